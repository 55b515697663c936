#pragma once
/// \file mesh_facts.h
/// Per-face geometry and global topology of a mesh, computed once in O(F).

#include <vector>

#include "core/types.h"
#include "mesh/adjacency.h"
#include "mesh/mesh.h"

namespace qc {

/// Topology of one connected component (faces connected across shared edges).
struct ComponentFacts {
  int faces = 0;
  int vertices = 0;
  int edges = 0;
  int boundary_loops = 0;
  int euler = 0;  ///< χ = V − E + F
  int genus = 0;  ///< g = (2 − χ − b) / 2 for an orientable surface with b boundary loops
};

/// Everything later stages ask of a mesh, in the mesh's own units.
struct MeshFacts {
  std::vector<double> face_area;    ///< #F areas
  std::vector<Vec3> face_normal;    ///< #F unit normals (zero vector for a zero-area face)
  std::vector<Vec3> face_centroid;  ///< #F centroids
  FaceAdjacency adjacency;          ///< face across each edge
  std::vector<int> face_component;  ///< #F component index, components numbered in face order
  std::vector<ComponentFacts> components;
  /// Boundary loops as vertex index cycles, in the order of the border edges' direction.
  std::vector<std::vector<int>> boundary_loops;
  double area = 0;  ///< total area
  Vec3 bbox_min{}, bbox_max{};
  /// σ (thesis Fig. 3.2): mean over all interior edges of D_ij = |a b| + |b c|, with a, c the
  /// centroids of the two faces and b the midpoint of their shared edge. 0 if there is none.
  double sigma = 0;
  int genus_total() const;  ///< sum of the components' genera
};

/// Computes the facts of a triangle mesh in O(F).
/// \pre every face has three distinct vertex indices in range (true after read_mesh).
MeshFacts compute_mesh_facts(const Mesh& mesh);

/// The sum of the triangles' areas (the mesh's units squared; NaN if a point is not finite).
double surface_area(const Mesh& mesh);

}  // namespace qc
