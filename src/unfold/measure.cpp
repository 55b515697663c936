#include "unfold/measure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/percentile.h"
#include "core/polygon2d.h"
#include "unfold/piece.h"

namespace qc {

int count_polygon_crossings(const std::vector<Vec2>& loop) {
  return static_cast<int>(polygon_crossings(loop).size());
}

std::vector<std::array<int, 2>> polygon_crossings(const std::vector<Vec2>& loop) {
  const int n = static_cast<int>(loop.size());
  std::vector<std::array<int, 2>> crossings;
  if (n < 3) return crossings;
  auto at = [&](int i) -> const Vec2& { return loop[i % n]; };
  double x0 = loop[0][0], x1 = x0, y0 = loop[0][1], y1 = y0, perimeter = 0;
  for (int i = 0; i < n; ++i) {
    x0 = std::min(x0, loop[i][0]), x1 = std::max(x1, loop[i][0]);
    y0 = std::min(y0, loop[i][1]), y1 = std::max(y1, loop[i][1]);
    perimeter += distance(at(i), at(i + 1));
  }
  // Cells about n in number, but never smaller than the mean edge, so an edge covers O(1) cells.
  const double wx = x1 - x0, wy = y1 - y0;
  double h = std::max(std::sqrt(wx * wy / n), perimeter / n);
  if (!(h > 0) || !std::isfinite(h)) h = 1;
  const int gx = static_cast<int>(wx / h) + 1, gy = static_cast<int>(wy / h) + 1;
  auto cx = [&](double x) { return std::clamp(static_cast<int>((x - x0) / h), 0, gx - 1); };
  auto cy = [&](double y) { return std::clamp(static_cast<int>((y - y0) / h), 0, gy - 1); };
  struct Box {
    double x0, x1, y0, y1;
  };
  std::vector<Box> box(n);
  std::vector<int> start(static_cast<std::size_t>(gx) * gy + 1, 0);
  for (int i = 0; i < n; ++i) {
    const Vec2 &a = at(i), &b = at(i + 1);
    box[i] = {std::min(a[0], b[0]), std::max(a[0], b[0]), std::min(a[1], b[1]),
              std::max(a[1], b[1])};
    for (int iy = cy(box[i].y0); iy <= cy(box[i].y1); ++iy)
      for (int ix = cx(box[i].x0); ix <= cx(box[i].x1); ++ix) ++start[iy * gx + ix + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<int> cell_edges(static_cast<std::size_t>(start.back()));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i)
      for (int iy = cy(box[i].y0); iy <= cy(box[i].y1); ++iy)
        for (int ix = cx(box[i].x0); ix <= cx(box[i].x1); ++ix)
          cell_edges[fill[iy * gx + ix]++] = i;
  }
  for (int iy = 0; iy < gy; ++iy)
    for (int ix = 0; ix < gx; ++ix) {
      const int c = iy * gx + ix;
      for (int s = start[c]; s < start[c + 1]; ++s)
        for (int t = s + 1; t < start[c + 1]; ++t) {
          const int i = std::min(cell_edges[s], cell_edges[t]);
          const int j = std::max(cell_edges[s], cell_edges[t]);
          const Box &a = box[i], &b = box[j];
          if (a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0) continue;
          // Count the pair once: in the cell holding the low corner of the boxes' overlap.
          if (cx(std::max(a.x0, b.x0)) != ix || cy(std::max(a.y0, b.y0)) != iy) continue;
          bool meet;
          if (j == i + 1 || (i == 0 && j == n - 1)) {
            // Consecutive edges share a vertex: they overlap only by folding back on each other.
            const int first = (i == 0 && j == n - 1) ? j : i;
            const Vec2 &p = at(first), &q = at(first + 1), &r = at(first + 2);
            meet = orient2d(p, q, r) == 0 &&
                   (p[0] - q[0]) * (r[0] - q[0]) + (p[1] - q[1]) * (r[1] - q[1]) > 0;
          } else {
            meet = segments_intersect(at(i), at(i + 1), at(j), at(j + 1));
          }
          if (meet) crossings.push_back({i, j});
        }
    }
  std::sort(crossings.begin(), crossings.end());
  return crossings;
}

namespace {

/// Whether two closed polygons' edges cross or touch (bounding boxes first). O(#a · #b).
bool loops_meet(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2 &p = a[i], &q = a[(i + 1) % a.size()];
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Vec2 &r = b[j], &t = b[(j + 1) % b.size()];
      if (std::max(p[0], q[0]) < std::min(r[0], t[0]) ||
          std::max(r[0], t[0]) < std::min(p[0], q[0]) ||
          std::max(p[1], q[1]) < std::min(r[1], t[1]) ||
          std::max(r[1], t[1]) < std::min(p[1], q[1]))
        continue;
      if (segments_intersect(p, q, r, t)) return true;
    }
  }
  return false;
}

}  // namespace

int count_loop_crossings(const std::vector<std::vector<Vec2>>& loops) {
  int n = 0;
  for (std::size_t a = 0; a < loops.size(); ++a) {
    n += count_polygon_crossings(loops[a]);
    for (std::size_t b = a + 1; b < loops.size(); ++b) n += loops_meet(loops[a], loops[b]);
  }
  return n;
}

UnfoldQuality measure_unfolding(const Mesh& mesh, const std::vector<Vec2>& uv) {
  const unfold_detail::DiskPiece piece = unfold_detail::make_holed_piece(mesh);
  if (uv.size() != mesh.V.size())
    throw SolverError("measure_unfolding: one 2D position per vertex is needed");
  const double inf = std::numeric_limits<double>::infinity();
  UnfoldQuality q;
  double area3 = 0, area2 = 0;
  std::vector<std::array<double, 2>> strains;  // (strain, 3D area) per triangle
  strains.reserve(mesh.F.size());
  for (const Tri& t : mesh.F) {
    const Vec3& p0 = mesh.V[t[0]];
    // A sliver has no shape to keep or turn over (is_sliver_triangle).
    if (is_sliver_triangle(p0, mesh.V[t[1]], mesh.V[t[2]])) continue;
    const Vec3 e1 = mesh.V[t[1]] - p0, e2 = mesh.V[t[2]] - p0;
    const double l1 = norm(e1);
    const double a = 0.5 * norm(cross(e1, e2));
    // 3D triangle in its plane: columns (l1, 0) and (x, y).
    const double x = dot(e1, e2) / l1, y = 2 * a / l1;
    const Vec2 &u0 = uv[t[0]], &u1 = uv[t[1]], &u2 = uv[t[2]];
    const double p00 = u1[0] - u0[0], p01 = u2[0] - u0[0];
    const double p10 = u1[1] - u0[1], p11 = u2[1] - u0[1];
    // J = P2 · P3⁻¹ with P3⁻¹ = [[1/l1, −x/(l1 y)], [0, 1/y]].
    const double j00 = p00 / l1, j01 = (p01 - p00 * x / l1) / y;
    const double j10 = p10 / l1, j11 = (p11 - p10 * x / l1) / y;
    // Without cancellation near an isometry: with J = [[a, b], [c, d]],
    // σ1,2 = (hypot(a + d, c − b) ± hypot(a − d, c + b)) / 2; σ2 from det = σ1 σ2.
    const double det = j00 * j11 - j01 * j10;
    const double s1 = 0.5 * (std::hypot(j00 + j11, j10 - j01) + std::hypot(j00 - j11, j10 + j01));
    const double s2 = s1 > 0 ? std::abs(det) / s1 : 0.0;
    const double stretch = s2 > 0 ? std::max(s1, 1 / s2) - 1 : inf;
    q.mean_stretch += a * stretch;
    q.max_stretch = std::max(q.max_stretch, stretch);
    strains.push_back({std::max(std::abs(s1 - 1), std::abs(s2 - 1)), a});
    q.mean_conformal += a * (s2 > 0 ? s1 / s2 - 1 : inf);
    q.mean_area += a * (s2 > 0 ? std::abs(std::log(s1 * s2)) : inf);
    const double signed2 = 0.5 * (p00 * p11 - p01 * p10);
    area3 += a;
    area2 += signed2;
    q.flipped += signed2 <= 0;
  }
  q.mean_stretch /= area3;
  q.mean_conformal /= area3;
  q.mean_area /= area3;
  q.area_ratio = area2 / area3;
  const std::array<double, 2> p95_max = weighted_p95_and_max(strains);
  q.strain_p95 = p95_max[0], q.strain_max = p95_max[1];

  std::vector<const std::vector<int>*> loops{&piece.boundary};
  for (const auto& hole : piece.holes) loops.push_back(&hole);
  std::vector<double> l3, l2;
  std::vector<std::vector<Vec2>> outlines;
  for (const std::vector<int>* loop : loops) {
    const std::size_t nb = loop->size();
    outlines.emplace_back(nb);
    for (std::size_t i = 0; i < nb; ++i) {
      const int a = (*loop)[i], b = (*loop)[(i + 1) % nb];
      l3.push_back(distance(mesh.V[a], mesh.V[b]));
      l2.push_back(distance(uv[a], uv[b]));
      q.boundary_length_3d += l3.back();
      q.boundary_length_2d += l2.back();
      outlines.back()[i] = uv[a];
    }
  }
  const double s = q.boundary_length_2d > 0 ? q.boundary_length_3d / q.boundary_length_2d : inf;
  double abs_error = 0;
  for (std::size_t i = 0; i < l3.size(); ++i) {
    abs_error += std::abs(l2[i] - l3[i]);
    q.max_boundary_error = std::max(q.max_boundary_error, std::abs(l2[i] / l3[i] - 1));
    q.D += std::abs(s * l2[i] - l3[i]);
    q.D_mean += std::abs(s * l2[i] / l3[i] - 1);
  }
  q.boundary_error = abs_error / q.boundary_length_3d;
  q.D_mean /= static_cast<double>(l3.size());
  q.boundary_crossings = count_loop_crossings(outlines);
  q.overlap = q.boundary_crossings > 0;
  return q;
}

}  // namespace qc
