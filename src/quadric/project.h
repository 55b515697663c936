#pragma once
/// \file project.h
/// Closest points on quadrics (foot points).

#include "quadric/classify.h"
#include "quadric/quadric.h"

namespace qc {

/// The point of the surface closest to p (both in the quadric's frame, not the canonical one).
///
/// In the canonical frame the Lagrange condition x_i = p_i / (1 + λ k_i) reduces the problem to
/// one monotone equation in λ on the interval where all 1 + λ k_i > 0 (central types
/// Σ k_i x_i² = k0), or in μ for the paraboloids (Σ k_i x_i² = z); on that interval the
/// Lagrangian's Hessian is positive definite, so its single root is the global minimum. The root
/// is bracketed and found by safeguarded Newton (at most 200 steps); the case where the minimum
/// sits at an end of the interval (p on an axis, e.g. an ellipsoid's centre) is solved in closed
/// form. The result is polished by Newton on the full Lagrange system if its residual is not at
/// rounding level. Types with no surface (`empty`) return p; `point` returns the point, `line`
/// its foot on the line.
Vec3 project_to_quadric(const CanonicalQuadric& q, const Vec3& p);

/// Foot point on a general quadric by Newton's method on the Lagrange system
/// x − p + λ ∇f(x) = 0, f(x) = 0, started at `start` (bounded: at most `max_iterations` steps,
/// each a damped step that never increases the residual). For points close to the surface;
/// prefer the canonical overload when the type is known.
Vec3 project_to_quadric_newton(const Quadric& f, const Vec3& p, const Vec3& start,
                               int max_iterations = 50);

}  // namespace qc
