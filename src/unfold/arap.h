#pragma once
/// \file arap.h
/// As-rigid-as-possible parameterisation (Liu, Zhang, Xu, Gotsman, Gortler 2008), local/global.

#include <vector>

#include "core/types.h"
#include "mesh/mesh.h"

namespace qc {

/// Options of `arap`.
struct ArapOptions {
  int max_iterations = 50;  ///< local/global rounds at most
  /// Stop when one round lowers the energy by less than this fraction of it.
  double relative_tolerance = 1e-6;
  /// Hold every boundary vertex (of every loop) where `initial` has it (instead of one
  /// vertex): the interior moves towards an isometry while the outline, and so every boundary
  /// edge's length, stays exactly as given (after a boundary-exact map such as BFF's).
  bool hold_boundary = false;
  /// With hold_boundary: boundary vertices that move all the same (e.g. where the outline
  /// was changed and should relax with the inside). Vertex indices; others are ignored.
  std::vector<int> released;
};

/// What one `arap` run did.
struct ArapReport {
  int iterations = 0;         ///< local/global rounds run
  double initial_energy = 0;  ///< energy of the initial map with its best rotations, length²
  double energy = 0;          ///< energy of the result, length²
};

/// Improves a flattening towards an isometry.
///
/// Minimises E = ½ Σ_t Σ_edges cot θ ‖(u_i − u_j) − R_t (x_i − x_j)‖² over the positions u and
/// one rotation R_t per triangle, where x are the triangle's own 3D edge vectors in a plane and
/// θ the 3D angle opposite the edge. Local step: each R_t is the rotation closest to the
/// triangle's cotangent-weighted cross-covariance (closed form in 2D). Global step: the
/// positions from L u = b with the cotangent Laplacian L, one vertex (or with hold_boundary
/// every boundary loop) held at its initial position; L is factorised once and reused in every
/// round. The result is at true size (no scaling), moved so its vertex centroid is at the origin
/// and its principal axis on x.
///
/// \param mesh a topological disk or a disk with holes (a ring: the global step needs no disk):
///        #V positions, #F counter-clockwise triangles, any length unit
/// \param initial #V 2D positions to start from, counter-clockwise (e.g. the best conformal map);
///        its scale does not matter much, the first global step sets it
/// \param report optional: rounds and energies
/// \return #V 2D positions in the mesh's length unit
/// \throws SolverError if the mesh is not of genus 0 with a boundary or `initial` has the wrong
///         size
std::vector<Vec2> arap(const Mesh& mesh, const std::vector<Vec2>& initial,
                       const ArapOptions& options = {}, ArapReport* report = nullptr);

}  // namespace qc
