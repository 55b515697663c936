#pragma once
/// \file intersect.h
/// Points on the intersection of two quadric surfaces, by min-norm Gauss–Newton.

#include "quadric/quadric.h"

namespace qc {

/// Result of intersect_quadrics.
struct IntersectionPoint {
  Vec3 point{};
  /// max(|f1|/|∇f1|, |f2|/|∇f2|) at `point`: first-order distance to the farther surface.
  double residual = 0;
  /// sin of the angle between the two surface normals at `point` (1: perpendicular, 0: tangent).
  double conditioning = 0;
  bool converged = false;  ///< residual reached `tolerance`
  int iterations = 0;
};

/// Moves x0 onto {f1 = 0} ∩ {f2 = 0}: each step x ← x − Jᵀ(JJᵀ)⁻¹F with F the two first-order
/// distances and J their unit gradients (the minimum-norm correction, orthogonal to the curve's
/// tangent ∇f1 × ∇f2), halved while it does not reduce |F|, and at most `max_step` long. Where
/// the normals are nearly parallel (JJᵀ singular) it takes the least-squares step along the
/// mean normal instead. At most `max_iterations` steps: it never runs away.
IntersectionPoint intersect_quadrics(const Quadric& f1, const Quadric& f2, const Vec3& x0,
                                     double tolerance = 1e-12, double max_step = 0.1,
                                     int max_iterations = 50);

}  // namespace qc
