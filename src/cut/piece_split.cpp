#include "cut/piece_split.h"

#include <algorithm>
#include <map>
#include <set>

#include "cut/split_mesh.h"

namespace qc {

std::vector<Piece> split_piece(const Piece& piece, const std::vector<int>& path, int cut_id) {
  std::map<std::pair<int, int>, bool> on_path;  // undirected → runs along the path's direction
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int a = path[i], b = path[i + 1];
    on_path[{std::min(a, b), std::max(a, b)}] = a < b;
  }
  std::map<std::pair<int, int>, PieceEdge> old_boundary;
  for (const auto& loop : piece.boundary)
    for (const PieceEdge& e : loop) old_boundary[{e.from, e.to}] = e;
  const SplitMesh split = split_along_edges(piece.mesh.F, [&](int a, int b) {
    return on_path.count({std::min(a, b), std::max(a, b)}) > 0;
  });
  int count = 0;
  const std::vector<int> comp = triangle_components(split.F, count);
  std::vector<Piece> out;
  for (int c = 0; c < count; ++c) {
    Piece p;
    p.region = piece.region;
    p.surface = piece.surface;
    p.notes = piece.notes;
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
        auto pe = on_path.find({std::min(oa, ob), std::max(oa, ob)});
        e.kind = EdgeKind::cut;
        e.id = cut_id;
        e.side = pe != on_path.end() && ((oa < ob) == pe->second) ? 0 : 1;
      }
      return e;
    });
    p.cuts = boundary_cuts(p);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<std::vector<PieceEdge>> labelled_boundary(const std::vector<Tri>& F,
                                                      const std::function<PieceEdge(int, int)>& label) {
  // Directed edges, sorted and unique; a boundary edge is one whose reverse is not there.
  std::vector<std::pair<int, int>> directed;
  directed.reserve(3 * F.size());
  int max_vertex = -1;
  for (const Tri& t : F)
    for (int k = 0; k < 3; ++k) directed.push_back({t[k], t[(k + 1) % 3]}), max_vertex = std::max(max_vertex, t[k]);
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
