#pragma once
/// \file quadric.h
/// A quadric surface f(x) = 0 as ten coefficients.

#include <array>

#include "core/types.h"

namespace qc {

/// f(x, y, z) = c0 + c1 x + c2 y + c3 z + c4 x² + c5 xy + c6 xz + c7 y² + c8 yz + c9 z².
///
/// Equivalently f(p) = pᵀ A p + bᵀ p + c with A = [[c4, c5/2, c6/2], [c5/2, c7, c8/2],
/// [c6/2, c8/2, c9]], b = (c1, c2, c3), c = c0. The coefficients are in whatever frame the
/// owner documents (the pipeline's is the normalised frame of read_mesh).
struct Quadric {
  std::array<double, 10> c{};

  double value(const Vec3& p) const;
  /// ∇f(p) = 2 A p + b.
  Vec3 gradient(const Vec3& p) const;
  /// The constant Hessian 2A.
  Mat3 hessian() const;
  /// A (the symmetric quadratic part).
  Mat3 quadratic_part() const;
  Vec3 linear_part() const { return {c[1], c[2], c[3]}; }
  double constant_part() const { return c[0]; }
  /// The same surface with ‖(c1 … c9)‖ = 1 and a sign fixed by the first non-zero coefficient
  /// of highest degree, so that equal surfaces have equal coefficients.
  Quadric normalized() const;
};

/// Builds the quadric pᵀ A p + bᵀ p + c (A is symmetrised).
Quadric quadric_from_matrix_form(const Mat3& A, const Vec3& b, double c);

/// The quadric g with g(y) = f(M y + t) for all y (M any 3x3 matrix).
Quadric substitute_affine(const Quadric& f, const Mat3& M, const Vec3& t);

}  // namespace qc
