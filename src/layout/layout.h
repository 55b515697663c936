#pragma once
/// \file layout.h
/// The kit: every flattened piece at true size with glue tabs and matching labels, packed
/// onto pages. Lengths in millimetres; page coordinates have their origin at the page's
/// top-left corner with y pointing down (as SVG, PDF viewers and cutting machines show them).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "cut/cut_pieces.h"
#include "unfold/flatten_pieces.h"

namespace qc {

/// A sheet of paper, portrait as named.
struct Paper {
  double width_mm = 210;
  double height_mm = 297;
  double margin_mm = 10;  ///< nothing is printed closer than this to an edge
};

/// "A4", "A3", "Letter", "Legal" (any case) or "WxH" in mm (e.g. "300x450"); nullopt if
/// neither. The margin is left at its default.
std::optional<Paper> parse_paper(const std::string& name);

/// Which edges of a glued pair get a tab.
enum class TabMode { none, one, both };
/// "none", "one", "both"; nullopt otherwise.
std::optional<TabMode> parse_tab_mode(const std::string& name);

/// Parameters of layout_pieces.
struct LayoutOptions {
  Paper paper;
  bool landscape = false;
  double tab_width_mm = 6;
  TabMode tabs = TabMode::one;
  double text_mm = 3;   ///< height of the edge labels (piece names are 1.5× this)
  double gap_mm = 2;    ///< least distance between two pieces' outlines with their tabs
  int nest_turns = 24;  ///< turns tried per piece when nesting (nest_shapes)
  /// A tab is notched (split in two, each with its own angled ends) where its edge turns by
  /// more than this, and at least every max_tab_run_mm, so it folds along a curved edge.
  double notch_angle_deg = 25;
  double max_tab_run_mm = 30;
  /// A dart or slit of one piece too narrow for a tab gets a flap filling 0.8 of it where it
  /// opens this wide somewhere and runs this long (mm): narrower, nothing can be glued into it.
  double least_flap_slit_mm = 0.5;
  double least_flap_length_mm = 0.8;
  /// Two edge parts of a seam whose ends do not meet exactly (both sides share their points,
  /// a region kept on its own mesh faces too, since its seams go onto its mesh chains: this is
  /// a safeguard) are still partners when their ends are this close in 3D (normalised units,
  /// bounding-box diagonal 1).
  double match_tolerance = 0.02;
};

/// One glue tab: a strip along part of a piece's edge, outside the piece.
struct Tab {
  /// Closed polygon on the page: the base (fold line) first, `base_points` points along the
  /// piece's edge, then the outer edge back.
  std::vector<Vec2> outline;
  int base_points = 0;
};

/// Text printed on a piece.
struct Label {
  std::string text;
  Vec2 at{0, 0};       ///< centre of the text on the page
  double angle = 0;    ///< radians, of the text's baseline on the page (y down), in (−π/2, π/2]
  double size_mm = 3;  ///< text height
  int glue = -1;  ///< the glue pair (Layout::glue) an edge label names; −1 for the piece's name
};

/// One side of a glued pair on its piece: the piece's boundary vertices along it and where they
/// are on the page.
struct GluePart {
  int glue = -1;              ///< index in Layout::glue
  int side = 0;               ///< which of the pair's sides (GlueEdge::pieces) this is
  std::vector<int> vertices;  ///< the piece mesh's vertices along the edge, in order
  std::vector<Vec2> poly;     ///< the same on the page, mm
};

/// One pair of edges that glue together (a seam's or a cut's two sides, or the part of them
/// between two of their pieces), with the label printed on both.
struct GlueEdge {
  EdgeKind kind = EdgeKind::seam;
  int id = -1;                        ///< seam or cut id
  std::string label;                  ///< printed on both edges
  std::array<int, 2> pieces{-1, -1};  ///< the piece holding each side (−1: open, no partner)
  std::array<int, 2> tabs{0, 0};      ///< tabs placed on each side
  double length_mm[2] = {0, 0};       ///< each side's length on paper
  /// Both sides on one piece, lying on each other on paper (a flat ring cut open to flatten
  /// it): nothing to glue, no label or tab, and not cut.
  bool closed = false;
};

/// One piece on its page.
struct PlacedPiece {
  int page = -1;         ///< 0-based
  std::string name;      ///< printed inside it ("P<id>")
  std::vector<Vec2> uv;  ///< #V flat positions on the page, mm
  /// The cutting line: the piece's outline with the tabs' outer edges spliced in, as simple
  /// closed polygons (largest first), one per boundary loop; where a cut's two sides lie on
  /// each other on paper the outline is split there and the cut is not drawn.
  std::vector<std::vector<Vec2>> cut_lines;
  std::vector<Tab> tabs;
  std::vector<Label> labels;    ///< its name first, then one per glued edge part
  std::vector<GluePart> edges;  ///< its sides of glued pairs (closed ones aside)
  double area_mm2 = 0;          ///< of the piece itself, without tabs
};

/// The whole kit.
struct Layout {
  Paper paper;  ///< as printed (landscape already applied)
  int pages = 0;
  std::vector<PlacedPiece> pieces;  ///< same order as the FlatSet's pieces
  std::vector<GlueEdge> glue;
  double utilisation = 0;  ///< Σ piece area / (pages × printable area)
  /// Σ area inside the cutting lines (pieces with their tabs) / (pages × printable area): how
  /// much of the paper the nesting fills.
  double utilisation_with_tabs = 0;
  double mm_per_unit = 0;  ///< the print scale: paper mm per normalised unit
  int labels_omitted = 0;  ///< edge labels with no place clear of the outline and the others
  int names_omitted = 0;   ///< pieces too small for their name
  std::vector<std::string> notes;
};

/// The printable area of a paper in mm (width, height) after the margins and orientation.
std::array<double, 2> printable_area(const LayoutOptions& options);

/// Lays the pieces out: true size at `mm_per_unit` (paper mm per normalised unit), a label on
/// both edges of every glued pair (edges are matched through their shared 3D points, so a
/// seam split between several pieces gets one label per part), tabs on one side of each pair
/// (or both, or none) that overlap neither their own piece nor its other tabs, and the pieces
/// with their tabs nested by their cutting lines (nest_shapes: into each other's concave space
/// and holes, `nest_turns` turns each) inside the margins with gap_mm between pieces. Pieces
/// that do not fit the printable area in any turn are noted and put alone on a page
/// (flatten_pieces with page limits prevents this).
Layout layout_pieces(const FlatSet& flat, double mm_per_unit, const LayoutOptions& options);

/// A piece that reaches outside the printable area of its page: its index and the size of
/// its cutting outline (with tabs), mm.
struct OversizedPiece {
  int piece = -1;
  double width_mm = 0, height_mm = 0;
};

/// The pieces whose cutting outlines leave the printable area of their page (the paper less
/// its margins) by more than `tolerance_mm`: those too large for the page that could not be
/// split small enough.
std::vector<OversizedPiece> pieces_outside_printable_area(const Layout& layout,
                                                          double tolerance_mm = 0.01);

}  // namespace qc
