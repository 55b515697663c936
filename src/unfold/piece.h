#pragma once
/// \file piece.h
/// Internal to src/unfold: the disk topology and 3D angles every unfolding method starts from,
/// and the small post-processing steps they share. Plain types only.

#include <array>
#include <vector>

#include "mesh/mesh.h"

namespace qc::unfold_detail {

/// A paper piece checked to be a topological disk (or, by make_holed_piece, a disk with holes),
/// with its 3D corner angles.
struct DiskPiece {
  int vertex_count = 0;
  /// The boundary loop, in the direction that keeps the faces on its left (counter-clockwise
  /// once the piece is laid flat with its outside up). Each boundary vertex appears once.
  std::vector<int> boundary;
  /// #V: position of the vertex in `boundary`, or -1 for an interior vertex or one of `holes`.
  std::vector<int> boundary_index;
  /// The other boundary loops of a piece with holes (make_holed_piece), in the same direction
  /// as `boundary`; empty for a disk. Which loop is the outline on paper is not decided here.
  std::vector<std::vector<int>> holes;
  /// #F by 3: the 3D angle at each corner, radians, in (0, π).
  std::vector<std::array<double, 3>> angle;
  /// #F by 3: cotangent of `angle`.
  std::vector<std::array<double, 3>> cot;
};

/// Checks that `mesh` is one topological disk (manifold, consistently oriented, every vertex
/// used, one boundary loop, Euler characteristic 1, not every face a sliver) and computes its
/// angles; a sliver (is_sliver_triangle) keeps its angles but gets small positive cotangents
/// (10⁻³) instead of unbounded ones.
/// Throws SolverError naming the first failed condition. O(F).
DiskPiece make_disk_piece(const Mesh& mesh);

/// As make_disk_piece, but any number of boundary loops is taken: a piece of genus 0 (Euler
/// characteristic 2 − #loops), such as a ring. For the methods that need no disk (arap, the
/// measure of a map). Throws SolverError naming the first failed condition. O(F).
DiskPiece make_holed_piece(const Mesh& mesh);

/// Sum of the 3D lengths of the boundary edges.
double boundary_length_3d(const Mesh& mesh, const DiskPiece& piece);
/// Sum of the 2D lengths of the boundary edges under `uv`.
double boundary_length_2d(const std::vector<Vec2>& uv, const DiskPiece& piece);

/// Scales `uv` about the origin by s so that its boundary length equals the 3D one.
void scale_to_boundary_length(std::vector<Vec2>& uv, const Mesh& mesh, const DiskPiece& piece);

/// Rigid motion only: moves the vertex centroid to the origin and turns the principal axis of
/// the vertices onto x. Lengths, angles and orientation are unchanged.
void align_rigidly(std::vector<Vec2>& uv);

/// Free-boundary conformal map for the cotangent weights `cot` (#F by 3, one per corner, the
/// weight of the opposite edge): minimises the LSCM energy E_D − A with the two boundary
/// vertices farthest apart in 3D pinned at (0,0) and (their 3D distance, 0). With the 3D
/// cotangents this is LSCM; with those of other angles it lays out triangles of those angles.
/// The result is not scaled or aligned. Throws SolverError if the system is not positive definite.
std::vector<Vec2> conformal_map(const Mesh& mesh, const DiskPiece& piece,
                                const std::vector<std::array<double, 3>>& cot);

}  // namespace qc::unfold_detail
