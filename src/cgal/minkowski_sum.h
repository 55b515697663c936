#pragma once
/// \file minkowski_sum.h
/// Minkowski sums of plane polygons (CGAL Minkowski_sum_2, exact), the no-fit polygons the
/// page nesting places pieces by.

#include <vector>

#include "core/polygon2d.h"

namespace qc::cgal {

/// The Minkowski sum a ⊕ b = { p + q : p ∈ a, q ∈ b } of a polygon with holes and a simple
/// polygon, by CGAL's reduced convolution (holes of `a` that b's shape fits into become holes
/// of the sum). Exact arithmetic inside; the result's points are rounded to double.
/// A loop that is not simple is replaced by its convex hull, holes that are not valid are
/// dropped (the sum then covers at least the true one); empty if a or b encloses nothing.
/// \pre a.outer and b are simple polygons (any orientation, at least 3 points); a's holes are
///      simple, inside a.outer and apart from each other
/// \return the sum's outer loop counter-clockwise, its holes clockwise
PolygonWithHoles minkowski_sum(const PolygonWithHoles& a, const std::vector<Vec2>& b);

}  // namespace qc::cgal
