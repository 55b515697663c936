// The only translation unit that includes CGAL's Boolean_set_operations_2.
#include "cgal/polygon_boolean.h"

#include <CGAL/Boolean_set_operations_2.h>

#include "cgal/exact_polygons.h"

namespace qc::cgal {

bool interiors_intersect(const PolygonWithHoles& a, const PolygonWithHoles& b) {
  const PolygonH pa = covering(a), pb = covering(b);
  if (pa.outer_boundary().is_empty() || pb.outer_boundary().is_empty()) return false;
  return CGAL::do_intersect(pa, pb);
}

}  // namespace qc::cgal
