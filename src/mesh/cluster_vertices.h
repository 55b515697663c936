#pragma once
/// \file cluster_vertices.h
/// A coarse copy of a large mesh by vertex clustering on a uniform grid (Rossignac and Borrel
/// 1993), with the map from each face to the coarse face it became: what a coarse-to-fine
/// segmentation needs to carry regions back.

#include <vector>

#include "mesh/mesh.h"

namespace qc {

/// A mesh clustered down, and where its faces went.
struct ClusteredMesh {
  /// The coarse mesh: one vertex per cluster, at the mean of its vertices; its faces are the
  /// input's faces whose three corners fell into three different clusters, once per triangle,
  /// oriented as the first such face, and only while every edge keeps at most two faces running
  /// opposite ways (so the coarse mesh has no non-manifold or inconsistently oriented edge).
  Mesh mesh;
  /// #F of the input: the coarse face it became, or −1 where it collapsed (two corners in one
  /// cluster) or was left out to keep the coarse mesh's edges clean.
  std::vector<int> face_of;
  /// One unit normal per coarse face: that of the input faces it stands for (their area vectors
  /// summed), which follows the surface better than the coarse triangle's own (the means of
  /// neighbouring clusters make a rougher surface than the one they sample).
  std::vector<Vec3> normal;
  /// The grid's cell size, in the mesh's units.
  double cell = 0;
};

/// Clusters the vertices of `mesh` on a grid whose cell size is chosen so that about
/// `target_faces` faces remain (one estimate from the surface area, corrected once by the count
/// it gives). A cluster is the vertices of one cell that are connected through edges inside the
/// cell, so the two sides of a thin wall in one cell stay apart. O(F) time and memory.
/// \pre `mesh` as read_mesh leaves it (distinct corners, finite positions); 0 < target_faces
///   (at most 2²⁰ are used).
/// A mesh with no more than target_faces faces, or one whose grid would hold more than 2²¹
/// clusters (a dust of tiny components), is returned unchanged (face_of the identity, cell 0).
ClusteredMesh cluster_vertices(const Mesh& mesh, int target_faces);

}  // namespace qc
