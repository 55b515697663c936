#include "mesh/triangle_grid.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace qc {

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

std::array<long long, 3> TriangleGrid::key(const Vec3& p) const {
  return {static_cast<long long>(std::floor(p[0] / cell_)), static_cast<long long>(std::floor(p[1] / cell_)),
          static_cast<long long>(std::floor(p[2] / cell_))};
}

TriangleGrid::TriangleGrid(const Mesh& m, double cell) : mesh_(m), cell_(cell) {
  QC_CHECK(cell > 0, "grid cell must be positive");
  if (!m.F.empty()) lo_ = hi_ = m.V[m.F[0][0]];
  for (std::size_t f = 0; f < m.F.size(); ++f) {
    const Tri& t = m.F[f];
    Vec3 lo = m.V[t[0]], hi = m.V[t[0]];
    for (int k = 1; k < 3; ++k)
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], m.V[t[k]][d]), hi[d] = std::max(hi[d], m.V[t[k]][d]);
    for (int d = 0; d < 3; ++d) lo_[d] = std::min(lo_[d], lo[d]), hi_[d] = std::max(hi_[d], hi[d]);
    const auto a = key(lo), b = key(hi);
    for (long long i = a[0]; i <= b[0]; ++i)
      for (long long j = a[1]; j <= b[1]; ++j)
        for (long long l = a[2]; l <= b[2]; ++l) cells_[{i, j, l}].push_back(static_cast<int>(f));
  }
}

int TriangleGrid::nearest(const Vec3& p, double radius, double& dist) const {
  dist = radius;
  if (!is_finite(p) || mesh_.F.empty()) return -1;
  // Farther than the radius from the triangles' box: nothing to find (and no cell index to
  // overflow for points far away).
  double outside = 0;
  for (int d = 0; d < 3; ++d) {
    const double e = std::max({lo_[d] - p[d], p[d] - hi_[d], 0.0});
    outside += e * e;
  }
  if (outside > radius * radius) return -1;
  const auto k = key(p);
  // Growing shells of cells: a triangle found at distance d ≤ n·cell is the nearest once every
  // cell within n of p's cell has been searched.
  const long long n_max = static_cast<long long>(std::ceil(radius / cell_));
  int best = -1;
  long long done = -1;
  for (long long n = 1;; n = std::min(2 * n, n_max)) {
    for (long long i = -n; i <= n; ++i)
      for (long long j = -n; j <= n; ++j)
        for (long long l = -n; l <= n; ++l) {
          if (std::max({std::abs(i), std::abs(j), std::abs(l)}) <= done) continue;  // searched already
          auto it = cells_.find({k[0] + i, k[1] + j, k[2] + l});
          if (it == cells_.end()) continue;
          for (int f : it->second) {
            const Tri& t = mesh_.F[f];
            const double d = distance(p, closest_point_on_triangle(p, mesh_.V[t[0]], mesh_.V[t[1]], mesh_.V[t[2]]));
            if (d < dist) dist = d, best = f;
          }
        }
    done = n;
    if ((best >= 0 && dist <= static_cast<double>(n) * cell_) || n >= n_max) break;
  }
  return best;
}

}  // namespace qc
