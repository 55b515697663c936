#pragma once
/// \file remove_folds.h
/// Folds out of a piece's 3D triangles: two neighbouring triangles of a piece that turn more
/// than a right angle against each other are no smooth surface that paper can follow, and no
/// flattening maps them without a flip. A lift from a chart leaves such folds where the chart
/// and the surface disagree near the seams.

#include "cut/cut_pieces.h"

namespace qc {

/// What remove_folds did.
struct FoldRepair {
  int folded_before =
      0;  ///< interior edges whose two triangles' normals have a negative dot product
  int folded_after = 0;
  int delaunay_flips = 0;  ///< edges flipped because the angles facing them sum to more than π
  int flips = 0;           ///< edges flipped to undo a fold
  int moves = 0;           ///< interior vertices moved
};

/// Removes folds from `piece.mesh` where it can without touching the piece's boundary.
/// First every interior edge whose facing angles sum to more than π is flipped where its four
/// points lie nearly in one plane (the diagonals within 2 % of their length), as long as the two
/// new triangles agree with their neighbours at least as well as before or with normals within
/// 60° (a Delaunay flip: the thin triangles a lift leaves at a seam become fuller ones, and the
/// flattening's cotangent weights turn positive); each face is looked at once and the two faces
/// of every flip again, at most 4·F + 16 flips. Then, for at most `max_passes` rounds, an
/// interior edge between folded triangles is flipped when that makes the two triangles and their
/// neighbours agree better (the least dot product of neighbouring normals grows); where flips
/// are not enough, an interior vertex of a folded triangle moves to the centroid of its
/// neighbours, with its (u, v), when that is better in the same sense. Boundary vertices and
/// edges, and so every seam and cut point, stay as they are; the vertex count and order do not
/// change. Deterministic; O(F) when there is nothing to flip.
FoldRepair remove_folds(Piece& piece, int max_passes = 8);

}  // namespace qc
