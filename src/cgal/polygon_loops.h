#pragma once
/// \file polygon_loops.h
/// Internal to src/cgal: Vec2 loops as CGAL polygons of any kernel (a template; the includer
/// brings the kernel and CGAL/Polygon_2.h).

#include <vector>

#include "core/types.h"

namespace qc::cgal {

/// The loop as a CGAL polygon (of any kernel) without repeated consecutive points, the last
/// point not repeating the first.
template <class CgalPolygon>
CgalPolygon without_repeats(const std::vector<Vec2>& loop) {
  using Point = typename CgalPolygon::Point_2;
  CgalPolygon p;
  for (const Vec2& v : loop) {
    const Point q(v[0], v[1]);
    if (p.is_empty() || q != *(p.vertices_end() - 1)) p.push_back(q);
  }
  while (p.size() > 1 && *p.vertices_begin() == *(p.vertices_end() - 1))
    p.erase(p.vertices_end() - 1);
  return p;
}

}  // namespace qc::cgal
