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
#include "cut/piece_split.h"

namespace qc {
namespace {

/// Shortest path along interior edges from a boundary vertex to another boundary vertex that is
/// at least a quarter of the loop away along the boundary (Dijkstra, 3D edge lengths), through
/// interior vertices only; empty if there is none.
/// \param position per vertex, its index along the boundary loop (−1 inside); n the loop length
std::vector<int> shortest_cross_path(const Piece& p, int from, const std::vector<int>& position, int n,
                                     const std::vector<char>& on_boundary, double& length) {
  const int nv = static_cast<int>(p.mesh.V.size());
  std::vector<std::vector<int>> nb(nv);
  std::set<std::pair<int, int>> boundary_edges;
  for (const auto& loop : p.boundary)
    for (const PieceEdge& e : loop) boundary_edges.insert({std::min(e.from, e.to), std::max(e.from, e.to)});
  for (const Tri& t : p.mesh.F)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b && !boundary_edges.count({a, b})) nb[a].push_back(b), nb[b].push_back(a);
    }
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<int> prev(nv, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[from] = 0;
  queue.push({0, from});
  int to = -1;
  auto far_enough = [&](int v) {
    if (position[v] < 0) return false;
    const int d = std::abs(position[v] - position[from]);
    return std::min(d, n - d) >= n / 4;
  };
  while (!queue.empty()) {
    const auto [d, a] = queue.top();
    queue.pop();
    if (d > dist[a]) continue;
    if (a != from && far_enough(a)) {
      to = a;
      break;
    }
    if (a != from && on_boundary[a]) continue;  // the path stays inside
    for (int b : nb[a]) {
      const double nd = d + distance(p.mesh.V[a], p.mesh.V[b]);
      if (nd < dist[b]) dist[b] = nd, prev[b] = a, queue.push({nd, b});
    }
  }
  if (to < 0) return {};
  length = dist[to];
  std::vector<int> path;
  for (int v = to; v >= 0; v = prev[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

/// The split path of a piece: among eight evenly spread starting points on its boundary, the
/// shortest interior path to a boundary point at least a quarter of the boundary away.
std::vector<int> split_path(const Piece& p) {
  if (p.boundary.empty()) return {};
  const auto& loop = p.boundary[0];
  const int n = static_cast<int>(loop.size());
  std::vector<char> on_boundary(p.mesh.V.size(), 0);
  for (const auto& l : p.boundary)
    for (const PieceEdge& e : l) on_boundary[e.from] = 1;
  std::vector<int> position(p.mesh.V.size(), -1);
  for (int i = 0; i < n; ++i) position[loop[i].from] = i;
  std::vector<int> best;
  double best_len = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8 && n >= 4; ++k) {
    const int i = k * n / 8;
    double len = 0;
    std::vector<int> path = shortest_cross_path(p, loop[i].from, position, n, on_boundary, len);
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
      // Good: one-to-one, and glues (boundary lengths kept to 0.1 %).
      const bool good = ok && fp.quality.valid() && fp.quality.boundary_error <= opt.max_boundary_error;
      if (ok && !good && splits_done < opt.max_splits) {
        const std::vector<int> path = split_path(w.piece);
        if (!path.empty()) {
          std::vector<Piece> halves = split_piece(w.piece, path, kLocal + splits_done);
          if (halves.size() >= 2) {
            ++splits_done;
            for (Piece& h : halves) todo.push_back({std::move(h), w.original, w.splits + 1});
            continue;
          }
          w.piece.notes.push_back("a split gave " + std::to_string(halves.size()) + " parts");
        } else {
          int interior = 0;
          std::vector<char> ob(w.piece.mesh.V.size(), 0);
          for (const auto& l : w.piece.boundary)
            for (const PieceEdge& e : l) ob[e.from] = 1;
          for (char c : ob) interior += !c;
          w.piece.notes.push_back("no split path across it (" + std::to_string(interior) + " interior vertices, boundary " +
                                  std::to_string(w.piece.boundary.empty() ? 0 : w.piece.boundary[0].size()) + ")");
        }
      }
      if (ok && !fp.quality.valid())
        w.piece.notes.push_back(fp.quality.flipped ? "flipped triangles remain" : "its outline overlaps itself");
      else if (ok && !good)
        w.piece.notes.push_back("boundary lengths are not kept to " + std::to_string(100 * opt.max_boundary_error) + " %");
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
      p.cuts = boundary_cuts(p);
      out.pieces.pieces.push_back(std::move(p));
      out.flat.push_back(std::move(res.flat[k]));
    }
  }
  return out;
}

}  // namespace qc
