#pragma once
/// \file split_mesh.h
/// Cutting a triangle mesh open along a set of its edges.

#include <functional>
#include <vector>

#include "core/types.h"

namespace qc {

/// Result of split_along_edges.
struct SplitMesh {
  std::vector<Tri> F;       ///< the triangles on the new vertices
  std::vector<int> origin;  ///< per new vertex, the old vertex it copies
};

/// Splits a manifold triangle mesh along the marked edges: around every vertex, the triangles
/// are grouped into fans that meet across unmarked edges, and each fan gets its own copy of the
/// vertex. A slit's interior end (one marked edge) is not split; both sides of a marked edge end
/// up as boundary. O(F α(F)).
/// \param F the triangles
/// \param is_cut (a, b) → true if the edge between vertices a and b is to be cut (symmetric)
SplitMesh split_along_edges(const std::vector<Tri>& F, const std::function<bool(int, int)>& is_cut);

/// Connected components of triangles (through shared edges): component id per triangle, and
/// the number of components.
std::vector<int> triangle_components(const std::vector<Tri>& F, int& count);

}  // namespace qc
