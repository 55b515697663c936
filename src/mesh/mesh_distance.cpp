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

/// A grid over the target with cells about twice the size of its triangles: their mean edge,
/// or where most are slivers (CAD fans, long cylinder walls: √(2 × mean area), about the edge
/// of a well-shaped triangle of that area, is under half the mean edge) that size instead — a
/// few triangles per cell either way (a sliver is listed in every cell along it).
TriangleGrid target_grid(const Mesh& to, double spacing) {
  double area = 0;
  for (const Tri& t : to.F)
    area += 0.5 * norm(cross(to.V[t[1]] - to.V[t[0]], to.V[t[2]] - to.V[t[0]]));
  const double edge = mean_edge_length(to);
  const double shape =
      std::sqrt(2 * area / static_cast<double>(std::max<std::size_t>(to.F.size(), 1)));
  const double size = shape < 0.5 * edge ? shape : edge;
  return TriangleGrid(to, std::max({2 * size, spacing, 1e-9}));
}

/// Calls visit(point) for sample points of triangle (a, b, c) at most `spacing` apart: rows
/// parallel to its longest edge, √3/2 · spacing apart from that edge to the opposite corner,
/// each row sampled from end to end at most `spacing` apart — the density of a triangular
/// lattice of that edge, whatever the triangle's shape (a lattice along two edges would put
/// (L/spacing)²/2 points on a sliver of length L). Every point of the triangle lies within
/// `spacing` of a sample: its projection onto the nearer row on the longest edge's side lies on
/// that row (the rows shorten towards the corner), within spacing/2 of a sample and √3/2 ·
/// spacing across. Without `corners` the three corners are left out (they are the vertices). A
/// triangle whose longest edge is at most `spacing` has no samples.
template <typename Visit>
void triangle_samples(const Vec3& a, const Vec3& b, const Vec3& c, double spacing, bool corners,
                      Visit&& visit) {
  const double ab = distance(a, b), bc = distance(b, c), ca = distance(c, a);
  const double longest = std::max({ab, bc, ca});
  if (!(longest > spacing)) return;
  // p0 → p1 the longest edge, p2 the corner opposite.
  const Vec3& p0 = ab == longest ? a : bc == longest ? b : c;
  const Vec3& p1 = ab == longest ? b : bc == longest ? c : a;
  const Vec3& p2 = ab == longest ? c : bc == longest ? a : b;
  const double height = norm(cross(p1 - p0, p2 - p0)) / longest;
  const int rows =
      std::max(1, static_cast<int>(std::ceil(height / (0.8660254037844386 * spacing))));
  for (int k = 0; k < rows; ++k) {
    const double t = static_cast<double>(k) / rows;
    const Vec3 q0 = p0 + t * (p2 - p0), q1 = p1 + t * (p2 - p1);
    const int steps = std::max(1, static_cast<int>(std::ceil((1 - t) * longest / spacing)));
    for (int i = 0; i <= steps; ++i) {
      if (k == 0 && !corners && (i == 0 || i == steps)) continue;
      visit(q0 + (static_cast<double>(i) / steps) * (q1 - q0));
    }
  }
  if (corners) visit(p2);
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
    triangle_samples(from.V[t[0]], from.V[t[1]], from.V[t[2]], spacing, false, [&](const Vec3& p) {
      worst = farther(worst, Far{dist(p, worst.d), from.V.size() + f, p});
    });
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
    double sum = 0;
    int count = 0;
    auto add = [&](const Vec3& p) {
      double d = 0;
      grid.nearest(p, max_distance, d);
      sum += d;
      ++count;
    };
    triangle_samples(a, b, c, spacing, true, add);
    if (count == 0) add((1.0 / 3) * (a + b + c));
    area[f] = 0.5 * norm(cross(b - a, c - a));
    weighted[f] = area[f] * sum / count;
  });
  double total = 0, w = 0;
  for (std::size_t f = 0; f < from.F.size(); ++f) total += area[f], w += weighted[f];
  return total > 0 ? w / total : 0;
}

}  // namespace qc
