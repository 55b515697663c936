// The thesis's marching method (§3.4.1–3.4.2), written as the thesis describes it, bounded so
// that it cannot run away. Kept for comparison: docs/benchmarks.md shows why it is not the
// default.
#include "seams/marching.h"

#include <Eigen/Dense>
#include <cmath>

#include "quadric/project.h"

namespace qc {

bool OrientedBox::contains(const Vec3& p) const {
  const Vec3 d = mul_transposed(axes, p - center);
  for (int k = 0; k < 3; ++k)
    if (std::abs(d[k]) > half_extent[k]) return false;
  return true;
}

OrientedBox oriented_box(const std::vector<Vec3>& points, double scale) {
  OrientedBox box;
  if (points.empty()) return box;
  Vec3 c{0, 0, 0};
  for (const Vec3& p : points) c = c + p;
  c = (1.0 / static_cast<double>(points.size())) * c;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) {
    const Eigen::Vector3d d(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
    C += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) box.axes[i][k] = es.eigenvectors()(i, k);
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& p : points) {
    const Vec3 d = mul_transposed(box.axes, p - c);
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], d[k]), hi[k] = std::max(hi[k], d[k]);
  }
  box.center = c + mul(box.axes, 0.5 * (lo + hi));
  for (int k = 0; k < 3; ++k) box.half_extent[k] = 0.5 * scale * (hi[k] - lo[k]) + 1e-12;
  return box;
}

namespace {

double sign_of(double v) { return v < 0 ? -1.0 : 1.0; }

/// Algorithm 3.1: pull p onto both surfaces.
bool find_start(const CanonicalQuadric& a, const CanonicalQuadric& b, Vec3& p, double tolerance) {
  const Quadric fa = a.to_quadric().normalized(), fb = b.to_quadric().normalized();
  for (double lambda = 0; lambda <= 4; lambda += 1) {
    // The pencil Q = P_a + λ P_b replaces P_a when the plain iteration stalls (λ = 1, 2, ...);
    // it has no canonical form at hand, so its feet come from Newton's method.
    Quadric qa = fa;
    for (int i = 0; i < 10; ++i) qa.c[i] += lambda * fb.c[i];
    auto foot_a = [&](const Vec3& x) {
      return lambda == 0 ? project_to_quadric(a, x) : project_to_quadric_newton(qa, x, x);
    };
    Vec3 x = p;
    for (int it = 0; it < 50; ++it) {
      const Vec3 pa = foot_a(x), pb = project_to_quadric(b, x);
      if (distance(x, pa) + distance(x, pb) < tolerance) {
        p = x;
        return true;
      }
      const Vec3 dir = 0.5 * (pa + pb) - x;
      const double sa = sign_of(qa.value(x)), sb = sign_of(fb.value(x));
      Vec3 y = x;
      // Walk along dir until both surfaces' signs have flipped (at most 8 steps).
      for (int k = 0; k < 8; ++k) {
        y = y + dir;
        if (sign_of(qa.value(y)) != sa && sign_of(fb.value(y)) != sb) break;
      }
      x = y;
    }
  }
  return false;
}

}  // namespace

MarchResult march_intersection(const CanonicalQuadric& a, const CanonicalQuadric& b,
                               const Vec3& start, double step, int max_steps,
                               const OrientedBox& box_a, const OrientedBox& box_b, double ratio) {
  MarchResult out;
  Vec3 p = start;
  if (!find_start(a, b, p, 1e-3 * step)) {
    out.failure = "no start point";
    return out;
  }
  const Quadric fa = a.to_quadric(), fb = b.to_quadric();
  const Vec3 first = p;
  out.curve.push_back(p);
  bool left = false;
  for (out.steps = 0; out.steps < max_steps; ++out.steps) {
    const Vec3 na = fa.gradient(p), nb = fb.gradient(p);
    Vec3 t = cross((1 / norm(na)) * na, (1 / norm(nb)) * nb);
    const double tl = norm(t);
    if (!(tl > 0)) {
      out.failure = "tangent surfaces";
      return out;
    }
    p = p + (step / tl) * t;
    p = (1.0 / 3.0) * (p + project_to_quadric(a, p) + project_to_quadric(b, p));
    if (distance(p, first) > 2 * step) left = true;
    if (left && distance(p, first) < step) break;
    out.curve.push_back(p);
  }
  if (out.steps >= max_steps) {
    out.failure = "did not close";
    return out;
  }
  double total = 0, in_a = 0, in_b = 0;
  for (std::size_t i = 0; i < out.curve.size(); ++i) {
    const Vec3& u = out.curve[i];
    const Vec3& v = out.curve[(i + 1) % out.curve.size()];
    const double l = distance(u, v);
    total += l;
    const Vec3 mid = 0.5 * (u + v);
    if (box_a.contains(mid)) in_a += l;
    if (box_b.contains(mid)) in_b += l;
  }
  if (!(total > 0) || in_a < ratio * total || in_b < ratio * total) {
    out.failure = "wrong branch";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace qc
