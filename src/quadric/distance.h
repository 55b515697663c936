#pragma once
/// \file distance.h
/// Approximate point-to-quadric distance and the per-triangle and per-region errors built on
/// it (thesis §3.2.1.1, after Yan et al. 2006 and Taubin 1994).

#include <vector>

#include "mesh/mesh.h"
#include "quadric/quadric.h"

namespace qc {

/// Taubin's second-order approximate distance from p to {f = 0}: the positive root d of
/// F0 − F1 d − F2 d² = 0 with F0 = |f(p)|, F1 = |∇f(p)| and F2 the (constant) weighted norm
/// √(c4² + c7² + c9² + (c5² + c6² + c8²)/2) of the second-order part, computed as
/// 2F0 / (F1 + √(F1² + 4 F0 F2)). A lower bound of the Euclidean distance, never infinite; it
/// equals |f|/|∇f| for a plane and is invariant to scaling f. (Yan et al. print the F1 and F2
/// roles swapped; this is the corrected form.)
double taubin_distance(const Quadric& q, const Vec3& p);

/// d(t, P): ∫ δ² dA over triangle (a, b, c), δ = taubin_distance, by the degree-3 seven-point
/// rule (centroid 27/60, edge midpoints 8/60 each, vertices 3/60 each, times the area). This is
/// the thesis's "mean of δ² over sample points, times the area" with fixed sample points.
double triangle_error(const Quadric& q, const Vec3& a, const Vec3& b, const Vec3& c);

/// E'(R, P) = Σ w_t d(t, P) / Σ w_t A_t over the listed faces (weights empty = all 1): the
/// area-normalised mean squared distance, in (mesh units)².
double region_error(const Mesh& mesh, const Quadric& q, const std::vector<int>& faces,
                    const std::vector<double>& weights = {});

}  // namespace qc
