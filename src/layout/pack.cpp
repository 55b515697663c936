#include "layout/pack.h"
#include "core/deadline.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace qc {
namespace {

struct Rect {
  double x, y, w, h;
};

bool contains(const Rect& a, const Rect& b) {
  return b.x >= a.x && b.y >= a.y && b.x + b.w <= a.x + a.w && b.y + b.h <= a.y + a.h;
}

/// The free rectangles of one page (maximal empty rectangles, possibly overlapping).
struct Page {
  std::vector<Rect> free;

  /// Best short side fit for a w × h rectangle; score = leftover short side (lower is better).
  bool find(double w, double h, Rect& spot, double& score) const {
    bool found = false;
    for (const Rect& f : free) {
      if (w <= f.w && h <= f.h) {
        const double s = std::min(f.w - w, f.h - h);
        // Ties: lower, then further left (a stable, deterministic order).
        if (!found || s < score || (s == score && (f.y < spot.y || (f.y == spot.y && f.x < spot.x)))) {
          spot = {f.x, f.y, w, h};
          score = s;
          found = true;
        }
      }
    }
    return found;
  }

  void place(const Rect& used) {
    std::vector<Rect> next;
    for (const Rect& f : free) {
      if (used.x >= f.x + f.w || used.x + used.w <= f.x || used.y >= f.y + f.h || used.y + used.h <= f.y) {
        next.push_back(f);
        continue;
      }
      if (used.x > f.x) next.push_back({f.x, f.y, used.x - f.x, f.h});
      if (used.x + used.w < f.x + f.w) next.push_back({used.x + used.w, f.y, f.x + f.w - used.x - used.w, f.h});
      if (used.y > f.y) next.push_back({f.x, f.y, f.w, used.y - f.y});
      if (used.y + used.h < f.y + f.h) next.push_back({f.x, used.y + used.h, f.w, f.y + f.h - used.y - used.h});
    }
    // Drop free rectangles inside others.
    std::vector<Rect> kept;
    for (std::size_t i = 0; i < next.size(); ++i) {
      bool inside = false;
      for (std::size_t j = 0; j < next.size() && !inside; ++j) {
        if (i == j) continue;
        inside = contains(next[j], next[i]) && (!contains(next[i], next[j]) || j < i);
      }
      if (!inside) kept.push_back(next[i]);
    }
    free = std::move(kept);
  }
};

}  // namespace

std::vector<PackedRect> pack_rectangles(const std::vector<double>& width, const std::vector<double>& height,
                                        double page_width, double page_height) {
  const std::size_t n = width.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return width[a] * height[a] > width[b] * height[b]; });
  std::vector<PackedRect> out(n);
  std::vector<Page> pages;
  for (std::size_t i : order) {
    check_deadline("layout");
    const double w = width[i], h = height[i];
    const bool fits = w <= page_width && h <= page_height;
    const bool fits_turned = h <= page_width && w <= page_height;
    if (!fits && !fits_turned) continue;  // page −1
    bool placed = false;
    for (int attempt = 0; attempt < 2 && !placed; ++attempt) {
      if (attempt == 1) pages.push_back(Page{{{0, 0, page_width, page_height}}});
      for (std::size_t p = attempt == 1 ? pages.size() - 1 : 0; p < pages.size() && !placed; ++p) {
        Rect a{}, b{};
        double sa = std::numeric_limits<double>::infinity(), sb = sa;
        const bool fa = fits && pages[p].find(w, h, a, sa);
        const bool fb = fits_turned && pages[p].find(h, w, b, sb);
        if (!fa && !fb) continue;
        const bool turn = fb && (!fa || sb < sa);
        const Rect& r = turn ? b : a;
        pages[p].place(r);
        out[i] = {static_cast<int>(p), r.x, r.y, turn};
        placed = true;
      }
    }
  }
  return out;
}

}  // namespace qc
