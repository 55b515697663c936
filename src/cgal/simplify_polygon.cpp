// The only translation unit that includes CGAL's Polyline_simplification_2.
#include "cgal/simplify_polygon.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

#include <algorithm>
#include <vector>

#include "cgal/polygon_loops.h"

namespace qc::cgal {

namespace {

// Exact predicates are what the constrained triangulation needs; no point is constructed.
using Ki = CGAL::Exact_predicates_inexact_constructions_kernel;
using PolygonI = CGAL::Polygon_2<Ki>;
using PolygonHI = CGAL::Polygon_with_holes_2<Ki>;
namespace PS = CGAL::Polyline_simplification_2;

/// The loop without repeated consecutive points (the triangulation would take them for one).
PolygonI to_inexact(const std::vector<Vec2>& loop) { return without_repeats<PolygonI>(loop); }

std::vector<Vec2> from_inexact(const PolygonI& p) {
  std::vector<Vec2> out;
  out.reserve(p.size());
  for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it)
    out.push_back({it->x(), it->y()});
  return out;
}

}  // namespace

PolygonWithHoles simplify_polygon(const PolygonWithHoles& p, double max_distance) {
  const PolygonI outer = to_inexact(p.outer);
  if (outer.size() < 3) return p;
  std::vector<PolygonI> holes;
  for (const auto& h : p.holes) {
    holes.push_back(to_inexact(h));
    if (holes.back().size() < 3) return p;
  }
  PolygonHI simplified;
  try {
    simplified =
        PS::simplify(PolygonHI(outer, holes.begin(), holes.end()), PS::Squared_distance_cost(),
                     PS::Stop_above_cost_threshold(max_distance * max_distance));
  } catch (...) {
    // The triangulation refused the constraints (they overlap): left as they are.
    return p;
  }
  PolygonWithHoles out;
  out.outer = from_inexact(simplified.outer_boundary());
  for (auto h = simplified.holes_begin(); h != simplified.holes_end(); ++h)
    out.holes.push_back(from_inexact(*h));
  // Crossing loops are triangulated with their crossings as new vertices: such a result is
  // not a simplification of p.
  std::vector<Vec2> given = p.outer;
  for (const auto& h : p.holes) given.insert(given.end(), h.begin(), h.end());
  std::sort(given.begin(), given.end());
  auto kept_only_given = [&](const std::vector<Vec2>& loop) {
    return loop.size() >= 3 && std::all_of(loop.begin(), loop.end(), [&](const Vec2& v) {
             return std::binary_search(given.begin(), given.end(), v);
           });
  };
  if (!kept_only_given(out.outer) ||
      !std::all_of(out.holes.begin(), out.holes.end(), kept_only_given))
    return p;
  return out;
}

}  // namespace qc::cgal
