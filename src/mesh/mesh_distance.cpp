#include "mesh/mesh_distance.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mesh/triangle_grid.h"

namespace qc {

namespace {

/// A grid over the target with cells about twice its mean edge: a few triangles per cell.
TriangleGrid target_grid(const Mesh& to, double spacing) {
  return TriangleGrid(to, std::max({2 * mean_edge_length(to), spacing, 1e-9}));
}

}  // namespace

namespace {

/// A sample and its distance; `key` orders equal distances (the smaller wins) so the result does
/// not depend on how the ranges are split.
struct Far {
  double d = -1;
  std::size_t key = 0;
  Vec3 p{0, 0, 0};
};

Far farther(const Far& x, const Far& y) {
  if (x.d != y.d) return x.d > y.d ? x : y;
  return x.key <= y.key ? x : y;
}

}  // namespace

FarthestSample sampled_farthest(const Mesh& from, const Mesh& to, double spacing,
                                double max_distance) {
  FarthestSample out;
  if (from.F.empty()) return out;
  if (to.F.empty()) {
    out.distance = max_distance;
    out.point = from.V.empty() ? Vec3{0, 0, 0} : from.V[0];
    return out;
  }
  const TriangleGrid grid = target_grid(to, spacing);
  // A sample's distance, or one below `worst` when it is nearer than that: it is not the
  // farthest, and the search stops at the first triangle that shows it (most samples lie on
  // the target, and that triangle is in their own cell). The farthest sample and its distance
  // come out exactly as with every distance exact.
  auto dist = [&](const Vec3& p, double worst) {
    double d = 0;
    grid.nearest(p, max_distance, d, worst);
    return d;
  };
  // Every vertex once, then lattice points of the faces larger than the spacing.
  const Far worst_vertices = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, from.V.size()), Far{},
      [&](const tbb::blocked_range<std::size_t>& r, Far acc) {
        for (std::size_t i = r.begin(); i != r.end(); ++i)
          acc = farther(acc, Far{dist(from.V[i], acc.d), i, from.V[i]});
        return acc;
      },
      farther);
  auto worst_on_face = [&](std::size_t f, Far worst) {
    const Tri& t = from.F[f];
    const Vec3 &a = from.V[t[0]], &b = from.V[t[1]], &c = from.V[t[2]];
    const double longest = std::max({distance(a, b), distance(b, c), distance(c, a)});
    const int n = static_cast<int>(std::ceil(longest / spacing));
    if (n <= 1) return worst;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        if ((i == 0 && j == 0) || (i == n) || (j == n)) continue;  // the corners are vertices
        const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
        const Vec3 p = a + u * (b - a) + v * (c - a);
        worst = farther(worst, Far{dist(p, worst.d), from.V.size() + f, p});
      }
    return worst;
  };
  const Far worst_faces = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, from.F.size()), Far{},
      [&](const tbb::blocked_range<std::size_t>& r, Far acc) {
        for (std::size_t f = r.begin(); f != r.end(); ++f) acc = worst_on_face(f, acc);
        return acc;
      },
      farther);
  const Far w = farther(worst_vertices, worst_faces);
  out.distance = std::max(0.0, w.d);
  out.point = w.p;
  return out;
}

double sampled_hausdorff(const Mesh& from, const Mesh& to, double spacing, double max_distance) {
  return sampled_farthest(from, to, spacing, max_distance).distance;
}

double sampled_mean_distance(const Mesh& from, const Mesh& to, double spacing,
                             double max_distance) {
  if (from.F.empty()) return 0;
  if (to.F.empty()) return max_distance;
  const TriangleGrid grid = target_grid(to, spacing);
  std::vector<double> weighted(from.F.size(), 0.0), area(from.F.size(), 0.0);
  tbb::parallel_for(std::size_t(0), from.F.size(), [&](std::size_t f) {
    const Tri& t = from.F[f];
    const Vec3 &a = from.V[t[0]], &b = from.V[t[1]], &c = from.V[t[2]];
    const double longest = std::max({distance(a, b), distance(b, c), distance(c, a)});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    double sum = 0;
    int count = 0;
    auto add = [&](const Vec3& p) {
      double d = 0;
      grid.nearest(p, max_distance, d);
      sum += d;
      ++count;
    };
    if (n == 1) {
      add((1.0 / 3) * (a + b + c));
    } else {
      for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j) {
          const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
          add(a + u * (b - a) + v * (c - a));
        }
    }
    area[f] = 0.5 * norm(cross(b - a, c - a));
    weighted[f] = area[f] * sum / count;
  });
  double total = 0, w = 0;
  for (std::size_t f = 0; f < from.F.size(); ++f) total += area[f], w += weighted[f];
  return total > 0 ? w / total : 0;
}

}  // namespace qc
