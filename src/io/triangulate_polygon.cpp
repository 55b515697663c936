#include "io/triangulate_polygon.h"

#include <algorithm>
#include <cmath>

#include "core/polygon2d.h"

namespace qc {
namespace {

bool inside_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return orient2d(a, b, p) > 0 && orient2d(b, c, p) > 0 && orient2d(c, a, p) > 0;
}

/// Smallest angle of a 2D triangle, as a cosine-free proxy: min over corners of sin(angle).
double min_sine(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double area2 = std::abs(orient2d(a, b, c));
  const double ab = distance(a, b), bc = distance(b, c), ca = distance(c, a);
  const double s1 = area2 / std::max(ab * ca, 1e-300);
  const double s2 = area2 / std::max(ab * bc, 1e-300);
  const double s3 = area2 / std::max(bc * ca, 1e-300);
  return std::min({s1, s2, s3});
}

}  // namespace

bool triangulate_polygon(const std::vector<Vec3>& points, const int* corners, int n,
                         std::vector<Tri>& out) {
  if (n < 3) return true;
  if (n == 3) {
    out.push_back({corners[0], corners[1], corners[2]});
    return true;
  }
  // Newell normal, then project on the plane orthogonal to its largest component so that the
  // projected polygon keeps its orientation (counter-clockwise).
  Vec3 nrm{0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const Vec3& p = points[corners[i]];
    const Vec3& q = points[corners[(i + 1) % n]];
    nrm[0] += (p[1] - q[1]) * (p[2] + q[2]);
    nrm[1] += (p[2] - q[2]) * (p[0] + q[0]);
    nrm[2] += (p[0] - q[0]) * (p[1] + q[1]);
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(nrm[k]) > std::abs(nrm[axis])) axis = k;
  const int i1 = (axis + 1) % 3, i2 = (axis + 2) % 3;
  const double sign = nrm[axis] >= 0 ? 1.0 : -1.0;
  std::vector<Vec2> p2(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec3& p = points[corners[i]];
    p2[i] = {p[i1], sign * p[i2]};
  }
  std::vector<int> ring(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) ring[i] = i;

  bool simple = true;
  // For small polygons pick the best-shaped ear each time; for big ones the first valid ear
  // (keeps the cost quadratic).
  const bool choose_best = n <= 16;
  while (ring.size() > 3) {
    const int m = static_cast<int>(ring.size());
    int best = -1;
    double best_quality = -1;
    for (int i = 0; i < m; ++i) {
      const int a = ring[(i + m - 1) % m], b = ring[i], c = ring[(i + 1) % m];
      if (orient2d(p2[a], p2[b], p2[c]) <= 0) continue;  // reflex or flat corner
      bool empty = true;
      for (int j = 0; j < m && empty; ++j) {
        const int v = ring[j];
        if (v == a || v == b || v == c) continue;
        if (inside_triangle(p2[v], p2[a], p2[b], p2[c])) empty = false;
      }
      if (!empty) continue;
      const double q = min_sine(p2[a], p2[b], p2[c]);
      if (q > best_quality) {
        best_quality = q;
        best = i;
      }
      if (!choose_best) break;
    }
    if (best < 0) {
      // No valid ear: the polygon is self-intersecting or flat. Finish it as a fan.
      simple = false;
      for (int i = 1; i + 1 < m; ++i)
        out.push_back({corners[ring[0]], corners[ring[i]], corners[ring[i + 1]]});
      return simple;
    }
    const int a = ring[(best + m - 1) % m], b = ring[best], c = ring[(best + 1) % m];
    out.push_back({corners[a], corners[b], corners[c]});
    ring.erase(ring.begin() + best);
  }
  out.push_back({corners[ring[0]], corners[ring[1]], corners[ring[2]]});
  return simple;
}

}  // namespace qc
