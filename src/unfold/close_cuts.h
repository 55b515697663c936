#pragma once
/// \file close_cuts.h
/// Cuts that were only made so that a piece could be flattened as a disk, closed again where
/// their two sides lie on each other on paper: a flat ring keeps its hole instead of a slit.

#include "unfold/flatten_pieces.h"

namespace qc {

/// Closes every cut whose two sides are on one piece and lie on each other both on paper and in
/// 3D — a planar ring or a face with holes, cut from its outline to each hole so that it could be
/// flattened as a disk. Such a slit glues to itself, but no tab fits in it and the paper is whole
/// there: the two copies of each of its vertices are welded, its edges become interior, the
/// piece keeps one boundary loop per hole (Piece::boundary, notes say so), and the cut stays in
/// the list with `CutLine::closed` set. Geometry, quality figures and every other cut are
/// unchanged; a cut whose closing would not leave a manifold genus-0 piece is left as it is.
/// \param tolerance largest distance between the two copies of a vertex, on paper and in 3D, as
///   a share of the piece's size (the diagonal of its flat positions' bounding box). The default,
///   10⁻⁴, is 20 µm on a 200 mm piece: a slit that opens less cannot be cut or glued, and
///   welding it moves no triangle corner by more than that.
/// \returns how many cuts were closed
int close_flat_cuts(FlatSet& set, double tolerance = 1e-4);

/// The step of close_flat_cuts for one piece and one cut id (whatever the cut list says):
/// closes it in `piece` and its flat positions `uv` and returns true, or changes nothing.
bool close_cut(Piece& piece, std::vector<Vec2>& uv, int cut, double tolerance = 1e-4);

/// Whether the outline of `piece` under `uv` — which touches itself along a cut whose two sides
/// lie on each other — is simple once those cuts are closed: at least one closes, and the loops
/// then neither cross themselves nor each other. Such a piece needs no split for overlap.
/// O(n²) in the boundary's length for the loops against each other.
bool simple_once_closed(const Piece& piece, const std::vector<Vec2>& uv, double tolerance = 1e-4);

}  // namespace qc
