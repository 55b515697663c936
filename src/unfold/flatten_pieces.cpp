#include "unfold/flatten_pieces.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <string>
#include <tuple>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/polygon2d.h"
#include "cut/piece_split.h"
#include "mesh/mesh_facts.h"
#include "quadric/project.h"
#include "unfold/arap.h"
#include "unfold/bff.h"
#include "unfold/close_cuts.h"
#include "unfold/developable_surface.h"
#include "unfold/measure.h"
#include "unfold/untangle.h"

namespace qc {
namespace {

/// Dijkstra on 3D edge lengths from `sources` to the nearest vertex with `is_target`, along
/// edges that are not on the boundary and through interior vertices only (a source may be on
/// the boundary), never through a `blocked` vertex; the path runs source … target, empty if no
/// target is reachable.
std::vector<int> shortest_path_to(const Piece& p, const std::vector<char>& on_boundary,
                                  const std::vector<int>& sources,
                                  const std::function<bool(int)>& is_target,
                                  const std::vector<char>* blocked = nullptr) {
  const int nv = static_cast<int>(p.mesh.V.size());
  std::set<std::pair<int, int>> boundary_edges;
  for (const auto& loop : p.boundary)
    for (const PieceEdge& e : loop)
      boundary_edges.insert({std::min(e.from, e.to), std::max(e.from, e.to)});
  std::vector<std::vector<int>> nb(nv);
  for (const Tri& t : p.mesh.F)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b && !boundary_edges.count({a, b})) nb[a].push_back(b), nb[b].push_back(a);
    }
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<int> prev(nv, -1);
  std::vector<char> source(nv, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int s : sources) dist[s] = 0, source[s] = 1, queue.push({0, s});
  int to = -1;
  while (!queue.empty()) {
    const auto [d, a] = queue.top();
    queue.pop();
    if (d > dist[a]) continue;
    if (!source[a] && is_target(a)) {
      to = a;
      break;
    }
    if (!source[a] && on_boundary[a]) continue;  // the path stays inside
    for (int b : nb[a]) {
      if (blocked && (*blocked)[b]) continue;
      const double nd = d + distance(p.mesh.V[a], p.mesh.V[b]);
      if (nd < dist[b]) dist[b] = nd, prev[b] = a, queue.push({nd, b});
    }
  }
  if (to < 0) return {};
  std::vector<int> path;
  for (int v = to; v >= 0; v = prev[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<char> boundary_flags(const Piece& p) {
  std::vector<char> on_boundary(p.mesh.V.size(), 0);
  for (const auto& l : p.boundary)
    for (const PieceEdge& e : l) on_boundary[e.from] = 1;
  return on_boundary;
}

/// Paths that separate two crossing edges of the flattened outline, so that the parts that
/// collide on paper become different pieces: from the arc of the outline between the two
/// edges (the shorter one, away from its ends) across the piece to the other arc, as far from
/// the crossing edges as the first arc is long first, then nearer (each distinct path once, in
/// that order). Empty if the outline is simple or no such path exists.
std::vector<std::vector<int>> separating_paths(const Piece& p, const std::vector<Vec2>& uv) {
  if (p.boundary.size() != 1) return {};
  const auto& loop = p.boundary[0];
  const int n = static_cast<int>(loop.size());
  std::vector<Vec2> outline(n);
  for (int i = 0; i < n; ++i) outline[i] = uv[loop[i].from];
  const std::vector<std::array<int, 2>> crossings = polygon_crossings(outline);
  if (crossings.empty()) return {};
  // The most local crossing: the one whose shorter arc is shortest.
  int best = 0, best_arc = n;
  for (int c = 0; c < static_cast<int>(crossings.size()); ++c) {
    const int d = crossings[c][1] - crossings[c][0];
    const int arc = std::min(d, n - d);
    if (arc < best_arc) best_arc = arc, best = c;
  }
  int i = crossings[best][0], j = crossings[best][1];
  if (n - (j - i) < j - i)
    std::swap(i, j), j += n;  // arc A = positions i+1 … j (mod n) is the shorter
  const int a_len = j - i, b_len = n - a_len;
  const int a_margin = (a_len - 1) / 4;
  std::vector<int> position(p.mesh.V.size(), -1);
  for (int k = 0; k < n; ++k) position[loop[k].from] = k;
  std::vector<int> sources;
  for (int k = a_margin; k <= a_len - 1 - a_margin; ++k)
    sources.push_back(loop[(i + 1 + k) % n].from);
  const std::vector<char> on_boundary = boundary_flags(p);
  // Far from the crossing first (then as far as a quarter of the other arc), so that neither
  // part is a sliver; nearer after.
  std::vector<std::vector<int>> paths;
  for (const int reach : {std::max(a_len, n / 16), (b_len - 1) / 4, a_len, 1}) {
    const int b_margin = std::max(1, std::min(reach, (b_len - 1) / 4));
    auto is_target = [&](int v) {
      if (position[v] < 0) return false;
      const int k = ((position[v] - (j + 1)) % n + n) % n;  // offset into arc B
      return k < b_len && k >= b_margin && k <= b_len - 1 - b_margin;
    };
    std::vector<int> path = shortest_path_to(p, on_boundary, sources, is_target);
    if (!path.empty() && std::find(paths.begin(), paths.end(), path) == paths.end())
      paths.push_back(std::move(path));
  }
  return paths;
}

/// A cut where the piece's curvature is, from the log scale factors u of its boundary-fixed
/// conformal map (bff_scale_factors; among the vertices of flipped triangles when there are
/// any). Where the paper must shrink most (the least u < 0: positive curvature, a cone) a dart,
/// the shortest path from the boundary to that vertex, lets the piece open there and stay one
/// piece. Where it must grow most (the largest u > 0: negative curvature, a saddle) a dart
/// would only make its two sides overlap, so the cut runs through that vertex from the
/// boundary to the boundary (the two shortest paths from it that share nothing else, ending at
/// least a quarter of the boundary's length apart), and each part takes half its excess angle.
/// The larger |u| decides. Empty if the piece has no interior vertex; `dart` tells which.
std::vector<int> curvature_path(const Piece& p, const std::vector<Vec2>& uv, bool& dart) {
  const std::vector<char> on_boundary = boundary_flags(p);
  std::vector<double> u;
  try {
    u = bff_scale_factors(p.mesh);
  } catch (const SolverError&) {
    return {};
  }
  std::vector<char> candidate(p.mesh.V.size(), 0);
  bool any_flipped = false;
  for (const Tri& t : p.mesh.F) {
    if (orient2d(uv[t[0]], uv[t[1]], uv[t[2]]) > 0) continue;
    for (int v : t)
      if (!on_boundary[v]) candidate[v] = 1, any_flipped = true;
  }
  int worst = -1;
  for (int v = 0; v < static_cast<int>(p.mesh.V.size()); ++v) {
    if (on_boundary[v] || (any_flipped && !candidate[v])) continue;
    if (worst < 0 || std::abs(u[v]) > std::abs(u[worst])) worst = v;
  }
  if (worst < 0) return {};
  auto reaches_boundary = [&](int v) { return on_boundary[v] != 0; };
  std::vector<int> first = shortest_path_to(p, on_boundary, {worst}, reaches_boundary);
  dart = u[worst] <= 0;
  if (dart || first.empty()) {
    std::reverse(first.begin(), first.end());
    return first;
  }
  // Through the saddle: a second path from it, apart from the first, to a far boundary point.
  const auto& loop = p.boundary[0];
  const int n = static_cast<int>(loop.size());
  std::vector<double> at(p.mesh.V.size(), -1.0);
  double perimeter = 0;
  for (int i = 0; i < n; ++i)
    at[loop[i].from] = perimeter,
    perimeter += distance(p.mesh.V[loop[i].from], p.mesh.V[loop[i].to]);
  const double end_at = at[first.back()];
  std::vector<char> blocked(p.mesh.V.size(), 0);
  for (std::size_t k = 1; k < first.size(); ++k) blocked[first[k]] = 1;
  auto far_end = [&](int v) {
    if (at[v] < 0 || end_at < 0) return false;
    const double d = std::abs(at[v] - end_at);
    return std::min(d, perimeter - d) >= perimeter / 4;
  };
  const std::vector<int> second = shortest_path_to(p, on_boundary, {worst}, far_end, &blocked);
  if (second.empty()) return {};
  std::vector<int> path(second.rbegin(), second.rend());    // far end … worst
  path.insert(path.end(), first.begin() + 1, first.end());  // … first's boundary end
  return path;
}

/// The length of a path of piece vertices in 3D.
double path_length(const Piece& p, const std::vector<int>& path) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    l += distance(p.mesh.V[path[i]], p.mesh.V[path[i + 1]]);
  return l;
}

/// split_paths' paths when none leaves its eight starting points: from each eighth of the
/// boundary as a whole (every point of it a start) to a point outside it, at least `quarter`
/// from both its ends (`at`: along the loop to each point, `position`: each vertex's point). A
/// piece whose boundary points see no interior vertex, as the sides of narrow gores cut nearly to
/// their pole where they join their flower's core, is split from the few points that do (the
/// cut ends at the core), across the core.
std::vector<std::pair<double, std::vector<int>>> split_paths_from_arcs(
    const Piece& p, const std::vector<char>& on_boundary, const std::vector<int>& position,
    const std::vector<double>& at, double quarter) {
  const auto& loop = p.boundary[0];
  const int n = static_cast<int>(loop.size());
  const double perimeter = at[n];
  std::vector<std::pair<double, std::vector<int>>> found;
  for (int k = 0; k < 8 && n >= 8; ++k) {
    const int first = k * n / 8, last = (k + 1) * n / 8 - 1;  // the arc's points
    std::vector<int> sources;
    for (int i = first; i <= last; ++i) sources.push_back(loop[i].from);
    auto far_enough = [&](int v) {
      if (position[v] < 0 || (position[v] >= first && position[v] <= last)) return false;
      const double x = at[position[v]];
      for (const int end : {first, last}) {
        const double d = std::abs(x - at[end]);
        if (std::min(d, perimeter - d) < quarter) return false;
      }
      return true;
    };
    std::vector<int> path = shortest_path_to(p, on_boundary, sources, far_enough);
    if (path.size() >= 2) found.emplace_back(path_length(p, path), std::move(path));
  }
  return found;
}

/// Split paths of a piece, shortest first: from each of eight starting points spread evenly along
/// its boundary, the shortest interior path to a boundary point at least a quarter of the
/// boundary away, the boundary measured by its points (family 0) or by its length in 3D
/// (family 1: it crosses the piece instead of cutting a corner off where the boundary's points
/// are dense); family 2 aims at a point 40–60 % of the boundary's length away, which halves it.
std::vector<std::vector<int>> split_paths(const Piece& p, int family) {
  if (p.boundary.empty()) return {};
  const auto& loop = p.boundary[0];
  const int n = static_cast<int>(loop.size());
  const std::vector<char> on_boundary = boundary_flags(p);
  std::vector<int> position(p.mesh.V.size(), -1);
  const bool points = family == 0;
  std::vector<double> at(n + 1, 0.0);  // along the loop to each point: its index, or its length
  for (int i = 0; i < n; ++i) {
    position[loop[i].from] = i;
    at[i + 1] = points ? i + 1 : at[i] + distance(p.mesh.V[loop[i].from], p.mesh.V[loop[i].to]);
  }
  const double perimeter = at[n];
  // By points: the k·n/8-th point, and at least n/4 points away (whole numbers). The third
  // family aims across: 40–60 % of the boundary's length away, so the piece is halved.
  const double quarter = points        ? static_cast<double>(n / 4)
                         : family == 1 ? perimeter / 4
                                       : 0.4 * perimeter;
  std::vector<std::pair<double, std::vector<int>>> found;
  for (int k = 0, i = 0; k < 8 && n >= 4; ++k) {
    if (points)
      i = k * n / 8;
    else
      while (i + 1 < n && at[i] < k * perimeter / 8) ++i;
    auto far_enough = [&, i](int v) {
      if (position[v] < 0) return false;
      const double d = std::abs(at[position[v]] - at[i]);
      return std::min(d, perimeter - d) >= quarter;
    };
    std::vector<int> path = shortest_path_to(p, on_boundary, {loop[i].from}, far_enough);
    if (path.size() >= 2) found.emplace_back(path_length(p, path), std::move(path));
  }
  if (found.empty()) found = split_paths_from_arcs(p, on_boundary, position, at, quarter);
  // Ties keep the order of the starting points.
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<int>> paths;
  for (auto& f : found)
    if (std::find(paths.begin(), paths.end(), f.second) == paths.end())
      paths.push_back(std::move(f.second));
  return paths;
}

/// The area of a piece's triangles in 3D.
double piece_area(const Piece& p) { return surface_area(p.mesh); }

/// The area of a piece's flat map (its paper, at true size).
double flat_area(const Piece& p, const FlatPiece& fp) {
  double a = 0;
  for (const Tri& t : p.mesh.F)
    a += 0.5 * std::abs(orient2d(fp.uv[t[0]], fp.uv[t[1]], fp.uv[t[2]]));
  return a;
}

struct Work {
  Piece piece;
  int original;
  int splits;
  std::string map_note = {};  ///< what was done to its map, noted on the piece if it is kept
  /// The part's map when the cut that made it was measured before it was made (a cut for
  /// stretch alone is made only where its parts strain less).
  std::optional<FlatPiece> premapped = std::nullopt;
  /// Whether that measure already bent this piece from that map and the bend did not meet
  /// the budget: bending it again would give the same (bend_piece is deterministic).
  bool bend_missed_budget = false;
};

/// A part of a cut for stretch alone as it was measured: its map, and whether a bend from it
/// was tried and missed the budget (Work::bend_missed_budget).
struct PartMap {
  FlatPiece map;
  bool bend_missed_budget = false;
};

/// What one input piece became: its pieces, their maps, and a rule per split cut.
struct Result {
  std::vector<Piece> pieces;
  std::vector<FlatPiece> flat;
  std::vector<std::string> split_rules;  // per split cut: "dart", "page" or "split"
};

/// Split cuts are numbered locally from this base, then renumbered.
constexpr int kLocal = 1 << 28;

/// The cuts one input piece may take: `limit` for what would not glue (flips, an outline that
/// overlaps itself, boundary lengths not kept, larger than the page), and half of it besides
/// for stretch alone, so that cuts against stretch never use up what gluing needs.
struct SplitBudget {
  int limit = 0;
  int done = 0;     ///< all cuts made (they number the local cut ids)
  int stretch = 0;  ///< of them, cuts made for stretch alone
  /// Whether a cut may leave a part under min_piece_area when every cut would and the piece
  /// would not glue uncut (off where a fragment's union with its neighbour is cut again).
  bool small_parts = true;
  bool room_to_glue() const { return done - stretch < limit; }
  bool room_for_stretch() const { return stretch < limit / 2; }
};

/// BFF's map with a few flipped triangles and an outline that does not cross itself, its
/// flips undone by laying out the vertices around them again (untangle_flips: the boundary,
/// and so every glued edge, stays exact). The work's map note says how many moved.
void untangle_exact_map(Work& w, std::vector<Vec2>& uv, UnfoldQuality& q) {
  if (q.flipped == 0 || q.overlap) return;
  std::vector<Vec2> fixed = uv;
  const UntangleResult r = untangle_flips(w.piece.mesh, fixed);
  if (r.flipped_after > 0) return;
  const UnfoldQuality fq = measure_unfolding(w.piece.mesh, fixed);
  if (!fq.valid()) return;
  w.map_note = "boundary-exact map: " + std::to_string(r.flipped_before) +
               " flipped triangles undone by laying out " + std::to_string(r.moved) +
               " vertices around them again";
  uv = std::move(fixed), q = fq;
}

/// Whether a map strains more than the stretch budget (max_strain_p95, max_strain_max) allows.
bool over_stretch_budget(const UnfoldQuality& q, const FlattenOptions& opt) {
  return q.strain_p95 > opt.max_strain_p95 || q.strain_max > opt.max_strain_max;
}

/// How far a map is over the stretch budget: the larger of strain_p95 / max_strain_p95 and
/// strain_max / max_strain_max (over 1: over the budget).
double stretch_excess(const UnfoldQuality& q, const FlattenOptions& opt) {
  return std::max(q.strain_p95 / opt.max_strain_p95, q.strain_max / opt.max_strain_max);
}

/// The note of a piece left over the stretch budget.
std::string stretch_note(const UnfoldQuality& q, const FlattenOptions& opt) {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "stretch above the budget: %.2f %% at the 95th percentile, %.2f %% at most (budget "
                "%.2f %%, %.2f %%)",
                100 * q.strain_p95, 100 * q.strain_max, 100 * opt.max_strain_p95,
                100 * opt.max_strain_max);
  return buf;
}

/// BFF's map over the stretch budget, its interior moved towards an isometry with the outline
/// held (arap with hold_boundary): BFF extends the boundary harmonically, which keeps every
/// boundary length but not the lengths inside. Kept when it strains less and stays one-to-one.
void relax_exact_map(Work& w, std::vector<Vec2>& uv, UnfoldQuality& q, const FlattenOptions& opt) {
  if (!q.valid() || !over_stretch_budget(q, opt)) return;
  ArapOptions ao;
  ao.hold_boundary = true;
  ao.max_iterations = 30;
  try {
    std::vector<Vec2> relaxed = arap(w.piece.mesh, uv, ao);
    const UnfoldQuality rq = measure_unfolding(w.piece.mesh, relaxed);
    if (!rq.valid() || !(stretch_excess(rq, opt) < stretch_excess(q, opt)) ||
        rq.strain_p95 > q.strain_p95 || rq.strain_max > q.strain_max)
      return;
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "inside relaxed with the outline held: stretch %.2f %% → %.2f %% (p95), %.2f %% "
                  "→ %.2f %% (max)",
                  100 * q.strain_p95, 100 * rq.strain_p95, 100 * q.strain_max, 100 * rq.strain_max);
    w.map_note += (w.map_note.empty() ? "" : "; ") + std::string(buf);
    uv = std::move(relaxed), q = rq;
  } catch (const SolverError&) {
    // Keep BFF's map.
  }
}

/// An outline that touches itself only along cuts whose two sides lie on each other (a flat
/// ring cut open to a disk) is no overlap: close_flat_cuts welds such cuts shut at the end.
void forgive_closed_slits(const Piece& piece, const std::vector<Vec2>& uv, UnfoldQuality& q) {
  if (q.overlap && q.flipped == 0 && simple_once_closed(piece, uv)) {
    q.overlap = false;
    q.boundary_crossings = 0;
  }
}
void forgive_closed_slits(const Piece& piece, FlatPiece& fp) {
  forgive_closed_slits(piece, fp.uv, fp.quality);
}

/// The flat map of one piece into fp (uv, method, quality). Returns false when no method
/// could map it (the reason is in the piece's notes).
bool map_piece(Work& w, const FlattenOptions& opt, const SplitBudget& budget, FlatPiece& fp) {
  try {
    std::optional<std::pair<std::vector<Vec2>, UnfoldQuality>> exact;  // BFF's map, when made
    if (opt.method == UnfoldMethod::best) {
      // The exact-boundary map (BFF) first. A piece whose BFF map is one-to-one and keeps
      // its lengths but is larger than the page, or stretches more than allowed while the
      // budget still has room for a dart, is cut (or, too large with no cut left, refused) on
      // that map alone: the choice rule puts
      // the exact boundary first, so the other three maps would only be measured to be
      // split (none of them keeps the boundary to within boundary_tie on a curved piece).
      try {
        std::vector<Vec2> uv = bff(w.piece.mesh, opt.unfold.bff);
        UnfoldQuality q = measure_unfolding(w.piece.mesh, uv);
        untangle_exact_map(w, uv, q);
        relax_exact_map(w, uv, q, opt);
        forgive_closed_slits(w.piece, uv, q);  // so that the choice below may take it
        RotatedBox box;
        const bool too_large = std::isfinite(opt.max_width + opt.max_height) &&
                               !fitting_box(uv, opt.max_width, opt.max_height, box);
        const bool too_stretched = over_stretch_budget(q, opt) && budget.room_for_stretch();
        if (q.valid() && q.boundary_error <= opt.max_boundary_error &&
            (too_large || too_stretched)) {
          fp.uv = std::move(uv), fp.method = UnfoldMethod::bff, fp.quality = q;
          forgive_closed_slits(w.piece, fp);
          return true;
        }
        exact.emplace(std::move(uv), q);
      } catch (const SolverError&) {
        // The full choice below tries every method.
      }
      const UnfoldChoice c = choose_unfolding(w.piece.mesh, opt.unfold, exact ? &*exact : nullptr);
      fp.uv = c.uv, fp.method = c.method, fp.quality = c.quality;
    } else {
      fp.uv = unfold(w.piece.mesh, opt.method, opt.unfold);
      fp.method = opt.method;
      fp.quality = measure_unfolding(w.piece.mesh, fp.uv);
    }
    forgive_closed_slits(w.piece, fp);
    return true;
  } catch (const SolverError& e) {
    w.piece.notes.push_back(std::string("unfolding failed: ") + e.what());
    return false;
  }
}

/// Whether the map is good enough and fits the page; `fits` is set.
bool map_is_good(const FlatPiece& fp, bool ok, const FlattenOptions& opt, bool& fits) {
  fits = true;
  if (ok && std::isfinite(opt.max_width + opt.max_height)) {
    RotatedBox box;
    fits = fitting_box(fp.uv, opt.max_width, opt.max_height, box);
  }
  return ok && fp.quality.valid() && fp.quality.boundary_error <= opt.max_boundary_error &&
         !over_stretch_budget(fp.quality, opt) && fits;
}

/// Distance (normalised units) within which a vertex counts as on its piece's quadric.
constexpr double kOnQuadric = 1e-6;

/// Whether every vertex of a piece lies on its quadric (within kOnQuadric): an analytic
/// chart's piece, not one of a discrete chart that follows the mesh (nor one with no quadric).
bool lies_on_its_quadric(const Piece& piece) {
  if (piece.surface.type == QuadricType::empty) return false;
  for (const Vec3& p : piece.mesh.V)
    if (distance(p, project_to_quadric(piece.surface, p)) > kOnQuadric) return false;
  return true;
}

/// How many halvings find the least share of a bend that meets the budget (bend_piece).
constexpr int kBendBisections = 6;

/// The largest distance between two position lists of the same mesh.
double farthest_move(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0;
  for (std::size_t v = 0; v < a.size(); ++v) d = std::max(d, distance(a[v], b[v]));
  return d;
}

/// Whether any triangle of `mesh` turns over when its vertices move to `x`.
bool turns_a_triangle(const Mesh& mesh, const std::vector<Vec3>& x) {
  for (const Tri& t : mesh.F) {
    const Vec3 a = cross(mesh.V[t[1]] - mesh.V[t[0]], mesh.V[t[2]] - mesh.V[t[0]]);
    const Vec3 b = cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]);
    if (!(dot(a, b) > 0)) return true;
  }
  return false;
}

/// One share t of a bend: the positions x₀ + t (x₁ − x₀), their bff map and its quality.
struct BendShare {
  double t = 0;
  std::vector<Vec3> x;
  std::vector<Vec2> uv;
  UnfoldQuality quality;
  bool mapped = false;
};

/// Shares of one bend of a piece (from its model positions x₀ to the developable surface x₁),
/// each flattened by bff; what bend_piece keeps of them.
class BendPath {
 public:
  BendPath(const Piece& piece, std::vector<Vec3> bent, const FlattenOptions& opt)
      : piece_(piece),
        bent_(std::move(bent)),
        opt_(opt),
        room_(opt.max_shape_error - piece.shape_error) {}

  BendShare at(double t) const {
    BendShare s;
    s.t = t;
    s.x.resize(bent_.size());
    for (std::size_t v = 0; v < bent_.size(); ++v)
      s.x[v] = piece_.mesh.V[v] + t * (bent_[v] - piece_.mesh.V[v]);
    Mesh m = piece_.mesh;
    m.V = s.x;
    try {
      s.uv = bff(m, opt_.unfold.bff);
    } catch (const SolverError&) {
      return s;
    }
    s.quality = measure_unfolding(m, s.uv);
    s.mapped = true;
    return s;
  }

  /// Within 80 % of the stretch budget (and one-to-one).
  bool meets_budget(const BendShare& s) const {
    return s.mapped && s.quality.valid() && s.quality.strain_p95 <= 0.8 * opt_.max_strain_p95 &&
           s.quality.strain_max <= 0.8 * opt_.max_strain_max;
  }

  /// A share a piece may take: within the room its shape error leaves, no triangle turned over,
  /// its map one-to-one with the boundary lengths kept.
  bool keepable(const BendShare& s) const {
    return s.mapped && s.quality.valid() &&
           s.quality.max_boundary_error <= opt_.max_boundary_error &&
           farthest_move(s.x, piece_.mesh.V) <= room_ && !turns_a_triangle(piece_.mesh, s.x);
  }

  /// The least share in (0, hi] that meets the budget, by bisection (`best` meets it at hi).
  BendShare least_meeting_budget(BendShare best) const {
    double lo = 0;
    for (int i = 0; i < kBendBisections; ++i) {
      BendShare s = at(0.5 * (lo + best.t));
      if (meets_budget(s))
        best = std::move(s);
      else
        lo = s.t;
    }
    return best;
  }

  /// The largest keepable share below `hi` (whose share is not), by bisection; t = 0 (the
  /// model, unmapped) when none is found.
  BendShare largest_keepable(double hi) const {
    BendShare best;
    for (int i = 0; i < kBendBisections; ++i) {
      BendShare s = at(0.5 * (best.t + hi));
      if (keepable(s))
        best = std::move(s);
      else
        hi = s.t;
    }
    return best;
  }

 private:
  const Piece& piece_;
  std::vector<Vec3> bent_;
  const FlattenOptions& opt_;
  double room_;
};

/// Bends a piece into a developable surface through its outline (developable_surface) and
/// flattens that again (bff: every length kept). With to_budget only as much of the bend is
/// taken as meets 80 % of the stretch budget — the positions x₀ + t (x₁ − x₀) for the least t
/// found by bisection — so the piece leaves the model no more than it must. A bend that cannot
/// be taken whole (a triangle turned over, a map that flips or changes the boundary lengths,
/// beyond max_shape_error) is taken as far as it can be: the largest such t. Kept only if the
/// new map strains less at the 95th percentile and at most and fits the page; then the piece's
/// mesh holds the bent shape. Returns whether it was kept.
bool bend_piece(Piece& piece, FlatPiece& fp, const FlattenOptions& opt, bool to_budget) {
  const UnfoldQuality& q = fp.quality;
  const double room = opt.max_shape_error - piece.shape_error;
  if (!q.valid() || q.strain_max <= opt.bend_threshold || !(room > 0)) return false;
  DevelopableOptions dop;
  // Half a bend within the room is the least a budget could take: beyond twice it, give up.
  dop.max_displacement = (to_budget ? 2 : 1) * room;
  DevelopableReport report;
  std::vector<Vec3> bent;
  try {
    bent = developable_surface(piece.mesh, dop, &report);
  } catch (const SolverError&) {
    return false;
  }
  if (report.gave_up) return false;
  const BendPath path(piece, std::move(bent), opt);
  BendShare share = path.at(1);
  if (to_budget && path.meets_budget(share)) share = path.least_meeting_budget(std::move(share));
  if (!path.keepable(share)) share = path.largest_keepable(share.t);
  if (!(share.t > 0)) return false;
  const UnfoldQuality& bq = share.quality;
  if (!(bq.strain_p95 < q.strain_p95) || !(bq.strain_max < q.strain_max)) return false;
  RotatedBox box;
  if (std::isfinite(opt.max_width + opt.max_height) &&
      !fitting_box(share.uv, opt.max_width, opt.max_height, box))
    return false;
  const double moved = farthest_move(share.x, piece.mesh.V);
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "bent %sinto a developable surface through its outline: stretch %.2f %% → %.2f %% "
                "(p95), %.2f %% → "
                "%.2f %% (max); moved at most %.2g of the diagonal",
                share.t < 1 && !path.meets_budget(share) ? "part of the way " : "",
                100 * q.strain_p95, 100 * bq.strain_p95, 100 * q.strain_max, 100 * bq.strain_max,
                moved);
  piece.notes.push_back(buf);
  piece.mesh.V = std::move(share.x);
  fp.uv = std::move(share.uv);
  fp.method = UnfoldMethod::bff;
  fp.quality = bq;
  piece.shape_error += moved;
  return true;
}

/// The parts of a piece cut along `path`, or none when the cut would leave the piece whole
/// and closed; `smallest` is set to the area of the smallest part when there are two or more
/// (infinite for a dart that opens the piece).
std::vector<Piece> parts_along(const Piece& piece, const std::vector<int>& path, int cut_id,
                               bool dart, double& smallest) {
  std::vector<Piece> parts = split_piece(piece, path, cut_id);
  const bool opened = dart && parts.size() == 1 && parts[0].boundary.size() == 1;
  if (parts.size() < 2 && !opened) return {};
  smallest = std::numeric_limits<double>::infinity();
  if (parts.size() >= 2)
    for (const Piece& h : parts) smallest = std::min(smallest, piece_area(h));
  return parts;
}

/// How many cuts for stretch alone are mapped and measured before the piece is left as it is.
constexpr int kStretchCutTries = 4;
/// cut_relieves_stretch: how much over the piece one part of an uneven cut may strain, and
/// the share of the piece's strained area its parts may keep.
constexpr double kPartStrainGrowth = 1.25;
constexpr double kStrainedAreaDrop = 0.85;

/// One part of a cut for stretch alone, mapped as it will be made: bent where that brings it
/// within the budget (a dart to a cone point, then the rest bent, where neither alone would
/// do), and whether it strains little enough for the cut to help (stretch_cut_helps).
struct MeasuredPart {
  bool helps = false;
  std::optional<Piece> bent;  ///< the part bent, where that was kept
  PartMap map;
};

MeasuredPart measure_part(const Piece& piece, const Work& w, const FlatPiece& fp,
                          const FlattenOptions& opt, const SplitBudget& budget) {
  MeasuredPart out;
  Work part{piece, w.original, w.splits + 1};
  FlatPiece& m = out.map.map;
  m.original = w.original;
  m.splits = w.splits + 1;
  if (!map_piece(part, opt, budget, m) || !m.quality.valid() ||
      m.quality.boundary_error > opt.max_boundary_error)
    return out;
  if (opt.surface != PieceSurface::exact && over_stretch_budget(m.quality, opt) &&
      !lies_on_its_quadric(piece)) {
    Piece bent = piece;
    FlatPiece bent_map = m;
    if (bend_piece(bent, bent_map, opt, opt.surface == PieceSurface::over_budget) &&
        !over_stretch_budget(bent_map.quality, opt))
      out.bent = std::move(bent), m = std::move(bent_map);
    else
      out.map.bend_missed_budget = true;
  }
  const bool p95_over = fp.quality.strain_p95 > opt.max_strain_p95;
  out.helps = p95_over ? m.quality.strain_p95 <= kPartStrainGrowth * fp.quality.strain_p95
                       : m.quality.strain_max <= 0.9 * fp.quality.strain_max &&
                             m.quality.strain_p95 <= opt.max_strain_p95;
  return out;
}

/// Whether a cut made for stretch alone relieves it (its parts mapped into `maps`): where the
/// piece strains more than max_strain_p95 at the 95th percentile, by cut_relieves_stretch;
/// where only its largest strain is over max_strain_max, every part's is a tenth under it and
/// none goes over max_strain_p95. A dart that does not relieve the stretch (a spike of
/// curvature at one vertex, a dart that only moves it) is not made. The parts are measured at
/// once (one TBB task each; once one fails, those not started are not measured).
bool stretch_cut_helps(std::vector<Piece>& parts, const Work& w, const FlatPiece& fp,
                       const FlattenOptions& opt, const SplitBudget& budget,
                       std::vector<std::optional<PartMap>>& maps) {
  std::vector<MeasuredPart> measured(parts.size());
  std::atomic<bool> refused{false};
  tbb::parallel_for(std::size_t(0), parts.size(), [&](std::size_t k) {
    if (refused.load()) return;
    measured[k] = measure_part(parts[k], w, fp, opt, budget);
    if (!measured[k].helps) refused = true;
  });
  if (refused) return false;
  std::vector<PartStrain> strains;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (measured[k].bent) parts[k] = std::move(*measured[k].bent);
    strains.push_back({piece_area(parts[k]), measured[k].map.map.quality.strain_p95});
    maps[k] = std::move(measured[k].map);
  }
  const bool p95_over = fp.quality.strain_p95 > opt.max_strain_p95;
  return !p95_over || cut_relieves_stretch(strains, {piece_area(w.piece), fp.quality.strain_p95});
}

/// Cuts a piece whose map is not good by what failed: an outline that runs into itself is
/// separated where it does; flips and boundary lengths that do not keep are the piece's
/// curvature: a dart to where it stretches most; failing both, a cut across the piece. A cut
/// that would leave a part under min_piece_area gives way to the next candidate. The parts go
/// back onto `todo`. Returns false (with a note) when no cut could be made.
bool cut_for_problem(Work& w, const FlatPiece& fp, bool fits, bool must, const FlattenOptions& opt,
                     SplitBudget& budget, std::vector<Work>& todo, Result& res) {
  // The candidates in order, each marked whether it is a dart.
  std::vector<std::pair<std::vector<int>, bool>> candidates;
  if (fp.quality.overlap)
    for (auto& path : separating_paths(w.piece, fp.uv))
      candidates.emplace_back(std::move(path), false);
  // Stretch alone is darted only in a piece that fits the page: a dart does not make a piece
  // smaller, and the parts of the page's cut get their own darts.
  const bool curvature = !fp.quality.valid() ||
                         fp.quality.boundary_error > opt.max_boundary_error ||
                         (fits && over_stretch_budget(fp.quality, opt));
  if ((candidates.empty() || fp.quality.overlap) && curvature) {
    bool is_dart = false;
    if (std::vector<int> path = curvature_path(w.piece, fp.uv, is_dart);
        !path.empty() && !(is_dart && fp.quality.overlap))
      candidates.emplace_back(std::move(path), is_dart);
  }
  for (auto& path : split_paths(w.piece, 0)) candidates.emplace_back(std::move(path), false);
  if (candidates.empty()) {
    int interior = 0;
    for (char c : boundary_flags(w.piece)) interior += !c;
    w.piece.notes.push_back(
        "no split path across it (" + std::to_string(interior) + " interior vertices, boundary " +
        std::to_string(w.piece.boundary.empty() ? 0 : w.piece.boundary[0].size()) + ")");
    return false;
  }
  // The first candidate whose parts are all large enough (the other split families made only
  // when the first candidates all leave a small part); failing that, for what would not glue,
  // the one whose smallest part is largest: a small piece can still be built, a piece that
  // overlaps itself or flips cannot.
  // For stretch alone, the first few such candidates are mapped, and the first whose parts
  // strain less is made (stretch_cut_helps).
  std::vector<Piece> parts, fallback;
  std::vector<std::optional<PartMap>> maps;
  bool dart = false, fallback_dart = false;
  double fallback_smallest = -1;
  std::size_t tried = 0;
  int measured = 0;
  for (int family = 1; family <= 3; ++family) {
    for (const auto& [path, is_dart] : candidates) {
      double smallest = 0;
      std::vector<Piece> cut = parts_along(w.piece, path, kLocal + budget.done, is_dart, smallest);
      ++tried;
      if (cut.empty()) continue;
      if (smallest >= opt.min_piece_area) {
        maps.assign(cut.size(), std::nullopt);
        if (!must &&
            (measured++ >= kStretchCutTries || !stretch_cut_helps(cut, w, fp, opt, budget, maps)))
          continue;
        parts = std::move(cut), dart = is_dart;
        break;
      }
      if (smallest > fallback_smallest)
        fallback = std::move(cut), fallback_dart = is_dart, fallback_smallest = smallest;
    }
    if (!parts.empty() || family == 3) break;
    candidates.clear();
    for (auto& path : split_paths(w.piece, family)) candidates.emplace_back(std::move(path), false);
  }
  // A map that flips nothing and lays nothing over itself, whose every boundary edge keeps its
  // length to within the glue's tolerance, that fits the page: kept rather than cut small.
  const bool tolerable =
      fp.quality.valid() && fp.quality.max_boundary_error <= opt.tolerable_boundary_error && fits;
  if (parts.empty() && must && budget.small_parts && !fallback.empty() && !tolerable) {
    parts = std::move(fallback), dart = fallback_dart;
    for (Piece& h : parts)
      h.notes.push_back(
          "cut from a piece where every cut of the " + std::to_string(tried) +
          " tried left a part under the smallest piece area (the most even one was made)");
  }
  if (parts.empty()) {
    w.piece.notes.push_back(measured > 0
                                ? "no cut of the " + std::to_string(measured) +
                                      " measured leaves it straining less"
                                : "no cut of the " + std::to_string(tried) +
                                      " tried leaves every part at least the smallest piece area");
    return false;
  }
  if (maps.size() != parts.size()) maps.assign(parts.size(), std::nullopt);
  ++budget.done;
  budget.stretch += !must;
  // "page": cut only because it was larger than the page.
  const bool only_size = fits == false && fp.quality.valid() &&
                         fp.quality.boundary_error <= opt.max_boundary_error &&
                         !over_stretch_budget(fp.quality, opt);
  res.split_rules.push_back(dart && parts.size() == 1 ? "dart" : only_size ? "page" : "split");
  for (std::size_t k = 0; k < parts.size(); ++k) {
    Work part{std::move(parts[k]), w.original, w.splits + 1};
    if (maps[k])
      part.premapped = std::move(maps[k]->map),
      part.bend_missed_budget = maps[k]->bend_missed_budget;
    todo.push_back(std::move(part));
  }
  return true;
}

/// The note of a piece that keeps a problem; a piece without a map becomes one point on
/// paper and counts every triangle as flat (so it is never taken for a good piece).
void note_remaining_problem(Work& w, FlatPiece& fp, bool ok, bool good, bool fits,
                            const FlattenOptions& opt) {
  if (ok && !fp.quality.valid())
    w.piece.notes.push_back(fp.quality.flipped ? "flipped triangles remain"
                                               : "its outline overlaps itself");
  else if (ok && fp.quality.boundary_error > opt.max_boundary_error)
    w.piece.notes.push_back("boundary lengths are not kept to " +
                            std::to_string(100 * opt.max_boundary_error) + " %");
  else if (ok && !fits)
    w.piece.notes.push_back("larger than the page");
  else if (ok && !good)
    w.piece.notes.push_back(stretch_note(fp.quality, opt));
  if (!ok) {
    fp.uv.assign(w.piece.mesh.V.size(), Vec2{0, 0});
    fp.quality = UnfoldQuality{};
    fp.quality.flipped = static_cast<int>(w.piece.mesh.F.size());
  }
}

/// Whether a note is one of note_remaining_problem's (it describes the piece's map, so a union's
/// new map replaces it).
bool is_map_problem_note(const std::string& n) {
  for (const char* prefix :
       {"flipped triangles remain", "its outline overlaps itself", "boundary lengths are not kept",
        "larger than the page", "mean stretch above", "stretch above the budget"})
    if (n.rfind(prefix, 0) == 0) return true;
  return false;
}

/// One input piece flattened, cut where its map fails, within its budget of cuts (`small_parts`:
/// see SplitBudget).
Result flatten_original(const Piece& piece, int index, const FlattenOptions& opt,
                        bool small_parts = true) {
  Result res;
  std::vector<Work> todo{{piece, index, 0}};
  SplitBudget budget;
  budget.small_parts = small_parts;
  budget.limit = opt.max_splits +
                 static_cast<int>(piece.mesh.F.size()) / std::max(1, opt.splits_per_triangles);
  while (!todo.empty()) {
    check_deadline("unfold");
    Work w = std::move(todo.back());
    todo.pop_back();
    FlatPiece fp;
    fp.original = w.original;
    fp.splits = w.splits;
    bool ok = true;
    if (w.premapped)
      fp = std::move(*w.premapped);
    else
      ok = map_piece(w, opt, budget, fp);
    bool fits = true;
    bool good = map_is_good(fp, ok, opt, fits);
    const bool must =
        !ok || !fp.quality.valid() || fp.quality.boundary_error > opt.max_boundary_error || !fits;
    // Stretch alone, on a piece that follows the mesh rather than its quadric: bent into a
    // developable surface before it is cut, where that meets the budget. A piece on its quadric
    // is cut by the rules and darted first (its shape is the model's own); it is bent only where
    // that leaves it over the budget (bend_pieces).
    if (ok && !good && !must && opt.surface != PieceSurface::exact && !w.bend_missed_budget &&
        !lies_on_its_quadric(w.piece)) {
      Piece bent = w.piece;
      FlatPiece bent_fp = fp;
      if (bend_piece(bent, bent_fp, opt, opt.surface == PieceSurface::over_budget) &&
          !over_stretch_budget(bent_fp.quality, opt)) {
        w.piece = std::move(bent), fp = std::move(bent_fp);
        good = true;
      }
    }
    if (ok && !good && (must ? budget.room_to_glue() : budget.room_for_stretch()) &&
        cut_for_problem(w, fp, fits, must, opt, budget, todo, res))
      continue;
    note_remaining_problem(w, fp, ok, good, fits, opt);
    if (!w.map_note.empty()) w.piece.notes.push_back(w.map_note);
    res.pieces.push_back(std::move(w.piece));
    res.flat.push_back(std::move(fp));
  }
  return res;
}

/// A directed boundary edge by its two end points, exactly.
using PointEdge = std::array<double, 6>;
PointEdge point_edge(const Vec3& a, const Vec3& b) { return {a[0], a[1], a[2], b[0], b[1], b[2]}; }

/// Piece `q` with piece `p` welded on along the boundary edges they share (the same two points,
/// in opposite directions: a seam between their regions or a cut between them), or nothing when
/// they share none or the union is not one disk. With `longest_run_only`, only the longest run of
/// shared edges is welded (a fragment that touches q along two stretches would close a ring; the
/// other stretches stay glued edges, both sides on the union). Labels, (u, v) and notes are
/// kept; the union lies on q's region and surface.
std::optional<Piece> welded(const Piece& q, const Piece& p, bool longest_run_only) {
  std::map<PointEdge, const PieceEdge*> q_edges;
  for (const auto& loop : q.boundary)
    for (const PieceEdge& e : loop) q_edges[point_edge(q.mesh.V[e.from], q.mesh.V[e.to])] = &e;
  std::vector<int> to_q(p.mesh.V.size(), -1);
  bool shared = false;
  for (const auto& loop : p.boundary) {
    const std::size_t n = loop.size();
    std::vector<const PieceEdge*> partner(n, nullptr);
    for (std::size_t i = 0; i < n; ++i)
      if (auto it = q_edges.find(point_edge(p.mesh.V[loop[i].to], p.mesh.V[loop[i].from]));
          it != q_edges.end())
        partner[i] = it->second;
    std::vector<char> keep(n, 0);
    for (std::size_t i = 0; i < n; ++i) keep[i] = partner[i] != nullptr;
    if (longest_run_only) {
      // The runs of shared edges along the loop; only the longest (in 3D) is welded.
      std::size_t start = 0;
      while (start < n && keep[start]) ++start;
      if (start == n) start = 0;  // all shared: one run
      double best = -1, len = 0;
      std::size_t best_first = 0, first = 0;
      for (std::size_t k = 1; k <= n; ++k) {
        const std::size_t i = (start + k) % n;
        if (keep[i]) {
          if (len == 0) first = i;
          len += distance(p.mesh.V[loop[i].from], p.mesh.V[loop[i].to]);
        }
        if ((!keep[i] || k == n) && len > 0) {
          if (len > best) best = len, best_first = first;
          len = 0;
        }
      }
      std::vector<char> run(n, 0);
      for (std::size_t i = best_first; best >= 0 && keep[i] && !run[i]; i = (i + 1) % n) run[i] = 1;
      keep = std::move(run);
    }
    for (std::size_t i = 0; i < n; ++i)
      if (keep[i]) {
        to_q[loop[i].from] = partner[i]->to, to_q[loop[i].to] = partner[i]->from;
        shared = true;
      }
  }
  if (!shared) return std::nullopt;
  Piece u = q;
  u.shape_error = std::max(p.shape_error, q.shape_error);
  for (std::size_t v = 0; v < p.mesh.V.size(); ++v)
    if (to_q[v] < 0) {
      to_q[v] = static_cast<int>(u.mesh.V.size());
      u.mesh.V.push_back(p.mesh.V[v]);
      u.uv.push_back(v < p.uv.size() ? p.uv[v] : Vec2{0, 0});
    }
  for (const Tri& t : p.mesh.F) u.mesh.F.push_back({to_q[t[0]], to_q[t[1]], to_q[t[2]]});
  std::map<std::pair<int, int>, PieceEdge> label;
  for (const auto& loop : q.boundary)
    for (const PieceEdge& e : loop) label[{e.from, e.to}] = e;
  for (const auto& loop : p.boundary)
    for (PieceEdge e : loop) {
      e.from = to_q[e.from], e.to = to_q[e.to];
      label[{e.from, e.to}] = e;
    }
  auto loops = boundary_from_labels(u.mesh.F, label);
  if (!loops || loops->size() != 1) return std::nullopt;
  u.boundary = std::move(*loops);
  if (euler_characteristic(u) != 1) return std::nullopt;
  for (const std::string& n : p.notes)
    if (std::find(u.notes.begin(), u.notes.end(), n) == u.notes.end()) u.notes.push_back(n);
  u.notes.erase(std::remove_if(u.notes.begin(), u.notes.end(), is_map_problem_note), u.notes.end());
  u.cuts = boundary_cuts(u);
  return u;
}

/// Whether the map of a union is good enough to replace its larger piece's: one-to-one and on
/// the page, its boundary lengths kept (to max_boundary_error, or as well as the piece's own map
/// kept them), its mean stretch within `stretch` (max_mean_stretch, or the worse of the two
/// pieces' own: a fragment left stretched, or a piece whose budget ran out, may still be joined).
bool union_is_good(const FlatPiece& u, const FlatPiece& before, double stretch,
                   const FlattenOptions& opt) {
  bool fits = true;
  if (std::isfinite(opt.max_width + opt.max_height)) {
    RotatedBox box;
    fits = fitting_box(u.uv, opt.max_width, opt.max_height, box);
  }
  const UnfoldQuality &q = u.quality, &b = before.quality;
  return fits && q.valid() &&
         q.boundary_error <= std::max(opt.max_boundary_error, b.boundary_error) &&
         q.max_boundary_error <= std::max(opt.tolerable_boundary_error, b.max_boundary_error) &&
         q.mean_stretch <= stretch;
}

/// Gives the split cuts of `res` (numbered from kLocal) ids at the end of `cuts`, with their
/// region and rule, and adds their lengths; the pieces' sides are set where they are placed.
void number_split_cuts(Result& res, int region, std::vector<CutLine>& cuts) {
  const int base = static_cast<int>(cuts.size());
  for (const std::string& rule : res.split_rules) {
    CutLine cl;
    cl.region = region;
    cl.rule = rule;
    cuts.push_back(cl);
  }
  for (Piece& p : res.pieces) {
    for (auto& loop : p.boundary)
      for (PieceEdge& e : loop)
        if (e.kind == EdgeKind::cut && e.id >= kLocal) {
          e.id = base + (e.id - kLocal);
          cuts[e.id].length += 0.5 * distance(p.mesh.V[e.from], p.mesh.V[e.to]);
        }
    p.cuts = boundary_cuts(p);
  }
}

/// Pieces under min_piece_area joined with a neighbour. See merge_fragments.
class FragmentMerger {
  static constexpr std::size_t kRecut = 2;
  /// The most mean stretch a union may take in to hold a fragment: beyond it the paper would not
  /// take the shape anyway (a union round a sharp cone point: three faces of a tetrahedron).
  static constexpr double kMostStretch = 0.15;

 public:
  FragmentMerger(FlatSet& out, const FlattenOptions& opt)
      : out_(out), pieces_(out.pieces.pieces), opt_(opt) {
    gone_.assign(pieces_.size(), 0);
    into_.assign(pieces_.size(), -1);
    version_.assign(pieces_.size(), 0);
    for (std::size_t i = 0; i < pieces_.size(); ++i) own(static_cast<int>(i), true);
  }

  /// Up to three rounds (a fragment whose neighbours all refused it may fit one of them once
  /// it has grown), then the pieces and cuts renumbered. A fragment refused is tried again only
  /// once it or a neighbour has changed: merge is a function of them alone, and would refuse
  /// it again.
  void run() {
    std::map<int, std::vector<std::pair<int, int>>> refused;  // fragment -> its surroundings
    for (int round = 0, merged = 1; round < 3 && merged > 0; ++round) {
      merged = 0;
      for (std::size_t i = 0; i < pieces_.size(); ++i) {
        const int pi = static_cast<int>(i);
        if (gone_[pi] || std::min(piece_area(pieces_[pi]), flat_area(pieces_[pi], out_.flat[pi])) >=
                             opt_.min_piece_area)
          continue;
        std::vector<std::pair<int, int>> around = surroundings(pi);
        if (auto it = refused.find(pi); it != refused.end() && it->second == around) continue;
        if (merge(pi))
          ++merged;
        else
          refused[pi] = std::move(around);
      }
    }
    renumber();
  }

 private:
  /// The fragment and its neighbours, each with the number of times it has changed.
  std::vector<std::pair<int, int>> surroundings(int pi) const {
    std::vector<std::pair<int, int>> out{{pi, version_[pi]}};
    for (int qi : neighbours(pi)) out.emplace_back(qi, version_[qi]);
    return out;
  }

  /// Records (add) or forgets piece i's boundary edges.
  void own(int i, bool add) {
    for (const auto& loop : pieces_[i].boundary)
      for (const PieceEdge& e : loop) {
        const PointEdge k = point_edge(pieces_[i].mesh.V[e.from], pieces_[i].mesh.V[e.to]);
        if (add)
          owner_[k] = i;
        else if (auto it = owner_.find(k); it != owner_.end() && it->second == i)
          owner_.erase(it);
      }
  }

  /// The fragment's neighbours, the one it shares the longest boundary with first.
  std::vector<int> neighbours(int pi) const {
    std::map<int, double> along;
    const Piece& p = pieces_[pi];
    for (const auto& loop : p.boundary)
      for (const PieceEdge& e : loop)
        if (auto it = owner_.find(point_edge(p.mesh.V[e.to], p.mesh.V[e.from]));
            it != owner_.end() && it->second != pi)
          along[it->second] += distance(p.mesh.V[e.from], p.mesh.V[e.to]);
    std::vector<std::pair<double, int>> order;
    for (const auto& [qi, len] : along) order.emplace_back(-len, qi);
    std::sort(order.begin(), order.end());
    std::vector<int> out;
    for (const auto& [neg, qi] : order) out.push_back(qi);
    return out;
  }

  /// Welds fragment pi onto a neighbour: the first whose union maps well as one piece; failing
  /// that, the first whose union, cut again where its map fails, comes out in parts that all
  /// map well and none under min_piece_area (the cut between the two moves to where the union
  /// can take it; the first kRecut unions only: each is a whole flattening); failing both, the
  /// union (whole or cut again) that glues — one-to-one, its boundary lengths kept, on the
  /// page — with the least mean stretch, up to kMostStretch: a piece too small to hold and label
  /// is worse than a stretched one. Returns whether it was merged.
  bool merge(int pi) {
    struct Option {
      int qi = -1;
      Result res;
      double stretch = std::numeric_limits<double>::infinity();
    };
    Option best;
    constexpr double kAny = std::numeric_limits<double>::infinity();
    std::vector<std::pair<int, Piece>> unions;
    for (int qi : neighbours(pi)) {
      std::optional<Piece> u = welded(pieces_[qi], pieces_[pi], false);
      if (!u) u = welded(pieces_[qi], pieces_[pi], true);
      if (!u) continue;
      Work w{*u, out_.flat[qi].original, out_.flat[qi].splits};
      FlatPiece fp;
      fp.original = w.original;
      fp.splits = w.splits;
      SplitBudget none;
      const bool mapped = map_piece(w, opt_, none, fp);
      if (mapped && union_is_good(fp, out_.flat[qi], kAny, opt_)) {
        if (!w.map_note.empty()) w.piece.notes.push_back(w.map_note);
        if (fp.quality.mean_stretch > opt_.max_mean_stretch)
          w.piece.notes.push_back("mean stretch above " + std::to_string(opt_.max_mean_stretch));
        Result whole;
        whole.pieces.push_back(std::move(w.piece));
        whole.flat.push_back(std::move(fp));
        const double stretch = whole.flat[0].quality.mean_stretch;
        if (stretch <= ceiling(pi, qi)) return place(pi, qi, std::move(whole));
        if (stretch < best.stretch) best = {qi, std::move(whole), stretch};
      }
      // A union larger than the page is not cut again: the cuts that fit the page made the
      // fragment.
      bool fits = true;
      if (mapped) map_is_good(fp, true, opt_, fits);
      if (fits) unions.emplace_back(qi, std::move(*u));
    }
    // Cut again: the union with the neighbour it shares the most with, and the next one, both
    // at once (each is a whole flattening), then taken in that order.
    if (unions.size() > kRecut) unions.resize(kRecut);
    std::vector<Result> recut(unions.size());
    tbb::parallel_for(std::size_t(0), unions.size(), [&](std::size_t k) {
      check_deadline("unfold");
      recut[k] =
          flatten_original(unions[k].second, out_.flat[unions[k].first].original, opt_, false);
    });
    for (std::size_t r = 0; r < unions.size(); ++r) {
      const int qi = unions[r].first;
      Result& res = recut[r];
      for (FlatPiece& fp : res.flat) fp.splits += out_.flat[qi].splits;
      bool glues = !res.pieces.empty();
      double stretch = 0;
      for (std::size_t k = 0; glues && k < res.pieces.size(); ++k) {
        glues = piece_area(res.pieces[k]) >= opt_.min_piece_area &&
                union_is_good(res.flat[k], out_.flat[qi], kAny, opt_);
        stretch = std::max(stretch, res.flat[k].quality.mean_stretch);
      }
      if (!glues) continue;
      if (stretch <= ceiling(pi, qi)) return place(pi, qi, std::move(res));
      if (stretch < best.stretch) best = {qi, std::move(res), stretch};
    }
    if (best.qi < 0 || best.stretch > kMostStretch) return false;
    return place(pi, best.qi, std::move(best.res));
  }

  /// Fragment pi and piece qi become the pieces of `res` (its split cuts numbered).
  bool place(int pi, int qi, Result res) {
    number_split_cuts(res, pieces_[qi].region, out_.pieces.cuts);
    std::vector<Piece> more(std::make_move_iterator(res.pieces.begin() + 1),
                            std::make_move_iterator(res.pieces.end()));
    std::vector<FlatPiece> more_flat(res.flat.begin() + 1, res.flat.end());
    replace(pi, qi, std::move(res.pieces[0]), std::move(res.flat[0]), std::move(more),
            std::move(more_flat));
    return true;
  }

  /// The mean stretch a union of pieces pi and qi may have.
  double ceiling(int pi, int qi) const {
    return std::max({opt_.max_mean_stretch, out_.flat[pi].quality.mean_stretch,
                     out_.flat[qi].quality.mean_stretch});
  }

  /// Piece qi becomes `q` (and `more` are added beside it); fragment pi is gone into it.
  void replace(int pi, int qi, Piece q, FlatPiece fq, std::vector<Piece> more,
               std::vector<FlatPiece> more_flat) {
    const std::string note = "took in a piece under the smallest piece area from region " +
                             std::to_string(pieces_[pi].region);
    own(pi, false), own(qi, false);
    q.notes.push_back(note);
    pieces_[qi] = std::move(q);
    out_.flat[qi] = std::move(fq);
    own(qi, true);
    ++version_[qi];
    gone_[pi] = 1, into_[pi] = qi;
    for (std::size_t k = 0; k < more.size(); ++k) {
      more[k].notes.push_back(note);
      pieces_.push_back(std::move(more[k]));
      out_.flat.push_back(std::move(more_flat[k]));
      gone_.push_back(0), into_.push_back(-1), version_.push_back(0);
      own(static_cast<int>(pieces_.size()) - 1, true);
    }
  }

  /// Drops the merged fragments; the cuts' sides by the pieces that hold them now.
  void renumber() {
    std::vector<int> index(pieces_.size(), -1);
    int kept = 0;
    for (std::size_t i = 0; i < pieces_.size(); ++i)
      if (!gone_[i]) index[i] = kept++;
    std::vector<Piece> left;
    std::vector<FlatPiece> left_flat;
    for (std::size_t i = 0; i < pieces_.size(); ++i)
      if (!gone_[i])
        left.push_back(std::move(pieces_[i])), left_flat.push_back(std::move(out_.flat[i]));
    pieces_ = std::move(left);
    out_.flat = std::move(left_flat);
    auto holder = [&](int i) {
      while (gone_[i]) i = into_[i];
      return index[i];
    };
    for (CutLine& c : out_.pieces.cuts)
      for (int& side : c.pieces)
        if (side >= 0) side = holder(side);
    for (std::size_t i = 0; i < pieces_.size(); ++i)
      for (const auto& loop : pieces_[i].boundary)
        for (const PieceEdge& e : loop)
          if (e.kind == EdgeKind::cut) out_.pieces.cuts[e.id].pieces[e.side] = static_cast<int>(i);
  }

  FlatSet& out_;
  std::vector<Piece>& pieces_;
  const FlattenOptions& opt_;
  std::vector<char> gone_;
  std::vector<int> into_;           ///< the piece a fragment was welded onto
  std::vector<int> version_;        ///< how many times each piece has been replaced
  std::map<PointEdge, int> owner_;  ///< every boundary edge's piece, kept up to date
};

/// The final pass: the pieces FlattenOptions::surface names bent (bend_piece) — with
/// over_budget, those still beyond the budget, bent as far as it takes; with developable,
/// every piece that strains more than bend_threshold, to no strain.
void bend_pieces(FlatSet& out, const FlattenOptions& opt) {
  if (opt.surface == PieceSurface::exact) return;
  tbb::parallel_for(std::size_t(0), out.flat.size(), [&](std::size_t i) {
    FlatPiece& fp = out.flat[i];
    if (opt.surface == PieceSurface::over_budget && !over_stretch_budget(fp.quality, opt)) return;
    bend_piece(out.pieces.pieces[i], fp, opt, opt.surface == PieceSurface::over_budget);
  });
}

/// Pieces under min_piece_area, welded onto a neighbour — across a seam or a cut, the one they
/// share the longest edge with first — where the union flattens well (union_is_good), or cut
/// again into parts that all do and none small. The cuts' pieces are renumbered.
void merge_fragments(FlatSet& out, const FlattenOptions& opt) {
  if (!(opt.min_piece_area > 0)) return;
  FragmentMerger(out, opt).run();
}

/// A narrow slit of one piece welded shut (close_narrow_slits): its cut and how far it opened.
struct ClosedSlit {
  int cut = -1;
  SlitOpening opening;
};

/// The note of a piece whose slit was welded shut; `elsewhere`: the cut still runs on other
/// pieces.
std::string closed_slit_note(const ClosedSlit& s, const CutLine& cut, bool elsewhere,
                             const FlattenOptions& opt) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "cut %d (%s) closed again%s: on paper it opened %.3g wide and ran %.3g long "
                "(normalised units; slits under %.3g wide or %.3g long are closed), and the "
                "piece flattens whole",
                s.cut, cut.rule.c_str(), elsewhere ? " on this piece" : "", s.opening.width,
                s.opening.length, opt.close_slit_width, opt.close_slit_length);
  return buf;
}

/// The cuts some piece has an edge of.
std::set<int> cuts_left(const std::vector<Piece>& pieces) {
  std::set<int> left;
  for (const Piece& p : pieces)
    for (const auto& loop : p.boundary)
      for (const PieceEdge& e : loop)
        if (e.kind == EdgeKind::cut) left.insert(e.id);
  return left;
}

/// Whether a slit opening is one close_narrow_slits closes.
bool is_narrow(const SlitOpening& s, const FlattenOptions& opt) {
  return s.found && (s.width < opt.close_slit_width || s.length < opt.close_slit_length);
}

/// How much further over the stretch budget than the map with the slit a closed piece's map
/// may be (a slit that narrow was barely opening the paper).
constexpr double kClosedSlitExcess = 1.05;

/// The cuts with both sides on a piece's boundary, in order.
std::vector<int> cuts_on_both_sides(const Piece& piece) {
  std::map<int, int> sides;  // cut → bit per side
  for (const auto& loop : piece.boundary)
    for (const PieceEdge& e : loop)
      if (e.kind == EdgeKind::cut) sides[e.id] |= 1 << std::clamp(e.side, 0, 1);
  std::vector<int> both;
  for (const auto& [cut, bits] : sides)
    if (bits == 3) both.push_back(cut);
  return both;
}

/// Local/global rounds that relax a welded ring's map (map_welded_ring).
constexpr int kRingArapIterations = 100;
/// A boundary edge whose length on paper a weld changed by more than this (relative) moves
/// with the inside (outline_changed_by_weld).
constexpr double kWeldChangedEdge = 1e-9;
/// A boundary edge whose length on paper is off its 3D length by more than this (relative)
/// moves with the inside too (outline_changed_by_weld): holding it would keep its error.
constexpr double kWeldOffEdge = 1e-4;
/// How many boundary vertices either way of a changed edge move with it (map_welded_ring).
constexpr int kWeldReleasedReach = 2;

/// The boundary vertices of the welded piece `after` (map `after_uv`) where the weld changed
/// the outline of `before` (map `before_uv`): both ends of every boundary edge that is not a
/// boundary edge of `before` between the same 3D points with the same length on paper
/// (kWeldChangedEdge) or is not at its 3D length (kWeldOffEdge), and kWeldReleasedReach more
/// along the loop either way.
std::vector<int> outline_changed_by_weld(const Piece& before, const std::vector<Vec2>& before_uv,
                                         const Piece& after, const std::vector<Vec2>& after_uv) {
  std::map<std::pair<Vec3, Vec3>, double> was;  // boundary edge by its 3D ends → paper length
  for (const auto& loop : before.boundary)
    for (const PieceEdge& e : loop)
      was[{before.mesh.V[e.from], before.mesh.V[e.to]}] =
          length(before_uv[e.to] - before_uv[e.from]);
  std::vector<int> out;
  for (const auto& loop : after.boundary) {
    const int n = static_cast<int>(loop.size());
    for (int i = 0; i < n; ++i) {
      const PieceEdge& e = loop[i];
      const double now = length(after_uv[e.to] - after_uv[e.from]);
      const double l3 = distance(after.mesh.V[e.from], after.mesh.V[e.to]);
      const auto it = was.find({after.mesh.V[e.from], after.mesh.V[e.to]});
      if (it != was.end() && std::abs(now - it->second) <= kWeldChangedEdge * it->second &&
          std::abs(now - l3) <= kWeldOffEdge * l3)
        continue;
      for (int k = -kWeldReleasedReach; k <= kWeldReleasedReach + 1; ++k)
        out.push_back(loop[((i + k) % n + n) % n].from);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// The map of a piece that a welded slit left a ring (a disk with holes, which BFF, ABF++ and
/// LSCM do not map): the map with the slit, welded (weld_slit moved the copies of each paired
/// vertex onto one), relaxed towards an isometry (arap, which needs no disk) with the outline
/// held where the map with the slit (`before`, `before_uv`) had it, but where the weld changed
/// it (outline_changed_by_weld). The slit was narrow, so the welded map is close to one
/// already, and the glued edges away from the slit keep their lengths.
bool map_welded_ring(Work& w, const Piece& before, const std::vector<Vec2>& before_uv,
                     const std::vector<Vec2>& welded_uv, FlatPiece& m) {
  try {
    ArapOptions ao;
    ao.max_iterations = kRingArapIterations;
    ao.hold_boundary = true;
    ao.released = outline_changed_by_weld(before, before_uv, w.piece, welded_uv);
    m.uv = arap(w.piece.mesh, welded_uv, ao);
    m.method = UnfoldMethod::arap;
    m.quality = measure_unfolding(w.piece.mesh, m.uv);
    w.map_note = "welded ring relaxed as rigidly as possible (arap), its outline held but for " +
                 std::to_string(ao.released.size()) + " vertices by the slit";
    return true;
  } catch (const SolverError&) {
    return false;
  }
}

/// A disk's map with no room left for a cut (map_piece with every method), one-to-one: a
/// piece that was bent already bent again as the last pass bends (bend_pieces), where the
/// surface option asks for it; a piece on the model or its quadric as it is.
bool map_uncut(Work& w, const FlattenOptions& opt, FlatPiece& m) {
  const SplitBudget no_cuts;
  if (!map_piece(w, opt, no_cuts, m) || !m.quality.valid()) return false;
  if (!(w.piece.shape_error > 0)) return true;
  if (opt.surface == PieceSurface::developable ||
      (opt.surface == PieceSurface::over_budget && over_stretch_budget(m.quality, opt)))
    bend_piece(w.piece, m, opt, opt.surface == PieceSurface::over_budget);
  return true;
}

/// A piece's map once a slit is welded: map_uncut (a piece on the model or its quadric is not
/// bent for a slit: it is closed only if it flattens well as it is). A piece the weld left a
/// ring is mapped by map_welded_ring from `welded_uv` (`before`, `before_uv`: the piece and
/// map with the slit), as it is.
bool map_closed_piece(Work& w, const Piece& before, const std::vector<Vec2>& before_uv,
                      const std::vector<Vec2>& welded_uv, const FlattenOptions& opt, FlatPiece& m) {
  if (w.piece.boundary.size() > 1)
    return map_welded_ring(w, before, before_uv, welded_uv, m) && m.quality.valid();
  return map_uncut(w, opt, m);
}

/// How far one glued run of a closed piece's outline (its edges along one side of one seam or
/// cut) may be on paper from its 3D length, relative, unless it was that far before: half the
/// mismatch evaluate allows between two glued sides.
constexpr double kClosedSlitRunError = 2.5e-3;

/// Per glued run of a piece's outline (seam or cut, id, side): |Σ ℓ2D − Σ ℓ3D| / Σ ℓ3D under uv.
std::map<std::tuple<EdgeKind, int, int>, double> glued_run_errors(const Piece& piece,
                                                                  const std::vector<Vec2>& uv) {
  std::map<std::tuple<EdgeKind, int, int>, std::array<double, 2>> sums;  // ℓ2D, ℓ3D
  for (const auto& loop : piece.boundary)
    for (const PieceEdge& e : loop) {
      if (e.kind == EdgeKind::border) continue;
      auto& s = sums[{e.kind, e.id, e.side}];
      s[0] += length(uv[e.to] - uv[e.from]);
      s[1] += distance(piece.mesh.V[e.from], piece.mesh.V[e.to]);
    }
  std::map<std::tuple<EdgeKind, int, int>, double> out;
  for (const auto& [run, s] : sums) out[run] = s[1] > 0 ? std::abs(s[0] - s[1]) / s[1] : 0.0;
  return out;
}

/// Whether every glued run the closed piece keeps is as long on paper as in 3D to within
/// kClosedSlitRunError, or no further off than it was with the slit.
bool glued_runs_kept(const Piece& before, const std::vector<Vec2>& before_uv, const Piece& after,
                     const std::vector<Vec2>& after_uv) {
  const auto old_errors = glued_run_errors(before, before_uv);
  for (const auto& [run, error] : glued_run_errors(after, after_uv)) {
    const auto it = old_errors.find(run);
    if (error > std::max(kClosedSlitRunError, it == old_errors.end() ? 0.0 : it->second))
      return false;
  }
  return true;
}

/// The narrow slits of a piece welded one at a time, the piece mapped again whole after each
/// (map_closed_piece): kept where that map is one-to-one, keeps the boundary lengths (in all
/// and along every glued run: glued_runs_kept), fits the page and is over the stretch budget
/// by no more than kClosedSlitExcess times the map with the slit (or within it). Returns the
/// slits closed.
std::vector<ClosedSlit> close_slits_of_piece(Piece& piece, FlatPiece& fp,
                                             const FlattenOptions& opt) {
  std::vector<ClosedSlit> closed;
  for (int c : cuts_on_both_sides(piece)) {
    const SlitOpening opening = slit_opening(piece, fp.uv, c);
    if (!is_narrow(opening, opt)) continue;
    Work w{piece, fp.original, fp.splits};
    std::vector<Vec2> welded_uv = fp.uv;
    FlatPiece m;
    if (!weld_slit(w.piece, welded_uv, c) || !map_closed_piece(w, piece, fp.uv, welded_uv, opt, m))
      continue;
    bool fits = true;
    map_is_good(m, true, opt, fits);
    if (!m.quality.valid() || m.quality.boundary_error > opt.max_boundary_error || !fits ||
        stretch_excess(m.quality, opt) >
            std::max(1.0, kClosedSlitExcess * stretch_excess(fp.quality, opt)) ||
        !glued_runs_kept(piece, fp.uv, w.piece, m.uv))
      continue;
    m.original = fp.original, m.splits = fp.splits;
    auto& notes = w.piece.notes;
    notes.erase(std::remove_if(notes.begin(), notes.end(), is_map_problem_note), notes.end());
    if (!w.map_note.empty()) notes.push_back(w.map_note);
    if (over_stretch_budget(m.quality, opt)) notes.push_back(stretch_note(m.quality, opt));
    piece = std::move(w.piece);
    fp = std::move(m);
    closed.push_back({c, opening});
  }
  return closed;
}

/// The vertices of a piece's boundary loop between the two sides of cut `cut` on it, both
/// ways round: gaps[0] from where side 0's run ends to where side 1's begins, gaps[1] from
/// where side 1's ends to where side 0's begins, in loop order (a dart's tip alone is one of
/// them). Both empty unless the cut lies on one loop, each side one run of it.
std::array<std::vector<int>, 2> slit_gaps(const Piece& p, int cut) {
  std::array<std::vector<int>, 2> gaps;
  int on = -1;
  for (std::size_t l = 0; l < p.boundary.size(); ++l)
    for (const PieceEdge& e : p.boundary[l])
      if (e.kind == EdgeKind::cut && e.id == cut) {
        if (on >= 0 && on != static_cast<int>(l)) return gaps;
        on = static_cast<int>(l);
      }
  if (on < 0) return gaps;
  const auto& loop = p.boundary[on];
  const int n = static_cast<int>(loop.size());
  auto side_of = [&](int i) {
    const PieceEdge& e = loop[i % n];
    return e.kind == EdgeKind::cut && e.id == cut ? std::clamp(e.side, 0, 1) : -1;
  };
  std::vector<int> on_cut;  // the cut's edges, in loop order
  for (int i = 0; i < n; ++i)
    if (side_of(i) >= 0) on_cut.push_back(i);
  std::array<int, 2> last{-1, -1}, first{-1, -1};  // per side: its run's last and first edge
  int changes = 0;
  for (std::size_t k = 0; k < on_cut.size(); ++k) {
    const int i = on_cut[k], j = on_cut[(k + 1) % on_cut.size()];
    if (side_of(i) == side_of(j)) continue;
    ++changes;
    last[side_of(i)] = i, first[side_of(j)] = j;
  }
  if (changes != 2) return gaps;
  for (int s = 0; s < 2; ++s)
    for (int k = last[s] + 1;; ++k) {
      gaps[s].push_back(loop[k % n].from);
      if (k % n == first[1 - s]) break;
    }
  return gaps;
}

/// The part of a list from `lo` to `hi` of its length (fractions; at least its middle
/// element), or all of it when shorter than 4.
std::vector<int> middle_share(const std::vector<int>& v, double lo, double hi) {
  if (v.size() < 4) return v;
  const double n = static_cast<double>(v.size());
  const auto a = static_cast<long>(std::floor(lo * n)),
             b = std::max(a + 1, static_cast<long>(std::ceil(hi * n)));
  return {v.begin() + a, v.begin() + std::min(b, static_cast<long>(v.size()))};
}

/// Paths across a piece that part the two sides of cut `cut` onto two pieces: the shortest
/// path inside from the boundary between the sides one way round (slit_gaps) to the boundary
/// between them the other way. First from any of `aims` there (the tip of another slit to
/// part, so that one cut parts both) to each fifth of the other gap, then from the middle
/// fifth of one gap to the other's, the middle half, and anywhere on them; each distinct path
/// once.
std::vector<std::vector<int>> parting_paths(const Piece& p, int cut, const std::vector<int>& aims) {
  const auto gaps = slit_gaps(p, cut);
  if (gaps[0].empty() || gaps[1].empty()) return {};
  const std::vector<char> on_boundary = boundary_flags(p);
  std::vector<std::vector<int>> paths;
  auto add = [&](const std::vector<int>& from, const std::vector<int>& to) {
    std::vector<char> target(p.mesh.V.size(), 0);
    for (int v : to) target[v] = 1;
    std::vector<int> path =
        shortest_path_to(p, on_boundary, from, [&](int v) { return target[v] != 0; });
    if (path.size() >= 2 && std::find(paths.begin(), paths.end(), path) == paths.end())
      paths.push_back(std::move(path));
  };
  constexpr double kMargins[] = {0.4, 0.25, 0.0};
  for (int s = 0; s < 2; ++s) {
    std::vector<int> tips;
    for (int v : gaps[1 - s])
      if (std::find(aims.begin(), aims.end(), v) != aims.end()) tips.push_back(v);
    if (!tips.empty())
      for (int fifth = 0; fifth < 5; ++fifth)
        add(tips, middle_share(gaps[s], 0.2 * fifth, 0.2 * (fifth + 1)));
  }
  for (const double margin : kMargins)
    add(middle_share(gaps[0], margin, 1 - margin), middle_share(gaps[1], margin, 1 - margin));
  return paths;
}

/// Partings per piece, and parting paths mapped per slit (part_narrow_slits).
constexpr int kMostPartings = 4;
constexpr int kMostPartingTries = 3;

/// A piece cut in two along a parting path: the parts, and per part the vertex of the piece
/// each of its vertices copies (split_piece).
struct Parting {
  std::vector<Piece> parts;
  std::vector<std::vector<int>> origins;
};

/// The two parts of a piece along each parting path of cut `cut` (parting_paths, aiming at
/// the tips of the other cuts in `narrow`, the slits to part) that are both at least
/// min_piece_area: those that leave the fewest of `narrow` with both sides on one part first,
/// then the most even (by the smaller part's area; ties in the paths' order).
std::vector<Parting> partings(const Piece& piece, int cut, int cut_id,
                              const std::vector<int>& narrow, const FlattenOptions& opt) {
  std::vector<int> aims;  // the tips of the other slits to part
  for (int c : narrow)
    if (c != cut)
      for (const std::vector<int>& gap : slit_gaps(piece, c))
        if (gap.size() == 1) aims.push_back(gap[0]);
  struct Found {
    int left;
    double smaller;
    Parting parting;
  };
  std::vector<Found> found;
  for (const std::vector<int>& path : parting_paths(piece, cut, aims)) {
    Parting pt;
    pt.parts = split_piece(piece, path, cut_id, &pt.origins);
    if (pt.parts.size() != 2) continue;
    double smaller = std::numeric_limits<double>::infinity();
    int left = 0;
    for (const Piece& h : pt.parts) {
      smaller = std::min(smaller, piece_area(h));
      for (int c : cuts_on_both_sides(h))
        left += std::find(narrow.begin(), narrow.end(), c) != narrow.end();
    }
    if (smaller >= opt.min_piece_area) found.push_back({left, smaller, std::move(pt)});
  }
  std::stable_sort(found.begin(), found.end(), [](const Found& x, const Found& y) {
    return x.left != y.left ? x.left < y.left : x.smaller > y.smaller;
  });
  std::vector<Parting> out;
  for (Found& f : found) out.push_back(std::move(f.parting));
  return out;
}

/// Whether a part's map is one to keep: one-to-one, keeping the boundary lengths (to
/// max_boundary_error or no worse than the piece's map `fp`, in all and along every glued
/// run: glued_runs_kept), fitting the page, straining no more than `fp` beyond the budget.
bool part_map_is_good(const Piece& piece, const FlatPiece& fp, const Piece& part,
                      const FlatPiece& m, const FlattenOptions& opt) {
  bool fits = true;
  map_is_good(m, true, opt, fits);
  return m.quality.valid() &&
         m.quality.boundary_error <= std::max(opt.max_boundary_error, fp.quality.boundary_error) &&
         fits && stretch_excess(m.quality, opt) <= std::max(1.0, stretch_excess(fp.quality, opt)) &&
         glued_runs_kept(piece, fp.uv, part, m.uv);
}

/// The maps of the two parts of `piece` (map `fp`): each disk mapped again whole (map_uncut:
/// a smaller piece may flatten with less stretch), else — or where that map is not kept
/// (part_map_is_good) — the piece's own map on the part's vertices, which the cut only
/// divides; nothing when either is not kept. The parts may be bent again (`works`).
std::optional<std::array<FlatPiece, 2>> part_maps(const Piece& piece, const FlatPiece& fp,
                                                  std::array<Work, 2>& works,
                                                  const std::vector<std::vector<int>>& origins,
                                                  const FlattenOptions& opt) {
  std::array<FlatPiece, 2> maps;
  for (int k = 0; k < 2; ++k) {
    FlatPiece& m = maps[k];
    if (works[k].piece.boundary.size() == 1) {
      Work again = works[k];
      if (map_uncut(again, opt, m) && part_map_is_good(piece, fp, again.piece, m, opt)) {
        works[k] = std::move(again);
        m.original = fp.original, m.splits = fp.splits + 1;
        continue;
      }
    }
    m = FlatPiece{};
    for (int v : origins[k]) m.uv.push_back(fp.uv[v]);
    m.method = fp.method;
    m.quality = measure_unfolding(works[k].piece.mesh, m.uv);
    forgive_closed_slits(works[k].piece, m);
    if (!part_map_is_good(piece, fp, works[k].piece, m, opt)) return std::nullopt;
    m.original = fp.original, m.splits = fp.splits + 1;
  }
  return maps;
}

/// The parts of a parted piece with their maps, noted, onto `todo`; the first keeps the
/// slits the piece had welded (`closed`).
void keep_parts(std::array<Work, 2>& works, std::array<FlatPiece, 2>& maps, int cut,
                const SlitOpening& opening, const FlattenOptions& opt,
                std::vector<ClosedSlit>& closed,
                std::vector<std::tuple<Piece, FlatPiece, std::vector<ClosedSlit>>>& todo) {
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "parted from the other side of cut %d by a cut across the piece: that slit opened "
                "%.3g wide on paper (normalised units), too narrow for a flap, and would not close "
                "without straining the piece",
                cut, opening.width);
  for (int k = 1; k >= 0; --k) {
    auto& notes = works[k].piece.notes;
    notes.erase(std::remove_if(notes.begin(), notes.end(), is_map_problem_note), notes.end());
    if (!works[k].map_note.empty()) notes.push_back(works[k].map_note);
    if (over_stretch_budget(maps[k].quality, opt))
      notes.push_back(stretch_note(maps[k].quality, opt));
    notes.push_back(buf);
    todo.emplace_back(std::move(works[k].piece), std::move(maps[k]),
                      k == 0 ? std::move(closed) : std::vector<ClosedSlit>{});
  }
}

/// What one piece became once its narrow slits were parted (part_narrow_slits): its pieces,
/// their maps and a rule per parting cut (numbered from kLocal), and per piece the slits
/// welded shut once parted from the rest.
struct PartedPiece {
  Result res;
  std::vector<std::vector<ClosedSlit>> closed;
};

/// One piece with its narrow slits parted (part_narrow_slits). Each part first has its own
/// narrow slits welded where it now flattens well whole (close_slits_of_piece: a slit the
/// whole piece could not take up, a part may), then what is left parted again. A piece with
/// no slit to part is returned as it is.
PartedPiece part_slits_of_piece(const Piece& piece, const FlatPiece& fp,
                                const FlattenOptions& opt) {
  PartedPiece out;
  Result& res = out.res;
  std::vector<std::tuple<Piece, FlatPiece, std::vector<ClosedSlit>>> todo{{piece, fp, {}}};
  bool first = true;
  while (!todo.empty()) {
    auto [p, f, closed] = std::move(todo.back());
    todo.pop_back();
    if (!first) {
      std::vector<ClosedSlit> now = close_slits_of_piece(p, f, opt);
      closed.insert(closed.end(), now.begin(), now.end());
    }
    first = false;
    std::vector<int> narrow;  // the slits to part
    std::map<int, SlitOpening> openings;
    for (int c : cuts_on_both_sides(p))
      if (const SlitOpening s = slit_opening(p, f.uv, c); s.found && s.width < opt.part_slit_width)
        narrow.push_back(c), openings[c] = s;
    bool done = false;
    for (int c : narrow) {
      if (done || static_cast<int>(res.split_rules.size()) >= kMostPartings) break;
      const SlitOpening& opening = openings[c];
      const int id = kLocal + static_cast<int>(res.split_rules.size());
      int tries = 0;
      for (Parting& pt : partings(p, c, id, narrow, opt)) {
        if (tries++ >= kMostPartingTries) break;
        std::array<Work, 2> works{Work{std::move(pt.parts[0]), f.original, f.splits + 1},
                                  Work{std::move(pt.parts[1]), f.original, f.splits + 1}};
        std::optional<std::array<FlatPiece, 2>> maps = part_maps(p, f, works, pt.origins, opt);
        if (!maps) continue;
        res.split_rules.push_back("split");
        keep_parts(works, *maps, c, opening, opt, closed, todo);
        done = true;
        break;
      }
    }
    if (!done)
      res.pieces.push_back(std::move(p)), res.flat.push_back(std::move(f)),
          out.closed.push_back(std::move(closed));
  }
  return out;
}

}  // namespace

bool cut_relieves_stretch(const std::vector<PartStrain>& parts, const PartStrain& piece) {
  if (parts.empty()) return false;
  double worst = 0, strained = 0;
  for (const PartStrain& p : parts) worst = std::max(worst, p.p95), strained += p.area * p.p95;
  if (worst <= 1.05 * piece.p95) return true;
  return parts.size() >= 2 && worst <= kPartStrainGrowth * piece.p95 &&
         strained <= kStrainedAreaDrop * piece.area * piece.p95;
}

int close_narrow_slits(FlatSet& out, const FlattenOptions& opt) {
  if (!(opt.close_slit_width > 0) && !(opt.close_slit_length > 0)) return 0;
  const std::size_t n = std::min(out.flat.size(), out.pieces.pieces.size());
  std::vector<std::vector<ClosedSlit>> closed(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    closed[i] = close_slits_of_piece(out.pieces.pieces[i], out.flat[i], opt);
  });
  // A cut is closed once no piece has an edge of it left (a gore may run over several).
  const std::set<int> left = cuts_left(out.pieces.pieces);
  int count = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (const ClosedSlit& s : closed[i]) {
      ++count;
      CutLine& cut = out.pieces.cuts[s.cut];
      cut.closed = cut.closed || !left.count(s.cut);
      out.pieces.pieces[i].notes.push_back(closed_slit_note(s, cut, left.count(s.cut), opt));
    }
  return count;
}

int part_narrow_slits(FlatSet& out, const FlattenOptions& opt) {
  if (!(opt.part_slit_width > 0)) return 0;
  const std::size_t n = std::min(out.flat.size(), out.pieces.pieces.size());
  std::vector<PartedPiece> results(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    const Piece& p = out.pieces.pieces[i];
    for (int c : cuts_on_both_sides(p))
      if (const SlitOpening s = slit_opening(p, out.flat[i].uv, c);
          s.found && s.width < opt.part_slit_width) {
        results[i] = part_slits_of_piece(p, out.flat[i], opt);
        return;
      }
  });
  int count = 0;
  std::vector<std::pair<int, ClosedSlit>> welded;  // piece, slit
  for (std::size_t i = 0; i < n; ++i) {
    Result& res = results[i].res;
    if (res.split_rules.empty()) continue;
    count += static_cast<int>(res.split_rules.size());
    number_split_cuts(res, out.pieces.pieces[i].region, out.pieces.cuts);
    for (std::size_t k = 0; k < res.pieces.size(); ++k) {
      const int at = k == 0 ? static_cast<int>(i) : static_cast<int>(out.pieces.pieces.size());
      for (const ClosedSlit& s : results[i].closed[k]) welded.push_back({at, s});
      if (k == 0) {
        out.pieces.pieces[i] = std::move(res.pieces[0]), out.flat[i] = std::move(res.flat[0]);
      } else {
        out.pieces.pieces.push_back(std::move(res.pieces[k]));
        out.flat.push_back(std::move(res.flat[k]));
      }
    }
  }
  if (count == 0) return 0;
  for (std::size_t i = 0; i < out.pieces.pieces.size(); ++i)
    for (const auto& loop : out.pieces.pieces[i].boundary)
      for (const PieceEdge& e : loop)
        if (e.kind == EdgeKind::cut) out.pieces.cuts[e.id].pieces[e.side] = static_cast<int>(i);
  const std::set<int> left = cuts_left(out.pieces.pieces);
  for (const auto& [i, s] : welded) {
    CutLine& cut = out.pieces.cuts[s.cut];
    cut.closed = cut.closed || !left.count(s.cut);
    out.pieces.pieces[i].notes.push_back(closed_slit_note(s, cut, left.count(s.cut), opt));
  }
  return count;
}

FlatSet flatten_pieces(const PieceSet& input, const FlattenOptions& opt) {
  FlatSet out;
  out.pieces.cuts = input.cuts;
  out.pieces.notes = input.notes;
  // Each original piece is processed on its own (in parallel); split cuts get ids afterwards.
  std::vector<Result> results(input.pieces.size());
  tbb::parallel_for(std::size_t(0), input.pieces.size(), [&](std::size_t i) {
    results[i] = flatten_original(input.pieces[i], static_cast<int>(i), opt);
  });
  for (std::size_t i = 0; i < results.size(); ++i) {
    Result& res = results[i];
    const int base_piece = static_cast<int>(out.pieces.pieces.size());
    number_split_cuts(res, input.pieces[i].region, out.pieces.cuts);
    for (std::size_t k = 0; k < res.pieces.size(); ++k) {
      Piece& p = res.pieces[k];
      for (const auto& loop : p.boundary)
        for (const PieceEdge& e : loop)
          if (e.kind == EdgeKind::cut)
            out.pieces.cuts[e.id].pieces[e.side] = base_piece + static_cast<int>(k);
      out.pieces.pieces.push_back(std::move(p));
      out.flat.push_back(std::move(res.flat[k]));
    }
  }
  merge_fragments(out, opt);
  bend_pieces(out, opt);
  close_flat_cuts(out);
  close_narrow_slits(out, opt);
  part_narrow_slits(out, opt);
  return out;
}

const char* to_string(PieceSurface s) {
  switch (s) {
    case PieceSurface::exact:
      return "exact";
    case PieceSurface::over_budget:
      return "over-budget";
    case PieceSurface::developable:
      return "developable";
  }
  return "?";
}

std::optional<PieceSurface> parse_piece_surface(const std::string& name) {
  for (PieceSurface s : {PieceSurface::exact, PieceSurface::over_budget, PieceSurface::developable})
    if (name == to_string(s)) return s;
  return std::nullopt;
}

}  // namespace qc
