#pragma once
/// \file seam_curves.h
/// The seams' curves: where neighbouring regions' surfaces meet, tangent neighbours refitted
/// to share their curve, and the curves cleaned of reversals.

#include <vector>

#include "mesh/triangle_grid.h"
#include "quadric/classify.h"
#include "quadric/moments.h"
#include "seams/seam_graph.h"

namespace qc {

/// Makes tangent neighbours share their seam exactly.
///
/// Where two regions' surfaces touch tangentially along their shared chain (a capsule's
/// hemisphere on its cylinder, a fillet on a face), their intersection is ill-conditioned or
/// empty: fitted separately, the sphere lies a hair inside the cylinder. For each such seam
/// (median sine of the angle between the surfaces along the chain below min_conditioning, and
/// the surfaces within the allowed move of each other) the chain samples are projected onto the
/// kept surface (a plane, else the larger region's), and the other region's quadric is refitted
/// through all of them (fit_quadric_through), then classified again. The refit is kept only if
/// it is of a type with a (u, v) chart (has_chart: not a pair of planes), the points lie on the
/// new surface (1e-9) and the region's first-order error stays within
/// twice its old value (plus 1e-6); the seam then gets those points (`tangent`). A region
/// that is kept for one tangent seam is never refitted for another.
/// \param region_moments moments of each region's faces
/// \param surfaces one canonical surface per region; refitted ones are replaced
/// \return the number of tangent seams made exact
int refit_tangent_surfaces(SeamGraph& graph, const Mesh& mesh,
                           const std::vector<Moments>& region_moments,
                           std::vector<CanonicalQuadric>& surfaces,
                           const std::vector<double>& reach, const SeamOptions& options,
                           const ClassifyOptions& classify = {});

/// Drops every inner point where the polyline turns back (its two segments at an obtuse angle,
/// or either of zero length), round after round until none is left. A curve between two smooth
/// surfaces does not turn by 90° within one seam spacing: such a turn is where projecting a
/// chain's samples onto the curve put them out of order, or where the first sample behind a
/// moved junction points back at it, and left there it is a hairpin in both regions' boundaries
/// that no flattening lays flat. An open polyline keeps its ends; at least two points (open) or
/// three (closed) remain. compute_seam_curves applies it to every seam between two regions.
/// \return how many points were dropped
int drop_reversals(std::vector<Vec3>& points, bool open);

/// Computes every junction point and seam curve from the regions' proxies.
/// \param surfaces one canonical proxy surface per region (normalised frame)
/// \param reach per region, how far from the mesh its proxy may be expected to stray: twice its
///        worst face's RMS distance (empty: max_move only). A seam's points may move
///        max(max_move, reach of either region) from the mesh chain.
/// \param face_region #F region per face (used by the marching method's region boxes; may be
///        empty otherwise)
void compute_seam_curves(SeamGraph& graph, const Mesh& mesh,
                         const std::vector<CanonicalQuadric>& surfaces,
                         const std::vector<double>& reach, const SeamOptions& options,
                         const std::vector<int>& face_region = {});

/// Puts the seams round `regions` on their mesh chains: for regions printed on their own mesh
/// faces, whose outline runs along the chains, so that their neighbours are cut along the same
/// points. Every junction of a listed region moves to its mesh vertex; every seam of a listed
/// region gets one point per chain vertex (method `chain`): the vertex itself, or where the
/// chain made smooth on the mesh puts it (as a fallback seam is smoothed, within half a mean
/// edge or a seam spacing), unless it is a junction, lies on two chains, or the move would turn
/// over a face of a listed region. Any other seam ending at a moved junction gets that end
/// moved (and its reversals dropped). Residuals, deviations and lengths are measured again.
/// Called again with more regions, it gives the seams it had already put on their chains the
/// same points unless a face of a region added beside them would turn over.
/// \param grid nearest-triangle queries on `mesh` (any cell size; the cut's)
/// \param face_region #F region per face (the segmentation's)
/// \param surfaces one per region (the seams' residuals are measured against them)
/// \param regions every region on its own faces (ids < surfaces.size())
/// \return the regions whose boundary points changed (sorted)
/// \throw InternalError when face_region is not one per face
std::vector<int> seams_along_mesh_chains(SeamGraph& graph, const Mesh& mesh,
                                         const TriangleGrid& grid,
                                         const std::vector<int>& face_region,
                                         const std::vector<CanonicalQuadric>& surfaces,
                                         const std::vector<int>& regions,
                                         const SeamOptions& options = {});

}  // namespace qc
