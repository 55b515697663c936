// Tests of src/layout (and core/polygon2d): nesting, tabs, labels, pages.
#include "layout/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "cgal/minkowski_sum.h"
#include "cgal/polygon_boolean.h"
#include "cgal/simplify_polygon.h"
#include "core/polygon2d.h"
#include "cut/piece_split.h"
#include "export/kit_files.h"
#include "io/read_mesh.h"
#include "kit/make_kit.h"
#include "layout/label_placement.h"
#include "layout/nest.h"
#include "layout/text_metrics.h"
#include "mesh/mesh_facts.h"
#include "quadric/moments.h"
#include "seams/seams.h"
#include "segment/segmentation.h"
#include "unfold/flatten_pieces.h"
#include "unfold/measure.h"

namespace qc {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Polygon2d, SmallestBoxOfATurnedRectangleIsTheRectangle) {
  // A 40 × 10 rectangle turned by 30°, with points along its sides.
  std::vector<Vec2> pts;
  for (int i = 0; i <= 8; ++i)
    for (const Vec2 p :
         {Vec2{5.0 * i, 0}, Vec2{5.0 * i, 10}, Vec2{0, 1.25 * i}, Vec2{40, 1.25 * i}})
      pts.push_back(rotate(p, kPi / 6));
  EXPECT_EQ(convex_hull(pts).size(), 4u);
  const std::vector<RotatedBox> boxes = hull_edge_boxes(pts);
  ASSERT_FALSE(boxes.empty());
  EXPECT_NEAR(boxes[0].width * boxes[0].height, 400, 1e-9);
  RotatedBox fit;
  // Fits a 12 × 45 box only standing up: the quarter turn is found.
  ASSERT_TRUE(fitting_box(pts, 12, 45, fit));
  EXPECT_NEAR(fit.width, 10, 1e-9);
  EXPECT_NEAR(fit.height, 40, 1e-9);
  for (const Vec2& p : pts) {
    const Vec2 q = rotate(p, fit.angle);
    EXPECT_GE(q[0] - fit.min[0], -1e-9);
    EXPECT_LE(q[0] - fit.min[0], 10 + 1e-9);
    EXPECT_GE(q[1] - fit.min[1], -1e-9);
    EXPECT_LE(q[1] - fit.min[1], 40 + 1e-9);
  }
  EXPECT_FALSE(fitting_box(pts, 9, 45, fit));
}

TEST(Polygon2d, OverlapTests) {
  const std::vector<Vec2> a{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Vec2> inside{{0.5, 0.5}, {1, 0.5}, {1, 1}};
  const std::vector<Vec2> apart{{3, 0}, {4, 0}, {4, 1}};
  const std::vector<Vec2> crossing{{1, 1}, {3, 1}, {3, 3}};
  EXPECT_TRUE(polygons_overlap(a, inside));
  EXPECT_TRUE(polygons_overlap(inside, a));
  EXPECT_FALSE(polygons_overlap(a, apart));
  EXPECT_TRUE(polygons_overlap(a, crossing));
  EXPECT_NEAR(signed_area(a), 4, 1e-12);
  // A region inside another's hole does not overlap it; one across the hole's edge does.
  const std::vector<std::vector<Vec2>> ring{{{0, 0}, {10, 0}, {10, 10}, {0, 10}},
                                            {{2, 2}, {2, 8}, {8, 8}, {8, 2}}};
  EXPECT_FALSE(regions_overlap(ring, {{{3, 3}, {7, 3}, {7, 7}, {3, 7}}}));
  EXPECT_TRUE(regions_overlap(ring, {{{1, 3}, {7, 3}, {7, 7}, {1, 7}}}));
  EXPECT_TRUE(regions_overlap({{{3, 3}, {7, 3}, {7, 7}, {3, 7}}}, {{{4, 4}, {5, 4}, {5, 5}}}));
  EXPECT_TRUE(
      polygons_overlap(ring[0], {{3, 3}, {7, 3}, {7, 7}, {3, 7}}));  // outlines alone: inside
}

/// A closed circle of radius r about c, n points, counter-clockwise.
std::vector<Vec2> circle(const Vec2& c, double r, int n = 96) {
  std::vector<Vec2> out;
  for (int k = 0; k < n; ++k)
    out.push_back({c[0] + r * std::cos(2 * kPi * k / n), c[1] + r * std::sin(2 * kPi * k / n)});
  return out;
}

/// The part of the annulus r0 ≤ |p| ≤ r1 with angle in [a0, a1], counter-clockwise.
std::vector<Vec2> arc(double r0, double r1, double a0, double a1, int n = 48) {
  std::vector<Vec2> out;
  for (int k = 0; k <= n; ++k) out.push_back(rotate({r1, 0}, a0 + (a1 - a0) * k / n));
  for (int k = n; k >= 0; --k) out.push_back(rotate({r0, 0}, a0 + (a1 - a0) * k / n));
  return out;
}

/// The shapes' loops where the nesting put them.
std::vector<std::vector<std::vector<Vec2>>> nested_loops(const std::vector<NestShape>& shapes,
                                                         const NestResult& r) {
  std::vector<std::vector<std::vector<Vec2>>> out;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    out.emplace_back();
    for (const auto& loop : shapes[i].loops) {
      out.back().emplace_back();
      for (const Vec2& p : loop)
        out.back().back().push_back(rotate(p, r.placements[i].angle) + r.placements[i].offset);
    }
  }
  return out;
}

/// The distance from p to the segment uv.
double to_segment(const Vec2& p, const Vec2& u, const Vec2& v) {
  const Vec2 e = v - u;
  const double t = std::clamp(dot(p - u, e) / std::max(dot(e, e), 1e-300), 0.0, 1.0);
  return length(p - (u + t * e));
}

/// The distance from p to the closed loop's edges.
double to_loop(const Vec2& p, const std::vector<Vec2>& loop) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < loop.size(); ++k)
    best = std::min(best, to_segment(p, loop[k], loop[(k + 1) % loop.size()]));
  return best;
}

double segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segments_intersect(a, b, c, d)) return 0;
  return std::min(
      {to_segment(a, c, d), to_segment(b, c, d), to_segment(c, a, b), to_segment(d, a, b)});
}

double loops_distance(const std::vector<std::vector<Vec2>>& x,
                      const std::vector<std::vector<Vec2>>& y) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : x)
    for (const auto& q : y)
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < q.size(); ++j)
          best = std::min(
              best, segment_distance(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()]));
  return best;
}

/// The region as one polygon with holes: the largest loop and the others as its holes.
PolygonWithHoles as_polygon(std::vector<std::vector<Vec2>> loops) {
  std::sort(loops.begin(), loops.end(), [](const auto& a, const auto& b) {
    return std::abs(signed_area(a)) > std::abs(signed_area(b));
  });
  PolygonWithHoles p;
  p.outer = loops[0];
  p.holes.assign(loops.begin() + 1, loops.end());
  return p;
}

/// Every piece inside the page, and no two on a page overlapping (exact test, CGAL) or
/// closer than the gap.
void expect_apart_on_pages(const std::vector<NestShape>& shapes, const NestResult& r, double w,
                           double h, double gap) {
  const auto placed = nested_loops(shapes, r);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    ASSERT_GE(r.placements[i].page, 0);
    ASSERT_LT(r.placements[i].page, r.pages);
    for (const auto& loop : placed[i])
      for (const Vec2& p : loop) {
        EXPECT_GE(p[0], -1e-9) << i;
        EXPECT_LE(p[0], w + 1e-9) << i;
        EXPECT_GE(p[1], -1e-9) << i;
        EXPECT_LE(p[1], h + 1e-9) << i;
      }
    for (std::size_t k = 0; k < i; ++k) {
      if (r.placements[k].page != r.placements[i].page) continue;
      EXPECT_FALSE(cgal::interiors_intersect(as_polygon(placed[i]), as_polygon(placed[k])))
          << i << " and " << k;
      EXPECT_FALSE(regions_overlap(placed[i], placed[k])) << i << " and " << k;
      EXPECT_GE(loops_distance(placed[i], placed[k]), gap - 1e-6) << i << " and " << k;
    }
  }
}

TEST(SimplifyPolygon, ARingOfFineCirclesKeepsFewVerticesWithinTheToleranceAndNoLoopCrosses) {
  // A ring 0.03 wide between circles of 2 000 points, simplified within 0.05: a simplification
  // of each loop alone could cut the outer circle's chords across the inner one.
  PolygonWithHoles ring;
  ring.outer = circle({1, 2}, 10, 2000);
  ring.holes = {circle({1, 2}, 9.97, 2000)};
  std::reverse(ring.holes[0].begin(), ring.holes[0].end());
  const double tolerance = 0.05;
  const PolygonWithHoles s = cgal::simplify_polygon(ring, tolerance);
  ASSERT_EQ(s.holes.size(), 1u);
  // A chord of a circle of radius 10 within 0.05 of it spans 2·√(2·10·0.05) = 2 units: some
  // 31 chords round; the inner loop is held by the outer one's vertices as well.
  EXPECT_LT(s.outer.size(), 200u);
  EXPECT_LT(s.holes[0].size(), 400u);
  EXPECT_GE(s.outer.size(), 28u);
  // Every point kept is one of the input's, and every input point is within the tolerance of
  // its simplified loop.
  for (const auto& [in, out] : {std::pair{&ring.outer, &s.outer}, {&ring.holes[0], &s.holes[0]}}) {
    for (const Vec2& q : *out) EXPECT_NE(std::find(in->begin(), in->end(), q), in->end());
    for (const Vec2& q : *in) EXPECT_LE(to_loop(q, *out), tolerance * (1 + 1e-9));
  }
  // No edge of one loop meets an edge of the other.
  for (std::size_t i = 0; i < s.outer.size(); ++i)
    for (std::size_t j = 0; j < s.holes[0].size(); ++j)
      ASSERT_FALSE(segments_intersect(s.outer[i], s.outer[(i + 1) % s.outer.size()], s.holes[0][j],
                                      s.holes[0][(j + 1) % s.holes[0].size()]))
          << i << " " << j;
  // A loop that crosses itself (a figure of eight) cannot be triangulated: it comes back whole.
  PolygonWithHoles eight;
  eight.outer = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  const PolygonWithHoles same = cgal::simplify_polygon(eight, 0.5);
  EXPECT_EQ(same.outer, eight.outer);
  // A piece's outline can touch itself: a slit of no width (out along a segment and back), or
  // two corners at one point. Either comes back covering what it covered, with no new point.
  PolygonWithHoles slit;
  slit.outer = {{0, 0}, {4, 0}, {4, 2}, {2.01, 2}, {2, 1}, {1.99, 2}, {0, 2}};
  slit.outer.insert(slit.outer.begin() + 4, {2, 1.5});
  PolygonWithHoles pinched;
  pinched.outer = {{0, 0}, {2, 1}, {4, 0}, {4, 2}, {2, 1}, {0, 2}};
  PolygonWithHoles zero_width;
  zero_width.outer = {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 1}, {2, 2}, {0, 2}};
  // And outlines the tolerance could collapse: one of no area, one smaller than the tolerance.
  PolygonWithHoles flat, tiny;
  flat.outer = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  tiny.outer = {{0, 0}, {0.01, 0}, {0.01, 0.01}, {0.005, 0.012}, {0, 0.01}};
  for (const PolygonWithHoles* p : {&slit, &pinched, &zero_width, &flat, &tiny}) {
    const PolygonWithHoles r = cgal::simplify_polygon(*p, 0.05);
    ASSERT_GE(r.outer.size(), 3u);
    for (const Vec2& q : r.outer)
      EXPECT_NE(std::find(p->outer.begin(), p->outer.end(), q), p->outer.end());
    for (const Vec2& q : p->outer) EXPECT_LE(to_loop(q, r.outer), 0.05 * (1 + 1e-9));
  }
}

TEST(MinkowskiSum, HolesTooSmallForTheShapeAreFilledAndTheOthersShrink) {
  // A 100 mm square with two 30 mm square holes and, after them, three 1 mm ones; summed with
  // a 5 mm square: a 105 mm square, the big holes 25 mm, the small ones filled. (CGAL 5.5's own
  // hole filter erased past the end of its list on holes like these: several to drop, behind
  // the ones it keeps.)
  auto square = [](double x, double y, double side) {
    return std::vector<Vec2>{{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
  };
  PolygonWithHoles a;
  a.outer = square(0, 0, 100);
  a.holes = {square(10, 10, 30), square(60, 10, 30), square(50, 50, 1), square(60, 60, 1),
             square(50, 80, 1)};
  for (auto& h : a.holes) std::reverse(h.begin(), h.end());
  const PolygonWithHoles sum = cgal::minkowski_sum(a, square(0, 0, 5));
  EXPECT_NEAR(signed_area(sum.outer), 105.0 * 105.0, 1e-9);
  ASSERT_EQ(sum.holes.size(), 2u);
  for (const auto& h : sum.holes) EXPECT_NEAR(std::abs(signed_area(h)), 25.0 * 25.0, 1e-9);
}

TEST(Nest, RowCoversOfADiskAreItsChordsOverEachBand) {
  // A 400-gon of radius 10: the cover of a band is the widest chord in it (at the band's edge
  // nearer the centre, or the diameter if the band holds the centre).
  const std::vector<Vec2> disk = circle({3, -2}, 10, 400);
  const double h = 0.75;
  const std::vector<std::vector<Span>> rows = row_covers({disk}, -12.5, h, 34);
  for (int k = 0; k < 34; ++k) {
    const double b0 = -12.5 + k * h + 2, b1 = b0 + h;  // about the centre's y = −2
    if (b1 < -10 || b0 > 10) {
      EXPECT_TRUE(rows[k].empty()) << k;
      continue;
    }
    ASSERT_EQ(rows[k].size(), 1u) << k;
    const double y = (b0 <= 0 && b1 >= 0) ? 0 : std::min(std::abs(b0), std::abs(b1));
    const double half = std::sqrt(std::max(0.0, 100 - y * y));
    EXPECT_NEAR(rows[k][0].lo, 3 - half, 0.01) << k;  // the 400-gon is within 0.0004 of the circle
    EXPECT_NEAR(rows[k][0].hi, 3 + half, 0.01) << k;
  }
  // A ring: the bands through its hole have two spans.
  const std::vector<std::vector<Span>> ring =
      row_covers({circle({0, 0}, 10), circle({0, 0}, 6)}, -1, 2, 1);
  ASSERT_EQ(ring[0].size(), 2u);
  EXPECT_NEAR(ring[0][0].hi, -std::sqrt(36.0 - 1), 0.05);
  EXPECT_NEAR(ring[0][1].lo, std::sqrt(36.0 - 1), 0.05);
}

TEST(Nest, ADiskGoesIntoARingsHole) {
  // A ring of radii 40 and 60 fills a 130 × 130 page but for its hole; a disk of radius 30
  // fits nowhere else.
  std::vector<NestShape> shapes(2);
  shapes[0].loops = {circle({0, 0}, 60), circle({0, 0}, 40)};
  shapes[1].loops = {circle({5, 5}, 30)};
  const NestResult r = nest_shapes(shapes, 130, 130);
  EXPECT_EQ(r.pages, 1);
  expect_apart_on_pages(shapes, r, 130, 130, 2);
  const Vec2 ring = r.placements[0].offset;
  const Vec2 disk = rotate({5, 5}, r.placements[1].angle) + r.placements[1].offset;
  EXPECT_LE(length(disk - ring) + 30, 40 - 2 + 1e-6);
}

TEST(Nest, TwoSquareFramesShareATallPage) {
  // Two 95 mm square frames with a round hole, each hole on the left of the first: on a
  // 190 × 277 page they stack (95 + 2 + 95 < 277).
  std::vector<NestShape> shapes(2);
  for (NestShape& s : shapes) {
    std::vector<Vec2> sq{{0, 0}, {95, 0}, {95, 95}, {0, 95}};
    std::vector<Vec2> hole = circle({47.5, 47.5}, 30);
    std::reverse(hole.begin(), hole.end());
    s.loops = {sq, hole};
  }
  const NestResult r = nest_shapes(shapes, 190, 277);
  EXPECT_EQ(r.pages, 1);
  expect_apart_on_pages(shapes, r, 190, 277, 2);
}

TEST(Nest, TwoConcaveArcsNest) {
  // Two half rings (radii 40 and 50): each box is 100 × 50; side by side they need 202 mm,
  // stacked 102 mm. Nested (one arc over the other) they take about 82 mm.
  std::vector<NestShape> shapes(2);
  shapes[0].loops = {arc(40, 50, 0, kPi)};
  shapes[1].loops = {arc(40, 50, 0, kPi)};
  const NestResult r = nest_shapes(shapes, 110, 92);
  EXPECT_EQ(r.pages, 1);
  expect_apart_on_pages(shapes, r, 110, 92, 2);
}

TEST(Nest, StripsLongerThanThePageIsWideLieAlongItSideBySide) {
  // Three 140 × 20 strips on a 120 × 150 page. A strip's highest spot is at 45° (with the
  // coarse turns) or 60° (its lowest point 113 or 131 mm down, not 140), where it blocks most
  // of the page's width: three strips take two pages. Upright, side by side, they take 64 of
  // the 120 mm.
  std::vector<NestShape> shapes(3);
  for (NestShape& s : shapes) s.loops = {{{0, 0}, {140, 0}, {140, 20}, {0, 20}}};
  NestOptions highest_only;
  highest_only.box_passes = false;
  EXPECT_EQ(nest_shapes(shapes, 120, 150, highest_only).pages, 2);
  const NestResult r = nest_shapes(shapes, 120, 150);
  EXPECT_EQ(r.pages, 1);
  expect_apart_on_pages(shapes, r, 120, 150, 2);
  for (const NestPlacement& p : r.placements)
    EXPECT_NEAR(std::abs(std::sin(p.angle)), 1.0, 1e-9);  // upright
}

TEST(Nest, AShapeWithoutAreaTakesNoRoomAndNoPage) {
  std::vector<NestShape> shapes(3);
  shapes[0].loops = {circle({0, 0}, 20)};
  shapes[1].loops = {{{0, 0}, {5, 0}}};  // two points: no region
  const NestResult r = nest_shapes(shapes, 100, 100);
  EXPECT_EQ(r.pages, 1);
  EXPECT_EQ(r.placements[1].page, 0);
  EXPECT_EQ(r.placements[2].page, 0);
  EXPECT_FALSE(r.placements[1].alone);
  for (const double c : {r.placements[0].offset[0], r.placements[0].offset[1]})
    EXPECT_TRUE(std::isfinite(c));
}

TEST(Nest, ManyShapesNeverOverlapStayOnTheirPagesAndComeOutTheSameTwice) {
  // Stars, L shapes, rings and arcs of many sizes, and one too large for the page.
  std::vector<NestShape> shapes;
  for (int i = 0; i < 28; ++i) {
    const double s = 8 + std::fmod(37.0 * i, 45);
    NestShape sh;
    switch (i % 4) {
      case 0: {
        std::vector<Vec2> star;
        for (int k = 0; k < 14; ++k) star.push_back(rotate({k % 2 ? s : 0.45 * s, 0}, kPi * k / 7));
        sh.loops = {star};
        break;
      }
      case 1:
        sh.loops = {
            {{0, 0}, {s, 0}, {s, 0.3 * s}, {0.3 * s, 0.3 * s}, {0.3 * s, 1.4 * s}, {0, 1.4 * s}}};
        break;
      case 2:
        sh.loops = {circle({0, 0}, s, 40), circle({0, 0}, 0.6 * s, 40)};
        break;
      default:
        sh.loops = {arc(0.7 * s, s, 0.3, 2.6, 20)};
    }
    shapes.push_back(std::move(sh));
  }
  shapes.push_back({{{{0, 0}, {400, 0}, {400, 20}, {0, 20}}}});  // longer than the page's diagonal
  const double w = 190, h = 277;
  const NestResult r = nest_shapes(shapes, w, h);
  ASSERT_EQ(r.placements.size(), shapes.size());
  EXPECT_TRUE(r.placements.back().alone);
  EXPECT_EQ(r.notes.size(), 1u);
  std::vector<NestShape> fitting(shapes.begin(), shapes.end() - 1);
  NestResult fr = r;
  fr.placements.pop_back();
  expect_apart_on_pages(fitting, fr, w, h, 2);
  double area = 0;
  for (const auto& sh : fitting) {
    double a = 0;
    for (const auto& l : sh.loops) a += std::abs(signed_area(l)) * (&l == &sh.loops[0] ? 1 : -1);
    area += a;
  }
  // Fewer pages than the area alone would need, plus the one of the piece too large.
  EXPECT_LE(r.pages, static_cast<int>(std::ceil(area / (w * h) / 0.5)) + 1);
  // The same input, the same pages.
  const NestResult again = nest_shapes(shapes, w, h);
  ASSERT_EQ(again.pages, r.pages);
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    EXPECT_EQ(again.placements[i].page, r.placements[i].page);
    EXPECT_EQ(again.placements[i].angle, r.placements[i].angle);
    EXPECT_EQ(again.placements[i].offset, r.placements[i].offset);
  }
}

TEST(Paper, NamesSizesAndTabModes) {
  EXPECT_NEAR(parse_paper("A4")->width_mm, 210, 0);
  EXPECT_NEAR(parse_paper("a3")->height_mm, 420, 0);
  EXPECT_NEAR(parse_paper("Letter")->width_mm, 215.9, 1e-12);
  EXPECT_NEAR(parse_paper("Legal")->height_mm, 355.6, 1e-12);
  const auto custom = parse_paper("300x450");
  ASSERT_TRUE(custom);
  EXPECT_EQ(custom->width_mm, 300);
  EXPECT_EQ(custom->height_mm, 450);
  EXPECT_FALSE(parse_paper("A5x"));
  EXPECT_FALSE(parse_paper("0x10"));
  EXPECT_FALSE(parse_paper("B4"));
  EXPECT_EQ(*parse_tab_mode("both"), TabMode::both);
  EXPECT_FALSE(parse_tab_mode("some"));
  LayoutOptions o;
  o.landscape = true;
  const auto area = printable_area(o);
  EXPECT_EQ(area[0], 277);
  EXPECT_EQ(area[1], 190);
}

/// The pawn's kit (make_kit) at 300 mm, so that its pieces need several A4 pages.
struct PawnKit {
  FlatSet flat;
  Layout layout;
  LayoutOptions options;
  double mm_per_unit = 0;  ///< the print scale make_kit chose
};

const PawnKit& pawn_kit() {
  static const PawnKit kit = [] {
    PawnKit k;
    const LoadedMesh lm = read_mesh(std::string(QC_EXAMPLES_DIR) + "/pawn.stl");
    KitOptions o;
    o.size_mm = 300;
    o.texture = false;
    Kit made = make_kit(lm, o);
    k.flat = std::move(made.flat);
    k.layout = std::move(made.layout);
    k.options = o.layout;
    k.mm_per_unit = made.mm_per_normalised;
    return k;
  }();
  return kit;
}

TEST(Layout, PawnKitLiesInsideTheMarginsWithoutOverlaps) {
  const PawnKit& k = pawn_kit();
  const Layout& L = k.layout;
  ASSERT_EQ(L.pieces.size(), k.flat.pieces.pieces.size());
  EXPECT_GE(L.pages, 1);
  for (const std::string& n : L.notes)
    EXPECT_EQ(n.find("larger than the printable area"), std::string::npos) << n;
  const double m = k.options.paper.margin_mm;
  for (const PlacedPiece& p : L.pieces) {
    ASSERT_GE(p.page, 0);
    ASSERT_LT(p.page, L.pages);
    auto inside = [&](const Vec2& q) {
      return q[0] >= m - 1e-9 && q[0] <= L.paper.width_mm - m + 1e-9 && q[1] >= m - 1e-9 &&
             q[1] <= L.paper.height_mm - m + 1e-9;
    };
    for (const Vec2& q : p.uv) EXPECT_TRUE(inside(q));
    for (const Tab& t : p.tabs)
      for (const Vec2& q : t.outline) EXPECT_TRUE(inside(q));
  }
  // No two pieces (with their tabs: the cutting lines) on a page overlap.
  for (std::size_t a = 0; a < L.pieces.size(); ++a)
    for (std::size_t b = 0; b < a; ++b) {
      if (L.pieces[a].page != L.pieces[b].page) continue;
      EXPECT_FALSE(regions_overlap(L.pieces[a].cut_lines, L.pieces[b].cut_lines)) << a << " " << b;
    }
  // No tab overlaps its own piece or another tab of it: every cutting line is a simple polygon.
  for (const PlacedPiece& p : L.pieces)
    for (const auto& line : p.cut_lines) EXPECT_EQ(count_polygon_crossings(line), 0) << p.name;
  EXPECT_GT(L.utilisation, 0.1);
  EXPECT_LE(L.utilisation, 1.0);
}

TEST(Layout, EveryGluedPairHasOneLabelOnEachOfItsTwoEdgesOfEqualLength) {
  const PawnKit& k = pawn_kit();
  std::map<std::string, int> printed;
  EXPECT_EQ(k.layout.names_omitted, 0);
  for (const PlacedPiece& p : k.layout.pieces)
    for (const Label& l : p.labels)
      if (l.text != p.name) ++printed[l.text];
  std::map<std::string, int> seen;
  int tabs = 0, closed = 0, missing = 0;
  for (const GlueEdge& g : k.layout.glue) {
    EXPECT_EQ(++seen[g.label], 1) << "label used twice: " << g.label;
    ASSERT_GE(g.pieces[0], 0) << g.label;  // the pawn is closed: every edge has a partner
    ASSERT_GE(g.pieces[1], 0) << g.label;
    if (g.closed) {
      // A flat ring's cut lies closed on paper: nothing to glue, nothing printed, not cut.
      EXPECT_EQ(g.pieces[0], g.pieces[1]) << g.label;
      EXPECT_EQ(printed[g.label], 0) << g.label;
      EXPECT_EQ(g.tabs[0] + g.tabs[1], 0) << g.label;
      EXPECT_GE(k.layout.pieces[g.pieces[0]].cut_lines.size(), 2u)
          << g.label;  // outer loop and hole
      ++closed;
      continue;
    }
    // Printed on both edges, but for an edge of a band narrower than the text with no tab of
    // its own (left out rather than laid over the outline or another label).
    EXPECT_LE(printed[g.label], 2) << g.label;
    missing += 2 - printed[g.label];
    // The two edges that glue have the same length on paper (true size, boundary kept).
    EXPECT_NEAR(g.length_mm[0], g.length_mm[1], 1e-3 * std::max(g.length_mm[0], 1.0)) << g.label;
    // tabs = one: never on both sides.
    EXPECT_TRUE(g.tabs[0] == 0 || g.tabs[1] == 0) << g.label;
    tabs += g.tabs[0] + g.tabs[1] > 0;
  }
  EXPECT_EQ(missing, k.layout.labels_omitted);
  EXPECT_LE(missing, static_cast<int>(0.1 * 2 * k.layout.glue.size()));
  // The pawn has flat rings (planar pieces with a hole): cut open to flatten, then closed again
  // (close_flat_cuts), so their cutting line is an outline and a hole and no pair glues there.
  EXPECT_EQ(closed, 0);
  int rings = 0;
  for (std::size_t i = 0; i < k.flat.pieces.pieces.size(); ++i)
    if (k.flat.pieces.pieces[i].boundary.size() == 2) {
      EXPECT_EQ(k.layout.pieces[i].cut_lines.size(), 2u) << k.layout.pieces[i].name;
      ++rings;
    }
  EXPECT_GE(rings, 1);
  // Nearly every pair gets a tab (narrow gore slots may leave a few without).
  EXPECT_GE(tabs, static_cast<int>(0.9 * k.layout.glue.size()));
  // The build order visits every piece once.
  std::vector<int> order = build_order(k.layout);
  std::sort(order.begin(), order.end());
  ASSERT_EQ(order.size(), k.layout.pieces.size());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], static_cast<int>(i));
}

/// A 40 mm square with a dart `depth` mm deep from the middle of its bottom edge, `mouth` mm
/// wide there. Both sides are cut 0 of the one piece (in 3D the mouth's two corners are one
/// point); the rest of the outline is border.
FlatSet square_with_dart(double depth, double mouth) {
  const Vec2 m0{20 - 0.5 * mouth, 0}, tip{20, depth}, m1{20 + 0.5 * mouth, 0};
  FlatSet set;
  Piece p;
  FlatPiece fp;
  fp.uv = {{0, 0}, m0, tip, m1, {40, 0}, {40, 40}, {0, 40}, {20, 25}};
  for (const Vec2& q : fp.uv) p.mesh.V.push_back({q[0], q[1], 0});
  p.mesh.V[3] = p.mesh.V[1];
  for (int k = 0; k < 7; ++k) p.mesh.F.push_back({k, (k + 1) % 7, 7});
  p.uv.assign(p.mesh.V.size(), Vec2{0, 0});
  p.boundary = labelled_boundary(p.mesh.F, [](int a, int) {
    PieceEdge e;
    e.kind = a == 1 || a == 2 ? EdgeKind::cut : EdgeKind::border;
    e.id = 0;
    e.side = a == 2;
    return e;
  });
  set.pieces.pieces.push_back(p);
  CutLine c;
  c.rule = "dart";
  c.pieces = {0, 0};
  set.pieces.cuts.push_back(c);
  set.flat.push_back(fp);
  return set;
}

TEST(Layout, ANarrowDartGetsAFlapInsideItsSlit) {
  // A dart 10 mm deep, 0.8 mm wide at the mouth: no 1 mm tab fits beside either side.
  const FlatSet set = square_with_dart(10, 0.8);
  ASSERT_EQ(set.pieces.pieces[0].boundary.size(), 1u);
  const Layout L = layout_pieces(set, 1.0, LayoutOptions{});
  ASSERT_EQ(L.glue.size(), 1u);
  const GlueEdge& g = L.glue[0];
  EXPECT_EQ(g.kind, EdgeKind::cut);
  EXPECT_EQ(g.tabs[0] + g.tabs[1], 1);
  // The flap lies in the slit (the triangle mouth–tip–mouth, on the page), and the cutting
  // line stays one simple loop.
  const PlacedPiece& pp = L.pieces[0];
  ASSERT_EQ(pp.tabs.size(), 1u);
  const std::vector<Vec2> slit{pp.uv[1], pp.uv[2], pp.uv[3]};
  auto in_slit = [&](const Vec2& q) {  // in the closed triangle
    for (int k = 0; k < 3; ++k) {
      const Vec2 &a = slit[k], &b = slit[(k + 1) % 3], &o = slit[(k + 2) % 3];
      const double side = (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
      const double ref = (b[0] - a[0]) * (o[1] - a[1]) - (b[1] - a[1]) * (o[0] - a[0]);
      if (side * ref < -1e-9) return false;
    }
    return true;
  };
  for (const Vec2& q : pp.tabs[0].outline) EXPECT_TRUE(in_slit(q)) << q[0] << " " << q[1];
  double flap = std::abs(signed_area(pp.tabs[0].outline)), wedge = std::abs(signed_area(slit));
  EXPECT_NEAR(flap, 0.8 * wedge, 0.05 * wedge);  // 0.8 of the slit's width all along
  ASSERT_EQ(pp.cut_lines.size(), 1u);
  EXPECT_EQ(count_polygon_crossings(pp.cut_lines[0]), 0);
}

TEST(Layout, AShortDartGetsAFlapWhereItOpensEnoughAndNoneWhereItIsTooNarrow) {
  // 1 mm deep and 0.8 mm wide at the mouth: at least least_flap_length_mm long and
  // least_flap_slit_mm wide, a flap. 0.4 mm wide: nothing fits in it (flattening parts such a
  // slit onto two pieces instead, part_narrow_slits).
  const LayoutOptions o;
  ASSERT_LE(o.least_flap_length_mm, 1.0);
  const Layout wide = layout_pieces(square_with_dart(1, 0.8), 1.0, o);
  ASSERT_EQ(wide.glue.size(), 1u);
  EXPECT_EQ(wide.glue[0].tabs[0] + wide.glue[0].tabs[1], 1);
  ASSERT_EQ(wide.pieces[0].tabs.size(), 1u);
  const Layout narrow = layout_pieces(square_with_dart(1, 0.4), 1.0, o);
  ASSERT_EQ(narrow.glue.size(), 1u);
  EXPECT_EQ(narrow.glue[0].tabs[0] + narrow.glue[0].tabs[1], 0);
  EXPECT_TRUE(narrow.pieces[0].tabs.empty());
}

/// A flat piece: the polygon `outline` (counter-clockwise, x y at z = 0, mm) fanned from
/// `centre`, laid flat as it is; the boundary edge from outline[k] is seam 0 (on `side`) where
/// glued[k], else border 1.
std::pair<Piece, FlatPiece> fan_piece(const std::vector<Vec2>& outline, const Vec2& centre,
                                      const std::vector<bool>& glued, int side) {
  Piece p;
  FlatPiece fp;
  fp.uv = outline;
  fp.uv.push_back(centre);
  for (const Vec2& q : fp.uv) p.mesh.V.push_back({q[0], q[1], 0});
  const int n = static_cast<int>(outline.size());
  for (int k = 0; k < n; ++k) p.mesh.F.push_back({k, (k + 1) % n, n});
  p.uv.assign(p.mesh.V.size(), Vec2{0, 0});
  p.region = side;
  p.boundary = labelled_boundary(p.mesh.F, [&](int a, int) {
    PieceEdge e;
    e.kind = glued[a] ? EdgeKind::seam : EdgeKind::border;
    e.id = glued[a] ? 0 : 1;
    e.side = side;
    return e;
  });
  return {p, fp};
}

TEST(Layout, TwoPiecesThatMeetAlongOneMillimetreGetOneSmallTab) {
  // Two 20 mm squares side by side whose only glued edge is 1 mm of their common side (the
  // rest is border): too short for a tab of the usual least length (1.5 mm), it still gets
  // one, 0.4 mm wide, on one side.
  FlatSet set;
  auto [a, fa] = fan_piece({{0, 0}, {20, 0}, {20, 9.5}, {20, 10.5}, {20, 20}, {0, 20}}, {10, 10},
                           {false, false, true, false, false, false}, 0);
  auto [b, fb] = fan_piece({{20, 0}, {40, 0}, {40, 20}, {20, 20}, {20, 10.5}, {20, 9.5}}, {30, 10},
                           {false, false, false, false, true, false}, 1);
  set.pieces.pieces = {a, b};
  set.flat = {fa, fb};
  const Layout L = layout_pieces(set, 1.0, LayoutOptions{});
  ASSERT_EQ(L.glue.size(), 1u);
  const GlueEdge& g = L.glue[0];
  EXPECT_NEAR(g.length_mm[0], 1.0, 1e-9);
  EXPECT_EQ(g.tabs[0] + g.tabs[1], 1);
  const int side = g.tabs[0] ? 0 : 1;
  const PlacedPiece& pp = L.pieces[g.pieces[side]];
  ASSERT_EQ(pp.tabs.size(), 1u);
  const Tab& t = pp.tabs[0];
  ASSERT_EQ(t.base_points, 2);
  EXPECT_NEAR(length(t.outline[1] - t.outline[0]), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(signed_area(t.outline)), 0.5 * (1.0 + 0.2) * 0.4, 1e-9);  // trapezoid
  ASSERT_EQ(pp.cut_lines.size(), 1u);
  EXPECT_EQ(count_polygon_crossings(pp.cut_lines[0]), 0);
}

TEST(Layout, APairsLabelIsPrintedOnBothSidesOrOnNeither) {
  // A 30 × 20 mm square glued along its right side to a strip of the same height, without
  // tabs: a strip 8 mm wide holds the pair's label, one 2 mm wide does not, and then the
  // square's side has no label either (one with no partner to find would name nothing).
  for (const double width : {8.0, 2.0}) {
    FlatSet set;
    auto [a, fa] =
        fan_piece({{0, 0}, {30, 0}, {30, 20}, {0, 20}}, {15, 10}, {false, true, false, false}, 0);
    auto [b, fb] = fan_piece({{30, 0}, {30 + width, 0}, {30 + width, 20}, {30, 20}},
                             {30 + 0.5 * width, 10}, {false, false, false, true}, 1);
    set.pieces.pieces = {a, b};
    set.flat = {fa, fb};
    LayoutOptions o;
    o.tabs = TabMode::none;
    const Layout L = layout_pieces(set, 1.0, o);
    ASSERT_EQ(L.glue.size(), 1u);
    int printed = 0;
    for (const PlacedPiece& p : L.pieces)
      for (const Label& l : p.labels) printed += l.glue == 0;
    EXPECT_EQ(printed, width > 5 ? 2 : 0) << width;
    EXPECT_EQ(L.labels_omitted, 2 - printed) << width;
  }
}

TEST(Layout, TheTabGoesToTheSideWithNoRoomForTheLabelWhichThenLiesOnTheTab) {
  // A 30 × 20 mm square glued along its right side to a strip 2 mm wide: the strip has no room
  // for the pair's label inside, so the tab goes onto the strip and the label with it; both
  // sides carry the label, whichever piece comes first.
  for (const bool strip_first : {false, true}) {
    FlatSet set;
    auto [a, fa] =
        fan_piece({{0, 0}, {30, 0}, {30, 20}, {0, 20}}, {15, 10}, {false, true, false, false}, 0);
    auto [b, fb] =
        fan_piece({{30, 0}, {32, 0}, {32, 20}, {30, 20}}, {31, 10}, {false, false, false, true}, 1);
    set.pieces.pieces = strip_first ? std::vector<Piece>{b, a} : std::vector<Piece>{a, b};
    set.flat = strip_first ? std::vector<FlatPiece>{fb, fa} : std::vector<FlatPiece>{fa, fb};
    const int strip = strip_first ? 0 : 1;
    const Layout L = layout_pieces(set, 1.0, LayoutOptions{});
    ASSERT_EQ(L.glue.size(), 1u);
    const GlueEdge& g = L.glue[0];
    const int strip_side = g.pieces[0] == strip ? 0 : 1;
    EXPECT_GT(g.tabs[strip_side], 0) << strip_first;
    EXPECT_EQ(g.tabs[1 - strip_side], 0) << strip_first;
    int printed = 0;
    for (const PlacedPiece& p : L.pieces)
      for (const Label& l : p.labels) printed += l.glue == 0;
    EXPECT_EQ(printed, 2) << strip_first;
  }
}

TEST(Layout, TabsNoneGivesNoTabsAndTheSameLabels) {
  const PawnKit& k = pawn_kit();
  LayoutOptions o = k.options;
  o.tabs = TabMode::none;
  const Layout none = layout_pieces(k.flat, k.mm_per_unit, o);
  ASSERT_EQ(none.glue.size(), k.layout.glue.size());
  for (std::size_t i = 0; i < none.glue.size(); ++i) {
    EXPECT_EQ(none.glue[i].label, k.layout.glue[i].label);
    EXPECT_EQ(none.glue[i].tabs[0] + none.glue[i].tabs[1], 0);
  }
  for (const PlacedPiece& p : none.pieces) EXPECT_TRUE(p.tabs.empty());
}

TEST(LabelPlacement, LabelsStayInsideTheirPieceAndClearOfEachOtherOrAreLeftOut) {
  // A 40 × 20 mm rectangle: its name, a label on each side, and eight more on its left side,
  // more than 20 mm can hold.
  const std::vector<std::vector<Vec2>> loops{{{0, 0}, {40, 0}, {40, 20}, {0, 20}}};
  std::vector<LabelRequest> req;
  req.push_back({"P7", {}, 4.5, 3, {}});
  const std::vector<std::vector<Vec2>> sides{
      {{0, 0}, {40, 0}}, {{40, 0}, {40, 20}}, {{40, 20}, {0, 20}}, {{0, 20}, {0, 0}}};
  for (int s = 0; s < 4; ++s) req.push_back({"S" + std::to_string(s), sides[s], 3, 3, {}});
  for (int k = 0; k < 8; ++k) req.push_back({"C1" + std::to_string(k), sides[3], 3, 3, {}});
  TextMetrics metrics;
  std::vector<char> placed;
  const std::vector<Label> labels =
      place_labels(loops, req, metrics, LabelPlacementOptions{}, placed);
  ASSERT_EQ(labels.size(), req.size());
  // The name and three sides; the nine labels of the left side cannot all have room.
  for (int s = 0; s < 4; ++s) EXPECT_TRUE(placed[s]) << req[s].text;
  int left = placed[4];
  for (std::size_t k = 5; k < req.size(); ++k) left += placed[k];
  EXPECT_GE(left, 2);
  EXPECT_LT(left, 9);
  std::vector<std::array<Vec2, 4>> boxes;
  for (std::size_t k = 0; k < req.size(); ++k) {
    if (!placed[k]) continue;
    const auto box = label_box(labels[k], metrics, 0);
    for (const Vec2& c : box) {
      EXPECT_GT(c[0], 0) << labels[k].text;
      EXPECT_LT(c[0], 40) << labels[k].text;
      EXPECT_GT(c[1], 0) << labels[k].text;
      EXPECT_LT(c[1], 20) << labels[k].text;
    }
    for (const auto& b : boxes) EXPECT_FALSE(boxes_overlap(box, b)) << labels[k].text;
    boxes.push_back(box);
  }
  // An edge label lies along its edge: the bottom side's is level, the right side's upright.
  EXPECT_NEAR(std::abs(std::sin(labels[1].angle)), 0, 1e-9);
  EXPECT_NEAR(std::abs(std::sin(labels[2].angle)), 1, 1e-9);
  EXPECT_LT(labels[1].at[1], 6);  // near the bottom side
}

TEST(LabelPlacement, ASecondLabelOfTheSamePairOfPiecesTakesOnlyTheRoomTheFirstLeaves) {
  // A 12 × 6 mm rectangle holds one label along its bottom side. The label of a shorter edge
  // there goes first (it has fewer places), unless it is a second label between the same two
  // pieces: then the first keeps the room.
  const std::vector<std::vector<Vec2>> loops{{{0, 0}, {12, 0}, {12, 6}, {0, 6}}};
  for (const bool secondary : {false, true}) {
    std::vector<LabelRequest> req;
    req.push_back({"222", {{0, 0}, {12, 0}}, 3, 3, {}});
    req.push_back({"111", {{0, 0}, {6, 0}}, 3, 3, {}, secondary});
    TextMetrics metrics;
    std::vector<char> placed;
    place_labels(loops, req, metrics, LabelPlacementOptions{}, placed);
    EXPECT_EQ(placed[0] + placed[1], 1) << secondary;
    EXPECT_EQ(placed[0], secondary ? 1 : 0) << secondary;
  }
}

TEST(TextMetrics, PangoSetsTheLabelFontAtItsSize) {
  // DejaVu Sans: capitals 0.729 em high, the figures 0.636 em wide; "88" twice as wide as "8".
  const TextExtent one = measure_text("8", 10), two = measure_text("88", 10);
  EXPECT_NEAR(two.logical_width, 2 * one.logical_width, 1e-9);
  EXPECT_NEAR(one.logical_width, 6.36, 0.05);
  const TextExtent cap = measure_text("H", 3 * kEmPerCap);
  EXPECT_NEAR(cap.height, 3, 0.05);
  EXPECT_NEAR(measure_text("H", 6 * kEmPerCap).height, 2 * cap.height, 1e-6);
}

/// The labels of an SVG page as printed: text, centre, font size (mm), angle (degrees).
struct SvgText {
  std::string text;
  double x, y, font, deg;
};
std::vector<SvgText> svg_texts(const std::string& svg) {
  // Each label is written as <text x="…" y="…" font-size="…" … rotate(a …)">text</text>.
  auto number_after = [&](std::size_t from, const std::string& key) {
    const std::size_t at = svg.find(key, from);
    return at == std::string::npos ? 0.0 : std::stod(svg.substr(at + key.size()));
  };
  std::vector<SvgText> out;
  for (std::size_t at = svg.find("<text "); at != std::string::npos;
       at = svg.find("<text ", at + 1)) {
    const std::size_t open_end = svg.find('>', at), close = svg.find("</text>", at);
    if (open_end == std::string::npos || close == std::string::npos) break;
    out.push_back({svg.substr(open_end + 1, close - open_end - 1), number_after(at, "x=\""),
                   number_after(at, "y=\""), number_after(at, "font-size=\""),
                   number_after(at, "rotate(")});
  }
  return out;
}

TEST(Layout, NoTwoLabelsOnAPawnPageOverlapAndEachLiesInsideItsCuttingLine) {
  // Read back from the SVG pages: each text's box in the label font (Pango's metrics), and the
  // rough box of 0.55 em per character by 0.75 em that a checker of the pages may use.
  const PawnKit& k = pawn_kit();
  TextMetrics metrics;
  int texts = 0;
  for (int page = 0; page < k.layout.pages; ++page) {
    const std::vector<SvgText> t = svg_texts(page_svg(k.layout, page));
    texts += static_cast<int>(t.size());
    std::vector<std::array<Vec2, 4>> exact, rough;
    for (const SvgText& s : t) {
      Label l;
      l.text = s.text;
      l.at = {s.x, s.y};
      l.angle = s.deg * kPi / 180;
      l.size_mm = s.font / kEmPerCap;
      EXPECT_GE(l.size_mm, 3 - 1e-4) << s.text;
      exact.push_back(label_box(l, metrics, 0));
      const double w = 0.55 * s.font * static_cast<double>(s.text.size()), h = 0.75 * s.font;
      const Vec2 u{std::cos(l.angle), std::sin(l.angle)}, v{-u[1], u[0]};
      rough.push_back({l.at - 0.5 * w * u - 0.5 * h * v, l.at + 0.5 * w * u - 0.5 * h * v,
                       l.at + 0.5 * w * u + 0.5 * h * v, l.at - 0.5 * w * u + 0.5 * h * v});
    }
    for (std::size_t a = 0; a < t.size(); ++a)
      for (std::size_t b = 0; b < a; ++b) {
        EXPECT_FALSE(boxes_overlap(exact[a], exact[b])) << t[a].text << " / " << t[b].text;
        EXPECT_FALSE(boxes_overlap(rough[a], rough[b])) << t[a].text << " / " << t[b].text;
      }
  }
  int labels = 0;
  for (std::size_t i = 0; i < k.layout.pieces.size(); ++i) {
    const PlacedPiece& p = k.layout.pieces[i];
    labels += static_cast<int>(p.labels.size());
    // Inside the piece's cutting line: on the piece, or on one of its tabs where a band is
    // narrower than the text.
    for (const Label& l : p.labels) {
      const auto box = label_box(l, metrics, 0);
      for (const Vec2& c : box) {
        int around = 0;
        for (const auto& o : p.cut_lines) around += point_in_polygon(c, o);
        EXPECT_EQ(around % 2, 1) << p.name << " " << l.text;
      }
      for (const auto& o : p.cut_lines)
        for (std::size_t m = 0; m < o.size(); ++m)
          for (int e = 0; e < 4; ++e)
            EXPECT_FALSE(segments_intersect(o[m], o[(m + 1) % o.size()], box[e], box[(e + 1) % 4]))
                << p.name << " " << l.text;
    }
  }
  EXPECT_EQ(texts, labels);
  EXPECT_GT(labels, static_cast<int>(k.layout.pieces.size()));
}

}  // namespace
}  // namespace qc
