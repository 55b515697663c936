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

/// The mean-value system of tutte_embedding for some vertices only: each vertex with `free[v]`
/// set moves to the weighted mean of its neighbours (Floater's weights from the 3D triangles),
/// the others stay where `uv` has them. With the held vertices around a convex region, the
/// free ones inside it turn no triangle over.
///
/// \param mesh any triangle mesh, any length unit
/// \param uv #V 2D positions; the free ones are replaced
/// \param free #V flags
/// 	hrows SolverError if a free vertex is in no triangle, the sizes differ or the system is
/// singular
void mean_value_layout(const Mesh& mesh, std::vector<Vec2>& uv, const std::vector<char>& free);

}  // namespace qc
