#pragma once
/// \file flatten_pieces.h
/// Every piece of a model flattened at true size, with no flips and no overlaps: pieces whose
/// best flattening still overlaps are split along a short cut and flattened again.

#include <string>
#include <vector>

#include "cut/pieces.h"
#include "unfold/choose.h"
#include "unfold/method.h"

namespace qc {

/// Parameters of flatten_pieces.
struct FlattenOptions {
  UnfoldMethod method = UnfoldMethod::best;
  UnfoldOptions unfold;
  int max_splits = 24;  ///< per original piece; beyond this the overlap is reported, not fixed
  /// A flattening whose relative boundary-length error exceeds this is split too (its edges
  /// would not glue to their partners).
  double max_boundary_error = 1e-3;
};

/// The flattening of one piece.
struct FlatPiece {
  /// #V 2D positions at true size in the pieces' length unit (normalised): a length on paper
  /// equals the 3D length (BFF and ARAP by construction; LSCM and ABF++ scaled so the boundary's
  /// total length is the 3D one).
  std::vector<Vec2> uv;
  UnfoldMethod method = UnfoldMethod::lscm;
  UnfoldQuality quality;
  int splits = 0;        ///< how many split cuts made this piece from its original
  int original = -1;     ///< index of the piece it came from in the input PieceSet
};

/// Pieces after splitting, and their flattenings (same order).
struct FlatSet {
  PieceSet pieces;
  std::vector<FlatPiece> flat;
};

/// Flattens every piece with the chosen method; a piece whose flattening has a flipped
/// triangle, a self-overlapping outline, or a boundary-length error above max_boundary_error is split in two along the shortest path of its edges
/// between two boundary points at least a quarter of its boundary apart (a new cut, rule "split", both sides
/// tagged) and each half is flattened again, up to max_splits times. Pieces are independent,
/// so they run in parallel; results do not depend on the thread count.
FlatSet flatten_pieces(const PieceSet& pieces, const FlattenOptions& options = {});

}  // namespace qc
