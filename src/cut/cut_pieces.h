#pragma once
/// \file cut_pieces.h
/// Paper pieces (thesis §3.5–3.6): each region's seam loops mapped into a planar chart of its
/// quadric, cut by the thesis's rules, triangulated (CGAL Mesh_2) and lifted back onto the
/// quadric. Every piece is a topological disk whose boundary edges know what they glue to
/// (after flattening, a flat face may get its holes back: close_flat_cuts).

#include <array>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "quadric/classify.h"
#include "seams/seams.h"
#include "segment/segmentation.h"

namespace qc {

/// Parameters of cut_pieces (thesis §3.5.3 names and defaults). Lengths in normalised units
/// (bounding-box diagonal 1).
struct CutOptions {
  /// The stretch budget the rules meet: the strain |σ − 1| of a piece's flat map at the 95th
  /// percentile of its area (evaluate's "stretch p95"). With gore_angle or min_vspacing at 0
  /// the gore count and the level cuts come from the region's curvature (stretch_rules.h), the
  /// estimate at the widest point kept to budget_share of max_strain.
  double max_strain = 0.02;
  double budget_share = 0.8;
  /// Ellipsoids: a meridian cut every gore_angle degrees ("banana peel"; the thesis's 30).
  /// 0: as many gores as the stretch budget asks (gores_for_strain), about the ellipsoid's axis
  /// whose gores strain least (gore_frame); a region that would need more than max_gores is cut
  /// in rings by level cuts instead, like a hyperboloid (levels_for_strain).
  double gore_angle = 0;
  int max_gores = 36;
  /// Ellipsoids: share of each meridian cut segment (between two consecutive crossings with the
  /// boundary, or a boundary and a pole) left uncut, at its end nearer the chart's centre pole,
  /// so the gores stay joined.
  double bridge = 0.10;
  /// δ_vs for hyperboloids and paraboloids: N_H level cuts v = const, N_H the largest integer
  /// with δ_vs · N_H < H, H the region's height measured on the surface along v (the length of
  /// the v-line across its (u, v) box at the middle u), as a fraction of the bounding-box diagonal.
  /// 0: the level cuts the stretch budget asks for (levels_for_strain, at most max_levels); the
  /// thesis's value is 0.4.
  double min_vspacing = 0;
  int max_levels = 48;
  double edge_length = 0.01;  ///< largest triangle edge on the surface
  /// Discrete charts (discrete_chart_pieces): a point lifted through the region's mesh goes onto
  /// the region's quadric where the quadric is within this distance of the mesh, stays on the
  /// mesh beyond twice it, and is blended between. The segmentation's RMS tolerance.
  double surface_tolerance = 0.005;
  double shape_bound = 0.125;  ///< Mesh_2's bound on sin² of the smallest angle (≈ 20.7°)
  /// A cut segment shorter than this many edge lengths on the surface is dropped (it would only
  /// leave a sliver).
  double min_cut_edges = 3;
  /// The most triangles the pieces may have in all, as estimated before cutting
  /// (estimated_piece_triangles): about 1.5 GB and a minute and a half of refinement.
  double max_triangles = 5e6;
};

/// What a piece's boundary edge glues to.
enum class EdgeKind {
  seam,    ///< a seam to another region's piece
  cut,     ///< a cut: the other side is another edge of this or a sibling piece
  border,  ///< the mesh's open border: glues to nothing
};
const char* to_string(EdgeKind k);

/// A boundary edge of a piece, from `from` to `to` (piece vertex indices), with the piece on
/// its left seen from outside.
struct PieceEdge {
  int from = -1, to = -1;
  EdgeKind kind = EdgeKind::seam;
  int id = -1;  ///< seam id (seam, border) or cut id (cut)
  /// seam: 0 if the piece's region is the seam's regions[0], 1 if regions[1]. cut: 0 on the
  /// side that runs along the cut's own direction, 1 on the other.
  int side = 0;
};

/// One paper piece.
struct Piece {
  int region = -1;
  CanonicalQuadric surface;  ///< the quadric the piece lies on (normalised frame)
  Mesh mesh;                 ///< 3D triangles on the surface, normalised frame, outward orientation
  std::vector<Vec2> uv;      ///< #V the quadric's (u, v) per vertex, u unwrapped within the piece
  /// The boundary as one closed loop (two or more when the piece is not a disk, which
  /// `notes` then says), each loop in order.
  std::vector<std::vector<PieceEdge>> boundary;
  std::vector<int> cuts;           ///< ids of the cuts on its boundary
  std::vector<std::string> notes;  ///< rule adjustments and anything unusual
  /// How far the piece's vertices may lie from the surface it was cut from, normalised units:
  /// 0 on it; a piece bent into a developable surface (unfold) adds the farthest any vertex
  /// moved, and its parts and unions keep the largest.
  double shape_error = 0;
};

/// A cut line: both of its sides are piece edges.
struct CutLine {
  int region = -1;
  /// "band" (opens a closed band), "gore" (ellipsoid meridian), "level" (v = const), "disk"
  /// (joins two boundary loops), "chart" (divides a region's disk whose discrete chart fails,
  /// discrete_chart.h: a piece on each side); added by flattening: "split" (across a piece), "page"
  /// (across a piece larger than the page) and "dart" (from the boundary to an interior point; both
  /// sides on the same piece).
  std::string rule;
  double parameter = 0;               ///< u of a band or gore cut, v of a level cut
  std::array<int, 2> pieces{-1, -1};  ///< the piece on side 0 and on side 1
  double length = 0;                  ///< on the surface, normalised units
  /// Welded shut again after flattening: its two sides lay on each other on paper
  /// (close_flat_cuts; a ring keeps its hole), or it opened too little for scissors and its
  /// piece flattens whole without it (close_narrow_slits). No edge of any piece runs along it.
  bool closed = false;
};

/// All pieces of a model.
struct PieceSet {
  std::vector<Piece> pieces;
  std::vector<CutLine> cuts;
  std::vector<std::string> notes;  ///< per-region notes ("region 3: ...")
};

/// Cuts every region into pieces.
///
/// Per region: the seam loops (their points exactly as the seams hold them) are mapped into a
/// planar chart of the region's surface — for surfaces of revolution an angular chart
/// g(v)·(cos u, sin u), which has no u seam, is regular at a pole the region contains
/// (g = L·|v − v_pole|) and conformal for bands (g = R·exp(L(v − v_m)/R)); for the others the
/// scaled (u, v) plane. The thesis's rules add cut lines (CutOptions); a closed band gets one cut
/// along its shortest ruling. The domain is triangulated with the seam points as fixed boundary
/// vertices, the size measured on the surface, and lifted by the inverse chart: interior and cut
/// vertices lie on the quadric, seam vertices are the seam's own points, so both sides of a seam
/// have identical vertices. Then the mesh is split along the cuts into pieces.
///
/// A region that no chart fits is printed on its own mesh faces, whose outline runs along its
/// mesh chains: its seams are then moved onto those chains (seams_along_mesh_chains) and the
/// regions round it cut again along them, so that both sides of every seam still share their
/// points.
/// \param mesh the normalised mesh; \param segmentation its regions
/// \param network the seams and the surfaces they lie on (compute_seams); the seams round a
///        region on its own faces are changed as above
/// \throw UsageError when the estimated triangle count exceeds options.max_triangles
///        (check_triangle_budget)
PieceSet cut_pieces(const Mesh& mesh, const Segmentation& segmentation, SeamNetwork& network,
                    const CutOptions& options = {});

/// How many triangles the pieces of `mesh` (normalised, diagonal 1) get at the edge length
/// `edge_length` (same units): 10 A / h² for the mesh's area A. Mesh_2's triangles at
/// h measure about 5 h²/A on planes, cones and cylinders and 9 h²/A on ellipsoid gores,
/// whose chart shrinks towards the poles: 10 is an upper bound.
double estimated_piece_triangles(const Mesh& mesh, double edge_length);

/// Refuses an edge length that would make more than options.max_triangles triangles.
/// \throw UsageError with the estimate and the least edge length the budget allows
void check_triangle_budget(const Mesh& mesh, const CutOptions& options);

/// Whether one region's pieces glue exactly: every boundary edge is a cut edge, every cut with both
/// of its sides there, or two consecutive points of the region's seams (its loops walked as the
/// seam graph orients them, points compared bit for bit), and each such seam edge is used exactly
/// once. Then the region's neighbour, if it glues exactly too, has the very same edges in reverse.
bool glues_exactly(const PieceSet& pieces, const SeamGraph& graph, int region);

/// Every piece's triangles in one mesh (pieces in order, each one's vertices after the last's;
/// nothing welded): for distances between the pieces and the input.
Mesh merged_pieces(const std::vector<Piece>& pieces);

}  // namespace qc
