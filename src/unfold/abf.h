#pragma once
/// \file abf.h
/// Angle Based Flattening, ABF++ (Sheffer, Lévy, Mogilnitsky, Bogomyakov 2005).

#include <vector>

#include "core/types.h"
#include "mesh/mesh.h"

namespace qc {

/// Options of `abf_plus_plus`.
struct AbfOptions {
  int max_iterations = 20;  ///< Newton steps at most
  /// Converged when every constraint residual and every Lagrangian gradient component divided
  /// by its corner's weight 2/β² is at most this, in radians. 1e-6 changes the laid-out lengths
  /// by about that fraction (0.3 µm on a 300 mm piece); Newton's next step would reach ~1e-12.
  double tolerance = 1e-6;
};

/// What one `abf_plus_plus` run did.
struct AbfReport {
  int iterations = 0;      ///< Newton steps taken
  int factorizations = 0;  ///< of the reduced system (the other steps reused the last one)
  double residual = 0;     ///< final residual in radians (see AbfOptions::tolerance)
  bool converged = false;  ///< residual ≤ tolerance within max_iterations
};

/// Flattens a disk-shaped piece by optimising its 2D angles, then lays out the triangles.
///
/// Angles: minimise Σ_c (α_c − β_c)² / β_c² over the corner angles α, where β are the 3D angles
/// (scaled at each interior vertex to sum to 2π), subject to: each triangle's angles sum to π;
/// at each interior vertex the angles sum to 2π and the wheel condition
/// Σ log sin α_next − Σ log sin α_prev = 0 holds. Newton's method on the Lagrangian, whose
/// Hessian in α is diagonal; each step is solved with ABF++'s block elimination (angles, then
/// triangle multipliers, both diagonal), leaving one sparse Cholesky factorisation of the
/// 2·#interior-vertices vertex-constraint system, on a pattern analysed once. The step after a
/// freshly factorised one reuses that factorisation (a simplified Newton step), and reuse goes
/// on while each such step cuts the residual at least fourfold; otherwise the next step
/// factorises anew. Steps are halved while an angle would leave (0, π).
///
/// Positions: each triangle's angles moved to sum to π exactly (least weighted change, a no-op
/// at convergence), then the free-boundary conformal (LSCM) system with their cotangents, whose
/// minimiser lays out triangles with exactly those angles when they are consistent; then scaled so
/// that the total boundary length equals the 3D one, centred and turned to its principal axis (as
/// `lscm`). The positions are computed from the last angles even when Newton stopped at
/// max_iterations (report->converged tells).
///
/// \param mesh a topological disk: #V positions, #F counter-clockwise triangles, any length unit
/// \param report optional: Newton steps, factorisations and residual
/// \return #V 2D positions in the same length unit, counter-clockwise
/// \throws SolverError if the mesh is not a disk or a linear system is singular
std::vector<Vec2> abf_plus_plus(const Mesh& mesh, const AbfOptions& options = {},
                                AbfReport* report = nullptr);

}  // namespace qc
