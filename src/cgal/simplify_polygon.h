#pragma once
/// \file simplify_polygon.h
/// Plane polygons with fewer vertices (CGAL Polyline_simplification_2), for work whose cost
/// grows with the vertex count and which can take a bounded error (the nesting's sums).

#include "core/polygon2d.h"

namespace qc::cgal {

/// `p` with vertices removed while each removed vertex stays within `max_distance` of the
/// segment that replaces it (CGAL's Squared_distance_cost, stopped above max_distance²). Every
/// point of p's boundary then lies within max_distance of the result's, with the loops moved
/// continuously, so p ⊆ result ⊕ disk(max_distance). The loops are simplified in one
/// constrained triangulation: none comes to cross itself or another. No new points: the
/// result's are some of p's. Loops that cross themselves or one another (the triangulation
/// would add their crossings as points), or that have fewer than three points, are not
/// simplified: `p` is returned as it is then.
/// \pre max_distance ≥ 0 (0 removes only collinear vertices)
PolygonWithHoles simplify_polygon(const PolygonWithHoles& p, double max_distance);

}  // namespace qc::cgal
