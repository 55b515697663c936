#include "core/polygon2d.h"

#include <algorithm>
#include <cmath>

namespace qc {
namespace {

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
         std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
}

struct Bounds {
  double x0, y0, x1, y1;
};

Bounds bounds(const std::vector<Vec2>& p) {
  Bounds b{p[0][0], p[0][1], p[0][0], p[0][1]};
  for (const Vec2& q : p) {
    b.x0 = std::min(b.x0, q[0]), b.y0 = std::min(b.y0, q[1]);
    b.x1 = std::max(b.x1, q[0]), b.y1 = std::max(b.y1, q[1]);
  }
  return b;
}

}  // namespace

std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  // Points within rounding of a hull edge's line count as on it (a turned straight side stays
  // one edge).
  const double span = distance(p.front(), p.back()) + std::abs(p.back()[1] - p.front()[1]);
  const double eps = 1e-12 * span * span;
  auto turn = [eps](const Vec2& o, const Vec2& a, const Vec2& b) {
    const double c = orient2d(o, a, b);
    return std::abs(c) <= eps ? 0.0 : c;
  };
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

Vec2 rotate(const Vec2& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * p[0] - s * p[1], s * p[0] + c * p[1]};
}

std::vector<RotatedBox> hull_edge_boxes(const std::vector<Vec2>& points) {
  const std::vector<Vec2> h = convex_hull(points);
  std::vector<RotatedBox> boxes;
  if (h.empty()) return boxes;
  const std::size_t n = h.size();
  for (std::size_t i = 0; i < std::max<std::size_t>(n, 1); ++i) {
    const Vec2& a = h[i];
    const Vec2& b = h[(i + 1) % n];
    const double angle = n < 2 ? 0.0 : -std::atan2(b[1] - a[1], b[0] - a[0]);
    RotatedBox box;
    box.angle = angle;
    std::vector<Vec2> r(n);
    for (std::size_t k = 0; k < n; ++k) r[k] = rotate(h[k], angle);
    const Bounds bb = bounds(r);
    box.min = {bb.x0, bb.y0};
    box.width = bb.x1 - bb.x0;
    box.height = bb.y1 - bb.y0;
    boxes.push_back(box);
  }
  std::stable_sort(boxes.begin(), boxes.end(), [](const RotatedBox& x, const RotatedBox& y) {
    return x.width * x.height < y.width * y.height;
  });
  return boxes;
}

bool fitting_box(const std::vector<Vec2>& points, double width, double height, RotatedBox& box) {
  for (const RotatedBox& b : hull_edge_boxes(points)) {
    if (b.width <= width && b.height <= height) {
      box = b;
      return true;
    }
    if (b.height <= width && b.width <= height) {
      // A quarter turn more: (x, y) → (−y, x).
      box.angle = b.angle + std::acos(0.0);
      box.min = {-(b.min[1] + b.height), b.min[0]};
      box.width = b.height;
      box.height = b.width;
      return true;
    }
  }
  return false;
}

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = orient2d(c, d, a), d2 = orient2d(c, d, b), d3 = orient2d(a, b, c),
               d4 = orient2d(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

bool point_in_polygon(const Vec2& p, const std::vector<Vec2>& poly) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) &&
        p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0])
      inside = !inside;
  }
  return inside;
}

bool polygons_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() < 3 || b.size() < 3) return false;
  return regions_overlap({a}, {b});
}

bool regions_overlap(const std::vector<std::vector<Vec2>>& a,
                     const std::vector<std::vector<Vec2>>& b) {
  for (const auto& la : a)
    for (const auto& lb : b) {
      if (la.size() < 3 || lb.size() < 3) continue;
      const Bounds ba = bounds(la), bb = bounds(lb);
      if (ba.x1 < bb.x0 || bb.x1 < ba.x0 || ba.y1 < bb.y0 || bb.y1 < ba.y0) continue;
      for (std::size_t i = 0; i < la.size(); ++i) {
        const Vec2 &p = la[i], &q = la[(i + 1) % la.size()];
        const double x0 = std::min(p[0], q[0]), x1 = std::max(p[0], q[0]);
        const double y0 = std::min(p[1], q[1]), y1 = std::max(p[1], q[1]);
        if (x1 < bb.x0 || bb.x1 < x0 || y1 < bb.y0 || bb.y1 < y0) continue;
        for (std::size_t j = 0; j < lb.size(); ++j)
          if (segments_intersect(p, q, lb[j], lb[(j + 1) % lb.size()])) return true;
      }
    }
  // No edges meet: one region holds the other only if a point of it is inside.
  for (const auto& la : a)
    if (la.size() >= 3 && inside_loops(la[0], b)) return true;
  for (const auto& lb : b)
    if (lb.size() >= 3 && inside_loops(lb[0], a)) return true;
  return false;
}

double region_area(const std::vector<std::vector<Vec2>>& loops) {
  double area = 0;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (loops[i].size() < 3) continue;
    int depth = 0;
    for (std::size_t j = 0; j < loops.size(); ++j)
      if (j != i && loops[j].size() >= 3 && point_in_polygon(loops[i][0], loops[j])) ++depth;
    area += (depth % 2 ? -1 : 1) * std::abs(signed_area(loops[i]));
  }
  return area;
}

double signed_area(const std::vector<Vec2>& poly) {
  double s = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 &a = poly[i], &b = poly[(i + 1) % poly.size()];
    s += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * s;
}

bool inside_loops(const Vec2& p, const std::vector<std::vector<Vec2>>& loops) {
  int around = 0;
  for (const auto& l : loops) around += point_in_polygon(p, l);
  return around % 2 == 1;
}

}  // namespace qc
