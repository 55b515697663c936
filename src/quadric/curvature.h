#pragma once
/// \file curvature.h
/// Gaussian curvature of a quadric surface at a point.

#include "core/types.h"
#include "quadric/quadric.h"

namespace qc {

/// The Gaussian curvature K of the surface f = 0 at a point p on it, in 1 / (f's length unit)²:
/// K = ∇fᵀ adj(H) ∇f / |∇f|⁴ with H the Hessian 2A and adj its adjugate (the implicit-surface
/// formula; Goldman, "Curvature formulas for implicit curves and surfaces", CAGD 2005). Positive
/// on ellipsoids and two-sheet hyperboloids, negative on one-sheet hyperboloids and saddles, 0
/// on cones, cylinders and planes. The sign does not depend on the sign of f.
/// Precondition: p lies on the surface (off it, the value is that of the level set through p).
/// Returns 0 where ∇f = 0 (a cone's apex, a singular point).
double gaussian_curvature(const Quadric& f, const Vec3& p);

}  // namespace qc
