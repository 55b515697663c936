#pragma once
/// \file exact_polygons.h
/// Internal to src/cgal (includes CGAL): plane polygons in CGAL's exact kernel, converted from
/// and to Vec2 loops, and made valid for the polygon packages.

#include <CGAL/Boolean_set_operations_2/Gps_polygon_validation.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include <vector>

#include "cgal/polygon_loops.h"
#include "core/polygon2d.h"

namespace qc::cgal {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Polygon = CGAL::Polygon_2<K>;
using PolygonH = CGAL::Polygon_with_holes_2<K>;

/// The loop without repeated consecutive points; empty if fewer than three remain or it
/// encloses no area.
inline Polygon to_cgal(const std::vector<Vec2>& loop, bool ccw) {
  Polygon p = without_repeats<Polygon>(loop);
  if (p.size() < 3 || p.area() == 0) return Polygon();
  if (p.is_counterclockwise_oriented() != ccw) p.reverse_orientation();
  return p;
}

/// A valid polygon with holes covering at least the given region: its holes are dropped if
/// they are not simple, strictly inside and apart (after rounding), and its outline replaced
/// by its convex hull if it is not simple. Empty if the outline encloses nothing.
inline PolygonH covering(const PolygonWithHoles& a) {
  Polygon outer = to_cgal(a.outer, true);
  if (outer.is_empty()) return PolygonH();
  if (!outer.is_simple()) {
    Polygon hull;
    CGAL::convex_hull_2(outer.vertices_begin(), outer.vertices_end(), std::back_inserter(hull));
    return PolygonH(hull);
  }
  PolygonH p(outer);
  for (const auto& h : a.holes) {
    Polygon hole = to_cgal(h, false);
    if (!hole.is_empty() && hole.is_simple()) p.add_hole(hole);
  }
  CGAL::Gps_segment_traits_2<K> traits;
  if (p.number_of_holes() > 0 && !CGAL::is_valid_polygon_with_holes(p, traits))
    return PolygonH(outer);
  return p;
}

inline std::vector<Vec2> from_cgal(const Polygon& p) {
  std::vector<Vec2> out;
  out.reserve(p.size());
  for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it)
    out.push_back({CGAL::to_double(it->x()), CGAL::to_double(it->y())});
  return out;
}

/// The polygon with holes as Vec2 loops, rounded to double.
inline PolygonWithHoles from_cgal(const PolygonH& p) {
  PolygonWithHoles out;
  out.outer = from_cgal(p.outer_boundary());
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) out.holes.push_back(from_cgal(*h));
  return out;
}

}  // namespace qc::cgal
