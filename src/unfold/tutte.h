#pragma once
/// \file tutte.h
/// Tutte's barycentric embedding of a disk (Tutte 1963; Floater 1997): the map that is
/// one-to-one whatever the triangles look like.

#include <vector>

#include "core/types.h"
#include "mesh/mesh.h"

namespace qc {

/// Maps a disk-shaped mesh into the plane one-to-one: the boundary loop onto a circle, spaced
/// by its 3D edge lengths (circumference = the 3D boundary length), and every interior vertex
/// at the mean of its neighbours weighted by Floater's mean value weights
/// w_ij = (tan(α_ij/2) + tan(β_ij/2)) / |x_i − x_j| (α, β: the angles at i on either side of
/// edge ij; one sparse LU factorisation, the system not being symmetric). With all weights
/// positive and the boundary convex, no triangle turns over (Floater 2003); a triangle whose
/// three corners all lie on the boundary is still a proper triangle of the circle. The weights
/// reproduce a flat piece exactly when its boundary is held in place (Floater 2003), and a
/// curved piece is far less squeezed than with uniform weights; angles and areas are still not
/// kept: this is the chart of last resort, for a piece of mesh whose conformal map (lscm) folds.
///
/// \param mesh a topological disk: #V positions, #F counter-clockwise triangles, any length unit
/// \return #V 2D positions in the same unit, counter-clockwise (positive area)
/// \throws SolverError if the mesh is not a disk or the system is singular
std::vector<Vec2> tutte_embedding(const Mesh& mesh);

}  // namespace qc
