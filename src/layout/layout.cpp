#include "layout/layout.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>
#include <set>

#include "core/deadline.h"
#include "core/polygon2d.h"
#include "layout/label_placement.h"
#include "layout/nest.h"
#include "layout/text_metrics.h"
#include "unfold/measure.h"

namespace qc {
namespace {

constexpr double kPi = std::numbers::pi;

Vec2 unit(const Vec2& a) {
  const double l = length(a);
  return l > 0 ? Vec2{a[0] / l, a[1] / l} : Vec2{1, 0};
}
/// Outward normal of an edge running along d: the piece lies on the left of its boundary.
Vec2 outward(const Vec2& d) {
  const Vec2 u = unit(d);
  return {u[1], -u[0]};
}

/// A run of one glue line (seam or cut, one side) along one boundary loop of one piece.
struct Segment {
  int piece = -1, loop = -1, start = 0, count = 0;
  EdgeKind kind = EdgeKind::seam;
  int id = -1, side = 0;
  bool closed = false;  ///< the whole loop, no end points
};

using GlueKey = std::pair<int, int>;  // (kind, id)

bool same_run(const PieceEdge& a, const PieceEdge& b) {
  return a.kind == b.kind && a.id == b.id && a.side == b.side;
}

/// Maximal runs of equal (kind, id, side) along every loop of every piece; borders left out.
std::vector<Segment> glue_runs(const PieceSet& ps) {
  std::vector<Segment> runs;
  for (int i = 0; i < static_cast<int>(ps.pieces.size()); ++i) {
    const auto& loops = ps.pieces[i].boundary;
    for (int l = 0; l < static_cast<int>(loops.size()); ++l) {
      const auto& loop = loops[l];
      const int n = static_cast<int>(loop.size());
      if (n == 0) continue;
      int s0 = -1;
      for (int k = 0; k < n && s0 < 0; ++k)
        if (!same_run(loop[(k + n - 1) % n], loop[k])) s0 = k;
      if (s0 < 0) {
        if (loop[0].kind != EdgeKind::border)
          runs.push_back({i, l, 0, n, loop[0].kind, loop[0].id, loop[0].side, true});
        continue;
      }
      for (int k = 0; k < n;) {
        const PieceEdge& e = loop[(s0 + k) % n];
        int c = 1;
        while (k + c < n && same_run(loop[(s0 + k + c) % n], e)) ++c;
        if (e.kind != EdgeKind::border)
          runs.push_back({i, l, (s0 + k) % n, c, e.kind, e.id, e.side, false});
        k += c;
      }
    }
  }
  return runs;
}

const PieceEdge& edge_at(const PieceSet& ps, const Segment& s, int k) {
  const auto& loop = ps.pieces[s.piece].boundary[s.loop];
  return loop[(s.start + k) % loop.size()];
}
const Vec3& point3(const PieceSet& ps, int piece, int v) { return ps.pieces[piece].mesh.V[v]; }

/// The parts of a segment cut after every edge k with cut_after[k] set (#count flags). A closed
/// segment is first turned to start after its first cut, so none of its parts straddles the
/// loop's start; without any cut it stays whole.
std::vector<Segment> split_segment(const PieceSet& ps, Segment s, std::vector<char> cut_after) {
  const int n = static_cast<int>(ps.pieces[s.piece].boundary[s.loop].size());
  if (s.closed) {
    const auto first = std::find(cut_after.begin(), cut_after.end(), 1);
    if (first == cut_after.end()) return {s};
    const int shift = static_cast<int>(first - cut_after.begin()) + 1;
    std::rotate(cut_after.begin(), cut_after.begin() + shift % s.count, cut_after.end());
    s.start = (s.start + shift) % n;
    s.closed = false;
  }
  std::vector<Segment> parts;
  int begin = 0;
  for (int k = 0; k < s.count; ++k) {
    if (k + 1 < s.count && !cut_after[k]) continue;
    Segment part = s;
    part.start = (s.start + begin) % n;
    part.count = k - begin + 1;
    parts.push_back(part);
    begin = k + 1;
  }
  return parts;
}

/// Splits runs where another run of the same glue line starts or ends (in 3D), so that every
/// part has exactly one partner across the glue line.
std::vector<Segment> split_at_breakpoints(const PieceSet& ps, const std::vector<Segment>& runs) {
  std::map<GlueKey, std::vector<Vec3>> breaks;
  for (const Segment& s : runs) {
    if (s.closed) continue;
    auto& b = breaks[{static_cast<int>(s.kind), s.id}];
    b.push_back(point3(ps, s.piece, edge_at(ps, s, 0).from));
    b.push_back(point3(ps, s.piece, edge_at(ps, s, s.count - 1).to));
  }
  for (auto& [k, b] : breaks) {
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
  }
  std::vector<Segment> out;
  for (const Segment& s : runs) {
    const auto it = breaks.find({static_cast<int>(s.kind), s.id});
    auto is_break = [&](const Vec3& p) {
      return it != breaks.end() && std::binary_search(it->second.begin(), it->second.end(), p);
    };
    std::vector<char> cut_after(s.count, 0);
    for (int k = 0; k < s.count; ++k)
      cut_after[k] = is_break(point3(ps, s.piece, edge_at(ps, s, k).to));
    for (const Segment& part : split_segment(ps, s, std::move(cut_after))) out.push_back(part);
  }
  return out;
}

/// The segment's points in order (count + 1 of them; the last equals the first when closed).
std::vector<int> segment_vertices(const PieceSet& ps, const Segment& s) {
  std::vector<int> v;
  for (int k = 0; k < s.count; ++k) v.push_back(edge_at(ps, s, k).from);
  v.push_back(edge_at(ps, s, s.count - 1).to);
  return v;
}

/// Everything about one piece before it is placed, in its own flat frame (mm).
struct Draft {
  std::vector<Vec2> uv;                  // #V
  std::vector<std::vector<Vec2>> loops;  // outline per boundary loop
  std::vector<Tab> tabs;
  std::vector<std::pair<int, int>>
      tab_span;  // per tab: (loop, first edge index); base runs from there
  std::vector<std::array<int, 2>> tab_owner;                // per tab: (glue pair, side)
  std::map<int, std::vector<std::array<int, 2>>> tab_also;  // a tab along several pairs: the others
  std::vector<Label> labels;
  /// Per glued edge part on this piece: its glue pair, its side, its polyline (for the label).
  struct EdgeToLabel {
    int glue = -1, side = 0;
    std::vector<Vec2> poly;
    std::vector<int> vertices;  // the piece's vertices along it
  };
  std::vector<EdgeToLabel> edges_to_label;
};

/// The tab's edges that are not its base, with the two end edges shortened at the base so
/// that touching the piece (or a neighbouring tab) where they start does not count.
std::vector<std::array<Vec2, 2>> free_edges(const Tab& t) {
  std::vector<std::array<Vec2, 2>> e;
  const auto& o = t.outline;
  const int n = static_cast<int>(o.size()), b = t.base_points;
  auto shorten = [](const Vec2& from, const Vec2& to) { return from + 0.02 * (to - from); };
  e.push_back({shorten(o[b - 1], o[b]), o[b]});
  for (int k = b; k + 1 < n; ++k) e.push_back({o[k], o[k + 1]});
  e.push_back({o[n - 1], shorten(o[0], o[n - 1])});
  return e;
}

bool tab_fits(const Tab& t, const Draft& d) {
  if (count_polygon_crossings(t.outline) > 0) return false;
  // Halfway between each outer point and the base: outside the piece. (This catches a tab on
  // one side of a cut whose two sides lie on each other in the plane, which no edge crossing
  // shows.)
  for (std::size_t k = t.base_points; k < t.outline.size(); ++k) {
    Vec2 nearest = t.outline[0];
    for (int b = 0; b < t.base_points; ++b)
      if (length(t.outline[b] - t.outline[k]) < length(nearest - t.outline[k]))
        nearest = t.outline[b];
    if (inside_loops(0.5 * (t.outline[k] + nearest), d.loops)) return false;
  }
  const std::vector<std::array<Vec2, 2>> mine = free_edges(t);
  double x0 = t.outline[0][0], x1 = x0, y0 = t.outline[0][1], y1 = y0;
  for (const Vec2& p : t.outline)
    x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]),
    y1 = std::max(y1, p[1]);
  auto near_box = [&](const Vec2& a, const Vec2& b) {
    return !(std::max(a[0], b[0]) < x0 || std::min(a[0], b[0]) > x1 || std::max(a[1], b[1]) < y0 ||
             std::min(a[1], b[1]) > y1);
  };
  for (const auto& loop : d.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 &a = loop[i], &b = loop[(i + 1) % loop.size()];
      if (!near_box(a, b)) continue;
      for (const auto& e : mine)
        if (segments_intersect(a, b, e[0], e[1])) return false;
    }
  for (const Tab& other : d.tabs) {
    const std::vector<std::array<Vec2, 2>> theirs = free_edges(other);
    for (const auto& f : theirs) {
      if (!near_box(f[0], f[1])) continue;
      for (const auto& e : mine)
        if (segments_intersect(f[0], f[1], e[0], e[1])) return false;
    }
    if (point_in_polygon(t.outline[t.base_points], other.outline) ||
        point_in_polygon(other.outline[other.base_points], t.outline))
      return false;
  }
  return true;
}

/// A tab along base points q (in loop order, piece on their left), w[i] wide at base point i
/// (along the mitred normal, so the strip keeps its width across a bend), with 45° ends (cut
/// back by the end's width, at most 0.4 of the base's length).
Tab make_tab(const std::vector<Vec2>& q, const std::vector<double>& w) {
  Tab t;
  t.outline = q;
  t.base_points = static_cast<int>(q.size());
  const double L = polyline_length(q);
  const double e0 = std::min(w.front(), 0.4 * L), e1 = std::min(w.back(), 0.4 * L);
  std::vector<double> s(q.size(), 0.0);
  for (std::size_t i = 1; i < q.size(); ++i) s[i] = s[i - 1] + length(q[i] - q[i - 1]);
  auto normal_at_vertex = [&](std::size_t i) {
    const Vec2 a = i > 0 ? outward(q[i] - q[i - 1]) : outward(q[1] - q[0]);
    const Vec2 b = i + 1 < q.size() ? outward(q[i + 1] - q[i]) : a;
    const Vec2 m = unit(a + b);
    // Keep the strip's width across a bend (miter), bounded.
    const double c = std::max(0.5, m[0] * a[0] + m[1] * a[1]);
    return (1.0 / c) * m;
  };
  std::vector<Vec2> outer;
  {
    auto [p, dir] = point_at_length(q, e0);
    outer.push_back(p + e0 * outward(dir));
  }
  for (std::size_t i = 1; i + 1 < q.size(); ++i)
    if (s[i] > e0 && s[i] < L - e1) outer.push_back(q[i] + w[i] * normal_at_vertex(i));
  {
    auto [p, dir] = point_at_length(q, L - e1);
    outer.push_back(p + e1 * outward(dir));
  }
  for (auto it = outer.rbegin(); it != outer.rend(); ++it) t.outline.push_back(*it);
  return t;
}

/// A tab of one width w along base points q.
Tab make_tab(const std::vector<Vec2>& q, double w) {
  return make_tab(q, std::vector<double>(q.size(), w));
}

/// How far the ray from p along unit direction u runs before it meets an edge of the piece or
/// of its tabs (infinity if it meets none); hits closer than 1e-6 (where it starts) are skipped.
double ray_room(const Vec2& p, const Vec2& u, const Draft& d) {
  double best = std::numeric_limits<double>::infinity();
  auto hit = [&](const Vec2& a, const Vec2& b) {
    const Vec2 e = b - a;
    const double den = u[0] * e[1] - u[1] * e[0];
    if (std::abs(den) < 1e-15) return;
    const Vec2 w = a - p;
    const double t = (w[0] * e[1] - w[1] * e[0]) / den;  // along the ray
    const double s = (w[0] * u[1] - w[1] * u[0]) / den;  // along the edge
    if (t > 1e-6 && s >= 0 && s <= 1) best = std::min(best, t);
  };
  for (const auto& loop : d.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) hit(loop[i], loop[(i + 1) % loop.size()]);
  for (const Tab& t : d.tabs)
    for (std::size_t i = 0; i < t.outline.size(); ++i)
      hit(t.outline[i], t.outline[(i + 1) % t.outline.size()]);
  return best;
}

/// A tab along base points q that narrows where the room outside the edge does (a gore's
/// slit, whose two sides close in towards its tip): at each base point its width is at most
/// 0.45 of the room along the outward normal (so the other side keeps clear), at most w; it
/// runs only along the stretch where that is 1 mm or more (make_tab). Empty if no stretch of
/// 1.5 mm has the room.
Tab make_narrowing_tab(const std::vector<Vec2>& q, double w, const Draft& d) {
  const std::size_t n = q.size();
  std::vector<double> width(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = i > 0 ? outward(q[i] - q[i - 1]) : outward(q[1] - q[0]);
    const Vec2 b = i + 1 < n ? outward(q[i + 1] - q[i]) : a;
    width[i] = std::min(w, 0.45 * ray_room(q[i], unit(a + b), d));
  }
  std::size_t first = 0, last = n - 1;
  while (first < n && width[first] < 1.0) ++first;
  while (last > first && width[last] < 1.0) --last;
  if (first >= last) return {};
  const std::vector<Vec2> base(q.begin() + static_cast<long>(first),
                               q.begin() + static_cast<long>(last) + 1);
  const std::vector<double> wb(width.begin() + static_cast<long>(first),
                               width.begin() + static_cast<long>(last) + 1);
  if (polyline_length(base) < 1.5) return {};
  return make_tab(base, wb);
}

/// Tabs along one segment's polyline, notched at sharp bends and every max_run; each tries
/// the full width, then half; returns the length covered.
double add_tabs(Draft& d, const std::vector<Vec2>& poly, int loop, int first_edge,
                const LayoutOptions& o, int& placed, std::array<int, 2> owner) {
  check_deadline("layout");
  const double cos_notch = std::cos(o.notch_angle_deg * kPi / 180);
  double covered = 0;
  std::size_t i0 = 0;
  double run = 0;
  for (std::size_t i = 1; i < poly.size(); ++i) {
    run += length(poly[i] - poly[i - 1]);
    bool cut_here = i + 1 == poly.size() || run >= o.max_tab_run_mm;
    if (!cut_here) {
      const Vec2 a = unit(poly[i] - poly[i - 1]), b = unit(poly[i + 1] - poly[i]);
      cut_here = a[0] * b[0] + a[1] * b[1] < cos_notch;
    }
    if (!cut_here) continue;
    // Full width, narrower, then the run in two halves, each narrower again.
    const auto try_run = [&](std::size_t a, std::size_t b) {
      const std::vector<Vec2> q(poly.begin() + static_cast<long>(a),
                                poly.begin() + static_cast<long>(b) + 1);
      const double L = polyline_length(q);
      if (L < 1.5) return false;
      const double w0 = std::min(o.tab_width_mm, 0.4 * L);
      auto keep = [&](Tab t, std::size_t from, double length) {
        d.tabs.push_back(std::move(t));
        d.tab_span.push_back({loop, first_edge + static_cast<int>(from)});
        d.tab_owner.push_back(owner);
        covered += length;
        ++placed;
        return true;
      };
      for (const double w : {w0, 0.5 * w0, 0.25 * w0}) {
        if (w < 1.0 && w != w0) break;
        Tab t = make_tab(q, w);
        if (tab_fits(t, d)) return keep(std::move(t), a, L);
      }
      // Where the room outside the edge closes in (a slit): a tab as wide as the room allows.
      Tab t = make_narrowing_tab(q, w0, d);
      if (t.base_points >= 2 && tab_fits(t, d)) {
        std::size_t from = 0;
        while (from < q.size() && q[from] != t.outline[0]) ++from;
        const double got = polyline_length(
            std::vector<Vec2>(t.outline.begin(), t.outline.begin() + t.base_points));
        return keep(std::move(t), a + from, got);
      }
      return false;
    };
    if (!try_run(i0, i) && i - i0 >= 2) {
      const std::size_t mid = (i0 + i) / 2;
      try_run(i0, mid);
      try_run(mid, i);
    }
    i0 = i;
    run = 0;
  }
  return covered;
}

/// A closed outline that touches itself (two of its vertices at the same place, as along a cut
/// whose sides lie on each other) split there into simple loops; loops without area (the cut's
/// way there and back) are dropped.
std::vector<std::vector<Vec2>> split_where_touching(std::vector<Vec2> line) {
  const double tol = 1e-6;
  auto key = [](const Vec2& p) {
    return std::make_pair(std::llround(p[0] * 1e4), std::llround(p[1] * 1e4));
  };
  std::vector<std::vector<Vec2>> out, todo{std::move(line)};
  while (!todo.empty()) {
    std::vector<Vec2> poly = std::move(todo.back());
    todo.pop_back();
    std::map<std::pair<long long, long long>, std::vector<int>> seen;
    int first = -1, second = -1;
    for (int i = 0; i < static_cast<int>(poly.size()) && first < 0; ++i) {
      const auto [kx, ky] = key(poly[i]);
      for (long long dx = -1; dx <= 1 && first < 0; ++dx)
        for (long long dy = -1; dy <= 1 && first < 0; ++dy) {
          const auto it = seen.find({kx + dx, ky + dy});
          if (it == seen.end()) continue;
          for (int j : it->second)
            if (length(poly[j] - poly[i]) <= tol) {
              first = j, second = i;
              break;
            }
        }
      seen[{kx, ky}].push_back(i);
    }
    if (first < 0) {
      if (poly.size() >= 3 && std::abs(signed_area(poly)) > 1e-6) out.push_back(std::move(poly));
      continue;
    }
    todo.emplace_back(poly.begin() + first, poly.begin() + second);
    std::vector<Vec2> rest(poly.begin() + second, poly.end());
    rest.insert(rest.end(), poly.begin(), poly.begin() + first);
    todo.push_back(std::move(rest));
  }
  // Largest first, so the outer loop leads.
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return std::abs(signed_area(a)) > std::abs(signed_area(b));
  });
  return out;
}

double normalised_angle(double a) {
  while (a > kPi / 2) a -= kPi;
  while (a <= -kPi / 2) a += kPi;
  return a;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::optional<Paper> parse_paper(const std::string& name) {
  const std::string n = lower(name);
  if (n == "a4") return Paper{210, 297, 10};
  if (n == "a3") return Paper{297, 420, 10};
  if (n == "letter") return Paper{215.9, 279.4, 10};
  if (n == "legal") return Paper{215.9, 355.6, 10};
  const std::size_t x = n.find('x');
  if (x == std::string::npos) return std::nullopt;
  try {
    std::size_t used = 0;
    const double w = std::stod(n.substr(0, x), &used);
    if (used != x) return std::nullopt;
    const std::string rest = n.substr(x + 1);
    const double h = std::stod(rest, &used);
    if (used != rest.size() || !(w >= 20 && h >= 20 && w <= 10000 && h <= 10000))
      return std::nullopt;
    return Paper{w, h, 10};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<TabMode> parse_tab_mode(const std::string& name) {
  if (name == "none") return TabMode::none;
  if (name == "one") return TabMode::one;
  if (name == "both") return TabMode::both;
  return std::nullopt;
}

std::vector<OversizedPiece> pieces_outside_printable_area(const Layout& layout,
                                                          double tolerance_mm) {
  std::vector<OversizedPiece> out;
  const double m = layout.paper.margin_mm - tolerance_mm;
  const double W = layout.paper.width_mm, H = layout.paper.height_mm;
  for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const auto& line : layout.pieces[i].cut_lines)
      for (const Vec2& p : line)
        x0 = std::min(x0, p[0]), y0 = std::min(y0, p[1]), x1 = std::max(x1, p[0]),
        y1 = std::max(y1, p[1]);
    if (!(x0 <= x1)) continue;
    if (x0 < m || y0 < m || x1 > W - m || y1 > H - m)
      out.push_back({static_cast<int>(i), x1 - x0, y1 - y0});
  }
  return out;
}

std::array<double, 2> printable_area(const LayoutOptions& o) {
  double w = o.paper.width_mm, h = o.paper.height_mm;
  if (o.landscape) std::swap(w, h);
  return {w - 2 * o.paper.margin_mm, h - 2 * o.paper.margin_mm};
}

namespace {

/// Each piece on paper at true size (mm), with its boundary loops.
std::vector<Draft> make_drafts(const FlatSet& flat, double mm) {
  const PieceSet& ps = flat.pieces;
  std::vector<Draft> drafts(ps.pieces.size());
  for (std::size_t i = 0; i < drafts.size(); ++i) {
    Draft& d = drafts[i];
    for (const Vec2& p : flat.flat[i].uv) d.uv.push_back(mm * p);
    for (const auto& loop : ps.pieces[i].boundary) {
      std::vector<Vec2> l;
      for (const PieceEdge& e : loop) l.push_back(d.uv[e.from]);
      d.loops.push_back(std::move(l));
    }
  }
  return drafts;
}

/// Two segments that glue (side 0 and side 1); -1 for a side without partner.
struct GluePair {
  int seg[2] = {-1, -1};
};

/// Pairs of segments whose glue line and 3D end points agree exactly, in a stable order (by
/// glue line, then by first appearance); the rest, per glue line and side, in `leftover`.
/// The point halfway along a segment in 3D.
Vec3 middle_point(const PieceSet& ps, const Segment& g) {
  double total = 0;
  for (int k = 0; k < g.count; ++k) {
    const PieceEdge& e = edge_at(ps, g, k);
    total += distance(point3(ps, g.piece, e.from), point3(ps, g.piece, e.to));
  }
  double walked = 0;
  for (int k = 0; k < g.count; ++k) {
    const PieceEdge& e = edge_at(ps, g, k);
    const Vec3 &a = point3(ps, g.piece, e.from), &b = point3(ps, g.piece, e.to);
    const double l = distance(a, b);
    if (walked + l >= 0.5 * total && l > 0) return a + ((0.5 * total - walked) / l) * (b - a);
    walked += l;
  }
  return point3(ps, g.piece, edge_at(ps, g, 0).from);
}

/// Parts with the same two ends on both sides of a glue line (a closed seam split at two
/// points has two, P → Q and Q → P) ordered so that side[1][k], the one whose middle is nearest
/// side[0][k]'s, glues to side[0][k].
void match_by_middles(const PieceSet& ps, const std::vector<Segment>& segments,
                      std::vector<int> (&side)[2]) {
  if (side[0].size() < 2 || side[1].size() < 2) return;
  std::vector<Vec3> mid1;
  for (int s : side[1]) mid1.push_back(middle_point(ps, segments[s]));
  std::vector<int> ordered;
  std::vector<char> used(side[1].size(), 0);
  for (int s : side[0]) {
    const Vec3 m = middle_point(ps, segments[s]);
    std::size_t best = side[1].size();
    for (std::size_t k = 0; k < side[1].size(); ++k)
      if (!used[k] && (best == side[1].size() || distance(mid1[k], m) < distance(mid1[best], m)))
        best = k;
    if (best == side[1].size()) break;
    used[best] = 1;
    ordered.push_back(side[1][best]);
  }
  for (std::size_t k = 0; k < side[1].size(); ++k)
    if (!used[k]) ordered.push_back(side[1][k]);
  side[1] = std::move(ordered);
}

std::vector<GluePair> pair_exactly(const PieceSet& ps, const std::vector<Segment>& segments,
                                   std::map<GlueKey, std::array<std::vector<int>, 2>>& leftover) {
  struct Group {
    std::vector<int> side[2];
  };
  std::map<std::tuple<int, int, Vec3, Vec3, bool>, Group> groups;
  std::vector<std::tuple<int, int, Vec3, Vec3, bool>> group_order;
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
    const Segment& g = segments[s];
    Vec3 a = point3(ps, g.piece, edge_at(ps, g, 0).from),
         b = point3(ps, g.piece, edge_at(ps, g, g.count - 1).to);
    if (g.closed) a = b = Vec3{0, 0, 0};
    if (b < a) std::swap(a, b);
    const auto key = std::make_tuple(static_cast<int>(g.kind), g.id, a, b, g.closed);
    auto [it, fresh] = groups.try_emplace(key);
    if (fresh) group_order.push_back(key);
    it->second.side[std::clamp(g.side, 0, 1)].push_back(s);
  }
  std::stable_sort(group_order.begin(), group_order.end(), [](const auto& x, const auto& y) {
    return std::make_pair(std::get<0>(x), std::get<1>(x)) <
           std::make_pair(std::get<0>(y), std::get<1>(y));
  });
  std::vector<GluePair> pairs;
  for (const auto& key : group_order) {
    Group& g = groups[key];
    match_by_middles(ps, segments, g.side);
    const std::size_t n = std::min(g.side[0].size(), g.side[1].size());
    for (std::size_t k = 0; k < n; ++k) pairs.push_back({{g.side[0][k], g.side[1][k]}});
    for (int side = 0; side < 2; ++side)
      for (std::size_t k = n; k < g.side[side].size(); ++k)
        leftover[{std::get<0>(key), std::get<1>(key)}][side].push_back(g.side[side][k]);
  }
  return pairs;
}

/// Parts whose ends do not meet exactly (a region kept on its own mesh faces follows the mesh,
/// not the seam curve): split at the other side's ends and paired by nearest ends (within
/// `tol`, mm); what stays alone becomes a one-sided pair. The parts are appended to `segments`.
void pair_leftovers(const PieceSet& ps, std::vector<Segment>& segments,
                    std::map<GlueKey, std::array<std::vector<int>, 2>>& leftover, double tol,
                    std::vector<GluePair>& pairs) {
  for (auto& [key, sides] : leftover) {
    if (sides[0].empty() || sides[1].empty()) {
      for (int side = 0; side < 2; ++side)
        for (int sg : sides[side]) {
          GluePair p;
          p.seg[side] = sg;
          pairs.push_back(p);
        }
      continue;
    }
    auto ends = [&](const Segment& g) {
      return std::array<Vec3, 2>{point3(ps, g.piece, edge_at(ps, g, 0).from),
                                 point3(ps, g.piece, edge_at(ps, g, g.count - 1).to)};
    };
    std::array<std::vector<int>, 2> parts;
    for (int side = 0; side < 2; ++side) {
      std::vector<Vec3> other_ends;
      for (int sg : sides[1 - side])
        if (!segments[sg].closed)
          for (const Vec3& e : ends(segments[sg])) other_ends.push_back(e);
      for (int sg : sides[side]) {
        const Segment g = segments[sg];
        std::vector<char> cut_after(g.count, 0);
        const std::array<Vec3, 2> own = ends(g);
        for (const Vec3& e : other_ends) {
          if (!g.closed && (distance(e, own[0]) <= tol || distance(e, own[1]) <= tol)) continue;
          int best = -1;
          double bd = tol;
          for (int k = 0; k + 1 < g.count; ++k) {
            const double dk = distance(point3(ps, g.piece, edge_at(ps, g, k).to), e);
            if (dk <= bd) bd = dk, best = k;
          }
          if (best >= 0) cut_after[best] = 1;
        }
        for (const Segment& part : split_segment(ps, g, std::move(cut_after))) {
          segments.push_back(part);
          parts[side].push_back(static_cast<int>(segments.size()) - 1);
        }
      }
    }
    struct Candidate {
      double cost;
      int a, b;
    };
    std::vector<Candidate> cand;
    for (int a : parts[0])
      for (int b : parts[1]) {
        const Segment &ga = segments[a], &gb = segments[b];
        if (ga.closed != gb.closed) continue;
        const auto ea = ends(ga), eb = ends(gb);
        const double cost = ga.closed ? 0.0
                                      : std::min(distance(ea[0], eb[1]) + distance(ea[1], eb[0]),
                                                 distance(ea[0], eb[0]) + distance(ea[1], eb[1]));
        if (cost <= 2 * tol) cand.push_back({cost, a, b});
      }
    std::stable_sort(cand.begin(), cand.end(),
                     [](const Candidate& x, const Candidate& y) { return x.cost < y.cost; });
    std::map<int, char> used;
    for (const Candidate& c : cand) {
      if (used[c.a] || used[c.b]) continue;
      used[c.a] = used[c.b] = 1;
      pairs.push_back({{c.a, c.b}});
    }
    for (int side = 0; side < 2; ++side)
      for (int sg : parts[side])
        if (!used[sg]) {
          GluePair p;
          p.seg[side] = sg;
          pairs.push_back(p);
        }
  }
}

/// Tabs on one side of a glued pair (both with TabMode::both): on the first side — or on the
/// second where only the first has room inside its piece for the pair's label (a ring or a fin
/// too narrow for the text beside a broad piece: the narrow side's label then goes onto its
/// tab, and both sides carry it) — or on the partner's when that one is mostly blocked and the
/// partner holds more.
void place_tabs(std::vector<Draft>& drafts, const std::vector<Segment>& segments, const GluePair& p,
                const std::vector<Vec2> (&poly)[2], GlueEdge& ge, const LayoutOptions& o,
                int glue_index, std::map<int, std::unique_ptr<EdgeLabelRoom>>& rooms,
                TextMetrics& metrics) {
  auto try_side = [&](int side) {
    const Segment& g = segments[p.seg[side]];
    return add_tabs(drafts[g.piece], poly[side], g.loop, g.start, o, ge.tabs[side],
                    {glue_index, side});
  };
  int first = p.seg[0] >= 0 ? 0 : 1;
  if (o.tabs == TabMode::one && p.seg[0] >= 0 && p.seg[1] >= 0) {
    auto room = [&](int side) {
      auto& r = rooms[ge.pieces[side]];
      if (!r) r = std::make_unique<EdgeLabelRoom>(drafts[ge.pieces[side]].loops, metrics);
      return r->has_room(poly[side], ge.label, o.text_mm);
    };
    if (room(first) && !room(1 - first)) first = 1 - first;
  }
  const double L = ge.length_mm[first];
  const std::size_t before = drafts[ge.pieces[first]].tabs.size();
  const double got = try_side(first);
  const int other = 1 - first;
  if (p.seg[other] >= 0) {
    if (o.tabs == TabMode::both) {
      try_side(other);
    } else if (got < 0.5 * L) {
      // Mostly blocked on this side: the partner's side, if it holds more.
      Draft& d0 = drafts[ge.pieces[first]];
      std::vector<Tab> saved(d0.tabs.begin() + static_cast<long>(before), d0.tabs.end());
      auto saved_span = std::vector<std::pair<int, int>>(
          d0.tab_span.begin() + static_cast<long>(before), d0.tab_span.end());
      auto saved_owner = std::vector<std::array<int, 2>>(
          d0.tab_owner.begin() + static_cast<long>(before), d0.tab_owner.end());
      const int saved_count = ge.tabs[first];
      d0.tabs.resize(before);
      d0.tab_span.resize(before);
      d0.tab_owner.resize(before);
      ge.tabs[first] = 0;
      const std::size_t before_other = drafts[ge.pieces[other]].tabs.size();
      const double got_other = try_side(other);
      if (got_other <= got) {
        Draft& d1 = drafts[ge.pieces[other]];
        d1.tabs.resize(before_other);
        d1.tab_span.resize(before_other);
        d1.tab_owner.resize(before_other);
        ge.tabs[other] = 0;
        d0.tabs.insert(d0.tabs.end(), saved.begin(), saved.end());
        d0.tab_span.insert(d0.tab_span.end(), saved_span.begin(), saved_span.end());
        d0.tab_owner.insert(d0.tab_owner.end(), saved_owner.begin(), saved_owner.end());
        ge.tabs[first] = saved_count;
      }
    }
  }
}

/// A glue edge per pair, labels on both sides of each glued one, and their tabs, into
/// `out.glue`; a note counts the one-sided pairs (open seams).
void glue_edges(const PieceSet& ps, const std::vector<Segment>& segments,
                std::vector<GluePair>& pairs, std::vector<Draft>& drafts, const LayoutOptions& o,
                Layout& out) {
  // Labels in a stable order: by glue line, then as found.
  std::stable_sort(pairs.begin(), pairs.end(), [&](const GluePair& x, const GluePair& y) {
    const Segment& a = segments[x.seg[0] >= 0 ? x.seg[0] : x.seg[1]];
    const Segment& b = segments[y.seg[0] >= 0 ? y.seg[0] : y.seg[1]];
    return std::make_pair(static_cast<int>(a.kind), a.id) <
           std::make_pair(static_cast<int>(b.kind), b.id);
  });
  std::map<GlueKey, int> parts_of;
  for (const GluePair& p : pairs) {
    const Segment& s = segments[p.seg[0] >= 0 ? p.seg[0] : p.seg[1]];
    ++parts_of[{static_cast<int>(s.kind), s.id}];
  }
  std::map<GlueKey, int> part_no;
  int open = 0;
  TextMetrics metrics;
  std::map<int, std::unique_ptr<EdgeLabelRoom>> rooms;  // per piece, made when first asked
  for (const GluePair& p : pairs) {
    const Segment& s = segments[p.seg[0] >= 0 ? p.seg[0] : p.seg[1]];
    const GlueKey k{static_cast<int>(s.kind), s.id};
    GlueEdge ge;
    ge.kind = s.kind;
    ge.id = s.id;
    ge.label = (s.kind == EdgeKind::seam ? "S" : "C") + std::to_string(s.id);
    if (parts_of[k] > 1) ge.label += "." + std::to_string(++part_no[k]);
    open += p.seg[0] < 0 || p.seg[1] < 0;
    std::vector<Vec2> poly[2];
    std::vector<int> verts[2];
    for (int side = 0; side < 2; ++side) {
      if (p.seg[side] < 0) continue;
      const Segment& g = segments[p.seg[side]];
      ge.pieces[side] = g.piece;
      verts[side] = segment_vertices(ps, g);
      for (int v : verts[side]) poly[side].push_back(drafts[g.piece].uv[v]);
      ge.length_mm[side] = polyline_length(poly[side]);
    }
    // A cut whose two sides lie on each other on paper (a flat ring cut open to flatten it)
    // needs no glue: the paper is whole there, and the cutting line skips it.
    if (p.seg[0] >= 0 && p.seg[1] >= 0 && ge.pieces[0] == ge.pieces[1] &&
        poly[0].size() == poly[1].size()) {
      double gap = 0;
      const std::size_t n = poly[0].size();
      for (std::size_t m = 0; m < n; ++m)
        gap = std::max(gap, length(poly[0][m] - poly[1][n - 1 - m]));
      ge.closed = gap <= 1e-6 * (1 + ge.length_mm[0]);
    }
    // An edge with no partner glues to nothing: it gets neither a label nor a tab.
    const bool glued = p.seg[0] >= 0 && p.seg[1] >= 0 && !ge.closed;
    if (glued)
      for (int side = 0; side < 2; ++side)
        drafts[ge.pieces[side]].edges_to_label.push_back(
            {static_cast<int>(out.glue.size()), side, poly[side], verts[side]});
    if (glued && o.tabs != TabMode::none)
      place_tabs(drafts, segments, p, poly, ge, o, static_cast<int>(out.glue.size()), rooms,
                 metrics);
    out.glue.push_back(ge);
  }
  if (open > 0)
    out.notes.push_back(
        std::to_string(open) +
        " edge parts of seams or cuts have no partner edge (open seams): no label, no tab");
}

/// Glued pairs left without a tab on either side (too short for one, or blocked where it would
/// go): along each boundary loop, a run of consecutive such edge parts gets one tab along the
/// whole run where it fits (add_tabs: notched, narrower where it must be) — folded under, a tab
/// glues to every partner along it — instead of a saw-tooth of tiny ones or none. Each pair of
/// the run counts the tab on that side.
void tab_bare_runs(const PieceSet& ps, const std::vector<Segment>& segments,
                   const std::vector<GluePair>& pairs, std::vector<Draft>& drafts,
                   const LayoutOptions& o, Layout& out) {
  if (o.tabs == TabMode::none) return;
  std::vector<std::array<int, 2>> glue_of(segments.size(), {-1, 0});
  for (std::size_t k = 0; k < pairs.size(); ++k)
    for (int side = 0; side < 2; ++side)
      if (pairs[k].seg[side] >= 0) glue_of[pairs[k].seg[side]] = {static_cast<int>(k), side};
  auto bare = [&](int s) {
    const int g = glue_of[s][0];
    if (g < 0) return false;
    const GlueEdge& ge = out.glue[g];
    return !ge.closed && ge.pieces[0] >= 0 && ge.pieces[1] >= 0 && ge.tabs[0] + ge.tabs[1] == 0;
  };
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>>
      on_loop;  // (piece, loop) → (start, segment)
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (segments[s].piece >= 0 && !segments[s].closed)
      on_loop[{segments[s].piece, segments[s].loop}].push_back(
          {segments[s].start, static_cast<int>(s)});
  for (auto& [where, list] : on_loop) {
    std::sort(list.begin(), list.end());
    const auto [piece, loop] = where;
    const int n = static_cast<int>(ps.pieces[piece].boundary[loop].size()),
              m = static_cast<int>(list.size());
    // Start after a part that is not bare, so that no run is split at the loop's start.
    int k0 = 0;
    while (k0 < m && bare(list[k0].second)) ++k0;
    if (k0 == m) k0 = 0;
    for (int step = 0; step < m;) {
      const int s0 = list[(k0 + step) % m].second;
      if (!bare(s0)) {
        ++step;
        continue;
      }
      std::vector<int> run{s0};
      while (step + static_cast<int>(run.size()) < m) {
        const Segment& last = segments[run.back()];
        const int next = list[(k0 + step + run.size()) % m].second;
        if (!bare(next) || (last.start + last.count) % n != segments[next].start) break;
        run.push_back(next);
      }
      std::vector<Vec2> poly;
      for (int s : run) {
        const std::vector<int> vs = segment_vertices(ps, segments[s]);
        // Each part after the first starts where the one before ends.
        for (std::size_t j = poly.empty() ? 0 : 1; j < vs.size(); ++j)
          poly.push_back(drafts[piece].uv[vs[j]]);
      }
      Draft& d = drafts[piece];
      const std::size_t before = d.tabs.size();
      const auto [g0, side0] = glue_of[run[0]];
      int placed = 0;
      if (poly.size() >= 2) add_tabs(d, poly, loop, segments[run[0]].start, o, placed, {g0, side0});
      if (placed > 0) {
        out.glue[g0].tabs[side0] += placed;
        for (std::size_t r = 1; r < run.size(); ++r) {
          const auto [g, side] = glue_of[run[r]];
          out.glue[g].tabs[side] += 1;
          for (std::size_t t = before; t < d.tabs.size(); ++t)
            d.tab_also[static_cast<int>(t)].push_back({g, side});
        }
      }
      step += static_cast<int>(run.size());
    }
  }
}

/// Widens a tab over a bare edge part next to it on the same loop: the tab's base grows by the
/// part's polyline (`after`: the part follows the tab's base; else it precedes it) and the tab
/// is made again (full width for its new length, then half, then a quarter) where it still
/// fits. True if the tab now runs along the part.
bool extend_tab(Draft& d, int t, const std::vector<Vec2>& part, bool after,
                const LayoutOptions& o) {
  const Tab& old = d.tabs[t];
  std::vector<Vec2> base(old.outline.begin(), old.outline.begin() + old.base_points);
  if (after)
    base.insert(base.end(), part.begin() + 1, part.end());
  else
    base.insert(base.begin(), part.begin(), part.end() - 1);
  const double L = polyline_length(base);
  const double w0 = std::min(o.tab_width_mm, 0.4 * L);
  Tab kept = std::move(d.tabs[t]);
  d.tabs.erase(d.tabs.begin() + t);
  bool ok = false;
  for (const double w : {w0, 0.5 * w0, 0.25 * w0}) {
    Tab grown = make_tab(base, w);
    if (tab_fits(grown, d)) {
      kept = std::move(grown);
      ok = true;
      break;
    }
  }
  d.tabs.insert(d.tabs.begin() + t, std::move(kept));
  return ok;
}

/// Glued pairs still without a tab (parts too short for one of their own, under 1.5 mm, lying
/// alone between tabbed parts): the tab of a neighbouring part of the same loop, on either
/// side of the pair, is made to run on along this part too, so no run of tiny tabs is needed.
void extend_tabs_over_bare_parts(const PieceSet& ps, const std::vector<Segment>& segments,
                                 const std::vector<GluePair>& pairs, std::vector<Draft>& drafts,
                                 const LayoutOptions& o, Layout& out) {
  if (o.tabs == TabMode::none) return;
  for (std::size_t g = 0; g < pairs.size(); ++g) {
    GlueEdge& ge = out.glue[g];
    if (ge.closed || ge.pieces[0] < 0 || ge.pieces[1] < 0 || ge.tabs[0] + ge.tabs[1] > 0) continue;
    for (int side = 0; side < 2 && ge.tabs[0] + ge.tabs[1] == 0; ++side) {
      const Segment& sg = segments[pairs[g].seg[side]];
      if (sg.closed) continue;
      Draft& d = drafts[sg.piece];
      const int n = static_cast<int>(ps.pieces[sg.piece].boundary[sg.loop].size());
      std::vector<Vec2> part;
      for (int v : segment_vertices(ps, sg)) part.push_back(d.uv[v]);
      for (int t = 0; t < static_cast<int>(d.tabs.size()) && ge.tabs[side] == 0; ++t) {
        const auto [loop, first] = d.tab_span[t];
        if (loop != sg.loop) continue;
        const int last = (first + d.tabs[t].base_points - 1) % n;
        const bool before_part = last == sg.start;  // the tab ends where the part starts
        const bool after_part =
            first % n == (sg.start + sg.count) % n;  // it starts where the part ends
        if (!before_part && !after_part) continue;
        if (!extend_tab(d, t, part, before_part, o)) continue;
        if (after_part) d.tab_span[t].second = sg.start;
        d.tab_also[t].push_back({static_cast<int>(g), side});
        ge.tabs[side] = 1;
      }
    }
  }
}

/// A flap along base points q that fills `share` of the slit between q and its other side
/// `other` (the same number of points, in the opposite direction: other[n − 1 − m] glues to
/// q[m]): base q, then the outer points q[m] + share (other[n − 1 − m] − q[m]) back, less
/// those on their base point (a slit's tip). Empty unless q and other have the same size ≥ 2.
Tab make_slit_flap(const std::vector<Vec2>& q, const std::vector<Vec2>& other, double share) {
  const std::size_t n = q.size();
  if (n < 2 || other.size() != n) return {};
  Tab t;
  t.outline = q;
  t.base_points = static_cast<int>(n);
  for (std::size_t m = n; m-- > 0;) {
    const Vec2 p = q[m] + share * (other[n - 1 - m] - q[m]);
    if (length(p - q[m]) > 1e-6) t.outline.push_back(p);
  }
  if (t.outline.size() < n + 1) return {};
  return t;
}

/// A tab along the whole of segment `sg` added to its piece's draft for side `side` of glued
/// pair `g`, which then has one there.
void attach_tab(Draft& d, Tab t, const Segment& sg, int g, int side, GlueEdge& ge) {
  d.tabs.push_back(std::move(t));
  d.tab_span.push_back({sg.loop, sg.start});
  d.tab_owner.push_back({g, side});
  ge.tabs[side] = 1;
}

/// Glued pairs still without a tab whose two sides are on one piece — a dart or a gore slit
/// too narrow for a 1 mm tab, closing in to its tip: one side gets a flap that fills 0.8 of
/// the slit (make_slit_flap), where the slit is least_flap_slit_mm wide or more somewhere and
/// least_flap_length_mm long.
/// The slit is then cut along its other side and closed by laying that side over the flap
/// (a dart overlapped rather than butted), instead of held by nothing.
void tab_narrow_slits(const PieceSet& ps, const std::vector<Segment>& segments,
                      const std::vector<GluePair>& pairs, std::vector<Draft>& drafts,
                      const LayoutOptions& o, Layout& out) {
  if (o.tabs == TabMode::none) return;
  constexpr double kSlitShare = 0.8;
  for (std::size_t g = 0; g < pairs.size(); ++g) {
    GlueEdge& ge = out.glue[g];
    if (ge.closed || ge.pieces[0] < 0 || ge.pieces[0] != ge.pieces[1] ||
        ge.tabs[0] + ge.tabs[1] > 0)
      continue;
    Draft& d = drafts[ge.pieces[0]];
    std::array<std::vector<Vec2>, 2> poly;
    for (int side = 0; side < 2; ++side)
      for (int v : segment_vertices(ps, segments[pairs[g].seg[side]]))
        poly[side].push_back(d.uv[v]);
    const std::size_t n = poly[0].size();
    if (n < 2 || poly[1].size() != n || polyline_length(poly[0]) < o.least_flap_length_mm) continue;
    double widest = 0;
    for (std::size_t m = 0; m < n; ++m)
      widest = std::max(widest, length(poly[1][n - 1 - m] - poly[0][m]));
    if (widest < o.least_flap_slit_mm) continue;
    for (int side = 0; side < 2 && ge.tabs[0] + ge.tabs[1] == 0; ++side) {
      const Segment& sg = segments[pairs[g].seg[side]];
      Tab t = make_slit_flap(poly[side], poly[1 - side], kSlitShare);
      if (t.base_points < 2 || !tab_fits(t, d)) continue;
      attach_tab(d, std::move(t), sg, static_cast<int>(g), side, ge);
    }
  }
}

/// Glued parts between two pieces still without a tab — too short for one of their own
/// (under 1.5 mm) and with no tabbed neighbour to run on from (a corner where two pieces
/// barely meet): a tab along the part where it is 0.8 mm or more, in the least tab's
/// proportions (0.4 of its length wide, 45° ends), on the first side where it fits. A lone
/// small tab, not a run of them: the parts beside it carry their own.
void tab_short_pairs(const PieceSet& ps, const std::vector<Segment>& segments,
                     const std::vector<GluePair>& pairs, std::vector<Draft>& drafts,
                     const LayoutOptions& o, Layout& out) {
  if (o.tabs == TabMode::none) return;
  constexpr double kShortest = 0.8, kShare = 0.4;  // mm; of the part's length
  for (std::size_t g = 0; g < pairs.size(); ++g) {
    GlueEdge& ge = out.glue[g];
    if (ge.closed || ge.pieces[0] < 0 || ge.pieces[1] < 0 || ge.pieces[0] == ge.pieces[1] ||
        ge.tabs[0] + ge.tabs[1] > 0)
      continue;
    for (int side = 0; side < 2 && ge.tabs[0] + ge.tabs[1] == 0; ++side) {
      const Segment& sg = segments[pairs[g].seg[side]];
      if (sg.closed) continue;
      Draft& d = drafts[sg.piece];
      std::vector<Vec2> q;
      for (int v : segment_vertices(ps, sg)) q.push_back(d.uv[v]);
      const double L = polyline_length(q);
      if (q.size() < 2 || L < kShortest) continue;
      Tab t = make_tab(q, std::min(o.tab_width_mm, kShare * L));
      if (!tab_fits(t, d)) continue;
      attach_tab(d, std::move(t), sg, static_cast<int>(g), side, ge);
    }
  }
}

/// The cutting lines of a piece on its page: each loop with the tabs' outer edges in place
/// of their bases. A line that crosses itself where tabs meet (tabs are checked one by one,
/// near their base ends only loosely) loses the tabs at the crossing (`active` set to 0) until
/// it is simple.
std::vector<std::vector<Vec2>> cutting_lines(const std::vector<std::vector<PieceEdge>>& loops,
                                             const Draft& d, const std::vector<Vec2>& page_uv,
                                             std::vector<char>& active) {
  for (int round = 0;; ++round) {
    std::map<std::pair<int, int>, int> tab_at;  // (loop, first edge) → tab
    for (int t = 0; t < static_cast<int>(d.tabs.size()); ++t) {
      if (!active[t]) continue;
      const auto [l, first] = d.tab_span[t];
      tab_at[{l, first % static_cast<int>(loops[l].size())}] = t;
    }
    std::vector<std::vector<Vec2>> lines;
    std::set<int> culprits;
    for (int l = 0; l < static_cast<int>(loops.size()); ++l) {
      const int n = static_cast<int>(loops[l].size());
      // Start at a tab's base if there is one, so the walk never begins inside a base.
      int k0 = 0;
      for (const auto& [span, t] : tab_at)
        if (span.first == l) {
          k0 = span.second;
          break;
        }
      std::vector<Vec2> line;
      std::vector<int> owner;  // per point: its tab, or −1
      for (int k = 0; k < n;) {
        const int e = (k0 + k) % n;
        const auto it = tab_at.find({l, e});
        if (it != tab_at.end()) {
          const Tab& t = d.tabs[it->second];
          line.push_back(t.outline[0]);
          for (std::size_t m = t.outline.size(); m-- > static_cast<std::size_t>(t.base_points);)
            line.push_back(t.outline[m]);
          owner.resize(line.size(), it->second);
          k += t.base_points - 1;
          continue;
        }
        line.push_back(page_uv[loops[l][e].from]);
        owner.push_back(-1);
        ++k;
      }
      const int m = static_cast<int>(line.size());
      for (const auto& c : polygon_crossings(line))
        for (int idx : {c[0], (c[0] + 1) % m, c[1], (c[1] + 1) % m})
          if (owner[idx] >= 0) culprits.insert(owner[idx]);
      for (auto& part : split_where_touching(std::move(line))) lines.push_back(std::move(part));
    }
    if (culprits.empty() || round > 50) {
      return lines;
    }
    for (int t : culprits) active[t] = 0;
  }
}

/// How many of each glue pair's sides carry its label, over `labels` (one list per piece).
std::vector<int> labelled_sides(const std::vector<const std::vector<Label>*>& labels,
                                std::size_t glue_count) {
  std::vector<int> sides(glue_count, 0);
  for (const auto* list : labels)
    for (const Label& l : *list)
      if (l.glue >= 0) ++sides[l.glue];
  return sides;
}

/// Removes every edge label whose pair is labelled on one side only (a label with no partner
/// to find), marks those pairs in `left_out`, and returns the pieces it removed labels from.
std::set<int> drop_one_sided_labels(const std::vector<std::vector<Label>*>& labels,
                                    std::vector<char>& left_out) {
  const std::vector<int> sides = labelled_sides({labels.begin(), labels.end()}, left_out.size());
  std::set<int> touched;
  for (int i = 0; i < static_cast<int>(labels.size()); ++i) {
    auto& list = *labels[i];
    const auto lone = [&](const Label& l) { return l.glue >= 0 && sides[l.glue] == 1; };
    for (const Label& l : list)
      if (lone(l)) left_out[l.glue] = 1, touched.insert(i);
    list.erase(std::remove_if(list.begin(), list.end(), lone), list.end());
  }
  return touched;
}

/// Every piece's labels placed (place_labels): its name, and each glued edge's label. A pair
/// whose label finds no place on one of its sides is given a shorter one on both, its number
/// among the kit's pairs, and its pieces placed again. A pair whose label then stands on one
/// side only is left out on both (a label with no partner to find names nothing), and the
/// piece that had it is placed again without it: the room it took may hold another pair's
/// label. A few such rounds; what stays one-sided after them is left out without placing
/// again.
void label_pieces(std::vector<Draft>& drafts, const LayoutOptions& o, Layout& out) {
  // One text measurer per thread (each has its own Pango font map); pieces are placed in
  // parallel, each on its own.
  tbb::enumerable_thread_specific<TextMetrics> metrics_of_thread;
  LabelPlacementOptions lo;
  const int np = static_cast<int>(drafts.size());
  std::vector<char> left_out(out.glue.size(), 0);  // pairs left out on both sides
  // The longest part of each pair of pieces names them; their other parts are secondary.
  std::map<std::pair<int, int>, int> principal;
  for (int g = 0; g < static_cast<int>(out.glue.size()); ++g) {
    const GlueEdge& e = out.glue[g];
    const auto key = std::minmax(e.pieces[0], e.pieces[1]);
    const auto it = principal.find(key);
    const auto len = [&](int h) {
      return std::max(out.glue[h].length_mm[0], out.glue[h].length_mm[1]);
    };
    if (it == principal.end())
      principal[key] = g;
    else if (len(g) > len(it->second))
      it->second = g;
  }
  auto place = [&](int i, std::vector<int>& failed) {
    Draft& d = drafts[i];
    std::vector<LabelRequest> req;
    std::vector<int> glue_of{-1};
    req.push_back({"P" + std::to_string(i), {}, 1.5 * o.text_mm, o.text_mm, d.tabs});
    for (const Draft::EdgeToLabel& e : d.edges_to_label) {
      if (left_out[e.glue]) continue;
      std::vector<Tab> own;
      for (std::size_t t = 0; t < d.tabs.size(); ++t)
        if (d.tab_owner[t] == std::array<int, 2>{e.glue, e.side}) own.push_back(d.tabs[t]);
      const GlueEdge& g = out.glue[e.glue];
      req.push_back({g.label, e.poly, o.text_mm, o.text_mm, std::move(own),
                     principal.at(std::minmax(g.pieces[0], g.pieces[1])) != e.glue});
      glue_of.push_back(e.glue);
    }
    std::vector<char> ok;
    std::vector<Label> labels = place_labels(d.loops, req, metrics_of_thread.local(), lo, ok);
    d.labels.clear();
    for (std::size_t k = 0; k < labels.size(); ++k) {
      labels[k].glue = glue_of[k];
      if (ok[k])
        d.labels.push_back(labels[k]);
      else if (k > 0)
        failed.push_back(glue_of[k]);
    }
  };
  // The pieces `which` placed at once; the pairs that failed on any of them, in the pieces'
  // order.
  auto place_all = [&](const std::vector<int>& which, std::vector<int>& failed) {
    std::vector<std::vector<int>> failed_on(which.size());
    tbb::parallel_for(std::size_t(0), which.size(),
                      [&](std::size_t q) { place(which[q], failed_on[q]); });
    for (const std::vector<int>& f : failed_on) failed.insert(failed.end(), f.begin(), f.end());
  };
  std::vector<int> all(static_cast<std::size_t>(np));
  std::iota(all.begin(), all.end(), 0);
  std::vector<int> failed;
  place_all(all, failed);
  std::sort(failed.begin(), failed.end());
  failed.erase(std::unique(failed.begin(), failed.end()), failed.end());
  if (!failed.empty()) {
    std::set<int> again;
    for (int g : failed) {
      out.glue[g].label = std::to_string(g + 1);
      again.insert(out.glue[g].pieces[0]), again.insert(out.glue[g].pieces[1]);
    }
    std::vector<int> still;
    place_all(std::vector<int>(again.begin(), again.end()), still);
    out.notes.push_back(std::to_string(failed.size()) +
                        " glued pairs are labelled by their number, for want of room");
  }
  std::vector<std::vector<Label>*> lists;
  for (Draft& d : drafts) lists.push_back(&d.labels);
  for (int round = 0; round < 4; ++round) {
    const std::set<int> touched = drop_one_sided_labels(lists, left_out);
    if (touched.empty()) break;
    std::vector<int> ignored;
    place_all(std::vector<int>(touched.begin(), touched.end()), ignored);
  }
  drop_one_sided_labels(lists, left_out);
}

/// The cutting lines of piece i in its own coordinates (cutting_lines); the tabs they gave up
/// are dropped, and the glue pairs' tab counts with them.
std::vector<std::vector<Vec2>> cut_lines_dropping_tabs(const PieceSet& ps, int i, Draft& d,
                                                       Layout& out) {
  std::vector<char> active(d.tabs.size(), 1);
  std::vector<std::vector<Vec2>> lines = cutting_lines(ps.pieces[i].boundary, d, d.uv, active);
  std::vector<Tab> kept;
  std::vector<std::array<int, 2>> kept_owner;
  std::vector<std::pair<int, int>> kept_span;
  std::map<int, std::vector<std::array<int, 2>>> kept_also;
  for (std::size_t t = 0; t < d.tabs.size(); ++t) {
    if (active[t]) {
      if (auto it = d.tab_also.find(static_cast<int>(t)); it != d.tab_also.end())
        kept_also[static_cast<int>(kept.size())] = it->second;
      kept.push_back(std::move(d.tabs[t]));
      kept_owner.push_back(d.tab_owner[t]);
      kept_span.push_back(d.tab_span[t]);
      continue;
    }
    const auto [g, side] = d.tab_owner[t];
    if (g >= 0) --out.glue[g].tabs[side];
    if (auto it = d.tab_also.find(static_cast<int>(t)); it != d.tab_also.end())
      for (const auto& [g2, side2] : it->second) --out.glue[g2].tabs[side2];
  }
  d.tabs = std::move(kept);
  d.tab_owner = std::move(kept_owner);
  d.tab_span = std::move(kept_span);
  d.tab_also = std::move(kept_also);
  return lines;
}

/// Piece i moved onto its page: every point turned and moved as nested, y flipped to the
/// page's downward y; labels on tabs the cutting line gave up are left out with them.
void place_piece(int i, Draft& d, std::vector<std::vector<Vec2>> lines, const NestPlacement& at,
                 const LayoutOptions& o, Layout& out) {
  const double page_h = out.paper.height_mm, margin = o.paper.margin_mm;
  auto to_page = [&](const Vec2& p) {
    const Vec2 q = rotate(p, at.angle) + at.offset;
    return Vec2{margin + q[0], page_h - margin - q[1]};
  };
  PlacedPiece& pp = out.pieces[i];
  pp.page = at.page;
  pp.name = "P" + std::to_string(i);
  for (const Vec2& p : d.uv) pp.uv.push_back(to_page(p));
  for (Tab& t : d.tabs)
    for (Vec2& p : t.outline) p = to_page(p);
  for (auto& line : lines)
    for (Vec2& p : line) p = to_page(p);
  pp.cut_lines = std::move(lines);
  pp.tabs = std::move(d.tabs);
  for (const Draft::EdgeToLabel& e : d.edges_to_label) {
    GluePart g{e.glue, e.side, e.vertices, {}};
    for (const Vec2& p : e.poly) g.poly.push_back(to_page(p));
    pp.edges.push_back(std::move(g));
  }
  for (Label l : d.labels) {
    const Vec2 dir{std::cos(l.angle), std::sin(l.angle)};
    const Vec2 a = to_page(l.at), c = to_page(l.at + dir);
    l.at = a;
    l.angle = normalised_angle(std::atan2(c[1] - a[1], c[0] - a[0]));
    if (inside_loops(l.at, pp.cut_lines)) pp.labels.push_back(l);
  }
  double a2 = 0;
  for (const auto& loop : d.loops) a2 += signed_area(loop);
  pp.area_mm2 = std::abs(a2);
}

}  // namespace

/// The labels as printed: a pair whose label a tab given up took from one side is left out on
/// the other too; then the edge labels and names left out are counted.
void count_labels(const std::vector<Draft>& drafts, Layout& out) {
  std::vector<std::vector<Label>*> lists;
  for (PlacedPiece& pp : out.pieces) lists.push_back(&pp.labels);
  std::vector<char> left_out(out.glue.size(), 0);
  drop_one_sided_labels(lists, left_out);
  out.labels_omitted = out.names_omitted = 0;
  for (std::size_t i = 0; i < out.pieces.size(); ++i) {
    int edge_labels = 0;
    bool named = false;
    for (const Label& l : out.pieces[i].labels) {
      edge_labels += l.glue >= 0;
      named = named || l.glue < 0;
    }
    out.labels_omitted += static_cast<int>(drafts[i].edges_to_label.size()) - edge_labels;
    out.names_omitted += !named;
  }
}

Layout layout_pieces(const FlatSet& flat, double mm, const LayoutOptions& o) {
  const PieceSet& ps = flat.pieces;
  const int np = static_cast<int>(ps.pieces.size());
  Layout out;
  out.paper = o.paper;
  out.mm_per_unit = mm;
  if (o.landscape) std::swap(out.paper.width_mm, out.paper.height_mm);
  std::vector<Draft> drafts = make_drafts(flat, mm);

  // Glue pairs: matched through their shared 3D end points, then by nearest ends.
  std::vector<Segment> segments = split_at_breakpoints(ps, glue_runs(ps));
  std::map<GlueKey, std::array<std::vector<int>, 2>> leftover;
  std::vector<GluePair> pairs = pair_exactly(ps, segments, leftover);
  pair_leftovers(ps, segments, leftover, o.match_tolerance, pairs);
  glue_edges(ps, segments, pairs, drafts, o, out);
  tab_bare_runs(ps, segments, pairs, drafts, o, out);
  extend_tabs_over_bare_parts(ps, segments, pairs, drafts, o, out);
  tab_narrow_slits(ps, segments, pairs, drafts, o, out);
  tab_short_pairs(ps, segments, pairs, drafts, o, out);

  label_pieces(drafts, o, out);

  // Nest the pieces by their cutting lines (outline and tabs) and move them onto the pages.
  std::vector<std::vector<std::vector<Vec2>>> lines(np);
  std::vector<NestShape> shapes(np);
  for (int i = 0; i < np; ++i) {
    lines[i] = cut_lines_dropping_tabs(ps, i, drafts[i], out);
    shapes[i].loops = lines[i];
  }
  const std::array<double, 2> area = printable_area(o);
  NestOptions no;
  no.gap = o.gap_mm;
  no.rotations = o.nest_turns;
  const NestResult nest = nest_shapes(shapes, area[0], area[1], no);
  out.notes.insert(out.notes.end(), nest.notes.begin(), nest.notes.end());
  out.pages = nest.pages;
  out.pieces.resize(np);
  double total_area = 0, cut_area = 0;
  for (int i = 0; i < np; ++i) {
    place_piece(i, drafts[i], std::move(lines[i]), nest.placements[i], o, out);
    total_area += out.pieces[i].area_mm2;
    cut_area += region_area(out.pieces[i].cut_lines);
  }
  count_labels(drafts, out);
  out.utilisation = out.pages > 0 ? total_area / (out.pages * area[0] * area[1]) : 0;
  out.utilisation_with_tabs = out.pages > 0 ? cut_area / (out.pages * area[0] * area[1]) : 0;
  if (out.labels_omitted > 0)
    out.notes.push_back(std::to_string(out.labels_omitted) +
                        " edge labels left out: no place clear of the outline and the other "
                        "labels on one side of their pair or both");
  if (out.names_omitted > 0)
    out.notes.push_back(std::to_string(out.names_omitted) +
                        " pieces have no room for their name: left out");
  return out;
}

}  // namespace qc
