#pragma once
/// \file polyline.h
/// Lengths along polylines, in 2D or 3D, given as points or as indices into a point array.

#include <cstddef>
#include <utility>
#include <vector>

#include "core/types.h"

namespace qc {

/// The length of the polyline through `points` (Vec2 or Vec3), and back to the first point
/// when `closed`. Summed segment by segment in order.
template <class Point>
double polyline_length(const std::vector<Point>& points, bool closed = false) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) l += distance(points[i], points[i + 1]);
  if (closed && points.size() > 1) l += distance(points.back(), points.front());
  return l;
}

/// The same for the polyline through points[chain[0]], points[chain[1]], …
template <class Point>
double polyline_length(const std::vector<Point>& points, const std::vector<int>& chain,
                       bool closed = false) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i)
    l += distance(points[chain[i]], points[chain[i + 1]]);
  if (closed && chain.size() > 1) l += distance(points[chain.back()], points[chain.front()]);
  return l;
}

/// The point at arc length s along an open 2D polyline (clamped to its ends) and the unit
/// direction of the segment it lies on ((1, 0) for a polyline without length).
std::pair<Vec2, Vec2> point_at_length(const std::vector<Vec2>& line, double s);

}  // namespace qc
