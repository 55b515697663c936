#pragma once
/// \file flatten_pieces.h
/// Every piece of a model flattened at true size, with no flips and no overlaps: pieces whose
/// best flattening still overlaps are split along a short cut and flattened again.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cut/cut_pieces.h"
#include "unfold/choose.h"
#include "unfold/method.h"

namespace qc {

/// The surface a piece is printed for.
enum class PieceSurface {
  /// On the model: its vertices stay where the cut put them and its flat map strains what it
  /// must (the stretch budget met by cutting alone).
  exact,
  /// Pieces whose strain is still beyond the budget after cutting are bent into the
  /// developable surface their flat map makes when glued at the outline (developable_surface):
  /// no stretch on paper, a shape error instead (FlatPiece::shape_error).
  over_budget,
  /// Every piece that strains at all is bent so.
  developable,
};
const char* to_string(PieceSurface s);
/// "exact", "over-budget", "developable"; nullopt for anything else.
std::optional<PieceSurface> parse_piece_surface(const std::string& name);

/// Parameters of flatten_pieces.
struct FlattenOptions {
  UnfoldMethod method = UnfoldMethod::best;
  UnfoldOptions unfold;
  /// Cuts per input piece for what would not glue: max_splits plus one per
  /// splits_per_triangles of its triangles (a big organic piece needs more), and half as many
  /// again for stretch alone; beyond that a failure is reported, not fixed.
  int max_splits = 24;
  int splits_per_triangles = 400;
  /// A flattening whose relative boundary-length error exceeds this is split too (its edges
  /// would not glue to their partners).
  double max_boundary_error = 1e-3;
  /// The stretch budget: a flattening whose strain (UnfoldQuality) at the 95th percentile of
  /// its area exceeds max_strain_p95, or anywhere exceeds max_strain_max, gets a dart too
  /// while the cut budget has room: paper does not stretch, so such a piece would not close up
  /// in 3D however well its edges glue.
  double max_strain_p95 = 0.02;
  double max_strain_max = 0.05;
  /// A fragment's union with its neighbour (too small a piece welded on) is taken when its
  /// area-weighted mean stretch (UnfoldQuality::mean_stretch) is within this, or no worse than
  /// the two pieces' own.
  double max_mean_stretch = 0.05;
  /// A flattening that fits in no turn of a max_width × max_height box (normalised units: the
  /// printable area less room for tabs, at the print scale) is split too, so that every piece
  /// fits on a page at true size. Infinite: no limit.
  double max_width = std::numeric_limits<double>::infinity();
  double max_height = std::numeric_limits<double>::infinity();
  /// No cut leaves a part under this area (normalised units²; at the print scale, the smallest
  /// piece a person can hold and label): a cut that would is passed over for the next
  /// candidate. 0: any part.
  double min_piece_area = 0;
  /// A map with no flip and no overlap that fits the page and keeps the length of every
  /// boundary edge to this (relative) is kept as it is when every cut would leave a part under
  /// min_piece_area: its glued edges still agree within evaluate's strict tolerance (0.5 %).
  double tolerable_boundary_error = 4e-3;
  /// Which pieces are bent into developable surfaces once flattened (PieceSurface). A bent
  /// piece keeps its outline, its flat map and so every glued edge; its interior leaves the
  /// model by at most max_shape_error (normalised units), or it is not bent. A piece whose
  /// strain is at most bend_threshold everywhere is never bent (no paper would tell).
  PieceSurface surface = PieceSurface::over_budget;
  double max_shape_error = 0.01;
  double bend_threshold = 2e-3;
  /// A cut whose two sides are on one piece (a dart, a gore slit) that opens on paper less
  /// than close_slit_width at its widest, or runs shorter than close_slit_length (normalised
  /// units, at the print scale: what scissors cannot cut out and no flap fits), is welded
  /// shut and its piece flattened again whole, where that map is one-to-one, keeps its
  /// boundary lengths, fits the page and strains within the budget or hardly more than with
  /// the slit (close_narrow_slits). 0: no slit is closed so.
  double close_slit_width = 0;
  double close_slit_length = 0;
  /// A cut whose two sides are on one piece and lie nearer than this on paper all along
  /// (normalised units, at the print scale: too narrow for a flap, so nothing could glue it)
  /// that close_narrow_slits left open is parted instead: a cut across the piece puts its two
  /// sides on two pieces (part_narrow_slits). 0: no slit is parted.
  double part_slit_width = 0;
};

/// The flattening of one piece.
struct FlatPiece {
  /// #V 2D positions at true size in the pieces' length unit (normalised): a length on paper
  /// equals the 3D length (BFF and ARAP by construction; LSCM and ABF++ scaled so the boundary's
  /// total length is the 3D one).
  std::vector<Vec2> uv;
  UnfoldMethod method = UnfoldMethod::lscm;
  UnfoldQuality quality;
  int splits = 0;     ///< how many split cuts made this piece from its original
  int original = -1;  ///< index of the piece it came from in the input PieceSet
  /// A piece bent into a developable surface (PieceSurface) has its mesh hold the bent shape
  /// and Piece::shape_error > 0; `quality` is always measured against the mesh it has.
};

/// Pieces after splitting, and their flattenings (same order).
struct FlatSet {
  PieceSet pieces;
  std::vector<FlatPiece> flat;
};

/// Flattens every piece with the chosen method and cuts the ones that fail, up to the cut budget
/// of each input piece (max_splits, splits_per_triangles; half as many again for stretch
/// alone), flattening the parts again:
/// - an outline that overlaps itself is split where it does: along the shortest path from the
///   outline between two crossing edges to the other side of the piece (rule "split");
/// - flipped triangles, a boundary-length error above max_boundary_error or a mean stretch
///   above max_mean_stretch are cut where the curvature is, from the interior vertex of
///   largest |u| in bff_scale_factors (among the vertices of flipped triangles if any): where
///   u < 0 (the paper must shrink: a cone) a dart (rule "dart"), the shortest path from the
///   boundary to it, so the piece opens there and stays one piece; where u > 0 (a saddle,
///   whose dart would only overlap) a cut through it from boundary to boundary ("split"); an
///   overlapping outline tries that cut too, after the separating ones;
/// - a piece too large for the page (max_width, max_height), and one where no path above
///   will do, is split along the shortest path between two boundary points at least a quarter
///   of its boundary apart (by points, then by length; rule "page" when size was the only
///   reason, else "split").
/// A cut that would leave a part under min_piece_area gives way to the next one; when every
/// cut would, a flip, an overlap, a boundary that does not keep its lengths (beyond
/// tolerable_boundary_error) or a piece too large for the page still takes the most even cut
/// (a small piece can be built, those cannot), stretch alone none. Last, a piece under
/// min_piece_area is welded onto the neighbour it shares the longest boundary with (across a
/// seam of another region or a cut; the same two points on both sides), where the union is one
/// disk whose map is good (or no worse than that piece's own); up to three rounds, so a fragment
/// refused by all may fit a neighbour that has grown. With FlattenOptions::surface other than
/// exact, a piece over the stretch budget is bent into a developable surface (bend_piece:
/// developable_surface, then bff): one that follows the mesh before it is cut for stretch, one on
/// its quadric after the cuts, only where they leave it over the budget. Last, a cut whose two
/// sides lie on each other on paper (a flat ring cut open to flatten it) is closed again
/// (close_flat_cuts): such a piece has a hole; and a dart or slit narrower or shorter than
/// close_slit_width or close_slit_length on paper is welded shut where its piece then
/// flattens as well whole (close_narrow_slits), and one narrower than part_slit_width left
/// open is parted onto two pieces (part_narrow_slits). The cut ids keep their meaning; their pieces
/// are renumbered. Both sides of every new cut are tagged. Pieces are independent, so they run in
/// parallel; results do not depend on the thread count.
FlatSet flatten_pieces(const PieceSet& pieces, const FlattenOptions& options = {});

/// flatten_pieces' last step, on its own: every cut with both sides on one piece's boundary (a
/// dart, a gore slit, a split whose parts were welded back) that opens there on paper less
/// than close_slit_width at its widest (slit_opening), or runs shorter than
/// close_slit_length, is welded shut on that piece (weld_slit) and the piece mapped again whole
/// with `options`' method — a piece already bent into a developable surface bent again as
/// FlattenOptions::surface asks, one on the model or its quadric never bent for it. Kept where
/// that map is one-to-one, keeps the boundary lengths to max_boundary_error, fits max_width ×
/// max_height and is within the stretch budget or over it by no more than 5 % beyond the map
/// with the slit. A cut left on no piece is marked CutLine::closed; the piece notes how far it
/// opened; every other piece is unchanged. Pieces run in parallel (the same result on any
/// thread count). Returns how many slits were closed.
int close_narrow_slits(FlatSet& set, const FlattenOptions& options);

/// flatten_pieces' step after close_narrow_slits: every cut with both sides on one piece that
/// opens there on paper less than part_slit_width at its widest (a slit that could not be
/// welded without straining the piece beyond the budget, too narrow for any flap) is parted
/// onto two pieces by a cut across the piece from the boundary between its two sides one way
/// round (a dart's tip, or the hole a slit runs to) to the boundary between them the other
/// way (parting_paths: from the middle half of each first, so that neither part is a sliver),
/// so that its two sides glue with a tab like any two pieces' edges. A parting is made where
/// both parts are disks of at least min_piece_area whose maps (with every method; a bent
/// piece bent again as FlattenOptions::surface asks) are one-to-one, keep the boundary
/// lengths, fit max_width × max_height and strain no more than the piece did (or within the
/// budget). The new cut has the rule "split"; the parts note why; part 0 takes the piece's
/// place and the others follow the last piece; the cuts' sides are tagged again. At most four
/// partings per piece. Pieces run in parallel (the same result on any thread count). Returns
/// how many slits were parted.
int part_narrow_slits(FlatSet& set, const FlattenOptions& options);

/// A piece or a part of it, by its stretch: its area and its 95th percentile of |σ − 1|.
struct PartStrain {
  double area = 0;
  double p95 = 0;
};

/// Whether a cut made because `piece` strains over the budget at its 95th percentile relieves
/// it, given its parts' stretch on paper: when no part strains more than a twentieth over the
/// piece (a cut that moves the stretch about can open the way for the next), or, when it cuts
/// the piece in two or more, no part strains more than a quarter over it and the parts'
/// strained area Σ area × p95 is at most 85 % of the piece's (one part within the budget, the
/// other a little worse: the curvature the cut could not take is left on less paper).
bool cut_relieves_stretch(const std::vector<PartStrain>& parts, const PartStrain& piece);

}  // namespace qc
