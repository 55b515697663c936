#include "cut/stretch_rules.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "quadric/chart.h"
#include "quadric/curvature.h"

namespace qc {

namespace {

constexpr double kPi = std::numbers::pi;

/// The ellipsoid q with its canonical axes turned so that axis `k` (0, 1, 2) becomes z; the
/// frame stays right-handed (x, y, z a cyclic turn of the old axes).
CanonicalQuadric with_z_axis(const CanonicalQuadric& q, int k) {
  CanonicalQuadric t = q;
  for (int i = 0; i < 3; ++i) {
    const int from = (k + 1 + i) % 3;  // new axis i is old axis k + 1 + i: z = old k
    for (int row = 0; row < 3; ++row) t.rotation[row][i] = q.rotation[row][from];
    t.axes[i] = q.axes[from];
  }
  return t;
}

/// Linear interpolation of v at weighed height w in the cumulative table (W[i] at v[i]).
double v_at(const std::vector<double>& W, const std::vector<double>& v, double w) {
  const auto it = std::lower_bound(W.begin(), W.end(), w);
  if (it == W.begin()) return v.front();
  if (it == W.end()) return v.back();
  const std::size_t i = static_cast<std::size_t>(it - W.begin());
  const double span = W[i] - W[i - 1];
  const double t = span > 0 ? (w - W[i - 1]) / span : 0.5;
  return v[i - 1] + t * (v[i] - v[i - 1]);
}

}  // namespace

double strip_strain(double gaussian_curvature, double width) {
  return std::abs(gaussian_curvature) * width * width / 8;
}

double cap_strain(double gaussian_curvature, double radius) {
  return std::abs(gaussian_curvature) * radius * radius / 4;
}

double gore_strain(const CanonicalQuadric& q, const std::vector<Vec2>& uv, int gores) {
  const Quadric f = q.to_quadric();
  const double alpha = 2 * kPi / std::max(gores, 1);
  double worst = 0;
  for (const Vec2& p : uv) {
    const double K = gaussian_curvature(f, from_uv(q, p));
    worst = std::max(worst, strip_strain(K, alpha * chart_speeds(q, p)[0]));
  }
  return worst;
}

int gores_for_strain(const CanonicalQuadric& q, const std::vector<Vec2>& uv, double strain,
                     int max_gores) {
  // Strain falls with the square of the gore count: solve from one count, then check upwards.
  const double at_one = gore_strain(q, uv, 1);
  if (!(strain > 0) || !std::isfinite(at_one)) return max_gores;
  int n = std::clamp(static_cast<int>(std::ceil(std::sqrt(at_one / strain))), 1, max_gores);
  while (n < max_gores && gore_strain(q, uv, n) > strain) ++n;
  return n;
}

CanonicalQuadric gore_frame(const CanonicalQuadric& q, const std::vector<Vec3>& points,
                            const std::vector<std::vector<Vec3>>& loops) {
  if (q.type != QuadricType::ellipsoid || q.axes.size() != 3 || points.empty()) return q;
  auto strain_of = [&](const CanonicalQuadric& c) {
    std::vector<Vec2> uv;
    uv.reserve(points.size());
    for (const Vec3& p : points) uv.push_back(to_uv(c, p));
    return gore_strain(c, uv, 12);
  };
  const double own = strain_of(q);
  CanonicalQuadric best = q;
  double best_strain = 0.75 * own;
  auto windings = [&](const CanonicalQuadric& c) {
    std::vector<long> w;
    for (const auto& loop : loops) {
      double total = 0;
      for (std::size_t i = 0; i < loop.size(); ++i)
        total += wrap_angle(to_uv(c, loop[(i + 1) % loop.size()])[0] - to_uv(c, loop[i])[0]);
      w.push_back(std::lround(std::abs(total) / (2 * kPi)));
    }
    return w;
  };
  const std::vector<long> own_windings = windings(q);
  for (int k = 0; k < 2; ++k) {  // axis 2 is q's own z
    const CanonicalQuadric t = with_z_axis(q, k);
    if (windings(t) != own_windings) continue;
    const double s = strain_of(t);
    if (s < best_strain) best = t, best_strain = s;
  }
  return best;
}

std::vector<double> levels_for_strain(const CanonicalQuadric& q, const std::vector<Vec2>& uv,
                                      double v_lo, double v_hi, const std::vector<double>& poles,
                                      double strain, int max_levels) {
  if (!(v_hi > v_lo) || uv.empty() || !(strain > 0)) return {};
  // Per v bin: the largest √|K| and |∂X/∂v| of the region's points in it.
  const int bins = 128;
  const double dv = (v_hi - v_lo) / bins;
  std::vector<double> root_k(bins, -1), speed(bins, 0);
  const Quadric f = q.to_quadric();
  for (const Vec2& p : uv) {
    const int b = std::clamp(static_cast<int>((p[1] - v_lo) / dv), 0, bins - 1);
    root_k[b] = std::max(root_k[b], std::sqrt(std::abs(gaussian_curvature(f, from_uv(q, p)))));
    speed[b] = std::max(speed[b], chart_speeds(q, p)[1]);
  }
  // Bins without a point take the nearest bin's figures (the band between two sampled rings).
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < bins; ++i) {
      const int b = pass == 0 ? i : bins - 1 - i, prev = pass == 0 ? b - 1 : b + 1;
      if (root_k[b] < 0 && prev >= 0 && prev < bins && root_k[prev] >= 0)
        root_k[b] = root_k[prev], speed[b] = speed[prev];
    }
  std::vector<double> W{0}, V{v_lo};
  for (int b = 0; b < bins; ++b) {
    W.push_back(W.back() + std::max(root_k[b], 0.0) * speed[b] * dv);
    V.push_back(v_lo + (b + 1) * dv);
  }
  const double total = W.back();
  bool cap_lo = false, cap_hi = false;
  for (double p : poles) {
    const double tol = 1e-3 * (v_hi - v_lo);
    if (std::abs(p - v_lo) <= tol)
      cap_lo = true;
    else if (std::abs(p - v_hi) <= tol)
      cap_hi = true;
  }
  const int caps = cap_lo + cap_hi;
  // Bands of weighed height y and caps of y / √2 (the same strain): the fewest bands with
  // caps · 2√strain + bands · 2√(2 strain) ≥ total, then the height shared out evenly.
  const double band = 2 * std::sqrt(2 * strain), cap = 2 * std::sqrt(strain);
  if (total <= (caps > 0 ? cap : band)) return {};
  const int n_bands =
      std::max(caps > 0 ? 0 : 1, static_cast<int>(std::ceil((total - caps * cap) / band - 1e-9)));
  const double y = total / (n_bands + caps / std::sqrt(2.0)), x = y / std::sqrt(2.0);
  std::vector<double> segments;
  if (cap_lo) segments.push_back(x);
  segments.insert(segments.end(), n_bands, y);
  if (cap_hi) segments.push_back(x);
  std::vector<double> cuts;
  double w = 0;
  for (std::size_t k = 0; k + 1 < segments.size(); ++k) cuts.push_back(w += segments[k]);
  std::vector<double> levels;
  for (double c : cuts)
    if (c > 0 && c < total) levels.push_back(v_at(W, V, c));
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  if (static_cast<int>(levels.size()) > max_levels) {
    // Too many for the rule: as many, evenly spread over the weighed height.
    levels.clear();
    for (int k = 1; k <= max_levels; ++k)
      levels.push_back(v_at(W, V, total * k / (max_levels + 1)));
  }
  return levels;
}

}  // namespace qc
