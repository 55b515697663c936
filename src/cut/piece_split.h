#pragma once
/// \file piece_split.h
/// Cutting a piece open along a path of its edges.

#include <vector>

#include "cut/pieces.h"

namespace qc {

/// Splits a piece along a path of its vertices from one boundary vertex to another
/// (consecutive path vertices joined by mesh edges). The new edges become a cut with id
/// `cut_id` (side 0 where the piece walks the path in its direction). Returns the pieces (two
/// for a path that crosses the piece).
std::vector<Piece> split_piece(const Piece& piece, const std::vector<int>& path, int cut_id);

}  // namespace qc
