#include "mesh/mesh_distance.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "mesh/triangle_grid.h"

namespace qc {

double sampled_hausdorff(const Mesh& from, const Mesh& to, double spacing, double max_distance) {
  if (from.F.empty()) return 0;
  if (to.F.empty()) return max_distance;
  const TriangleGrid grid(to, std::max(spacing, 0.005));
  auto worst_on_face = [&](std::size_t f) {
    const Tri& t = from.F[f];
    const Vec3 &a = from.V[t[0]], &b = from.V[t[1]], &c = from.V[t[2]];
    const double longest = std::max({distance(a, b), distance(b, c), distance(c, a)});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    double worst = 0;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
        const Vec3 p = a + u * (b - a) + v * (c - a);
        double d = 0;
        grid.nearest(p, max_distance, d);
        worst = std::max(worst, d);
      }
    return worst;
  };
  // The maximum does not depend on how the range is split: deterministic.
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, from.F.size()), 0.0,
      [&](const tbb::blocked_range<std::size_t>& r, double acc) {
        for (std::size_t f = r.begin(); f != r.end(); ++f) acc = std::max(acc, worst_on_face(f));
        return acc;
      },
      [](double x, double y) { return std::max(x, y); });
}

}  // namespace qc
