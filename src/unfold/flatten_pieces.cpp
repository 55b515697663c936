#include "unfold/flatten_pieces.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>

#include <tbb/parallel_for.h>

#include "core/errors.h"
#include "cut/split_mesh.h"

namespace qc {
namespace {

/// Shortest path along interior edges between two boundary vertices of a piece (Dijkstra, 3D
/// edge lengths); empty if there is none.
std::vector<int> shortest_cross_path(const Piece& p, int from, int to, const std::vector<char>& on_boundary,
                                     double& length) {
  const int n = static_cast<int>(p.mesh.V.size());
  std::vector<std::vector<int>> nb(n);
  std::set<std::pair<int, int>> boundary_edges;
  for (const auto& loop : p.boundary)
    for (const PieceEdge& e : loop) boundary_edges.insert({std::min(e.from, e.to), std::max(e.from, e.to)});
  for (const Tri& t : p.mesh.F)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b && !boundary_edges.count({a, b})) nb[a].push_back(b), nb[b].push_back(a);
    }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[from] = 0;
  queue.push({0, from});
  while (!queue.empty()) {
    const auto [d, a] = queue.top();
    queue.pop();
    if (d > dist[a]) continue;
    if (a == to) break;
    if (a != from && on_boundary[a]) continue;  // the path stays inside
    for (int b : nb[a]) {
      const double nd = d + distance(p.mesh.V[a], p.mesh.V[b]);
      if (nd < dist[b]) dist[b] = nd, prev[b] = a, queue.push({nd, b});
    }
  }
  length = dist[to];
  if (!std::isfinite(length)) return {};
  std::vector<int> path;
  for (int v = to; v >= 0; v = prev[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

/// The split path of a piece: among eight evenly spread starting points on its boundary, the
/// shortest interior path to the boundary point half the boundary away.
std::vector<int> split_path(const Piece& p) {
  if (p.boundary.empty()) return {};
  const auto& loop = p.boundary[0];
  const int n = static_cast<int>(loop.size());
  std::vector<char> on_boundary(p.mesh.V.size(), 0);
  for (const auto& l : p.boundary)
    for (const PieceEdge& e : l) on_boundary[e.from] = 1;
  std::vector<int> best;
  double best_len = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8 && n >= 4; ++k) {
    const int i = k * n / 8, j = (i + n / 2) % n;
    double len = 0;
    std::vector<int> path = shortest_cross_path(p, loop[i].from, loop[j].from, on_boundary, len);
    if (path.size() >= 2 && len < best_len) best_len = len, best = std::move(path);
  }
  return best;
}

struct Work {
  Piece piece;
  int original;
  int splits;
};

}  // namespace

std::vector<Piece> split_piece(const Piece& piece, const std::vector<int>& path, int cut_id) {
  std::map<std::pair<int, int>, bool> on_path;  // undirected → runs along the path's direction
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int a = path[i], b = path[i + 1];
    on_path[{std::min(a, b), std::max(a, b)}] = a < b;
  }
  std::map<std::pair<int, int>, PieceEdge> old_boundary;
  for (const auto& loop : piece.boundary)
    for (const PieceEdge& e : loop) old_boundary[{e.from, e.to}] = e;
  const SplitMesh split = split_along_edges(piece.mesh.F, static_cast<int>(piece.mesh.V.size()), [&](int a, int b) {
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
    std::set<std::pair<int, int>> directed;
    for (const Tri& t : p.mesh.F)
      for (int k = 0; k < 3; ++k) directed.insert({t[k], t[(k + 1) % 3]});
    std::multimap<int, PieceEdge> outgoing;
    for (const auto& [a, b] : directed) {
      if (directed.count({b, a})) continue;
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
      e.from = a, e.to = b;
      outgoing.insert({a, e});
    }
    while (!outgoing.empty()) {
      std::vector<PieceEdge> loop;
      auto it = outgoing.begin();
      const int start = it->first;
      while (it != outgoing.end()) {
        const PieceEdge e = it->second;
        outgoing.erase(it);
        loop.push_back(e);
        if (e.to == start) break;
        it = outgoing.find(e.to);
      }
      p.boundary.push_back(std::move(loop));
    }
    std::set<int> cuts;
    for (const auto& l : p.boundary)
      for (const PieceEdge& e : l)
        if (e.kind == EdgeKind::cut) cuts.insert(e.id);
    p.cuts.assign(cuts.begin(), cuts.end());
    out.push_back(std::move(p));
  }
  return out;
}

FlatSet flatten_pieces(const PieceSet& input, const FlattenOptions& opt) {
  FlatSet out;
  out.pieces.cuts = input.cuts;
  out.pieces.notes = input.notes;
  // Each original piece is processed on its own (in parallel); split cuts get ids afterwards.
  struct Result {
    std::vector<Piece> pieces;
    std::vector<FlatPiece> flat;
    std::vector<std::array<int, 2>> split_cuts;  // (local piece on side 0, side 1) per split
  };
  std::vector<Result> results(input.pieces.size());
  tbb::parallel_for(std::size_t(0), input.pieces.size(), [&](std::size_t i) {
    Result& res = results[i];
    std::vector<Work> todo{{input.pieces[i], static_cast<int>(i), 0}};
    int splits_done = 0;
    // Split cuts are numbered locally from a large base, then renumbered.
    constexpr int kLocal = 1 << 28;
    while (!todo.empty()) {
      Work w = std::move(todo.back());
      todo.pop_back();
      FlatPiece fp;
      fp.original = w.original;
      fp.splits = w.splits;
      bool ok = false;
      try {
        if (opt.method == UnfoldMethod::best) {
          const UnfoldChoice c = choose_unfolding(w.piece.mesh, opt.unfold);
          fp.uv = c.uv, fp.method = c.method, fp.quality = c.quality;
        } else {
          fp.uv = unfold(w.piece.mesh, opt.method, opt.unfold);
          fp.method = opt.method;
          fp.quality = measure_unfolding(w.piece.mesh, fp.uv);
        }
        ok = true;
      } catch (const SolverError& e) {
        w.piece.notes.push_back(std::string("unfolding failed: ") + e.what());
      }
      if (ok && !fp.quality.valid() && splits_done < opt.max_splits) {
        const std::vector<int> path = split_path(w.piece);
        if (!path.empty()) {
          std::vector<Piece> halves = split_piece(w.piece, path, kLocal + splits_done);
          if (halves.size() == 2) {
            ++splits_done;
            for (Piece& h : halves) todo.push_back({std::move(h), w.original, w.splits + 1});
            continue;
          }
        }
      }
      if (ok && !fp.quality.valid())
        w.piece.notes.push_back(fp.quality.flipped ? "flipped triangles remain" : "its outline overlaps itself");
      if (!ok) fp.uv.assign(w.piece.mesh.V.size(), Vec2{0, 0});
      res.pieces.push_back(std::move(w.piece));
      res.flat.push_back(std::move(fp));
    }
    res.split_cuts.assign(splits_done, {-1, -1});
  });
  for (std::size_t i = 0; i < results.size(); ++i) {
    Result& res = results[i];
    const int base_piece = static_cast<int>(out.pieces.pieces.size());
    const int base_cut = static_cast<int>(out.pieces.cuts.size());
    for (std::size_t s = 0; s < res.split_cuts.size(); ++s) {
      CutLine cl;
      cl.region = input.pieces[i].region;
      cl.rule = "split";
      out.pieces.cuts.push_back(cl);
    }
    for (std::size_t k = 0; k < res.pieces.size(); ++k) {
      Piece& p = res.pieces[k];
      const int pid = base_piece + static_cast<int>(k);
      for (auto& loop : p.boundary)
        for (PieceEdge& e : loop) {
          if (e.kind != EdgeKind::cut) continue;
          if (e.id >= (1 << 28)) {
            e.id = base_cut + (e.id - (1 << 28));
            out.pieces.cuts[e.id].length += 0.5 * distance(p.mesh.V[e.from], p.mesh.V[e.to]);
          }
          out.pieces.cuts[e.id].pieces[e.side] = pid;
        }
      std::set<int> cuts;
      for (const auto& l : p.boundary)
        for (const PieceEdge& e : l)
          if (e.kind == EdgeKind::cut) cuts.insert(e.id);
      p.cuts.assign(cuts.begin(), cuts.end());
      out.pieces.pieces.push_back(std::move(p));
      out.flat.push_back(std::move(res.flat[k]));
    }
  }
  return out;
}

}  // namespace qc
