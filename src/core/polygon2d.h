#pragma once
/// \file polygon2d.h
/// Small 2D geometry for laying pieces out on paper: convex hulls, the smallest bounding
/// rectangle over rotations, segment and polygon intersection tests. Plain Vec2, any unit.

#include <utility>
#include <vector>

#include "core/polyline.h"
#include "core/types.h"

namespace qc {

/// Twice the signed area of triangle oab: positive when o, a, b turn counter-clockwise.
inline double orient2d(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/// Convex hull of `points`, counter-clockwise, without collinear points (Andrew's monotone
/// chain, O(n log n)). Fewer than three distinct points give those points.
std::vector<Vec2> convex_hull(std::vector<Vec2> points);

/// A rotation of a point set and the axis-aligned box of the rotated points.
struct RotatedBox {
  double angle = 0;   ///< radians: the points are turned by this about the origin
  Vec2 min{0, 0};     ///< the box's lower corner after turning
  double width = 0;   ///< extent along x after turning
  double height = 0;  ///< extent along y after turning
};

/// p turned by `angle` about the origin.
Vec2 rotate(const Vec2& p, double angle);

/// The bounding boxes of `points` turned so that one edge of their convex hull lies along x
/// (one of them is the smallest-area box: Freeman & Shapira 1975), smallest area first.
std::vector<RotatedBox> hull_edge_boxes(const std::vector<Vec2>& points);

/// A turn of `points` whose box fits in width × height (after another quarter turn if needed,
/// which is then included in `angle`), preferring the smallest area; false if none does.
bool fitting_box(const std::vector<Vec2>& points, double width, double height, RotatedBox& box);

/// Whether segments ab and cd meet (touching counts).
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

/// Whether p lies inside the closed polygon `poly` (even-odd rule; on the edge is undefined).
bool point_in_polygon(const Vec2& p, const std::vector<Vec2>& poly);

/// Whether p lies inside a region bounded by closed loops (an outline and its holes): an odd
/// number of them around it.
bool inside_loops(const Vec2& p, const std::vector<std::vector<Vec2>>& loops);

/// Whether two closed polygons overlap: an edge of one meets an edge of the other, or one
/// lies inside the other. O(n m) with a bounding-box reject.
bool polygons_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

/// A region of the plane: one outer loop and the holes inside it.
struct PolygonWithHoles {
  std::vector<Vec2> outer;               ///< counter-clockwise where a function says so
  std::vector<std::vector<Vec2>> holes;  ///< clockwise where a function says so
};

/// Whether two regions, each bounded by closed loops (an outline and its holes, even–odd),
/// overlap: an edge of one meets an edge of the other, or a point of one lies inside the
/// other. A region inside the other's hole does not overlap it.
bool regions_overlap(const std::vector<std::vector<Vec2>>& a,
                     const std::vector<std::vector<Vec2>>& b);

/// The area of a region bounded by closed loops (an outline and its holes, even–odd): each
/// loop's area counted positive where it is nested in an even number of the others, negative
/// where in an odd number. Loops must not cross.
double region_area(const std::vector<std::vector<Vec2>>& loops);

/// Signed area, positive for counter-clockwise.
double signed_area(const std::vector<Vec2>& poly);

}  // namespace qc
