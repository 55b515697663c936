#pragma once
/// \file bff.h
/// Boundary First Flattening (Sawhney & Crane 2017) with the boundary scale factor u = 0.

#include <vector>

#include "core/types.h"
#include "mesh/mesh.h"

namespace qc {

/// Options of `bff`.
struct BffOptions {
  /// The boundary curve is closed by Newton steps on its tangent angles until the gap between
  /// its ends is at most this fraction of its length.
  double closure_tolerance = 1e-14;
  int max_closure_iterations = 20;
};

/// Flattens a disk-shaped piece so that every boundary edge keeps its 3D length exactly and the
/// interior is (discretely) conformal.
///
/// With target scale factor u = 0 on the boundary: solve L_II u_I = −K_I for the interior
/// scale factors (L the cotangent Laplacian, K the angle defects), read off the boundary
/// curvature k̃ = k + (L u)_B (the discrete Dirichlet-to-Neumann map), lay out the boundary as a
/// polygon with the 3D edge lengths and turning angles k̃, close it by the smallest
/// length-weighted change of its tangent angles (lengths untouched), and extend both
/// coordinates harmonically into the interior. One Cholesky factorisation of L_II, reused for
/// all three solves. docs/unfold.md gives the derivation. The result is moved so its vertex
/// centroid is at the origin and its principal axis on x; it is not scaled.
///
/// \param mesh a topological disk: #V positions, #F counter-clockwise triangles, any length unit
/// \return #V 2D positions in the same length unit, counter-clockwise
/// \throws SolverError if the mesh is not a disk or the boundary curve cannot be closed
std::vector<Vec2> bff(const Mesh& mesh, const BffOptions& options = {});

/// The log scale factors u of the conformal flattening whose boundary keeps its 3D lengths
/// (the first step of `bff`: L_II u_I = −K_I, u = 0 on the boundary). A length near a vertex
/// is multiplied by about e^u on paper, so the interior vertex of largest |u| is where the
/// piece's curvature makes its flattening stretch most: the place a dart should reach.
/// \param mesh a topological disk, #V positions, #F triangles
/// \return #V values, 0 on the boundary
/// \throws SolverError if the mesh is not a disk or the system is singular
std::vector<double> bff_scale_factors(const Mesh& mesh);

}  // namespace qc
