#pragma once
/// \file close_cuts.h
/// Cuts that were only made so that a piece could be flattened as a disk, closed again where
/// their two sides lie on each other on paper: a flat ring keeps its hole instead of a slit;
/// and the welding of a slit whose sides lie apart (slit_opening, weld_slit), for
/// close_narrow_slits.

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

/// How far a cut opens on paper where both its sides are on `piece`: its side-1 edges paired
/// with the side-0 edges at their place in 3D (within `tolerance` of the piece's flat size;
/// a cut that goes on to other pieces pairs only here), the largest distance under `uv`
/// between the two copies of a paired vertex (`width`) and the length of the paired edges of
/// side 1 (`length`), in the units of `uv`. `found` is false (and both 0) when no edge pairs.
struct SlitOpening {
  bool found = false;
  double width = 0;
  double length = 0;
};
SlitOpening slit_opening(const Piece& piece, const std::vector<Vec2>& uv, int cut,
                         double tolerance = 1e-4);

/// Welds the paired edges of slit_opening however far apart they lie on paper: the copies of
/// each paired vertex become one (side 0's, with its position in `uv`), those edges interior,
/// every other boundary edge keeps its label (as close_cut). Returns false and changes nothing
/// when no edge pairs or the result would not be a manifold piece of genus 0 (nor touch itself
/// at a point more than before). The map `uv` is then no longer a flattening of the welded
/// piece where the slit opened: the caller maps it again.
bool weld_slit(Piece& piece, std::vector<Vec2>& uv, int cut, double tolerance = 1e-4);

/// Whether the outline of `piece` under `uv` — which touches itself along a cut whose two sides
/// lie on each other — is simple once those cuts are closed: at least one closes, and the loops
/// then neither cross themselves nor each other. Such a piece needs no split for overlap.
/// O(n²) in the boundary's length for the loops against each other.
bool simple_once_closed(const Piece& piece, const std::vector<Vec2>& uv, double tolerance = 1e-4);

}  // namespace qc
