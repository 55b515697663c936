#pragma once
/// \file nest.h
/// Nesting pieces onto pages by their true shapes: pieces go into each other's concave space
/// and into holes, in several turns each, at the highest and then leftmost free spot, a few
/// orders tried. Lengths in any one unit (the layout uses mm).
///
/// The page is cut into rows of `row_height`. Per row it keeps the x-intervals that the
/// placed pieces, grown by the gap (their Minkowski sum with an octagon, CGAL), cover within
/// the row. A piece in one turn is a list of rows of x-intervals too (its cover of each row);
/// at a row offset, the x where every one of its intervals lands in free space are a union of
/// intervals found exactly: in x the no-fit polygon itself, in y a whole row at a time (a row
/// is blocked if the region covers any part of it, so the result is conservative).

#include <string>
#include <vector>

#include "core/types.h"

namespace qc {

/// One piece to place: its region, bounded by closed loops (an outline and its holes; several
/// outlines if it is in several parts), in the even–odd sense, in its own coordinates.
struct NestShape {
  std::vector<std::vector<Vec2>> loops;
};

/// Parameters of nest_shapes.
struct NestOptions {
  double gap = 2;      ///< least distance between two pieces (mm: room for scissors)
  int rotations = 24;  ///< turns tried per piece, evenly spaced from its smallest-box turn
  /// Each order is also tried with only this many of the turns (every rotations/coarse-th;
  /// 0: not): the finer turns fit pieces closer but their greedy choice is not always better.
  int coarse_rotations = 8;
  double row_height = 0.5;  ///< the page's rows; the finer, the tighter and the slower
  /// The outlines are simplified within this distance (mm) before they are grown by the gap,
  /// and grown by as much more: the gap is kept, and the sums cost less by the vertices saved.
  double outline_tolerance = 0.05;
  /// Orders tried (largest area first, longest side first, largest hull first, each with the
  /// coarse and the fine turns, then the best one with its last page's pieces first); the best
  /// kit is kept: fewest pages, then the last page's used height the least.
  int orders = 4;
  /// While the pieces' area would fit on fewer pages than the best nesting takes, the orders
  /// are tried again with the coarse turns, choosing each piece's turn by the smallest box
  /// around its page's pieces (instead of its lowest point highest).
  bool box_passes = true;
};

/// Where one piece went: page point = rotate(piece point, angle) + offset, in the printable
/// area's coordinates (origin at its lower-left corner, y up).
struct NestPlacement {
  int page = -1;
  double angle = 0;  ///< radians
  Vec2 offset{0, 0};
  bool alone = false;  ///< too large for the printable area in any turn: alone on its page
};

/// The nesting of every piece.
struct NestResult {
  std::vector<NestPlacement> placements;  ///< one per shape, in input order
  int pages = 0;
  double last_page_height = 0;  ///< extent used on the last page, from its top
  int orders_tried = 0;
  std::vector<std::string> notes;
};

/// Places every shape on pages of width × height: each at the highest, then leftmost, spot
/// where it keeps `gap` from every piece already on the page, in the turn whose lowest point
/// is then highest, on the first page with room. Holes and concave space of placed pieces
/// hold later ones, and a piece's own holes may hold pieces placed before it. A piece too
/// large for the page in every turn (and in the turn that fits its box best) is put alone on
/// a page of its own and noted. Deterministic: the same input gives the same placements.
/// \pre each shape has at least one loop of three or more points; width, height > 0
NestResult nest_shapes(const std::vector<NestShape>& shapes, double width, double height,
                       const NestOptions& options = {});

/// A closed interval [lo, hi] of x.
struct Span {
  double lo = 0, hi = 0;
};

/// The x-intervals a region (closed loops, even–odd) covers within each of `rows` horizontal
/// bands [y0 + k h, y0 + (k + 1) h]: the projection of the region's part in the band onto x
/// (its cross-sections at the band's edges and at every vertex inside it, and every edge's
/// part in the band), sorted and disjoint. Exact up to rounding.
std::vector<std::vector<Span>> row_covers(const std::vector<std::vector<Vec2>>& loops, double y0,
                                          double h, int rows);

}  // namespace qc
