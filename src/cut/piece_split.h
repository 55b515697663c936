#pragma once
/// \file piece_split.h
/// Cutting a piece open along a path of its edges.

#include <functional>
#include <vector>

#include "cut/pieces.h"

namespace qc {

/// Splits a piece along a path of its vertices from one boundary vertex to another
/// (consecutive path vertices joined by mesh edges). The new edges become a cut with id
/// `cut_id` (side 0 where the piece walks the path in its direction). Returns the pieces (two
/// for a path that crosses the piece).
std::vector<Piece> split_piece(const Piece& piece, const std::vector<int>& path, int cut_id);

/// The boundary of a set of triangles as closed loops of labelled edges: every directed edge
/// without its reverse (the triangles on its left), labelled by `label(from, to)` (which sets
/// kind, id and side; from and to are filled in), chained from → to.
std::vector<std::vector<PieceEdge>> labelled_boundary(const std::vector<Tri>& F,
                                                      const std::function<PieceEdge(int, int)>& label);

/// V − E + F of a piece (1 for a disk).
long long euler_characteristic(const Piece& piece);

/// The ids of the cuts on a piece's boundary, sorted, without repeats.
std::vector<int> boundary_cuts(const Piece& piece);

}  // namespace qc
