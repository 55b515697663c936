#include "unfold/close_cuts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/polygon2d.h"
#include "cut/piece_split.h"
#include "unfold/measure.h"

namespace qc {
namespace {

/// The diagonal of the bounding box of `uv`.
double flat_size(const std::vector<Vec2>& uv) {
  if (uv.empty()) return 0;
  Vec2 lo = uv[0], hi = uv[0];
  for (const Vec2& p : uv)
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return length(hi - lo);
}

/// The two sides of a cut on one piece, paired edge by edge: `to` (each side-1 vertex of a
/// paired edge onto the side-0 vertex at its place in 3D, within `tol`; -1 elsewhere, and at
/// a vertex both sides share, a dart's tip), and the side-1 edges (from, to) whose reverse
/// partner is a side-0 edge here.
/// A cut that goes on to other pieces pairs only where both its sides are on this one.
struct SlitPairs {
  std::vector<int> to;
  std::vector<std::pair<int, int>> edges;
};
SlitPairs slit_pairs(const Piece& p, int cut, double tol) {
  std::vector<std::pair<int, int>> side1;
  std::set<std::pair<int, int>> side0;
  std::set<int> side0_points;
  for (const auto& loop : p.boundary)
    for (const PieceEdge& e : loop)
      if (e.kind == EdgeKind::cut && e.id == cut) {
        if (e.side == 0)
          side0.insert({e.from, e.to}), side0_points.insert(e.from), side0_points.insert(e.to);
        else
          side1.push_back({e.from, e.to});
      }
  SlitPairs s;
  if (side0.empty() || side1.empty()) return s;
  // The side-0 vertex at the place of b: b itself where both sides share it (a dart's tip).
  auto partner = [&](int b) {
    if (side0_points.count(b)) return b;
    int best = -1;
    double best_d = tol;
    for (int a : side0_points)
      if (const double d = distance(p.mesh.V[a], p.mesh.V[b]); d <= best_d) best_d = d, best = a;
    return best;
  };
  s.to.assign(p.mesh.V.size(), -1);
  for (const auto& [b, c] : side1) {
    const int pb = partner(b), pc = partner(c);
    if (pb < 0 || pc < 0 || !side0.count({pc, pb})) continue;
    if (pb != b) s.to[b] = pb;
    if (pc != c) s.to[c] = pc;
    s.edges.push_back({b, c});
  }
  if (s.edges.empty()) s.to.clear();
  return s;
}

/// How many boundary edges of a piece belong to `cut`.
int cut_edges(const std::vector<std::vector<PieceEdge>>& loops, int cut) {
  int n = 0;
  for (const auto& loop : loops)
    for (const PieceEdge& e : loop) n += e.kind == EdgeKind::cut && e.id == cut;
  return n;
}

/// Piece `p` (with flat positions `uv`) with each vertex v where to[v] ≥ 0 welded onto to[v],
/// so that `interior` edges of `cut` (both sides counted) become interior; those left on the
/// boundary keep their labels. False (and nothing changed) when fewer or more do, or the
/// result would not be a manifold genus-0 piece whose every boundary edge keeps its label.
bool weld_across(Piece& p, std::vector<Vec2>& uv, const std::vector<int>& to, int cut,
                 int interior) {
  const int nv = static_cast<int>(p.mesh.V.size());
  // New indices: the vertices kept, in their order.
  std::vector<int> index(nv, -1);
  int kept = 0;
  for (int v = 0; v < nv; ++v)
    if (to[v] < 0) index[v] = kept++;
  for (int v = 0; v < nv; ++v)
    if (to[v] >= 0) index[v] = index[to[v]];
  Piece w = p;
  w.mesh.V.assign(kept, Vec3{});
  w.uv.assign(kept, Vec2{});
  std::vector<Vec2> wuv(kept);
  for (int v = 0; v < nv; ++v)
    if (to[v] < 0) {
      w.mesh.V[index[v]] = p.mesh.V[v];
      if (static_cast<std::size_t>(v) < p.uv.size()) w.uv[index[v]] = p.uv[v];
      wuv[index[v]] = uv[v];
    }
  std::map<std::pair<int, int>, int> directed;
  for (Tri& t : w.mesh.F) {
    for (int& v : t) v = index[v];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
    for (int k = 0; k < 3; ++k)
      if (++directed[{t[k], t[(k + 1) % 3]}] > 1) return false;  // not manifold or not oriented
  }
  std::map<std::pair<int, int>, PieceEdge> label;
  for (const auto& loop : p.boundary)
    for (PieceEdge e : loop) {
      e.from = index[e.from], e.to = index[e.to];
      if (!(e.kind == EdgeKind::cut && e.id == cut) || !label.count({e.from, e.to}))
        label[{e.from, e.to}] = e;
    }
  auto loops = boundary_from_labels(w.mesh.F, label);
  if (!loops || cut_edges(p.boundary, cut) - cut_edges(*loops, cut) != interior) return false;
  w.boundary = std::move(*loops);
  // No new vertex where the boundary touches itself (copies welded at a point, not along edges).
  auto touching = [](const std::vector<std::vector<PieceEdge>>& boundary) {
    std::set<int> starts;
    int n = 0;
    for (const auto& loop : boundary)
      for (const PieceEdge& e : loop) n += !starts.insert(e.from).second;
    return n;
  };
  if (touching(w.boundary) > touching(p.boundary)) return false;
  if (euler_characteristic(w) != 2 - static_cast<long long>(w.boundary.size())) return false;
  // The outline first: the loop that bounds the most area on paper (either way round).
  auto area = [&](const std::vector<PieceEdge>& loop) {
    double a = 0;
    for (const PieceEdge& e : loop)
      a += wuv[e.from][0] * wuv[e.to][1] - wuv[e.to][0] * wuv[e.from][1];
    return 0.5 * std::abs(a);
  };
  std::stable_sort(w.boundary.begin(), w.boundary.end(),
                   [&](const auto& x, const auto& y) { return area(x) > area(y); });
  w.cuts = boundary_cuts(w);
  p = std::move(w);
  uv = std::move(wuv);
  return true;
}

}  // namespace

bool close_cut(Piece& piece, std::vector<Vec2>& uv, int cut, double tolerance) {
  // Every edge of both sides pairs here, and the two copies of each vertex lie together on paper.
  const double tol = tolerance * flat_size(uv);
  const SlitPairs pairs = slit_pairs(piece, cut, tol);
  const int edges = cut_edges(piece.boundary, cut);
  if (pairs.edges.empty() || 2 * static_cast<int>(pairs.edges.size()) != edges) return false;
  for (std::size_t v = 0; v < pairs.to.size(); ++v)
    if (pairs.to[v] >= 0 && length(uv[v] - uv[pairs.to[v]]) > tol) return false;
  return weld_across(piece, uv, pairs.to, cut, edges);
}

SlitOpening slit_opening(const Piece& piece, const std::vector<Vec2>& uv, int cut,
                         double tolerance) {
  SlitOpening s;
  const SlitPairs pairs = slit_pairs(piece, cut, tolerance * flat_size(uv));
  for (std::size_t v = 0; v < pairs.to.size(); ++v)
    if (pairs.to[v] >= 0) s.width = std::max(s.width, length(uv[v] - uv[pairs.to[v]]));
  for (const auto& [b, c] : pairs.edges) s.length += length(uv[c] - uv[b]);
  s.found = !pairs.edges.empty();
  return s;
}

bool weld_slit(Piece& piece, std::vector<Vec2>& uv, int cut, double tolerance) {
  const SlitPairs pairs = slit_pairs(piece, cut, tolerance * flat_size(uv));
  return !pairs.edges.empty() &&
         weld_across(piece, uv, pairs.to, cut, 2 * static_cast<int>(pairs.edges.size()));
}

bool simple_once_closed(const Piece& piece, const std::vector<Vec2>& uv, double tolerance) {
  std::set<int> sides[2];
  for (const auto& loop : piece.boundary)
    for (const PieceEdge& e : loop)
      if (e.kind == EdgeKind::cut) sides[std::clamp(e.side, 0, 1)].insert(e.id);
  Piece p = piece;
  std::vector<Vec2> q = uv;
  bool closed = false;
  for (int c : sides[0])
    if (sides[1].count(c)) closed = close_cut(p, q, c, tolerance) || closed;
  if (!closed) return false;
  std::vector<std::vector<Vec2>> loops;
  for (const auto& loop : p.boundary) {
    loops.emplace_back();
    for (const PieceEdge& e : loop) loops.back().push_back(q[e.from]);
  }
  return count_loop_crossings(loops) == 0;
}

int close_flat_cuts(FlatSet& set, double tolerance) {
  int closed = 0;
  for (std::size_t c = 0; c < set.pieces.cuts.size(); ++c) {
    CutLine& cut = set.pieces.cuts[c];
    const int i = cut.pieces[0];
    if (cut.closed || i < 0 || i != cut.pieces[1] || static_cast<std::size_t>(i) >= set.flat.size())
      continue;
    Piece& p = set.pieces.pieces[i];
    if (!close_cut(p, set.flat[i].uv, static_cast<int>(c), tolerance)) continue;
    cut.closed = true;
    p.notes.push_back(
        "cut " + std::to_string(c) +
        " closed again: its two sides lie on each other on paper, so the piece keeps " +
        std::to_string(p.boundary.size() - 1) + (p.boundary.size() == 2 ? " hole" : " holes"));
    ++closed;
  }
  return closed;
}

}  // namespace qc
