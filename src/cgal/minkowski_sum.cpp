// The only translation unit that includes CGAL's Minkowski_sum_2.
#include "cgal/minkowski_sum.h"

#include <CGAL/minkowski_sum_2.h>

#include "cgal/exact_polygons.h"

namespace qc::cgal {

namespace {

/// `a` without the holes that b's shape cannot fit into (their bounding box narrower or lower
/// than b's): those are filled in the sum. CGAL 5.5's own filter (Hole_filter_2) drops the same
/// holes, but erases them one by one through iterators that the first erasure from the middle
/// of its deque invalidates (CGAL pull request 7339, fixed in 5.6): with two or more such holes
/// behind a kept one it reads freed memory. Done here, its filter finds nothing to erase.
PolygonH holes_b_fits_into(const PolygonH& a, const Polygon& b) {
  const CGAL::Bbox_2 bb = b.bbox();
  PolygonH kept(a.outer_boundary());
  for (auto h = a.holes_begin(); h != a.holes_end(); ++h) {
    const CGAL::Bbox_2 hb = h->bbox();
    if (hb.ymax() - hb.ymin() < bb.ymax() - bb.ymin() ||
        hb.xmax() - hb.xmin() < bb.xmax() - bb.xmin())
      continue;
    kept.add_hole(*h);
  }
  return kept;
}

}  // namespace

PolygonWithHoles minkowski_sum(const PolygonWithHoles& a, const std::vector<Vec2>& b) {
  const PolygonH pa = covering(a);
  const PolygonH pb = covering({b, {}});
  if (pa.outer_boundary().is_empty() || pb.outer_boundary().is_empty()) return {};
  return from_cgal(
      CGAL::minkowski_sum_2(holes_b_fits_into(pa, pb.outer_boundary()), pb.outer_boundary()));
}

}  // namespace qc::cgal
