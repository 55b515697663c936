#pragma once
/// \file piece_split.h
/// Cutting a piece open along a path of its edges.

#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "cut/cut_pieces.h"

namespace qc {

/// Splits a piece along a path of its vertices from one boundary vertex to another
/// (consecutive path vertices joined by mesh edges). The new edges become a cut with id
/// `cut_id` (side 0 where the piece walks the path in its direction). Returns the pieces (two
/// for a path that crosses the piece); `origins`, when given, receives per piece the vertex
/// of `piece` each of its vertices copies.
std::vector<Piece> split_piece(const Piece& piece, const std::vector<int>& path, int cut_id,
                               std::vector<std::vector<int>>* origins = nullptr);

/// Where to cut a closed genus-0 triangle mesh (no boundary, V − E + F = 2) so that it opens to
/// a disk: a tree of shortest edge paths joining its cone vertices — those whose angle defect
/// 2π − Σ angles exceeds `min_defect` radians, at most `max_cones`, the sharpest first —
/// returned as a walk around the tree (every tree edge twice, for split_piece). A faceted
/// solid (a tetrahedron, a box) is cut through all its corners and unfolds without stretch; a
/// smooth closed mesh without such cones gets one slit between two far-apart vertices, of
/// at least two edges (its flattening darts it where it still stretches). Empty for a mesh
/// of fewer than three vertices.
std::vector<int> cone_cut_tree(const Mesh& mesh, double min_defect = 0.3, int max_cones = 16);

/// The boundary of a set of triangles as closed loops of labelled edges: every directed edge
/// without its reverse (the triangles on its left), labelled by `label(from, to)` (which sets
/// kind, id and side; from and to are filled in), chained from → to.
std::vector<std::vector<PieceEdge>> labelled_boundary(
    const std::vector<Tri>& F, const std::function<PieceEdge(int, int)>& label);

/// labelled_boundary with each edge's label looked up in `labels` by (from, to); nothing when
/// a boundary edge has none there.
std::optional<std::vector<std::vector<PieceEdge>>> boundary_from_labels(
    const std::vector<Tri>& F, const std::map<std::pair<int, int>, PieceEdge>& labels);

/// Makes a piece's periodic u continuous: walking its edges breadth-first from vertex 0, each
/// vertex's u is moved by a multiple of 2π to within π of its neighbour's.
void unwrap_periodic_u(Piece& piece);

/// V − E + F of a piece (1 for a disk).
long long euler_characteristic(const Piece& piece);

/// The ids of the cuts on a piece's boundary, sorted, without repeats.
std::vector<int> boundary_cuts(const Piece& piece);

}  // namespace qc
