#pragma once
/// \file label_placement.h
/// Labels that can be read: each inside its piece, clear of the piece's outline (so of every
/// cutting line) and of every other label, along the edge it names. Lengths in millimetres, in
/// the piece's flat frame.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/types.h"
#include "layout/layout.h"
#include "layout/text_metrics.h"

namespace qc {

/// A label's printed box: the ink box of its text, made symmetric about `at` (so it does not
/// change when the page mirrors the piece), grown by `pad` on every side. Corners in order.
std::array<Vec2, 4> label_box(const Label& label, TextMetrics& metrics, double pad);

/// Whether two convex quadrilaterals overlap (separating axes; touching is not overlapping).
bool boxes_overlap(const std::array<Vec2, 4>& a, const std::array<Vec2, 4>& b);

/// One label to place on a piece.
struct LabelRequest {
  std::string text;
  /// The edge it names, as a polyline on the piece; empty for the piece's own name, which goes
  /// where the piece is widest.
  std::vector<Vec2> edge;
  double size_mm = 3;  ///< text height wanted
  double min_size_mm =
      3;  ///< and the least it may shrink to (the name only; edge labels keep theirs)
  /// Where it may go when the piece has no room (a band narrower than the text): these tabs
  /// (the edge's own, or for the name any of the piece's), inside one, along its fold.
  std::vector<Tab> tabs;
  /// A second label between the same two pieces (their pair is named by another of their
  /// edges): placed after the piece's other edge labels, in the room they leave.
  bool secondary = false;
};

struct LabelPlacementOptions {
  double clearance_mm = 0.4;  ///< least gap between a label's ink and the outline or another label
};

/// The room for edge labels inside one piece, other labels aside: its outline's grid made once,
/// then asked edge by edge.
class EdgeLabelRoom {
 public:
  /// \param loops the piece's outline, one closed polygon per boundary loop (copied)
  EdgeLabelRoom(const std::vector<std::vector<Vec2>>& loops, TextMetrics& metrics,
                const LabelPlacementOptions& options = {});
  ~EdgeLabelRoom();
  EdgeLabelRoom(const EdgeLabelRoom&) = delete;
  EdgeLabelRoom& operator=(const EdgeLabelRoom&) = delete;

  /// Whether an edge label of `text`, `size_mm` high, has a place along `edge` inside the
  /// piece clear of its outline (one of the places place_labels tries): the room a pair's
  /// side has for its label.
  bool has_room(const std::vector<Vec2>& edge, const std::string& text, double size_mm) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Places the edge labels first (secondary ones after the others), the one with the fewest
/// places first: its places are points along its edge (its middle first, then outwards every
/// 2.5 % of its length) at five depths in from it, turned along the edge there, where its box
/// lies inside the piece (an odd number of `loops` around it, no outline edge through it); of
/// those clear of the labels placed already it takes the one that blocks the least of the
/// places of the labels still to come (each such label's blocked share of its places, a
/// tenth of it for a secondary label), the earliest on a tie. Then the name at the piece's
/// widest free spots, at its size or down to min_size_mm. A label with no such place goes
/// inside one of its tabs along the fold, clear of the tab's outline and the other labels; one
/// with none gets none (`placed` false at its index).
/// \param loops the piece's outline, one closed polygon per boundary loop
std::vector<Label> place_labels(const std::vector<std::vector<Vec2>>& loops,
                                const std::vector<LabelRequest>& requests, TextMetrics& metrics,
                                const LabelPlacementOptions& options, std::vector<char>& placed);

}  // namespace qc
