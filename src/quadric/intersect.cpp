#include "quadric/intersect.h"

#include <algorithm>
#include <cmath>

namespace qc {
namespace {

struct Eval {
  double d1, d2;  // first-order signed distances
  Vec3 n1, n2;    // unit normals
  bool ok;
};

Eval evaluate(const Quadric& f1, const Quadric& f2, const Vec3& x) {
  Eval e{};
  const Vec3 g1 = f1.gradient(x), g2 = f2.gradient(x);
  const double l1 = norm(g1), l2 = norm(g2);
  e.ok = l1 > 0 && l2 > 0;
  if (!e.ok) return e;
  e.d1 = f1.value(x) / l1;
  e.d2 = f2.value(x) / l2;
  e.n1 = (1 / l1) * g1;
  e.n2 = (1 / l2) * g2;
  return e;
}

double size_of(const Eval& e) { return std::max(std::abs(e.d1), std::abs(e.d2)); }

}  // namespace

IntersectionPoint intersect_quadrics(const Quadric& f1, const Quadric& f2, const Vec3& x0,
                                     double tolerance, double max_step, int max_iterations) {
  IntersectionPoint out;
  Vec3 x = x0;
  Eval e = evaluate(f1, f2, x);
  for (int it = 0; it < max_iterations && e.ok; ++it) {
    if (size_of(e) <= tolerance) break;
    // J Jᵀ = [[1, c], [c, 1]] with c = n1·n2 (unit normals).
    const double c = dot(e.n1, e.n2);
    const double det = 1 - c * c;
    Vec3 step;
    if (det > 1e-10) {
      const double a = (e.d1 - c * e.d2) / det, b = (e.d2 - c * e.d1) / det;
      step = -1.0 * (a * e.n1 + b * e.n2);
    } else {
      // Tangent surfaces: move along the mean normal by the mean distance.
      const double s = c >= 0 ? 1.0 : -1.0;
      Vec3 m = e.n1 + s * e.n2;
      const double ml = norm(m);
      if (ml == 0) break;
      m = (1 / ml) * m;
      step = -0.5 * (e.d1 * dot(e.n1, m) + e.d2 * dot(e.n2, m)) * m;
    }
    const double len = norm(step);
    if (len > max_step) step = (max_step / len) * step;
    bool improved = false;
    for (int k = 0; k < 40; ++k) {
      const Vec3 xn = x + step;
      const Eval en = evaluate(f1, f2, xn);
      if (en.ok && size_of(en) < size_of(e)) {
        x = xn;
        e = en;
        improved = true;
        break;
      }
      step = 0.5 * step;
    }
    out.iterations = it + 1;
    if (!improved) break;
  }
  out.point = x;
  out.residual = e.ok ? size_of(e) : INFINITY;
  out.conditioning = e.ok ? norm(cross(e.n1, e.n2)) : 0.0;
  out.converged = e.ok && out.residual <= tolerance;
  return out;
}

}  // namespace qc
