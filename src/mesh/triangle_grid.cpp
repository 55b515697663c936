#include "mesh/triangle_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace qc {

double mean_edge_length(const Mesh& mesh) {
  double sum = 0;
  for (const Tri& t : mesh.F) sum += distance(mesh.V[t[0]], mesh.V[t[1]]);
  return mesh.F.empty() ? 0.0 : sum / static_cast<double>(mesh.F.size());
}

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
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

namespace {

/// Whether the values' interval [min, max] misses [−r, r].
bool apart(double p0, double p1, double p2, double r) {
  return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

}  // namespace

bool triangle_meets_box(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& centre,
                        const Vec3& half) {
  const Vec3 v0 = a - centre, v1 = b - centre, v2 = c - centre;
  for (int d = 0; d < 3; ++d)
    if (apart(v0[d], v1[d], v2[d], half[d])) return false;
  const std::array<Vec3, 3> edge{v1 - v0, v2 - v1, v0 - v2};
  for (const Vec3& e : edge)
    for (int d = 0; d < 3; ++d) {
      // The axis e × u_d (u_d the d-th unit vector).
      Vec3 axis{0, 0, 0};
      const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
      axis[d1] = e[d2];
      axis[d2] = -e[d1];
      const double r = half[d1] * std::abs(axis[d1]) + half[d2] * std::abs(axis[d2]);
      if (apart(dot(axis, v0), dot(axis, v1), dot(axis, v2), r)) return false;
    }
  const Vec3 n = cross(edge[0], edge[1]);
  const double r = half[0] * std::abs(n[0]) + half[1] * std::abs(n[1]) + half[2] * std::abs(n[2]);
  return std::abs(dot(n, v0)) <= r;
}

TriangleGrid::TriangleGrid(const Mesh& m, double cell) : mesh_(m), cell_(cell) {
  QC_CHECK(cell > 0 && std::isfinite(cell), "grid cell must be positive");
  const std::size_t nf = m.F.size();
  if (nf == 0) return;
  std::vector<std::array<Vec3, 2>> box(nf);
  lo_ = hi_ = m.V[m.F[0][0]];
  centre_.resize(nf);
  radius_.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const Tri& t = m.F[f];
    Vec3 lo = m.V[t[0]], hi = m.V[t[0]];
    for (int k = 1; k < 3; ++k)
      for (int d = 0; d < 3; ++d)
        lo[d] = std::min(lo[d], m.V[t[k]][d]), hi[d] = std::max(hi[d], m.V[t[k]][d]);
    for (int d = 0; d < 3; ++d) lo_[d] = std::min(lo_[d], lo[d]), hi_[d] = std::max(hi_[d], hi[d]);
    box[f] = {lo, hi};
    centre_[f] = (1.0 / 3) * (m.V[t[0]] + m.V[t[1]] + m.V[t[2]]);
    radius_[f] = std::max({distance(centre_[f], m.V[t[0]]), distance(centre_[f], m.V[t[1]]),
                           distance(centre_[f], m.V[t[2]])});
  }
  // Enough cells for a few triangles each, never so many that the array outgrows the mesh.
  const double max_cells = std::max(16.0 * static_cast<double>(nf), 1048576.0);
  auto count_cells = [&] {
    double n = 1;
    for (int d = 0; d < 3; ++d) n *= std::floor((hi_[d] - lo_[d]) / cell_) + 1;
    return n;
  };
  while (count_cells() > max_cells) cell_ *= 1.25;
  for (int d = 0; d < 3; ++d)
    dims_[d] = static_cast<long long>(std::floor((hi_[d] - lo_[d]) / cell_)) + 1;
  auto cell_of = [&](const Vec3& p, int d) {
    return std::clamp(static_cast<long long>(std::floor((p[d] - lo_[d]) / cell_)), 0LL,
                      dims_[d] - 1);
  };
  start_.assign(static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]) + 1, 0);
  // A triangle whose bounding box spans at most two cells along every axis is listed in all of
  // them (a few, and nearly all met); a longer one only in the cells it meets. Two passes: count
  // per cell, then fill (compressed rows, each cell's triangles in index order).
  const double grow =
      1e-9 * cell_ + 1e-12 * std::max({std::abs(lo_[0]), std::abs(lo_[1]), std::abs(lo_[2]),
                                       std::abs(hi_[0]), std::abs(hi_[1]), std::abs(hi_[2])});
  const Vec3 half{0.5 * cell_ + grow, 0.5 * cell_ + grow, 0.5 * cell_ + grow};
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<long long> fill;
    if (pass == 1) {
      for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
      tris_.resize(static_cast<std::size_t>(start_.back()));
      fill.assign(start_.begin(), start_.end() - 1);
    }
    for (std::size_t f = 0; f < nf; ++f) {
      const Tri& t = m.F[f];
      const long long i0 = cell_of(box[f][0], 0), i1 = cell_of(box[f][1], 0);
      const long long j0 = cell_of(box[f][0], 1), j1 = cell_of(box[f][1], 1);
      const long long l0 = cell_of(box[f][0], 2), l1 = cell_of(box[f][1], 2);
      const bool long_one = i1 - i0 > 1 || j1 - j0 > 1 || l1 - l0 > 1;
      for (long long l = l0; l <= l1; ++l)
        for (long long j = j0; j <= j1; ++j)
          for (long long i = i0; i <= i1; ++i) {
            const Vec3 centre{lo_[0] + (static_cast<double>(i) + 0.5) * cell_,
                              lo_[1] + (static_cast<double>(j) + 0.5) * cell_,
                              lo_[2] + (static_cast<double>(l) + 0.5) * cell_};
            if (long_one && !triangle_meets_box(m.V[t[0]], m.V[t[1]], m.V[t[2]], centre, half))
              continue;
            const std::size_t c = static_cast<std::size_t>((l * dims_[1] + j) * dims_[0] + i);
            if (pass == 0)
              ++start_[c + 1];
            else
              tris_[static_cast<std::size_t>(fill[c]++)] = static_cast<int>(f);
          }
    }
  }
}

int TriangleGrid::nearest(const Vec3& p, double radius, double& dist, double enough) const {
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
  // p's cell, possibly outside the grid (then clamped shells still cover the grid correctly).
  std::array<long long, 3> k{};
  for (int d = 0; d < 3; ++d) {
    const double c = std::floor((p[d] - lo_[d]) / cell_);
    k[d] = static_cast<long long>(std::clamp(c, -1.0, static_cast<double>(dims_[d])));
  }
  int best = -1;
  auto test_cell = [&](long long i, long long j, long long l) {
    const std::size_t c = static_cast<std::size_t>((l * dims_[1] + j) * dims_[0] + i);
    for (long long s = start_[c]; s < start_[c + 1] && !(dist < enough); ++s) {
      const int f = tris_[static_cast<std::size_t>(s)];
      if (distance(p, centre_[f]) - radius_[f] >= dist) continue;
      const Tri& t = mesh_.F[f];
      const double d =
          distance(p, closest_point_on_triangle(p, mesh_.V[t[0]], mesh_.V[t[1]], mesh_.V[t[2]]));
      if (d < dist) dist = d, best = f;
    }
  };
  // Shells of cells at Chebyshev distance n from p's cell. After shell n every triangle not yet
  // tested lies outside the box of searched cells, at least `reach` from p.
  const long long n_max =
      std::max({k[0], dims_[0] - 1 - k[0], k[1], dims_[1] - 1 - k[1], k[2], dims_[2] - 1 - k[2]});
  for (long long n = 0; n <= n_max; ++n) {
    const long long i0 = std::max(k[0] - n, 0LL), i1 = std::min(k[0] + n, dims_[0] - 1);
    const long long j0 = std::max(k[1] - n, 0LL), j1 = std::min(k[1] + n, dims_[1] - 1);
    const long long l0 = std::max(k[2] - n, 0LL), l1 = std::min(k[2] + n, dims_[2] - 1);
    for (long long l = l0; l <= l1; ++l)
      for (long long j = j0; j <= j1; ++j) {
        const bool face = std::abs(l - k[2]) == n || std::abs(j - k[1]) == n;
        if (face) {
          for (long long i = i0; i <= i1; ++i) test_cell(i, j, l);
        } else {
          if (k[0] - n >= 0 && k[0] - n < dims_[0]) test_cell(k[0] - n, j, l);
          if (n > 0 && k[0] + n >= 0 && k[0] + n < dims_[0]) test_cell(k[0] + n, j, l);
        }
      }
    double reach = std::numeric_limits<double>::infinity();
    for (int d = 0; d < 3; ++d) {
      const double box_lo = lo_[d] + static_cast<double>(k[d] - n) * cell_;
      const double box_hi = lo_[d] + static_cast<double>(k[d] + n + 1) * cell_;
      reach = std::min({reach, p[d] - box_lo, box_hi - p[d]});
    }
    if (dist <= reach || dist < enough) break;
  }
  return best;
}

}  // namespace qc
