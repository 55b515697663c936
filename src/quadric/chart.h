#pragma once
/// \file chart.h
/// (u, v) parametrizations of the quadric types that become paper pieces, and their inverses
/// (the thesis's tables 3.5/3.6 are garbled in the OCR copy; these are derived in
/// docs/quadrics.md).

#include <array>

#include "quadric/classify.h"

namespace qc {

/// Where a chart is defined and where it degenerates.
struct ChartInfo {
  bool periodic_u = false;      ///< u wraps: u and u + 2π are the same point; u ∈ [−π, π)
  double u_min = 0, u_max = 0;  ///< domain of u (±inf where unbounded)
  double v_min = 0, v_max = 0;  ///< domain of v (±inf where unbounded)
  /// Values of v where the whole u line maps to one point (pole, apex, vertex).
  std::vector<double> singular_v;
};

/// True for the types that have a chart: plane, ellipsoid, both hyperboloids, elliptic cone,
/// both paraboloids and the three cylinders.
bool has_chart(QuadricType t);

/// The chart's domain and singular set for this quadric.
/// \throw qc::SolverError if the type has no chart
ChartInfo chart_info(const CanonicalQuadric& q);

/// X(u, v): the point of the chart in the quadric's frame (not the canonical one). With
/// `u_origin` the periodic u is shifted: X(u) = X_canonical(u + u_origin).
///
/// | type | X_canonical(u, v) |
/// |---|---|
/// | plane | (u, v, 0) |
/// | ellipsoid | (a cos v cos u, b cos v sin u, c sin v), v ∈ [−π/2, π/2] |
/// | hyperboloid1 | (a cosh v cos u, b cosh v sin u, c sinh v) |
/// | hyperboloid2 | (a sinh v cos u, b sinh v sin u, ±c cosh v), v ≥ 0, ± the branch |
/// | elliptic_cone | (a v cos u, b v sin u, v) |
/// | elliptic_paraboloid | (a v cos u, b v sin u, v²), v ≥ 0 |
/// | hyperbolic_paraboloid | (a u, b v, u² − v²) |
/// | elliptic_cylinder | (a cos u, b sin u, v) |
/// | hyperbolic_cylinder | (±a cosh u, b sinh u, v), ± the branch |
/// | parabolic_cylinder | (u, v, u²/a²) |
/// \throw qc::SolverError if the type has no chart
Vec3 from_uv(const CanonicalQuadric& q, const Vec2& uv, double u_origin = 0);

/// The inverse of from_uv for a point on the surface (a point off it gets the parameters of a
/// nearby surface point; project first when it matters). Periodic u is returned in [−π, π).
/// \throw qc::SolverError if the type has no chart
Vec2 to_uv(const CanonicalQuadric& q, const Vec3& p, double u_origin = 0);

/// The chart's speeds (|∂X/∂u|, |∂X/∂v|) at (u, v), by central differences (step 10⁻⁶): the
/// surface length per unit of u and of v there.
/// \throw qc::SolverError if the type has no chart
std::array<double, 2> chart_speeds(const CanonicalQuadric& q, const Vec2& uv);

/// u wrapped into [−π, π).
double wrap_angle(double u);

}  // namespace qc
