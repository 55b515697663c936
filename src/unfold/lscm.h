#pragma once
/// \file lscm.h
/// Least squares conformal map (Lévy, Petitjean, Ray, Maillot 2002), free boundary.

#include <vector>

#include "core/types.h"
#include "mesh/mesh.h"

namespace qc {

/// Flattens a disk-shaped piece conformally in the least-squares sense.
///
/// Minimises the conformal energy E_C = E_D − A (Dirichlet energy of (u, v) with the 3D
/// cotangent weights, minus the signed area of the image) with the two boundary vertices that
/// are farthest apart pinned; E_C is invariant under similarities, so the pins only fix the
/// position, rotation and scale of the result, not its shape. The map is then scaled so that
/// the total 2D boundary length equals the total 3D boundary length (the thesis's D compares
/// boundaries at that scale), its vertex centroid moved to the origin and its principal axis
/// turned onto x. One sparse Cholesky factorisation of size 2(#V − 2).
///
/// \param mesh a topological disk: #V positions, #F counter-clockwise triangles, any length unit
/// \return #V 2D positions in the same length unit, counter-clockwise (positive area)
/// \throws SolverError if the mesh is not a disk or the system is singular
std::vector<Vec2> lscm(const Mesh& mesh);

}  // namespace qc
