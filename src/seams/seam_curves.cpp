// Seam geometry: junction corners by Gauss–Newton on all their surfaces, seam points by
// min-norm Gauss–Newton onto both surfaces from samples of the shared mesh chain, fallback to a
// curve near the chain where the surfaces are tangent or miss each other.
#include "seams/seam_curves.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/polyline.h"
#include "mesh/triangle_grid.h"
#include "quadric/chart.h"
#include "quadric/fit.h"
#include "quadric/intersect.h"
#include "quadric/project.h"
#include "quadric/proxy.h"
#include "seams/marching.h"
#include "seams/seam_graph.h"

namespace qc {
namespace {

/// Points at equal arc length along a polyline (closed: the last point is not repeated), with
/// spacing close to `spacing` and at least `min_segments` segments.
std::vector<Vec3> resample(const std::vector<Vec3>& line, bool closed, double spacing,
                           int min_segments) {
  std::vector<Vec3> pts = line;
  if (closed) pts.push_back(line.front());
  std::vector<double> s(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) s[i] = s[i - 1] + distance(pts[i - 1], pts[i]);
  const double total = s.back();
  int n = std::max(min_segments, static_cast<int>(std::ceil(total / spacing)));
  std::vector<Vec3> out;
  std::size_t seg = 0;
  const int count = closed ? n : n + 1;
  for (int k = 0; k < count; ++k) {
    const double t = total * k / n;
    while (seg + 2 < pts.size() && s[seg + 1] < t) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double a = len > 0 ? std::clamp((t - s[seg]) / len, 0.0, 1.0) : 0.0;
    out.push_back((1 - a) * pts[seg] + a * pts[seg + 1]);
  }
  if (!closed) out.back() = line.back();
  return out;
}

/// resample, but every vertex where the polyline turns by more than `corner_angle` (radians)
/// is kept exactly: each span between two such corners is resampled on its own. The corners
/// of an open border (a square sheet, a triangle) stay where they are instead of being cut
/// off by a chord.
std::vector<Vec3> resample_keeping_corners(const std::vector<Vec3>& line, bool closed,
                                           double spacing, int min_segments, double corner_angle) {
  const std::size_t n = line.size();
  if (n < 3) return resample(line, closed, spacing, min_segments);
  const double cos_corner = std::cos(corner_angle);
  std::vector<std::size_t> corners;
  for (std::size_t i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i) {
    const Vec3 u = line[i] - line[(i + n - 1) % n], w = line[(i + 1) % n] - line[i];
    const double nu = norm(u), nw = norm(w);
    if (nu > 0 && nw > 0 && dot(u, w) < cos_corner * nu * nw) corners.push_back(i);
  }
  if (corners.empty()) return resample(line, closed, spacing, min_segments);
  if (closed) {
    corners.push_back(corners.front() + n);  // the last span returns to the first corner
  } else {
    corners.insert(corners.begin(), 0);
    corners.push_back(n - 1);
  }
  const int spans = static_cast<int>(corners.size()) - 1;
  const int per_span = std::max(1, (min_segments + spans - 1) / spans);
  std::vector<Vec3> out;
  for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
    std::vector<Vec3> span;
    for (std::size_t i = corners[c]; i <= corners[c + 1]; ++i) span.push_back(line[i % n]);
    const std::vector<Vec3> r = resample(span, false, spacing, per_span);
    out.insert(out.end(), r.begin(), r.end() - 1);  // the span's end starts the next one
  }
  if (!closed) out.push_back(line.back());
  return out;
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return distance(p, a + t * ab);
}

/// Largest distance from the points to the polyline (closed or open).
double deviation_from(const std::vector<Vec3>& points, const std::vector<Vec3>& line, bool closed) {
  double worst = 0;
  const std::size_t m = line.size();
  for (const Vec3& p : points) {
    double best = std::numeric_limits<double>::infinity();
    if (m == 1) best = distance(p, line[0]);
    for (std::size_t i = 0; i + 1 < m; ++i)
      best = std::min(best, point_segment_distance(p, line[i], line[i + 1]));
    if (closed && m > 1)
      best = std::min(best, point_segment_distance(p, line.back(), line.front()));
    worst = std::max(worst, best);
  }
  return worst;
}

/// Gauss–Newton on several surfaces at once (least squares with unit gradients).
IntersectionPoint solve_corner(const std::vector<Quadric>& fs, const Vec3& x0, double tolerance,
                               double max_step) {
  IntersectionPoint out;
  Vec3 x = x0;
  const int m = static_cast<int>(fs.size());
  auto eval = [&](const Vec3& y, Eigen::MatrixXd& J, Eigen::VectorXd& F) {
    J.resize(m, 3);
    F.resize(m);
    for (int i = 0; i < m; ++i) {
      const Vec3 g = fs[i].gradient(y);
      const double l = norm(g);
      if (!(l > 0)) return false;
      F(i) = fs[i].value(y) / l;
      for (int k = 0; k < 3; ++k) J(i, k) = g[k] / l;
    }
    return true;
  };
  Eigen::MatrixXd J;
  Eigen::VectorXd F;
  bool ok = eval(x, J, F);
  for (int it = 0; it < 60 && ok; ++it) {
    if (F.cwiseAbs().maxCoeff() <= tolerance) break;
    const Eigen::Vector3d step = -J.completeOrthogonalDecomposition().solve(F);
    Vec3 d{step(0), step(1), step(2)};
    const double len = norm(d);
    if (!(len > 0) || !std::isfinite(len)) break;
    if (len > max_step) d = (max_step / len) * d;
    bool improved = false;
    for (int k = 0; k < 40; ++k) {
      Eigen::MatrixXd Jn;
      Eigen::VectorXd Fn;
      const Vec3 xn = x + d;
      if (eval(xn, Jn, Fn) && Fn.norm() < F.norm()) {
        x = xn, J = Jn, F = Fn;
        improved = true;
        break;
      }
      d = 0.5 * d;
    }
    out.iterations = it + 1;
    if (!improved) break;
  }
  out.point = x;
  out.residual = ok ? F.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
  out.converged = ok && out.residual <= tolerance;
  return out;
}

double surface_distance(const CanonicalQuadric& q, const Vec3& p) {
  return distance(p, project_to_quadric(q, p));
}

/// Unit normal of a canonical surface at a point on (or near) it.
Vec3 surface_normal(const Quadric& q, const Vec3& p) {
  const Vec3 g = q.gradient(p);
  const double l = norm(g);
  return l > 0 ? (1.0 / l) * g : Vec3{0, 0, 0};
}

}  // namespace

int refit_tangent_surfaces(SeamGraph& graph, const Mesh& mesh,
                           const std::vector<Moments>& region_moments,
                           std::vector<CanonicalQuadric>& surfaces,
                           const std::vector<double>& reach, const SeamOptions& opt,
                           const ClassifyOptions& classify) {
  const int n_regions = static_cast<int>(surfaces.size());
  std::vector<Quadric> quadrics;
  for (const CanonicalQuadric& s : surfaces) quadrics.push_back(s.to_quadric().normalized());
  auto is_plane = [&](int r) { return surfaces[r].type == QuadricType::plane; };

  struct Candidate {
    int seam, keep, refit;
    std::vector<Vec3> points;  // resampled chain, interior points on the kept surface
  };
  std::vector<Candidate> candidates;
  for (std::size_t si = 0; si < graph.seams.size(); ++si) {
    const Seam& s = graph.seams[si];
    const int a = s.regions[0], b = s.regions[1];
    if (b < 0 || (is_plane(a) && is_plane(b))) continue;
    double move = opt.max_move;
    for (int r : {a, b})
      if (static_cast<std::size_t>(r) < reach.size()) move = std::max(move, reach[r]);
    std::vector<Vec3> chain;
    for (int v : s.chain) chain.push_back(mesh.V[v]);
    std::vector<Vec3> pts = resample(chain, s.closed, opt.spacing, s.closed ? 6 : 2);
    const std::size_t first = s.closed ? 0 : 1, last = s.closed ? pts.size() : pts.size() - 1;
    if (last <= first) continue;
    std::vector<double> sines;
    bool near = true;
    for (std::size_t i = first; i < last && near; ++i) {
      const Vec3 fa = project_to_quadric(surfaces[a], pts[i]),
                 fb = project_to_quadric(surfaces[b], pts[i]);
      near = distance(fa, pts[i]) <= move && distance(fb, pts[i]) <= move;
      sines.push_back(
          norm(cross(surface_normal(quadrics[a], fa), surface_normal(quadrics[b], fb))));
    }
    if (!near) continue;
    std::nth_element(sines.begin(), sines.begin() + sines.size() / 2, sines.end());
    if (sines[sines.size() / 2] >= opt.min_conditioning) continue;
    Candidate c{static_cast<int>(si), a, b, {}};
    if (is_plane(b) || (!is_plane(a) && region_moments[b].area() > region_moments[a].area()))
      std::swap(c.keep, c.refit);
    for (std::size_t i = 0; i < pts.size(); ++i)
      pts[i] = project_to_quadric(surfaces[c.keep], pts[i]);
    c.points = std::move(pts);
    candidates.push_back(std::move(c));
  }

  std::vector<char> kept(n_regions, 0);
  for (const Candidate& c : candidates) kept[c.keep] = 1;
  std::vector<std::vector<int>> by_region(n_regions);
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (!kept[candidates[i].refit]) by_region[candidates[i].refit].push_back(static_cast<int>(i));

  int made = 0;
  for (int r = 0; r < n_regions; ++r) {
    if (by_region[r].empty()) continue;
    std::vector<Vec3> constraints;
    for (int ci : by_region[r]) {
      const Candidate& c = candidates[ci];
      const Seam& s = graph.seams[c.seam];
      const std::size_t first = s.closed ? 0 : 1,
                        last = s.closed ? c.points.size() : c.points.size() - 1;
      constraints.insert(constraints.end(), c.points.begin() + first, c.points.begin() + last);
    }
    const QuadricFit fit = fit_quadric_through(region_moments[r], constraints);
    if (!fit.valid) continue;
    const CanonicalQuadric refit = classify_quadric(fit.quadric, region_moments[r], classify);
    if (!has_chart(refit.type)) continue;  // the cut needs its (u, v) chart (intersecting planes)
    const double old_error = first_order_error(quadrics[r], region_moments[r]);
    const double new_error = first_order_error(refit.to_quadric().normalized(), region_moments[r]);
    if (!(new_error <= 2 * old_error + 1e-6)) continue;
    bool on_surface = true;
    for (const Vec3& p : constraints) on_surface = on_surface && surface_distance(refit, p) <= 1e-9;
    if (!on_surface) continue;
    surfaces[r] = refit;
    graph.regions[r].surface_refit = true;
    for (int ci : by_region[r]) {
      Seam& s = graph.seams[candidates[ci].seam];
      s.tangent = true;
      s.points = candidates[ci].points;
      ++made;
    }
  }
  return made;
}

namespace {

/// The fallback seam: the shared mesh chain, resampled and made smooth on the mesh. The samples
/// of a chain follow its zigzag of mesh edges; ten rounds move every inner point halfway to the
/// mean of its neighbours, then back onto the mesh (its nearest mesh point) and to within `reach`
/// of where it started (less within four points of a junction), so the curve stays on the surface
/// both regions were fitted to and near the chain. The ends (junctions) stay.
void relax_on_mesh(std::vector<Vec3>& pts, const Mesh& mesh, const TriangleGrid& grid, bool open,
                   double reach) {
  const std::size_t n = pts.size();
  if (n < 3) return;
  const std::vector<Vec3> start = pts;
  for (int round = 0; round < 10; ++round) {
    std::vector<Vec3> next = pts;
    for (std::size_t i = 0; i < n; ++i) {
      if (open && (i == 0 || i + 1 == n)) continue;
      Vec3 p = 0.5 * pts[i] + 0.25 * (pts[(i + n - 1) % n] + pts[(i + 1) % n]);
      double d = 0;
      const int f = grid.nearest(p, 4 * reach, d);
      if (f >= 0)
        p = closest_point_on_triangle(p, mesh.V[mesh.F[f][0]], mesh.V[mesh.F[f][1]],
                                      mesh.V[mesh.F[f][2]]);
      // Near a junction the allowed move tapers to nothing, so the curve does not hook round it.
      const double taper =
          open ? std::min(1.0, static_cast<double>(std::min(i, n - 1 - i)) / 4.0) : 1.0;
      const double from_start = distance(p, start[i]);
      if (!is_finite(p) || from_start > taper * reach) continue;
      next[i] = p;
    }
    pts = std::move(next);
  }
}

/// Largest distance of a junction's corner from the surfaces of its regions.
double junction_residual(const Junction& j, const std::vector<CanonicalQuadric>& surfaces) {
  double worst = 0;
  for (int r : j.regions)
    if (r >= 0) worst = std::max(worst, surface_distance(surfaces[r], j.point));
  return worst;
}

/// Every junction's corner: Gauss–Newton from its mesh vertex onto all its surfaces at once (two
/// surfaces: their intersection; one: its foot), within the regions' allowed move; where the
/// surfaces miss each other, the mesh vertex, where the seams that fall back (the smoothed mesh
/// chains) meet.
void solve_junctions(SeamGraph& graph, const Mesh& mesh,
                     const std::vector<CanonicalQuadric>& surfaces,
                     const std::vector<Quadric>& quadrics,
                     const std::function<double(const std::vector<int>&)>& allowed_move,
                     const SeamOptions& opt) {
  for (Junction& j : graph.junctions) {
    std::vector<int> regions;
    for (int r : j.regions)
      if (r >= 0) regions.push_back(r);
    const Vec3 v = mesh.V[j.mesh_vertex];
    const double move = allowed_move(regions);
    IntersectionPoint x;
    if (regions.size() >= 3) {
      std::vector<Quadric> fs;
      for (int r : regions) fs.push_back(quadrics[r]);
      x = solve_corner(fs, v, opt.tolerance, move);
    } else if (regions.size() == 2) {
      x = intersect_quadrics(quadrics[regions[0]], quadrics[regions[1]], v, opt.tolerance, move);
    } else {
      x.point = project_to_quadric(surfaces[regions[0]], v);
      x.converged = true;
    }
    j.solved = x.converged && distance(x.point, v) <= move;
    if (j.solved) {
      j.point = x.point;
    } else {
      j.point = v;
    }
    j.residual = junction_residual(j, surfaces);
  }
}

/// A seam's figures from its points: largest distance from either surface and from the mesh
/// chain, and its length.
void measure_seam(Seam& s, const std::vector<Vec3>& chain,
                  const std::vector<CanonicalQuadric>& surfaces) {
  const int a = s.regions[0], b = s.regions[1];
  s.max_residual = 0;
  for (const Vec3& p : s.points) {
    s.max_residual = std::max(s.max_residual, surface_distance(surfaces[a], p));
    if (b >= 0) s.max_residual = std::max(s.max_residual, surface_distance(surfaces[b], p));
  }
  s.max_deviation = deviation_from(s.points, chain, s.closed);
  s.length = polyline_length(s.points, s.closed);
}

}  // namespace

int drop_reversals(std::vector<Vec3>& pts, bool open) {
  int dropped = 0;
  for (bool again = true; again;) {
    again = false;
    const std::size_t n = pts.size();
    if (n < (open ? 3u : 4u)) break;
    for (std::size_t i = open ? 1 : 0; i < (open ? n - 1 : n); ++i) {
      const Vec3& a = pts[(i + n - 1) % n];
      const Vec3& b = pts[i];
      const Vec3& c = pts[(i + 1) % n];
      const Vec3 u = b - a, w = c - b;
      if (dot(u, w) > 0 && norm(u) > 0 && norm(w) > 0) continue;
      pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(i));
      ++dropped;
      again = true;
      break;
    }
  }
  return dropped;
}

void compute_seam_curves(SeamGraph& graph, const Mesh& mesh,
                         const std::vector<CanonicalQuadric>& surfaces,
                         const std::vector<double>& reach, const SeamOptions& opt,
                         const std::vector<int>& face_region) {
  // Region boxes for the marching method's branch test (thesis: OBB scaled by 1.2).
  std::vector<OrientedBox> boxes;
  if (opt.marching) {
    std::vector<std::vector<Vec3>> pts(surfaces.size());
    for (std::size_t f = 0; f < face_region.size(); ++f)
      for (int v : mesh.F[f]) pts[face_region[f]].push_back(mesh.V[v]);
    for (const auto& p : pts) boxes.push_back(oriented_box(p, 1.2));
  }
  auto allowed_move = [&](const std::vector<int>& regions) {
    double m = opt.max_move;
    for (int r : regions)
      if (r >= 0 && static_cast<std::size_t>(r) < reach.size()) m = std::max(m, reach[r]);
    return std::min(m, opt.max_distance);
  };
  std::vector<Quadric> quadrics;
  for (const CanonicalQuadric& s : surfaces) quadrics.push_back(s.to_quadric().normalized());

  solve_junctions(graph, mesh, surfaces, quadrics, allowed_move, opt);

  // Fallback seams are smoothed on the mesh, within half a mean edge (the staircase's depth) or
  // a seam spacing of the chain, whichever is more.
  // The grid over the mesh is built when the first seam falls back (on CSG models, never).
  const double mean_edge = mesh.F.empty() ? opt.spacing : mean_edge_length(mesh);
  const double smoothing_reach = std::max(opt.spacing, 0.5 * mean_edge);
  std::optional<TriangleGrid> grid;

  for (Seam& s : graph.seams) {
    check_deadline("seams");
    std::vector<Vec3> chain;
    for (int v : s.chain) chain.push_back(mesh.V[v]);
    const int a = s.regions[0], b = s.regions[1];
    const double move = allowed_move({a, b});
    // A border keeps its corners; a seam between two surfaces turns only at its junctions.
    std::vector<Vec3> pts =
        b < 0 ? resample_keeping_corners(chain, s.closed, opt.spacing, s.closed ? 6 : 2,
                                         opt.border_corner_angle)
              : resample(chain, s.closed, opt.spacing, s.closed ? 6 : 2);
    const bool open = !s.closed;
    auto fix_ends = [&](std::vector<Vec3>& p) {
      if (!open) return;
      if (s.junctions[0] >= 0) p.front() = graph.junctions[s.junctions[0]].point;
      if (s.junctions[1] >= 0) p.back() = graph.junctions[s.junctions[1]].point;
    };
    auto interior = [&](std::size_t i, std::size_t n) { return !open || (i > 0 && i + 1 < n); };
    if (s.tangent && b >= 0) {
      // Points set by refit_tangent_surfaces: already on both surfaces.
      pts = s.points;
      fix_ends(pts);
      s.method = SeamMethod::projection;
    } else if (b < 0) {
      // Border seam: the region's own surface along the mesh border, where it is near it.
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (interior(i, pts.size())) {
          const Vec3 foot = project_to_quadric(surfaces[a], pts[i]);
          const double d = distance(foot, pts[i]);
          const double w = std::clamp((2 * opt.border_reach - d) / opt.border_reach, 0.0, 1.0);
          if (is_finite(foot)) pts[i] = pts[i] + w * (foot - pts[i]);
        }
      fix_ends(pts);
      s.method = SeamMethod::projection;
    } else {
      auto project_all = [&](std::vector<Vec3>& p) {
        for (std::size_t i = 0; i < p.size(); ++i) {
          if (!interior(i, p.size())) continue;
          const IntersectionPoint x =
              intersect_quadrics(quadrics[a], quadrics[b], p[i], opt.tolerance, move);
          if (!x.converged || x.conditioning < opt.min_conditioning ||
              distance(x.point, p[i]) > move)
            return false;
          p[i] = x.point;
        }
        return true;
      };
      std::vector<Vec3> curve = pts;
      bool ok = false;
      if (opt.marching && !boxes.empty()) {
        const double chain_length = polyline_length(chain);
        const int max_steps = static_cast<int>(8 * (chain_length + 1) / opt.spacing) + 100;
        const MarchResult mr =
            march_intersection(surfaces[a], surfaces[b], chain.front(), opt.spacing, max_steps,
                               boxes[a], boxes[b], opt.marching_ratio);
        if (mr.ok) {
          // The traced loop covers the whole intersection: keep its points nearest the chain.
          for (std::size_t i = 0; i < curve.size(); ++i) {
            double best = std::numeric_limits<double>::infinity();
            for (const Vec3& q : mr.curve)
              if (distance(q, pts[i]) < best) best = distance(q, pts[i]), curve[i] = q;
          }
          s.method = SeamMethod::marching;
          ok = true;
        } else {
          s.failure = mr.failure;
        }
      } else if (project_all(curve)) {
        // Even out the spacing along the projected curve, then project once more.
        fix_ends(curve);
        drop_reversals(curve, open);
        std::vector<Vec3> even = resample(curve, s.closed, opt.spacing, s.closed ? 6 : 2);
        ok = project_all(even);
        if (ok) curve = std::move(even);
        s.method = surfaces[a].type == QuadricType::plane && surfaces[b].type == QuadricType::plane
                       ? SeamMethod::exact
                       : SeamMethod::projection;
      }
      // (An unsolved junction only moves the seam's end: it is flagged on the junction.)
      if (ok) {
        pts = std::move(curve);
        fix_ends(pts);
      } else {
        if (s.failure.empty()) s.failure = "no well-conditioned intersection near the chain";
        // Tangent or missing surfaces: the mesh chain itself, made smooth on the mesh.
        fix_ends(pts);
        if (!grid) grid.emplace(mesh, std::clamp(2 * mean_edge, 0.005, 0.05));
        relax_on_mesh(pts, mesh, *grid, open, smoothing_reach);
        s.method = SeamMethod::fallback;
      }
    }
    if (b >= 0) drop_reversals(pts, open);
    s.points = std::move(pts);
    measure_seam(s, chain, surfaces);
  }
}

namespace {

/// Whether triangle (a, b, c) still faces as it did and keeps a tenth of its area when its
/// corners move from `was` to `now`.
bool keeps_its_side(const std::array<Vec3, 3>& was, const std::array<Vec3, 3>& now) {
  const Vec3 n0 = cross(was[1] - was[0], was[2] - was[0]);
  const Vec3 n1 = cross(now[1] - now[0], now[2] - now[0]);
  return dot(n0, n1) > 0 && norm(n1) >= 0.1 * norm(n0);
}

/// The chains of the seams round `listed` regions, made smooth on the mesh vertex by vertex
/// (relax_on_mesh, no resampling): every chain vertex keeps one point. A vertex stays where it
/// is if it is a junction, lies on more than one chain, or its move would turn over, or shrink
/// to under a tenth, a face of a listed region (those faces are a piece as they are, and their
/// outline must follow the points).
std::map<int, Vec3> smoothed_chain_vertices(const SeamGraph& graph, const Mesh& mesh,
                                            const TriangleGrid& grid,
                                            const std::vector<int>& face_region,
                                            const std::vector<char>& listed, double reach) {
  auto is_listed = [&](int r) { return r >= 0 && listed[r]; };
  std::vector<int> on_chains(mesh.V.size(), 0);
  for (const Seam& s : graph.seams)
    for (int v : s.chain) ++on_chains[v];
  std::map<int, Vec3> moved;
  for (const Seam& s : graph.seams) {
    if (!is_listed(s.regions[0]) && !is_listed(s.regions[1])) continue;
    std::vector<Vec3> pts;
    for (int v : s.chain) pts.push_back(mesh.V[v]);
    relax_on_mesh(pts, mesh, grid, !s.closed, reach);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const int v = s.chain[i];
      const bool end = !s.closed && (i == 0 || i + 1 == pts.size());
      if (!end && on_chains[v] == 1 && pts[i] != mesh.V[v]) moved[v] = pts[i];
    }
  }
  // The listed regions' faces round the moved vertices; a face that would turn over takes its
  // corners back, round after round, until none does.
  std::vector<int> faces;
  for (std::size_t f = 0; f < mesh.F.size(); ++f)
    if (is_listed(face_region[f]))
      for (int v : mesh.F[f])
        if (moved.count(v)) {
          faces.push_back(static_cast<int>(f));
          break;
        }
  for (bool again = true; again;) {
    again = false;
    for (int f : faces) {
      std::array<Vec3, 3> was, now;
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.F[f][k];
        was[k] = mesh.V[v];
        const auto it = moved.find(v);
        now[k] = it == moved.end() ? was[k] : it->second;
      }
      if (keeps_its_side(was, now)) continue;
      for (int v : mesh.F[f]) again |= moved.erase(v) > 0;
    }
  }
  return moved;
}

}  // namespace

std::vector<int> seams_along_mesh_chains(SeamGraph& graph, const Mesh& mesh,
                                         const TriangleGrid& grid,
                                         const std::vector<int>& face_region,
                                         const std::vector<CanonicalQuadric>& surfaces,
                                         const std::vector<int>& regions,
                                         const SeamOptions& options) {
  QC_CHECK(face_region.size() == mesh.F.size(), "one region per face");
  std::vector<char> listed(surfaces.size(), 0);
  for (int r : regions) listed.at(r) = 1;
  auto is_listed = [&](int r) { return r >= 0 && listed[r]; };
  std::vector<char> moved_junction(graph.junctions.size(), 0), changed(surfaces.size(), 0);
  for (std::size_t ji = 0; ji < graph.junctions.size(); ++ji) {
    Junction& j = graph.junctions[ji];
    if (std::none_of(j.regions.begin(), j.regions.end(), is_listed) ||
        j.point == mesh.V[j.mesh_vertex])
      continue;
    j.point = mesh.V[j.mesh_vertex];
    j.residual = junction_residual(j, surfaces);
    moved_junction[ji] = 1;
  }
  const double mean_edge = mesh.F.empty() ? options.spacing : mean_edge_length(mesh);
  const std::map<int, Vec3> smooth = smoothed_chain_vertices(
      graph, mesh, grid, face_region, listed, std::max(options.spacing, 0.5 * mean_edge));
  for (Seam& s : graph.seams) {
    const bool along = is_listed(s.regions[0]) || is_listed(s.regions[1]);
    const bool ends = !s.closed && ((s.junctions[0] >= 0 && moved_junction[s.junctions[0]]) ||
                                    (s.junctions[1] >= 0 && moved_junction[s.junctions[1]]));
    if (!along && !ends) continue;
    std::vector<Vec3> chain;
    for (int v : s.chain) chain.push_back(mesh.V[v]);
    if (along) {
      std::vector<Vec3> points;
      for (int v : s.chain) {
        const auto it = smooth.find(v);
        points.push_back(it == smooth.end() ? mesh.V[v] : it->second);
      }
      if (s.method == SeamMethod::chain && points == s.points) continue;
      s.points = std::move(points);
      s.method = SeamMethod::chain;
    } else {
      if (s.junctions[0] >= 0) s.points.front() = graph.junctions[s.junctions[0]].point;
      if (s.junctions[1] >= 0) s.points.back() = graph.junctions[s.junctions[1]].point;
      if (s.regions[1] >= 0) drop_reversals(s.points, true);
    }
    measure_seam(s, chain, surfaces);
    for (int r : s.regions)
      if (r >= 0) changed[r] = 1;
  }
  std::vector<int> out;
  for (std::size_t r = 0; r < changed.size(); ++r)
    if (changed[r]) out.push_back(static_cast<int>(r));
  return out;
}

}  // namespace qc
