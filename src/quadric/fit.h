#pragma once
/// \file fit.h
/// Taubin's quadric fit and the least-squares plane, both from a region's moments.

#include <vector>

#include "quadric/moments.h"
#include "quadric/quadric.h"

namespace qc {

/// Result of fit_quadric.
struct QuadricFit {
  Quadric quadric;  ///< in the frame of the moments; ‖(c1 … c9)‖ = 1
  double lambda = 0;  ///< smallest generalised eigenvalue: ∫f² / ∫|∇f|², ≈ mean squared distance
  bool valid = false;  ///< false when the region does not determine a quadric (N singular:
                       ///< the region is planar or a line), in which case use the plane
};

/// Fits the quadric minimising sᵀMs / sᵀNs (Taubin 1991; thesis §3.2.1.2).
///
/// The constant c0 is eliminated (its optimum is −M_0r s_r / M_00, leaving the Schur complement
/// M' = M_rr − M_r0 M_0r / M_00), and M' s_r = λ N_rr s_r is solved for the smallest λ as a
/// symmetric-definite problem. Before solving, the matrices are rewritten in a frame centred on
/// the region's centroid and scaled to its size, which keeps them well conditioned for small or
/// distant regions; the result is transformed back. N_rr is never inverted when it is singular:
/// `valid` is false instead.
/// \param m moments of the region (area > 0)
QuadricFit fit_quadric(const Moments& m);

/// Taubin's fit constrained to pass through given points: the quadric minimising sᵀMs / sᵀNs
/// among those with f(p_k) = 0 for every listed point (up to `tolerance` relative to the
/// constraint matrix's largest singular value; directions below it count as satisfied).
///
/// Used where two neighbouring regions are tangent along their seam (a capsule's hemisphere and
/// cylinder): the second surface is refitted through the seam points on the first, so the two
/// surfaces really share the curve. `valid` is false when the constrained problem has no
/// non-trivial solution or N is singular on it.
/// \param m moments of the region (area > 0)
/// \param points the points the quadric must contain, in the frame of the moments
QuadricFit fit_quadric_through(const Moments& m, const std::vector<Vec3>& points,
                               double tolerance = 1e-9);

/// Families of quadrics simpler than the general one, each a linear space of coefficients, so
/// that Taubin's fit restricted to one is again a small generalised eigenproblem (`axis` is the
/// family's axis direction where it has one; every family also holds the planes it degenerates
/// to, which the classification then names).
enum class QuadricFamily {
  sphere,             ///< a|x|² + b·x + c (no axis)
  circular_cylinder,  ///< a|x − (x·d)d|² + b·x + c, b ⊥ d: ruled along d
  elliptic_cylinder,  ///< any quadratic form and linear part in the plane ⊥ d, + c: ruled along d
  revolution,  ///< a|x − (x·d)d|² + β(x·d)² + b·x + c: spheroids, cones, hyperboloids and
               ///< paraboloids of revolution about an axis along d
};
const char* to_string(QuadricFamily f);

/// Taubin's fit among the quadrics of one family (sᵀMs / sᵀNs over that linear space, in the
/// same well-conditioned local frame as fit_quadric). `valid` is false when the region does not
/// determine one (no area or extent, a zero axis, a singular system).
/// \param m moments of the region; \param axis the family's axis direction (any length > 0;
/// ignored by `sphere`), in the frame of the moments
QuadricFit fit_quadric_family(const Moments& m, QuadricFamily family, const Vec3& axis = {0, 0, 1});

/// The area-weighted least-squares plane of a region.
struct PlaneFit {
  Vec3 point{};                 ///< area centroid
  Vec3 normal{0, 0, 1};         ///< unit normal (eigenvector of the smallest covariance eigenvalue)
  Vec3 axis_u{1, 0, 0};         ///< in-plane unit axis of largest spread
  Vec3 axis_v{0, 1, 0};         ///< normal × axis_u
  double mean_sq_distance = 0;  ///< ∫ dist² dA / A: the smallest covariance eigenvalue
  Vec3 spread{};                ///< covariance eigenvalues along axis_u, axis_v, normal
};

/// Plane by area-weighted principal component analysis of the region's second moments.
PlaneFit fit_plane(const Moments& m);

/// The plane as a quadric: f(p) = normal · (p − point), so |f| is the distance.
Quadric plane_quadric(const PlaneFit& plane);

}  // namespace qc
