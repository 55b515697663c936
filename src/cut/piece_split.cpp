#include "cut/piece_split.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <queue>
#include <set>

#include "core/edge_key.h"
#include "cut/split_mesh.h"
#include "quadric/chart.h"

namespace qc {

std::vector<Piece> split_piece(const Piece& piece, const std::vector<int>& path, int cut_id,
                               std::vector<std::vector<int>>* origins) {
  std::map<std::pair<int, int>, bool> on_path;  // undirected → runs along the path's direction
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int a = path[i], b = path[i + 1];
    on_path[edge_key(a, b)] = a < b;
  }
  std::map<std::pair<int, int>, PieceEdge> old_boundary;
  for (const auto& loop : piece.boundary)
    for (const PieceEdge& e : loop) old_boundary[{e.from, e.to}] = e;
  const SplitMesh split = split_along_edges(
      piece.mesh.F, [&](int a, int b) { return on_path.count(edge_key(a, b)) > 0; });
  int count = 0;
  const std::vector<int> comp = triangle_components(split.F, count);
  std::vector<Piece> out;
  if (origins) origins->clear();
  for (int c = 0; c < count; ++c) {
    Piece p;
    p.region = piece.region;
    p.surface = piece.surface;
    p.notes = piece.notes;
    p.shape_error = piece.shape_error;
    std::map<int, int> local;
    std::vector<int> orig;
    for (std::size_t f = 0; f < split.F.size(); ++f) {
      if (comp[f] != c) continue;
      Tri t;
      for (int k = 0; k < 3; ++k) {
        auto it = local.find(split.F[f][k]);
        if (it == local.end()) {
          it = local.emplace(split.F[f][k], static_cast<int>(p.mesh.V.size())).first;
          const int o = split.origin[split.F[f][k]];
          orig.push_back(o);
          p.mesh.V.push_back(piece.mesh.V[o]);
          p.uv.push_back(piece.uv[o]);
        }
        t[k] = it->second;
      }
      p.mesh.F.push_back(t);
    }
    p.boundary = labelled_boundary(p.mesh.F, [&](int a, int b) {
      PieceEdge e;
      const int oa = orig[a], ob = orig[b];
      auto it = old_boundary.find({oa, ob});
      if (it != old_boundary.end()) {
        e = it->second;
      } else {
        auto pe = on_path.find(edge_key(oa, ob));
        e.kind = EdgeKind::cut;
        e.id = cut_id;
        e.side = pe != on_path.end() && ((oa < ob) == pe->second) ? 0 : 1;
      }
      return e;
    });
    p.cuts = boundary_cuts(p);
    out.push_back(std::move(p));
    if (origins) origins->push_back(std::move(orig));
  }
  return out;
}

namespace {

/// Angle defect 2π − Σ corner angles per vertex.
std::vector<double> angle_defects(const Mesh& m) {
  std::vector<double> defect(m.V.size(), 2 * std::numbers::pi);
  for (const Tri& t : m.F)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = m.V[t[(k + 1) % 3]] - m.V[t[k]], b = m.V[t[(k + 2) % 3]] - m.V[t[k]];
      const double na = norm(a), nb = norm(b);
      if (na > 0 && nb > 0) defect[t[k]] -= std::acos(std::clamp(dot(a, b) / (na * nb), -1.0, 1.0));
    }
  return defect;
}

/// Shortest edge paths from every vertex with dist 0 (the sources): distance and predecessor.
void shortest_paths(const Mesh& m, const std::vector<std::vector<int>>& nb,
                    std::vector<double>& dist, std::vector<int>& prev) {
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (std::size_t v = 0; v < dist.size(); ++v)
    if (dist[v] == 0) heap.push({0.0, static_cast<int>(v)});
  while (!heap.empty()) {
    const auto [d, a] = heap.top();
    heap.pop();
    if (d > dist[a]) continue;
    for (int b : nb[a]) {
      const double nd = d + distance(m.V[a], m.V[b]);
      if (nd < dist[b]) dist[b] = nd, prev[b] = a, heap.push({nd, b});
    }
  }
}

}  // namespace

std::vector<int> cone_cut_tree(const Mesh& mesh, double min_defect, int max_cones) {
  const int nv = static_cast<int>(mesh.V.size());
  if (nv < 3) return {};
  std::vector<std::vector<int>> nb(nv);
  for (const Tri& t : mesh.F)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (std::find(nb[a].begin(), nb[a].end(), b) == nb[a].end())
        nb[a].push_back(b), nb[b].push_back(a);
    }
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> defect = angle_defects(mesh);
  std::vector<int> order(nv);
  for (int v = 0; v < nv; ++v) order[v] = v;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return defect[a] > defect[b]; });
  std::vector<int> cones;
  for (int v : order)
    if (defect[v] > min_defect && static_cast<int>(cones.size()) < max_cones) cones.push_back(v);
  if (cones.size() < 2) {
    // No sharp corners: two far-apart vertices (farthest from vertex 0, then from that one).
    std::vector<double> dist(nv, inf);
    std::vector<int> prev(nv, -1);
    dist[0] = 0;
    shortest_paths(mesh, nb, dist, prev);
    const int a = static_cast<int>(std::max_element(dist.begin(), dist.end(),
                                                    [](double x, double y) {
                                                      return (std::isfinite(x) ? x : -1) <
                                                             (std::isfinite(y) ? y : -1);
                                                    }) -
                                   dist.begin());
    std::fill(dist.begin(), dist.end(), inf);
    dist[a] = 0;
    shortest_paths(mesh, nb, dist, prev);
    const int b = static_cast<int>(std::max_element(dist.begin(), dist.end(),
                                                    [](double x, double y) {
                                                      return (std::isfinite(x) ? x : -1) <
                                                             (std::isfinite(y) ? y : -1);
                                                    }) -
                                   dist.begin());
    cones = {a, b};
  }
  // The tree: from the first cone, add the shortest path to the nearest cone not yet in it.
  std::vector<char> in_tree(nv, 0);
  std::vector<std::vector<int>> tree(nv);
  in_tree[cones[0]] = 1;
  int tree_edges = 0;
  for (std::size_t added = 1; added < cones.size(); ++added) {
    std::vector<double> dist(nv, inf);
    std::vector<int> prev(nv, -1);
    for (int v = 0; v < nv; ++v)
      if (in_tree[v]) dist[v] = 0;
    shortest_paths(mesh, nb, dist, prev);
    int target = -1;
    for (int c : cones)
      if (!in_tree[c] && std::isfinite(dist[c]) && (target < 0 || dist[c] < dist[target]))
        target = c;
    if (target < 0) break;
    for (int v = target; !in_tree[v]; v = prev[v]) {
      in_tree[v] = 1;
      tree[v].push_back(prev[v]), tree[prev[v]].push_back(v);
      ++tree_edges;
    }
  }
  if (tree_edges == 0) return {};
  if (tree_edges == 1) {
    // A slit of one edge opens to a two-edge outline: lengthen it by a neighbour's edge.
    const int end = tree[cones[0]].empty() ? cones[1] : cones[0];
    const int other = tree[end][0];
    for (int w : nb[end])
      if (w != other) {
        tree[end].push_back(w), tree[w].push_back(end);
        break;
      }
  }
  // A walk around the tree: every edge down and back up.
  std::vector<int> walk;
  std::vector<std::pair<int, std::size_t>> stack = {{cones[0], 0}};
  std::vector<char> seen(nv, 0);
  seen[cones[0]] = 1;
  walk.push_back(cones[0]);
  while (!stack.empty()) {
    auto& [v, next] = stack.back();
    if (next < tree[v].size()) {
      const int w = tree[v][next++];
      if (seen[w]) continue;
      seen[w] = 1;
      walk.push_back(w);
      stack.push_back({w, 0});
    } else {
      stack.pop_back();
      if (!stack.empty()) walk.push_back(stack.back().first);
    }
  }
  return walk;
}

std::optional<std::vector<std::vector<PieceEdge>>> boundary_from_labels(
    const std::vector<Tri>& F, const std::map<std::pair<int, int>, PieceEdge>& labels) {
  bool unlabelled = false;
  auto loops = labelled_boundary(F, [&](int a, int b) {
    auto it = labels.find({a, b});
    if (it == labels.end()) return unlabelled = true, PieceEdge{};
    return it->second;
  });
  if (unlabelled) return std::nullopt;
  return loops;
}

std::vector<std::vector<PieceEdge>> labelled_boundary(
    const std::vector<Tri>& F, const std::function<PieceEdge(int, int)>& label) {
  // Directed edges, sorted and unique; a boundary edge is one whose reverse is not there.
  std::vector<std::pair<int, int>> directed;
  directed.reserve(3 * F.size());
  int max_vertex = -1;
  for (const Tri& t : F)
    for (int k = 0; k < 3; ++k)
      directed.push_back({t[k], t[(k + 1) % 3]}), max_vertex = std::max(max_vertex, t[k]);
  std::sort(directed.begin(), directed.end());
  directed.erase(std::unique(directed.begin(), directed.end()), directed.end());
  std::vector<PieceEdge> outgoing;  // boundary edges by (from, to)
  for (const auto& [a, b] : directed) {
    if (std::binary_search(directed.begin(), directed.end(), std::make_pair(b, a))) continue;
    PieceEdge e = label(a, b);
    e.from = a, e.to = b;
    outgoing.push_back(e);
  }
  // Per vertex, the first of its outgoing boundary edges not yet used: the loops take a
  // vertex's edges in (from, to) order, so a cursor per vertex finds the next one.
  std::vector<std::size_t> next(static_cast<std::size_t>(max_vertex + 1), outgoing.size());
  for (std::size_t i = outgoing.size(); i-- > 0;) next[outgoing[i].from] = i;
  std::vector<char> used(outgoing.size(), 0);
  auto take = [&](int v) -> std::size_t {
    std::size_t& i = next[v];
    while (i < outgoing.size() && outgoing[i].from == v && used[i]) ++i;
    return i < outgoing.size() && outgoing[i].from == v ? i : outgoing.size();
  };
  std::vector<std::vector<PieceEdge>> loops;
  for (std::size_t first = 0; first < outgoing.size(); ++first) {
    if (used[first]) continue;
    std::vector<PieceEdge> loop;
    const int start = outgoing[first].from;
    std::size_t i = first;
    while (i < outgoing.size()) {
      used[i] = 1;
      const PieceEdge e = outgoing[i];
      loop.push_back(e);
      if (e.to == start) break;
      i = take(e.to);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

void unwrap_periodic_u(Piece& piece) {
  if (piece.uv.empty()) return;
  std::vector<std::vector<int>> nb(piece.mesh.V.size());
  for (const Tri& t : piece.mesh.F)
    for (int k = 0; k < 3; ++k)
      nb[t[k]].push_back(t[(k + 1) % 3]), nb[t[(k + 1) % 3]].push_back(t[k]);
  std::vector<char> seen(piece.uv.size(), 0);
  std::vector<int> queue{0};
  seen[0] = 1;
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const int a = queue[h];
    for (int b : nb[a])
      if (!seen[b]) {
        seen[b] = 1;
        piece.uv[b][0] = piece.uv[a][0] + wrap_angle(piece.uv[b][0] - piece.uv[a][0]);
        queue.push_back(b);
      }
  }
}

long long euler_characteristic(const Piece& p) {
  long long boundary = 0;
  for (const auto& l : p.boundary) boundary += static_cast<long long>(l.size());
  const long long faces = static_cast<long long>(p.mesh.F.size());
  return static_cast<long long>(p.mesh.V.size()) - (3 * faces + boundary) / 2 + faces;
}

std::vector<int> boundary_cuts(const Piece& p) {
  std::set<int> cuts;
  for (const auto& l : p.boundary)
    for (const PieceEdge& e : l)
      if (e.kind == EdgeKind::cut) cuts.insert(e.id);
  return {cuts.begin(), cuts.end()};
}

}  // namespace qc
