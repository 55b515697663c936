#include "layout/label_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>

#include "core/polygon2d.h"

namespace qc {

std::array<Vec2, 4> label_box(const Label& label, TextMetrics& metrics, double pad) {
  const TextExtent& e = metrics.measure(label.text, label.size_mm * kEmPerCap);
  const double hw = 0.5 * e.width + std::abs(e.ink_x) + pad,
               hh = 0.5 * e.height + std::abs(e.ink_y) + pad;
  const Vec2 u{std::cos(label.angle), std::sin(label.angle)}, v{-u[1], u[0]};
  return {label.at - hw * u - hh * v, label.at + hw * u - hh * v, label.at + hw * u + hh * v,
          label.at - hw * u + hh * v};
}

bool boxes_overlap(const std::array<Vec2, 4>& a, const std::array<Vec2, 4>& b) {
  for (const auto* poly : {&a, &b})
    for (int i = 0; i < 4; ++i) {
      const Vec2 e = (*poly)[(i + 1) % 4] - (*poly)[i], n{-e[1], e[0]};
      double amin = std::numeric_limits<double>::infinity(), amax = -amin, bmin = amin,
             bmax = -amin;
      for (const Vec2& p : a) amin = std::min(amin, dot(n, p)), amax = std::max(amax, dot(n, p));
      for (const Vec2& p : b) bmin = std::min(bmin, dot(n, p)), bmax = std::max(bmax, dot(n, p));
      if (amax <= bmin || bmax <= amin) return false;
    }
  return true;
}

namespace {

/// The piece's outline edges in a uniform grid, for the edges near a box.
class OutlineGrid {
 public:
  OutlineGrid(const std::vector<std::vector<Vec2>>& loops, double cell)
      : loops_(loops), cell_(cell) {
    for (int l = 0; l < static_cast<int>(loops.size()); ++l)
      for (int i = 0, n = static_cast<int>(loops[l].size()); i < n; ++i) {
        const Vec2 &a = loops[l][i], &b = loops[l][(i + 1) % n];
        for (int x = key(std::min(a[0], b[0])); x <= key(std::max(a[0], b[0])); ++x)
          for (int y = key(std::min(a[1], b[1])); y <= key(std::max(a[1], b[1])); ++y)
            cells_[{x, y}].push_back({l, i});
      }
  }

  /// Whether an outline edge meets the convex quadrilateral `box`.
  bool crosses(const std::array<Vec2, 4>& box) const {
    double x0 = box[0][0], x1 = x0, y0 = box[0][1], y1 = y0;
    for (const Vec2& p : box)
      x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]),
      y1 = std::max(y1, p[1]);
    for (int x = key(x0); x <= key(x1); ++x)
      for (int y = key(y0); y <= key(y1); ++y) {
        const auto it = cells_.find({x, y});
        if (it == cells_.end()) continue;
        for (const auto& [l, i] : it->second) {
          const auto& L = loops_[l];
          const Vec2 &a = L[i], &b = L[(i + 1) % L.size()];
          if (point_in_box(a, box)) return true;
          for (int k = 0; k < 4; ++k)
            if (segments_intersect(a, b, box[k], box[(k + 1) % 4])) return true;
        }
      }
    return false;
  }

 private:
  static bool point_in_box(const Vec2& p, const std::array<Vec2, 4>& box) {
    for (int k = 0; k < 4; ++k)
      if (orient2d(box[k], box[(k + 1) % 4], p) * orient2d(box[0], box[1], box[2]) < 0)
        return false;
    return true;
  }
  int key(double c) const { return static_cast<int>(std::floor(c / cell_)); }

  const std::vector<std::vector<Vec2>>& loops_;
  double cell_;
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> cells_;
};

/// A place for a label: the label there and its box with the clearance.
struct Candidate {
  Label label;
  std::array<Vec2, 4> box;
};

/// An axis-aligned bounding box: x0, y0, x1, y1.
using Bounds = std::array<double, 4>;

Bounds bounds_of(const std::array<Vec2, 4>& a) {
  Bounds b{a[0][0], a[0][1], a[0][0], a[0][1]};
  for (int k = 1; k < 4; ++k)
    b = {std::min(b[0], a[k][0]), std::min(b[1], a[k][1]), std::max(b[2], a[k][0]),
         std::max(b[3], a[k][1])};
  return b;
}

/// Whether two bounding boxes meet (the quick test before boxes_overlap).
bool bounds_meet(const Bounds& a, const Bounds& b) {
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

/// Everything one piece's placement needs.
struct Placer {
  const std::vector<std::vector<Vec2>>& loops;
  TextMetrics& metrics;
  const LabelPlacementOptions& options;
  OutlineGrid grid;
  std::vector<std::array<Vec2, 4>> taken;

  bool inside(const Vec2& p) const { return inside_loops(p, loops); }

  /// Takes `l` if its box (with the clearance) lies inside the piece, clear of the outline
  /// and of the labels taken.
  bool take(const Label& l) {
    const std::array<Vec2, 4> box = label_box(l, metrics, options.clearance_mm);
    if (!inside(l.at) || grid.crosses(box)) return false;
    return take_clear(l, box);
  }

  bool take_clear(const Label& l, const std::array<Vec2, 4>& box) {
    for (const auto& t : taken)
      if (boxes_overlap(box, t)) return false;
    taken.push_back(label_box(l, metrics, 0));
    return true;
  }

  /// Inside one of the request's tabs, along its fold, at its middle first.
  bool place_on_tab(const LabelRequest& r, Label& out) {
    for (const Tab& t : r.tabs) {
      if (t.base_points < 2) continue;
      const std::vector<Vec2> base(t.outline.begin(), t.outline.begin() + t.base_points);
      const std::vector<std::vector<Vec2>> tab_loop{t.outline};
      const OutlineGrid tab_grid(tab_loop, 2 * r.size_mm);
      const double L = polyline_length(base);
      for (double size = r.size_mm;; size = std::max(size - 0.25 * r.size_mm, r.min_size_mm)) {
        const TextExtent& e = metrics.measure(r.text, size * kEmPerCap);
        const double hh = 0.5 * e.height + std::abs(e.ink_y) + options.clearance_mm;
        for (double f : {0.5, 0.35, 0.65}) {
          auto [p, dir] = point_at_length(base, f * L);
          const Vec2 normal{-dir[1], dir[0]};
          const double probe = 0.25 * hh;
          const Vec2 out_dir =
              point_in_polygon(p + probe * normal, t.outline) ? normal : -1.0 * normal;
          for (double k : {1.0, 1.3}) {
            Label l;
            l.text = r.text;
            l.size_mm = size;
            l.angle = std::atan2(dir[1], dir[0]);
            l.at = p + (k * hh + 0.1) * out_dir;
            const std::array<Vec2, 4> box = label_box(l, metrics, options.clearance_mm);
            if (!point_in_polygon(l.at, t.outline) || tab_grid.crosses(box)) continue;
            if (take_clear(l, box)) {
              out = l;
              return true;
            }
          }
        }
        if (size <= r.min_size_mm) break;
      }
    }
    return false;
  }

  /// An edge label's candidates, in order of preference: along its edge (its middle first,
  /// then outwards every 2.5 % of its length), at five depths in from it (0.6 to 3 times its
  /// box's half height), turned along the edge there; those whose box lies inside the piece,
  /// clear of its outline. Fine steps find the room in the narrow bands of organic pieces.
  std::vector<Candidate> edge_candidates(const LabelRequest& r, std::size_t enough = SIZE_MAX) {
    std::vector<Candidate> out;
    const double L = polyline_length(r.edge);
    const TextExtent& e = metrics.measure(r.text, r.size_mm * kEmPerCap);
    const double hw = 0.5 * e.width, hh = 0.5 * e.height + std::abs(e.ink_y) + options.clearance_mm;
    std::vector<double> fs{0.5};
    for (int q = 1; q < 20; ++q) fs.push_back(0.5 - 0.025 * q), fs.push_back(0.5 + 0.025 * q);
    for (double f : fs) {
      const double s = f * L;
      const Vec2 a = point_at_length(r.edge, s - hw).first,
                 b = point_at_length(r.edge, s + hw).first;
      auto [p, dir] = point_at_length(r.edge, s);
      if (length(b - a) > 0.25 * hw) dir = (1 / length(b - a)) * (b - a);
      const Vec2 normal{-dir[1], dir[0]};
      // The side of the edge the piece is on.
      const double probe = std::max(0.2, 0.25 * hh);
      const Vec2 in = inside(p + probe * normal)   ? normal
                      : inside(p - probe * normal) ? -1.0 * normal
                                                   : Vec2{0, 0};
      if (in[0] == 0 && in[1] == 0) continue;
      for (double k : {1.0, 3.0, 0.6, 1.5, 2.0}) {
        Candidate c;
        c.label.text = r.text;
        c.label.size_mm = r.size_mm;
        c.label.angle = std::atan2(dir[1], dir[0]);
        c.label.at = p + (k * hh + 0.2) * in;
        c.box = label_box(c.label, metrics, options.clearance_mm);
        if (!grid.crosses(c.box) && inside(c.label.at)) out.push_back(std::move(c));
        if (out.size() >= enough) return out;
      }
    }
    return out;
  }

  bool clear_of_taken(const std::array<Vec2, 4>& box) const {
    for (const auto& t : taken)
      if (boxes_overlap(box, t)) return false;
    return true;
  }

  /// The name: at the piece's points farthest from its outline, at its size or smaller, turned
  /// along the piece's longer side or across it.
  bool place_name(const LabelRequest& r, const std::vector<Vec2>& spots, double angle, Label& out) {
    for (double size = r.size_mm;; size = std::max(size - 0.25 * r.size_mm, r.min_size_mm)) {
      for (const Vec2& p : spots)
        for (double a : {angle, angle + 0.5 * std::numbers::pi}) {
          Label l;
          l.text = r.text;
          l.size_mm = std::max(size, r.min_size_mm);
          l.angle = a;
          l.at = p;
          if (take(l)) {
            out = l;
            return true;
          }
        }
      if (size <= r.min_size_mm) break;
    }
    return false;
  }
};

/// Points of the piece ordered by their distance from the outline, farthest first: a grid of
/// samples over its box (about 400), those inside.
std::vector<Vec2> widest_spots(const std::vector<std::vector<Vec2>>& loops, const Placer& placer) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  std::vector<Vec2> outline;
  for (const auto& l : loops)
    for (const Vec2& p : l) {
      x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]),
      y1 = std::max(y1, p[1]);
      outline.push_back(p);
    }
  if (outline.empty()) return {};
  const double step = std::max(std::sqrt((x1 - x0) * (y1 - y0) / 400), 1e-3);
  std::vector<std::pair<double, Vec2>> spots;
  const std::size_t stride = std::max<std::size_t>(1, outline.size() / 800);
  for (double y = y0 + 0.5 * step; y < y1; y += step)
    for (double x = x0 + 0.5 * step; x < x1; x += step) {
      const Vec2 p{x, y};
      if (!placer.inside(p)) continue;
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < outline.size(); k += stride)
        d = std::min(d, length(p - outline[k]));
      spots.push_back({-d, p});
    }
  std::stable_sort(spots.begin(), spots.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < spots.size() && i < 60; ++i) out.push_back(spots[i].second);
  return out;
}

}  // namespace

struct EdgeLabelRoom::Impl {
  Impl(const std::vector<std::vector<Vec2>>& outline, TextMetrics& metrics,
       const LabelPlacementOptions& opts)
      : loops(outline), options(opts), placer{loops, metrics, options, OutlineGrid(loops, 6), {}} {}
  std::vector<std::vector<Vec2>> loops;
  LabelPlacementOptions options;
  Placer placer;
};

EdgeLabelRoom::EdgeLabelRoom(const std::vector<std::vector<Vec2>>& loops, TextMetrics& metrics,
                             const LabelPlacementOptions& options)
    : impl_(std::make_unique<Impl>(loops, metrics, options)) {}

EdgeLabelRoom::~EdgeLabelRoom() = default;

bool EdgeLabelRoom::has_room(const std::vector<Vec2>& edge, const std::string& text,
                             double size_mm) const {
  LabelRequest r;
  r.text = text;
  r.edge = edge;
  r.size_mm = r.min_size_mm = size_mm;
  return !impl_->placer.edge_candidates(r, 1).empty();
}

std::vector<Label> place_labels(const std::vector<std::vector<Vec2>>& loops,
                                const std::vector<LabelRequest>& requests, TextMetrics& metrics,
                                const LabelPlacementOptions& options, std::vector<char>& placed) {
  double largest = 3;
  for (const LabelRequest& r : requests) largest = std::max(largest, r.size_mm);
  Placer placer{loops, metrics, options, OutlineGrid(loops, 2 * largest), {}};
  const int n = static_cast<int>(requests.size());
  std::vector<Label> out(n);
  placed.assign(n, 0);
  // Edge labels: each one's places clear of the outline; the one with the fewest goes first,
  // and takes the free place that blocks the fewest places of those still to come (each
  // counted as the share of that label's places it takes away), its edge's middle on a tie.
  // The name, turned along the piece's longest extent, goes where the piece is widest; its
  // places at full size count among those the edge labels should leave free.
  double angle = 0;
  {
    std::vector<Vec2> pts;
    for (const auto& l : loops) pts.insert(pts.end(), l.begin(), l.end());
    const std::vector<RotatedBox> boxes = hull_edge_boxes(pts);
    if (!boxes.empty())
      angle = boxes[0].width >= boxes[0].height ? -boxes[0].angle
                                                : -boxes[0].angle + 0.5 * std::numbers::pi;
  }
  std::vector<Vec2> spots;
  std::vector<std::vector<Candidate>> cand(n);
  for (int i = 0; i < n; ++i) {
    if (!requests[i].edge.empty()) {
      cand[i] = placer.edge_candidates(requests[i]);
      continue;
    }
    if (spots.empty()) spots = widest_spots(loops, placer);
    for (const Vec2& p : spots)
      for (double a : {angle, angle + 0.5 * std::numbers::pi}) {
        Candidate c;
        c.label.text = requests[i].text;
        c.label.size_mm = requests[i].size_mm;
        c.label.angle = a;
        c.label.at = p;
        c.box = label_box(c.label, metrics, options.clearance_mm);
        if (!placer.grid.crosses(c.box)) cand[i].push_back(std::move(c));
      }
  }
  std::vector<int> order;
  for (int i = 0; i < n; ++i)
    if (!requests[i].edge.empty()) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    if (requests[x].secondary != requests[y].secondary) return requests[y].secondary;
    if (cand[x].size() != cand[y].size()) return cand[x].size() < cand[y].size();
    return polyline_length(requests[x].edge) < polyline_length(requests[y].edge);
  });
  // Each candidate's bounds, and the bounds of each label's candidates together: a place
  // blocks none of a label's places where it misses their common bounds.
  std::vector<std::vector<Bounds>> cand_bounds(n);
  std::vector<Bounds> all_bounds(n);
  for (int i = 0; i < n; ++i) {
    const double inf = std::numeric_limits<double>::infinity();
    all_bounds[i] = {inf, inf, -inf, -inf};
    for (const Candidate& c : cand[i]) {
      const Bounds b = bounds_of(c.box);
      cand_bounds[i].push_back(b);
      all_bounds[i] = {std::min(all_bounds[i][0], b[0]), std::min(all_bounds[i][1], b[1]),
                       std::max(all_bounds[i][2], b[2]), std::max(all_bounds[i][3], b[3])};
    }
  }
  std::vector<char> done(n, 0);
  for (int i : order) {
    done[i] = 1;
    int best = -1;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int c = 0; c < static_cast<int>(cand[i].size()); ++c) {
      const Candidate& here = cand[i][c];
      if (!placer.clear_of_taken(here.box)) continue;
      double cost = 0;
      const Bounds& hb = cand_bounds[i][c];
      for (int j = 0; j < n; ++j) {
        if (done[j] || j == i || cand[j].empty() || !bounds_meet(hb, all_bounds[j])) continue;
        int blocked = 0;
        for (std::size_t t = 0; t < cand[j].size(); ++t)
          blocked += bounds_meet(hb, cand_bounds[j][t]) && boxes_overlap(here.box, cand[j][t].box);
        cost += (requests[j].secondary && !requests[i].secondary ? 0.1 : 1.0) *
                static_cast<double>(blocked) / static_cast<double>(cand[j].size());
      }
      if (cost < best_cost - 1e-12) best = c, best_cost = cost;
    }
    if (best >= 0) {
      out[i] = cand[i][best].label;
      placer.taken.push_back(label_box(out[i], metrics, 0));
      placed[i] = 1;
    }
  }
  for (int i : order)
    if (!placed[i]) placed[i] = placer.place_on_tab(requests[i], out[i]);
  for (int i = 0; i < n; ++i) {
    if (!requests[i].edge.empty()) continue;
    placed[i] = placer.place_name(requests[i], spots, angle, out[i]);
    if (!placed[i]) placed[i] = placer.place_on_tab(requests[i], out[i]);
  }
  return out;
}

}  // namespace qc
