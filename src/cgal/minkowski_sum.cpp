// The only translation unit that includes CGAL's Minkowski_sum_2.
#include "cgal/minkowski_sum.h"

#include <CGAL/minkowski_sum_2.h>

#include "cgal/exact_polygons.h"

namespace qc::cgal {

PolygonWithHoles minkowski_sum(const PolygonWithHoles& a, const std::vector<Vec2>& b) {
  const PolygonH pa = covering(a);
  const PolygonH pb = covering({b, {}});
  if (pa.outer_boundary().is_empty() || pb.outer_boundary().is_empty()) return {};
  return from_cgal(CGAL::minkowski_sum_2(pa, pb.outer_boundary()));
}

}  // namespace qc::cgal
