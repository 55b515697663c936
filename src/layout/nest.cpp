#include "layout/nest.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <numeric>

#include "cgal/minkowski_sum.h"
#include "cgal/simplify_polygon.h"
#include "core/deadline.h"
#include "core/polygon2d.h"

namespace qc {
namespace {

constexpr double kPi = std::numbers::pi;

/// Sorts the spans and merges those that overlap or touch.
void merge_spans(std::vector<Span>& s) {
  std::sort(s.begin(), s.end(), [](const Span& a, const Span& b) {
    return a.lo < b.lo || (a.lo == b.lo && a.hi < b.hi);
  });
  std::size_t n = 0;
  for (const Span& x : s) {
    if (n > 0 && x.lo <= s[n - 1].hi)
      s[n - 1].hi = std::max(s[n - 1].hi, x.hi);
    else
      s[n++] = x;
  }
  s.resize(n);
}

/// [lo, hi] less the sorted, disjoint spans.
std::vector<Span> complement(const std::vector<Span>& covered, double lo, double hi) {
  std::vector<Span> out;
  double at = lo;
  for (const Span& s : covered) {
    if (s.hi < at) continue;
    if (s.lo > hi) break;
    if (s.lo > at) out.push_back({at, s.lo});
    at = std::max(at, s.hi);
  }
  if (at < hi) out.push_back({at, hi});
  return out;
}

std::vector<Vec2> oriented(std::vector<Vec2> loop, bool ccw) {
  if ((signed_area(loop) > 0) != ccw) std::reverse(loop.begin(), loop.end());
  return loop;
}

/// The region's parts: each outer loop (nested an even number of times) with the loops
/// directly inside it as holes; outer loops counter-clockwise, holes clockwise.
std::vector<PolygonWithHoles> parts_of(const std::vector<std::vector<Vec2>>& loops) {
  const int n = static_cast<int>(loops.size());
  std::vector<int> depth(n, 0), parent(n, -1);
  for (int i = 0; i < n; ++i) {
    if (loops[i].size() < 3) continue;
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j) {
      if (j == i || loops[j].size() < 3 || !point_in_polygon(loops[i][0], loops[j])) continue;
      ++depth[i];
      const double a = std::abs(signed_area(loops[j]));
      if (a < best) best = a, parent[i] = j;
    }
  }
  std::vector<PolygonWithHoles> parts;
  std::map<int, int> part_of;
  for (int i = 0; i < n; ++i)
    if (loops[i].size() >= 3 && depth[i] % 2 == 0) {
      part_of[i] = static_cast<int>(parts.size());
      parts.push_back({oriented(loops[i], true), {}});
    }
  for (int i = 0; i < n; ++i)
    if (loops[i].size() >= 3 && depth[i] % 2 == 1 && part_of.count(parent[i]))
      parts[part_of[parent[i]]].holes.push_back(oriented(loops[i], false));
  return parts;
}

std::vector<Vec2> turned(const std::vector<Vec2>& loop, double angle) {
  std::vector<Vec2> out(loop.size());
  for (std::size_t k = 0; k < loop.size(); ++k) out[k] = rotate(loop[k], angle);
  return out;
}

/// A regular octagon around the origin whose inscribed circle has radius r.
std::vector<Vec2> octagon(double r) {
  const double R = r / std::cos(kPi / 8);
  std::vector<Vec2> out;
  for (int k = 0; k < 8; ++k)
    out.push_back({R * std::cos(kPi / 8 + k * kPi / 4), R * std::sin(kPi / 8 + k * kPi / 4)});
  return out;
}

}  // namespace

std::vector<std::vector<Span>> row_covers(const std::vector<std::vector<Vec2>>& loops, double y0,
                                          double h, int rows) {
  std::vector<std::vector<Span>> out(std::max(rows, 0));
  if (rows <= 0 || h <= 0) return out;
  struct Edge {
    Vec2 a, b;
  };
  std::vector<Edge> edges;
  std::vector<std::vector<int>> in_row(rows);
  std::vector<std::vector<double>> events(rows);
  auto row_of = [&](double y) { return static_cast<int>(std::floor((y - y0) / h)); };
  for (const auto& loop : loops) {
    const int n = static_cast<int>(loop.size());
    if (n < 3) continue;
    for (int k = 0; k < n; ++k) {
      const Vec2 &a = loop[k], &b = loop[(k + 1) % n];
      const int r0 = std::max(0, row_of(std::min(a[1], b[1]))),
                r1 = std::min(rows - 1, row_of(std::max(a[1], b[1])));
      for (int r = r0; r <= r1; ++r) in_row[r].push_back(static_cast<int>(edges.size()));
      edges.push_back({a, b});
      const int rv = row_of(a[1]);
      if (rv >= 0 && rv < rows) events[rv].push_back(a[1]);
    }
  }
  std::vector<double> xs;
  for (int r = 0; r < rows; ++r) {
    const double b0 = y0 + r * h, b1 = b0 + h;
    std::vector<Span>& spans = out[r];
    // Every edge's part in the band.
    for (int e : in_row[r]) {
      const Vec2 &a = edges[e].a, &b = edges[e].b;
      if (a[1] == b[1]) {
        if (a[1] >= b0 && a[1] <= b1) spans.push_back({std::min(a[0], b[0]), std::max(a[0], b[0])});
        continue;
      }
      double t0 = (b0 - a[1]) / (b[1] - a[1]), t1 = (b1 - a[1]) / (b[1] - a[1]);
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::max(t0, 0.0), t1 = std::min(t1, 1.0);
      if (t0 > t1) continue;
      const double x0 = a[0] + t0 * (b[0] - a[0]), x1 = a[0] + t1 * (b[0] - a[0]);
      spans.push_back({std::min(x0, x1), std::max(x0, x1)});
    }
    if (spans.empty()) continue;
    // Cross-sections at the band's edges and at the vertices inside it (even–odd).
    events[r].push_back(b0), events[r].push_back(b1);
    for (double y : events[r]) {
      xs.clear();
      for (int e : in_row[r]) {
        const Vec2 &a = edges[e].a, &b = edges[e].b;
        if ((a[1] <= y) != (b[1] <= y))
          xs.push_back(a[0] + (y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
      }
      std::sort(xs.begin(), xs.end());
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2) spans.push_back({xs[k], xs[k + 1]});
    }
    merge_spans(spans);
  }
  return out;
}

namespace {

/// One turn of a piece, cut into rows.
struct Turn {
  double angle = 0;
  double x0 = 0, y0 = 0, width = 0, height = 0;  ///< box of the turned outline
  bool fits = false;                             ///< on an empty page
  /// Per row j (the band [y0 + j h, y0 + (j + 1) h]): the piece's spans, x from x0.
  std::vector<std::vector<Span>> cover;
  std::vector<int> check_order;  ///< rows, widest span first (they fail soonest)
  std::vector<double> widest;    ///< per row: its widest span
};

/// One piece, prepared for every turn.
struct Prepared {
  double area = 0, hull_area = 0, long_side = 0;
  std::vector<PolygonWithHoles> parts;
  /// The parts simplified within NestOptions::outline_tolerance, for their sums with the gap.
  std::vector<PolygonWithHoles> simplified;
  std::vector<Turn> turns;
  bool fits = false;
};

/// A piece on a page.
struct Placed {
  int shape = -1, turn = 0, row = 0;  ///< its row 0 lies on page row `row`
  double x = 0;                       ///< its box's left side
};

/// One page: per row, the spans covered by placed pieces grown by the gap, and the free ones.
struct Page {
  std::vector<std::vector<Span>> covered, free;
  std::vector<double> widest_free;
  std::vector<Placed> pieces;
  double area = 0;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< the box around its pieces' boxes (empty: none)
};

/// How a piece's spot on a page is chosen among its turns (each at its highest spot).
enum class SpotRule { highest, smallest_box };

/// The nesting of one order, and how good it is.
struct Outcome {
  std::vector<NestPlacement> placements;
  int pages = 0;
  double last_page_height = 0;
  bool better_than(const Outcome& o) const {
    if (pages != o.pages) return pages < o.pages;
    return last_page_height < o.last_page_height - 1e-9;
  }
};

/// The reusable part of nesting: every piece prepared and cut into rows once per turn, its
/// grown cover computed once per turn it is placed in, kept for the orders tried after.
class Nester {
 public:
  Nester(const std::vector<NestShape>& shapes, double width, double height, const NestOptions& o)
      : width_(width),
        height_(height),
        h_(o.row_height > 0 ? o.row_height : 0.5),
        o_(o),
        rows_(static_cast<int>(std::floor(height / h_ + 1e-9))) {
    for (const NestShape& s : shapes) prepared_.push_back(prepare(s));
    sums_.resize(prepared_.size());
    sum_once_ = std::make_unique<std::once_flag[]>(prepared_.size());
  }

  const Prepared& piece(int i) const { return prepared_[i]; }

  /// The pieces placed in this order, each in every `stride`-th of its evenly spaced turns
  /// (and its best-fitting one), its spot chosen by `rule`.
  Outcome nest(const std::vector<int>& order, int stride, SpotRule rule) {
    Outcome out;
    out.placements.assign(prepared_.size(), {});
    std::vector<Page> pages;
    for (int i : order) {
      check_deadline("layout");
      const Prepared& p = prepared_[i];
      if (p.parts.empty()) {  // nothing to place: on the first page, where it takes no room
        if (pages.empty()) pages.push_back(empty_page());
        out.placements[i] = {0, 0, {0, 0}, false};
        continue;
      }
      if (!p.fits) {
        out.placements[i] = alone(i, static_cast<int>(pages.size()));
        pages.push_back(empty_page());
        pages.back().pieces.push_back({i, 0, 0, 0});
        continue;
      }
      for (std::size_t g = 0;; ++g) {
        if (g == pages.size()) pages.push_back(empty_page());
        Page& page = pages[g];
        if (!page.pieces.empty() && page.area + p.area > width_ * height_) continue;
        Placed at;
        // An empty page holds the piece in some turn (it fits), if not in the coarse ones.
        if (!best_spot(page, i, stride, rule, at) &&
            !(page.pieces.empty() && best_spot(page, i, 1, rule, at))) {
          if (page.pieces.empty()) {  // no row offset fits after all: alone, as too large
            out.placements[i] = alone(i, static_cast<int>(g));
            page.pieces.push_back({i, 0, 0, 0});
            break;
          }
          continue;
        }
        add(page, at);
        const Turn& t = p.turns[at.turn];
        out.placements[i] = {
            static_cast<int>(g), t.angle, {at.x - t.x0, at.row * h_ - t.y0}, false};
        break;
      }
    }
    out.pages = static_cast<int>(pages.size());
    if (!pages.empty()) {
      int low = rows_;
      for (const Placed& q : pages.back().pieces) low = std::min(low, q.row);
      out.last_page_height = height_ - low * h_;
    }
    return out;
  }

 private:
  Page empty_page() const {
    Page p;
    p.covered.assign(rows_, {});
    p.free.assign(rows_, {{0, width_}});
    p.widest_free.assign(rows_, width_);
    return p;
  }

  Prepared prepare(const NestShape& s) const {
    Prepared p;
    p.parts = parts_of(s.loops);
    if (p.parts.empty()) return p;
    for (const auto& part : p.parts)
      p.simplified.push_back(cgal::simplify_polygon(part, o_.outline_tolerance));
    std::vector<Vec2> pts;
    for (const auto& part : p.parts) {
      pts.insert(pts.end(), part.outer.begin(), part.outer.end());
      p.area += signed_area(part.outer);
      for (const auto& hole : part.holes) p.area += signed_area(hole);
    }
    p.hull_area = std::abs(signed_area(convex_hull(pts)));
    const std::vector<RotatedBox> boxes = hull_edge_boxes(pts);
    const double base = boxes.empty() ? 0.0 : boxes[0].angle;
    if (!boxes.empty()) p.long_side = std::max(boxes[0].width, boxes[0].height);
    std::vector<double> angles;
    for (int k = 0; k < std::max(1, o_.rotations); ++k)
      angles.push_back(base + 2 * kPi * k / std::max(1, o_.rotations));
    RotatedBox fit;
    if (fitting_box(pts, width_, height_, fit)) angles.push_back(fit.angle);
    for (double a : angles) {
      Turn t;
      t.angle = a;
      std::vector<std::vector<Vec2>> loops;
      for (const auto& part : p.parts) {
        loops.push_back(turned(part.outer, a));
        for (const auto& hole : part.holes) loops.push_back(turned(hole, a));
      }
      double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
      t.x0 = t.y0 = std::numeric_limits<double>::infinity();
      for (const auto& l : loops)
        for (const Vec2& v : l)
          t.x0 = std::min(t.x0, v[0]), t.y0 = std::min(t.y0, v[1]), x1 = std::max(x1, v[0]),
          y1 = std::max(y1, v[1]);
      t.width = x1 - t.x0, t.height = y1 - t.y0;
      t.fits = t.width <= width_ && t.height <= height_;
      p.fits = p.fits || t.fits;
      if (t.fits) {
        const int rows = std::max(1, static_cast<int>(std::ceil(t.height / h_ - 1e-9)));
        t.cover = row_covers(loops, t.y0, h_, rows);
        for (auto& row : t.cover)
          for (Span& sp : row) sp.lo -= t.x0, sp.hi -= t.x0;
        t.widest.assign(rows, 0);
        for (int j = 0; j < rows; ++j)
          for (const Span& sp : t.cover[j]) t.widest[j] = std::max(t.widest[j], sp.hi - sp.lo);
        t.check_order.resize(rows);
        std::iota(t.check_order.begin(), t.check_order.end(), 0);
        std::stable_sort(t.check_order.begin(), t.check_order.end(),
                         [&](int a2, int b2) { return t.widest[a2] > t.widest[b2]; });
      }
      p.turns.push_back(std::move(t));
    }
    return p;
  }

  NestPlacement alone(int i, int page) const {
    const Turn& t = prepared_[i].turns[0];
    return {page, t.angle, {-t.x0, height_ - t.height - t.y0}, true};
  }

  /// Lists leftmost_x works in, kept from one call to the next.
  struct SpanScratch {
    std::vector<Span> allowed, next;
  };

  /// Narrows s.allowed (the box's x so far, sorted and disjoint) to the x where `piece` (a span
  /// of it, x from its box) lies inside one of the row's `free` spans: the free spans wide
  /// enough, each shifted to the box x it allows — [f.lo − piece.lo, f.hi − piece.hi], sorted
  /// and disjoint as the free spans are — intersected with s.allowed in one merge.
  static void allow_fits(const Span& piece, const std::vector<Span>& free, SpanScratch& s) {
    const double width = piece.hi - piece.lo;
    const std::vector<Span>& a = s.allowed;
    s.next.clear();
    std::size_t i = 0, k = 0;
    while (i < a.size() && k < free.size()) {
      const Span& f = free[k];
      if (!(f.hi - f.lo >= width)) {
        ++k;
        continue;
      }
      const double flo = f.lo - piece.lo, fhi = f.hi - piece.hi;
      const double lo = std::max(a[i].lo, flo), hi = std::min(a[i].hi, fhi);
      if (lo <= hi) s.next.push_back({lo, hi});
      if (a[i].hi < fhi)
        ++i;
      else
        ++k;
    }
    std::swap(s.allowed, s.next);
  }

  /// The x of the piece's box at page row `row` where every span of it lands in free space:
  /// the leftmost, or −1 if none.
  double leftmost_x(const Page& page, const Turn& t, int row, SpanScratch& s) const {
    s.allowed.assign(1, {0, width_ - t.width});
    for (int j : t.check_order) {
      const int r = row + j;
      if (t.widest[j] > page.widest_free[r]) return -1;
      for (const Span& piece : t.cover[j]) {
        allow_fits(piece, page.free[r], s);
        if (s.allowed.empty()) return -1;
      }
    }
    return s.allowed.front().lo;
  }

  /// The area of the page's box around its pieces with piece i placed at `at`.
  double box_area_with(const Page& page, const Placed& at) const {
    const Turn& t = prepared_[at.shape].turns[at.turn];
    const double x0 = at.x, y0 = at.row * h_, x1 = x0 + t.width, y1 = y0 + t.height;
    if (page.pieces.empty()) return (x1 - x0) * (y1 - y0);
    return (std::max(page.x1, x1) - std::min(page.x0, x0)) *
           (std::max(page.y1, y1) - std::min(page.y0, y0));
  }

  /// Shape i's spot on the page over its turns, each turn at its highest (then leftmost) spot:
  /// by `rule`, the highest of them (then the leftmost), or the one that leaves the box around
  /// the page's pieces smallest (then the highest, the leftmost). False if none.
  bool best_spot(const Page& page, int i, int stride, SpotRule rule, Placed& best) const {
    const Prepared& p = prepared_[i];
    bool found = false;
    double best_box = 0;
    SpanScratch scratch;
    for (int ti = 0; ti < static_cast<int>(p.turns.size()); ++ti) {
      const Turn& t = p.turns[ti];
      if (!t.fits || (ti < o_.rotations && ti % stride != 0)) continue;
      const int top = static_cast<int>(std::floor((height_ - t.height) / h_ + 1e-9));
      // Under the highest rule no lower row can win; under the box rule any row can.
      for (int row = top; row >= 0 && (!found || rule == SpotRule::smallest_box || row >= best.row);
           --row) {
        const double x = leftmost_x(page, t, row, scratch);
        if (x < 0) continue;
        const Placed at{i, ti, row, x};
        const double box = rule == SpotRule::smallest_box ? box_area_with(page, at) : 0.0;
        const bool higher = !found || row > best.row || (row == best.row && x < best.x - 1e-9);
        const bool better =
            rule == SpotRule::highest
                ? higher
                : !found || box < best_box * (1 - 1e-9) || (box <= best_box * (1 + 1e-9) && higher);
        if (better) best = at, best_box = box, found = true;
        break;
      }
    }
    return found;
  }

  /// The piece grown by the gap, unturned: the loops of the Minkowski sums of its simplified
  /// parts with an octagon around the circle of radius gap + outline_tolerance. Made once per
  /// piece, by the first order that places it (the others wait for it); every turn of the piece
  /// turns these loops (the octagon turns with the piece and still holds the circle), so one
  /// sum serves every turn.
  const std::vector<std::vector<Vec2>>& grown_loops(int i) {
    std::call_once(sum_once_[i], [&] {
      // The simplified outline lies within the tolerance of the true one, so grown by as much
      // more it still covers the true one grown by the gap (octagon(a) ⊕ disk(b) ⊆ octagon(a + b)).
      const std::vector<Vec2> disk = octagon(o_.gap + o_.outline_tolerance);
      std::vector<std::vector<Vec2>> loops;
      for (const auto& part : prepared_[i].simplified) {
        const PolygonWithHoles sum = cgal::minkowski_sum(part, disk);
        loops.push_back(sum.outer);
        for (const auto& hole : sum.holes) loops.push_back(hole);
      }
      sums_[i] = std::move(loops);  // only once whole: a call that throws is made again
    });
    return sums_[i];
  }

  /// The piece's turn grown by the gap (grown_loops turned), cut into rows from `below` rows
  /// under the piece's row 0.
  const std::vector<std::vector<Span>>& grown(int i, int ti, int& below) {
    below = static_cast<int>(std::ceil((o_.gap + o_.outline_tolerance) / h_)) + 1;
    const auto key = std::make_pair(i, ti);
    // Orders are nested at the same time: one cover per piece and turn for all of them. Two
    // orders placing the same piece and turn at once make the same cover, and the first one
    // stored is kept. The map's nodes stay put.
    {
      const std::lock_guard<std::mutex> lock(grown_mutex_);
      if (auto it = grown_.find(key); it != grown_.end()) return it->second;
    }
    const Turn& t = prepared_[i].turns[ti];
    std::vector<std::vector<Vec2>> loops;
    for (const auto& loop : grown_loops(i)) loops.push_back(turned(loop, t.angle));
    const int rows = static_cast<int>(t.cover.size()) + 2 * below;
    std::vector<std::vector<Span>> cover = row_covers(loops, t.y0 - below * h_, h_, rows);
    for (auto& row : cover)
      for (Span& sp : row) sp.lo -= t.x0, sp.hi -= t.x0;
    const std::lock_guard<std::mutex> lock(grown_mutex_);
    return grown_.emplace(key, std::move(cover)).first->second;
  }

  void add(Page& page, const Placed& at) {
    int below = 0;
    const std::vector<std::vector<Span>>& g = grown(at.shape, at.turn, below);
    for (int j = 0; j < static_cast<int>(g.size()); ++j) {
      const int r = at.row - below + j;
      if (r < 0 || r >= rows_ || g[j].empty()) continue;
      for (const Span& s : g[j]) page.covered[r].push_back({s.lo + at.x, s.hi + at.x});
      merge_spans(page.covered[r]);
      page.free[r] = complement(page.covered[r], 0, width_);
      page.widest_free[r] = 0;
      for (const Span& f : page.free[r])
        page.widest_free[r] = std::max(page.widest_free[r], f.hi - f.lo);
    }
    const Turn& t = prepared_[at.shape].turns[at.turn];
    const double x0 = at.x, y0 = at.row * h_, x1 = x0 + t.width, y1 = y0 + t.height;
    if (page.pieces.empty()) {
      page.x0 = x0, page.y0 = y0, page.x1 = x1, page.y1 = y1;
    } else {
      page.x0 = std::min(page.x0, x0), page.y0 = std::min(page.y0, y0);
      page.x1 = std::max(page.x1, x1), page.y1 = std::max(page.y1, y1);
    }
    page.pieces.push_back(at);
    page.area += prepared_[at.shape].area;
  }

  double width_, height_, h_;
  NestOptions o_;
  int rows_;
  std::vector<Prepared> prepared_;
  std::map<std::pair<int, int>, std::vector<std::vector<Span>>> grown_;
  std::mutex grown_mutex_;
  std::vector<std::vector<std::vector<Vec2>>> sums_;  ///< grown_loops, per piece
  std::unique_ptr<std::once_flag[]> sum_once_;
};

/// The orders to try first: by area, by longest side, by hull area (each largest first, ties
/// by index), as many as asked.
std::vector<std::vector<int>> first_orders(const Nester& n, int count, int pieces) {
  std::vector<std::vector<int>> orders;
  auto by = [&](auto key) {
    std::vector<int> order(pieces);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) > key(b); });
    if (std::find(orders.begin(), orders.end(), order) == orders.end())
      orders.push_back(std::move(order));
  };
  by([&](int i) { return n.piece(i).area; });
  if (count > 1) by([&](int i) { return n.piece(i).long_side; });
  if (count > 2) by([&](int i) { return n.piece(i).hull_area; });
  return orders;
}

}  // namespace

NestResult nest_shapes(const std::vector<NestShape>& shapes, double width, double height,
                       const NestOptions& o) {
  NestResult result;
  const int n = static_cast<int>(shapes.size());
  if (n == 0) return result;
  Nester nester(shapes, width, height, o);
  // Each order with the coarse turns and with all of them (neither is always better), then
  // the best one with its last page's pieces first, which often fills the pages before it.
  const int turns = std::max(1, o.rotations);
  std::vector<int> strides{1};
  if (o.coarse_rotations > 0 && o.coarse_rotations < turns && turns % o.coarse_rotations == 0)
    strides.insert(strides.begin(), turns / o.coarse_rotations);
  Outcome best;
  std::vector<int> best_order;
  int best_stride = 1;
  SpotRule best_rule = SpotRule::highest;
  // A batch of nestings run at the same time (each reads the pieces and shares only the
  // grown covers), then judged in the batch's order: the same kit as one after the other.
  struct Try {
    std::vector<int> order;
    int stride;
    SpotRule rule;
  };
  auto attempt = [&](const std::vector<Try>& batch) {
    std::vector<Outcome> outs(batch.size());
    tbb::parallel_for(std::size_t(0), batch.size(), [&](std::size_t k) {
      outs[k] = nester.nest(batch[k].order, batch[k].stride, batch[k].rule);
    });
    for (std::size_t k = 0; k < batch.size(); ++k) {
      ++result.orders_tried;
      if (result.orders_tried == 1 || outs[k].better_than(best))
        best = std::move(outs[k]), best_order = batch[k].order, best_stride = batch[k].stride,
        best_rule = batch[k].rule;
    }
  };
  const std::vector<std::vector<int>> orders = first_orders(nester, std::max(1, o.orders - 1), n);
  std::vector<Try> first;
  for (int stride : strides)
    for (const auto& order : orders) first.push_back({order, stride, SpotRule::highest});
  attempt(first);
  // The same orders with the coarse turns, choosing the spot that keeps each page's pieces in
  // the smallest box, while the pieces' area leaves a page to save: the highest spot lays a
  // piece longer than the page is wide across the page's diagonal, where it blocks the most.
  double area = 0;
  for (int i = 0; i < n; ++i) area += nester.piece(i).area;
  const int least_pages = std::max(1, static_cast<int>(std::ceil(area / (width * height) - 1e-9)));
  if (o.box_passes && best.pages > least_pages) {
    std::vector<Try> boxes;
    for (const auto& order : orders)
      boxes.push_back({order, strides.front(), SpotRule::smallest_box});
    attempt(boxes);
  }
  if (best.pages > 1 && o.orders > 1) {
    std::vector<int> next;
    for (int i : best_order)
      if (best.placements[i].page == best.pages - 1) next.push_back(i);
    for (int i : best_order)
      if (best.placements[i].page != best.pages - 1) next.push_back(i);
    if (next != best_order) attempt({{next, best_stride, best_rule}});
  }
  result.placements = std::move(best.placements);
  result.pages = best.pages;
  result.last_page_height = best.last_page_height;
  for (int i = 0; i < n; ++i)
    if (result.placements[i].alone)
      result.notes.push_back("piece " + std::to_string(i) +
                             " is larger than the printable area; it is alone on its page");
  return result;
}

}  // namespace qc
