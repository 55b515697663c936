#pragma once
/// \file polygon_boolean.h
/// Regularised Boolean operations on plane polygons with holes (CGAL
/// Boolean_set_operations_2, exact): the exact overlap test of pieces on a page.

#include <vector>

#include "core/polygon2d.h"

namespace qc::cgal {

/// Whether the interiors of two polygons with holes meet (exact; touching boundaries do not
/// count).
/// \pre the loops of each are simple and properly nested
bool interiors_intersect(const PolygonWithHoles& a, const PolygonWithHoles& b);

}  // namespace qc::cgal
