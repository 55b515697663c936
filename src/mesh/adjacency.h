#pragma once
/// \file adjacency.h
/// Face-to-face adjacency of an indexed triangle mesh, built in O(F) from vertex stars.

#include <array>
#include <vector>

#include "core/types.h"

namespace qc {

/// Which face lies across each edge of each face.
struct FaceAdjacency {
  /// #F by 3: `across[f][k]` is the face across the edge from corner k to corner k+1 of face f,
  /// or -1 where that edge is on the border (or is not a clean two-face edge, see below).
  std::vector<std::array<int, 3>> across;
  /// Number of directed face edges that are not clean: the edge has more than two faces, or its
  /// neighbour runs the same way (inconsistent orientation). Zero on a repaired mesh.
  long long bad_edges = 0;
  /// Number of vertices whose faces do not form one fan (a pinched, non-manifold vertex).
  long long singular_vertices = 0;
};

/// Builds the face adjacency of a triangle mesh with `vertex_count` vertices.
/// \param F #F by 3 triangles, indices in [0, vertex_count), no repeated index within a face.
/// \return adjacency plus counts of non-manifold edges and vertices. O(F) time and memory.
FaceAdjacency build_face_adjacency(int vertex_count, const std::vector<Tri>& F);

/// Connected components of faces linked across edges.
/// \return #F component index per face; components are numbered in order of their first face.
std::vector<int> face_components(const FaceAdjacency& adj);

}  // namespace qc
