#include "quadric/quadric.h"

#include <cmath>

namespace qc {

double Quadric::value(const Vec3& p) const {
  const double x = p[0], y = p[1], z = p[2];
  return c[0] + c[1] * x + c[2] * y + c[3] * z + c[4] * x * x + c[5] * x * y + c[6] * x * z +
         c[7] * y * y + c[8] * y * z + c[9] * z * z;
}

Vec3 Quadric::gradient(const Vec3& p) const {
  const double x = p[0], y = p[1], z = p[2];
  return {c[1] + 2 * c[4] * x + c[5] * y + c[6] * z, c[2] + c[5] * x + 2 * c[7] * y + c[8] * z,
          c[3] + c[6] * x + c[8] * y + 2 * c[9] * z};
}

Mat3 Quadric::quadratic_part() const {
  return {{{c[4], c[5] / 2, c[6] / 2}, {c[5] / 2, c[7], c[8] / 2}, {c[6] / 2, c[8] / 2, c[9]}}};
}

Mat3 Quadric::hessian() const {
  Mat3 h = quadratic_part();
  for (auto& row : h)
    for (double& v : row) v *= 2;
  return h;
}

Quadric Quadric::normalized() const {
  double n = 0;
  for (int i = 1; i < 10; ++i) n += c[i] * c[i];
  n = std::sqrt(n);
  Quadric q = *this;
  if (n == 0) return q;
  // Sign: make the largest-magnitude second-order coefficient positive (or first-order, for a
  // plane) so that the representation is unique.
  int lead = 4;
  for (int i = 5; i < 10; ++i)
    if (std::abs(c[i]) > std::abs(c[lead])) lead = i;
  if (std::abs(c[lead]) <= 1e-12 * n) {
    lead = 1;
    for (int i = 2; i < 4; ++i)
      if (std::abs(c[i]) > std::abs(c[lead])) lead = i;
  }
  const double s = (c[lead] < 0 ? -1.0 : 1.0) / n;
  for (double& v : q.c) v *= s;
  return q;
}

Quadric quadric_from_matrix_form(const Mat3& A, const Vec3& b, double c) {
  Quadric q;
  q.c = {c,
         b[0],
         b[1],
         b[2],
         A[0][0],
         A[0][1] + A[1][0],
         A[0][2] + A[2][0],
         A[1][1],
         A[1][2] + A[2][1],
         A[2][2]};
  return q;
}

Quadric substitute_affine(const Quadric& f, const Mat3& M, const Vec3& t) {
  // f(My + t) = yᵀ (Mᵀ A M) y + (2 Mᵀ A t + Mᵀ b)ᵀ y + (tᵀ A t + bᵀ t + c).
  const Mat3 A = f.quadratic_part();
  const Vec3 b = f.linear_part();
  Mat3 AM{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) AM[i][j] += A[i][k] * M[k][j];
  Mat3 A2{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) A2[i][j] += M[k][i] * AM[k][j];
  const Vec3 At = mul(A, t);
  const Vec3 b2 = mul_transposed(M, 2.0 * At + b);
  const double c2 = dot(t, At) + dot(b, t) + f.c[0];
  return quadric_from_matrix_form(A2, b2, c2);
}

}  // namespace qc
