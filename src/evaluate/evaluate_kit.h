#pragma once
/// \file evaluate_kit.h
/// An independent check of a kit from its files alone (pieces.obj, report.json, page-NN.svg)
/// and the input mesh: how close the assembled pieces are to the input, how much the paper
/// stretches, whether glued edges have equal lengths, and whether anything overlaps.

#include <array>
#include <string>
#include <vector>

#include "evaluate/printed_colour.h"
#include "io/read_mesh.h"

namespace qc {

/// One pair of pieces that glue along edges shared in 3D.
struct GluedPair {
  int pieces[2] = {-1, -1};
  int edges = 0;                ///< shared boundary edges
  double paper_mm[2] = {0, 0};  ///< Σ length on paper of the shared edges, each piece's side
  double model_mm = 0;          ///< Σ 3D length at the print scale
  /// Σ 3D length at the print scale of the shared edges with a tab along them on either side
  /// (a fold line of the page's `score` group on the edge).
  double tabbed_mm = 0;
  /// |paper_mm[0] − paper_mm[1]| / max(model_mm, min_seam_mm): how much the two edges that
  /// glue differ, relative to their length (but never to less than a millimetre: a 0.01 mm
  /// difference along a 0.02 mm sliver of a seam is no mismatch anyone could glue).
  double mismatch = 0;
  /// max over both sides of |paper_mm − model_mm|, relative in the same way.
  double error_vs_3d = 0;
};

/// Everything evaluate_kit measures. Distances relative to the input's bounding-box diagonal.
struct KitEvaluation {
  int pieces = 0;
  int pages = 0;
  double hausdorff = 0;  ///< two-sided, relative
  bool hausdorff_capped =
      false;  ///< some samples lie farther than EvaluateOptions::max_distance: "> max"
  /// The two sides of `hausdorff` (relative) and where each is attained (input units): the
  /// piece point farthest from the input (pieces that stray), the input point farthest from the
  /// pieces (input not covered).
  double hausdorff_from_kit = 0, hausdorff_from_input = 0;
  Vec3 farthest_kit_point{0, 0, 0}, farthest_input_point{0, 0, 0};
  bool distances_measured = false;  ///< EvaluateOptions::distances
  double mean_distance = 0;         ///< mean of the two one-sided area-weighted means, relative
  /// |σ − 1| over both singular values of every triangle's 3D → paper map at the print scale.
  double stretch_mean = 0;  ///< area-weighted
  double stretch_p95 = 0;   ///< area-weighted 95th percentile
  double stretch_max = 0;
  /// The same per piece, in pieces.obj's order: (p95, max), as report.json's stretch_p95 and
  /// stretch_max give them.
  std::vector<std::array<double, 2>> piece_stretch;
  int flipped = 0;  ///< triangles turned over on paper, or flattened to no area (3D slivers aside)
  int overlaps =
      0;  ///< pairs of cutting outlines on a page that overlap, plus self-crossing outlines
  int open_edges =
      0;  ///< piece boundary edges with no partner edge in 3D (not on the input's border)
  int border_edges = 0;  ///< piece boundary edges along the input mesh's own border
  double open_length_mm = 0;
  /// Boundary length of all pieces in 3D at print scale (mm), edges along the input's own
  /// border aside: what open_length_mm is a share of.
  double boundary_length_mm = 0;
  /// open_length_mm / boundary_length_mm (0 for a kit without boundary): the share of the
  /// pieces' edges that glue to nothing.
  double open_share = 0;
  std::vector<GluedPair> glued;
  int pairs_without_tab = 0;  ///< glued pairs with a tab along none of their shared edges
  /// Share of the glued edges' 3D length with a tab on neither side.
  double glue_without_tab_share = 0;
  /// The glued seams and cut parts report.json lists (`seams`, closed ones aside) whose label
  /// text is not printed inside both of their pieces' cutting outlines on the SVG pages; and the
  /// glued pairs of pieces none of whose seams is.
  int seams_without_label = 0;
  int pairs_without_label = 0;
  double max_mismatch = 0;  ///< over glued pairs
  double max_error_vs_3d = 0;
  double scale_mm_per_unit = 0;
  int svg_pages = 0;  ///< page-NN.svg files found
  /// The colour printed on the pages against the input's (measure_printed_colour at every
  /// piece triangle's centroid), when the input has colour and EvaluateOptions::colour.
  PrintedColour colour;
  /// What does not fit together: the kit was made from another mesh, the page count differs
  /// from the page files. Each fails the strict check.
  std::vector<std::string> problems;
};

/// Parameters of evaluate_kit.
struct EvaluateOptions {
  double sample_spacing = 0.004;  ///< of the diagonal, for the distances
  double max_distance = 0.2;      ///< of the diagonal: farther samples count as this
  /// An outline crossing itself (or a hole crossing its piece's outer loop) counts as an
  /// overlap only where the crossing exceeds this, in mm: the SVG files are rounded to
  /// 0.0001 mm, and a touch that close is no overlap of paper.
  double crossing_tolerance_mm = 0.001;
  /// Seam mismatches are relative to the seam's length, but to no less than this (mm).
  double min_seam_mm = 1.0;
  /// Triangles smaller than this in 3D at the print scale (mm²), and slivers
  /// (is_sliver_triangle), count neither as flipped nor in the stretch: they have no area to
  /// turn over.
  double min_triangle_mm2 = 1e-9;
  /// A piece edge lies on the input's own border when both ends and its midpoint are within
  /// this of a border edge of the input (of the diagonal).
  double border_tolerance = 0.004;
  /// Measure the distances (the slowest part); off, `hausdorff` and `mean_distance` stay 0.
  bool distances = true;
  /// Compare the pages' printed colour with the input's (only when the input has colour).
  bool colour = true;
};

/// The limits of the strict check.
struct StrictLimits {
  double max_mismatch = 0.005;  ///< glued-edge mismatch (relative)
  /// Hausdorff distance between pieces and input (of the diagonal): farther, the kit is not
  /// this input's.
  double max_hausdorff = 0.05;
  /// Open edges (no partner, not on the input's border) as a share of the piece boundary.
  double max_open_share = 0.005;
};

/// Reads DIR/pieces.obj (one `o` per piece, `v` in input units, `vt` in mm on its page),
/// DIR/report.json ("scale_mm_per_unit", "pieces"[i]["page"], "pages") and the cutting paths
/// of DIR/page-NN.svg (group `cut`), and measures the kit against `input`.
/// The files must agree with each other: a scale that is no positive number, a pieces.obj with
/// other pieces or triangle counts than the report lists (cut short, or from another kit) are
/// malformed.
/// \throws InputError naming the file when one is missing or malformed
KitEvaluation evaluate_kit(const std::string& dir, const LoadedMesh& input,
                           const EvaluateOptions& options = {});

/// Why a kit fails the strict check, one reason each; empty when it passes: no overlap, no
/// flipped triangle, every glued pair's mismatch within the limit, open edges within their share
/// of the boundary, the pieces near the input (when the distances were measured), no problem
/// found (KitEvaluation::problems).
std::vector<std::string> strict_failures(const KitEvaluation& e, const StrictLimits& limits = {});

/// Whether a kit passes the strict check (strict_failures is empty), with this mismatch limit.
bool kit_passes(const KitEvaluation& e, double max_mismatch = 0.005);

/// A table for people.
std::string evaluation_text(const KitEvaluation& e);
/// The same as JSON.
std::string evaluation_json(const KitEvaluation& e);

}  // namespace qc
