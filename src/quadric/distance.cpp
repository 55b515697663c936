#include "quadric/distance.h"

#include <cmath>

namespace qc {

namespace {

double second_order_norm(const Quadric& q) {
  const auto& c = q.c;
  return std::sqrt(c[4] * c[4] + c[7] * c[7] + c[9] * c[9] +
                   0.5 * (c[5] * c[5] + c[6] * c[6] + c[8] * c[8]));
}

/// Taubin distance with F2 given (it is constant for a quadric); value and gradient share
/// their products.
inline double taubin_distance_f2(const Quadric& q, double F2, const Vec3& p) {
  const auto& c = q.c;
  const double x = p[0], y = p[1], z = p[2];
  const double gx = c[1] + 2 * c[4] * x + c[5] * y + c[6] * z;
  const double gy = c[2] + c[5] * x + 2 * c[7] * y + c[8] * z;
  const double gz = c[3] + c[6] * x + c[8] * y + 2 * c[9] * z;
  // f = c0 + ½ (b·p + ∇f·p) for a quadric (Euler's identity on each degree).
  const double f = c[0] + 0.5 * (c[1] * x + c[2] * y + c[3] * z + gx * x + gy * y + gz * z);
  const double F0 = std::abs(f);
  if (F0 == 0) return 0;
  const double F1 = std::sqrt(gx * gx + gy * gy + gz * gz);
  const double denom = F1 + std::sqrt(F1 * F1 + 4 * F0 * F2);
  return denom > 0 ? 2 * F0 / denom : 0.0;
}

}  // namespace

double taubin_distance(const Quadric& q, const Vec3& p) {
  return taubin_distance_f2(q, second_order_norm(q), p);
}

double triangle_error(const Quadric& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double area = 0.5 * norm(cross(b - a, c - a));
  if (area == 0) return 0;
  const double F2 = second_order_norm(q);
  auto sq = [&](const Vec3& p) {
    const double d = taubin_distance_f2(q, F2, p);
    return d * d;
  };
  const double centroid = sq((1.0 / 3.0) * (a + b + c));
  const double mids = sq(0.5 * (a + b)) + sq(0.5 * (b + c)) + sq(0.5 * (c + a));
  const double verts = sq(a) + sq(b) + sq(c);
  return area * (27.0 * centroid + 8.0 * mids + 3.0 * verts) / 60.0;
}

double region_error(const Mesh& mesh, const Quadric& q, const std::vector<int>& faces,
                    const std::vector<double>& weights) {
  double err = 0, area = 0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Tri& t = mesh.F[faces[i]];
    const Vec3 &a = mesh.V[t[0]], &b = mesh.V[t[1]], &c = mesh.V[t[2]];
    const double w = weights.empty() ? 1.0 : weights[i];
    err += w * triangle_error(q, a, b, c);
    area += w * 0.5 * norm(cross(b - a, c - a));
  }
  return area > 0 ? err / area : 0.0;
}

}  // namespace qc
