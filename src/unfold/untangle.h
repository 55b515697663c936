#pragma once
/// \file untangle.h
/// Undoing the flipped triangles of a flat map where they are: the vertices around them laid
/// out again by Tutte's mean-value system, the rest of the map (and its boundary) held.

#include <vector>

#include "core/types.h"
#include "mesh/mesh.h"

namespace qc {

/// What untangle_flips did.
struct UntangleResult {
  int flipped_before = 0;  ///< triangles of non-positive area in the map given
  int flipped_after = 0;   ///< in the map returned (0 when untangled; else the map is unchanged)
  int moved = 0;           ///< vertices laid out again
  int rings = 0;           ///< rings of neighbours around the flipped triangles that were freed
};

/// Lays out again the interior vertices within k rings of the flipped triangles of `uv`
/// (k = 1, 2, 4, … up to `max_rings`, the first k that leaves no triangle flipped), each at the
/// mean-value mean of its neighbours (mean_value_layout), every other vertex held: boundary
/// vertices never move, so the outline and the boundary lengths stay exactly as they were. A
/// map that still flips with every k is returned unchanged. Stretch rises where the vertices
/// move (measure it after).
///
/// \param mesh a topological disk, counter-clockwise triangles
/// \param uv #V 2D positions, counter-clockwise; replaced when untangled
/// \param max_rings the widest neighbourhood tried, in rings of edges (≥ 1)
/// \throws SolverError if the mesh is not a disk
UntangleResult untangle_flips(const Mesh& mesh, std::vector<Vec2>& uv, int max_rings = 16);

}  // namespace qc
