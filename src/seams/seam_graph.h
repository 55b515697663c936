#pragma once
/// \file seam_graph.h
/// Seam curves (thesis §3.4): where neighbouring regions' proxies meet, computed once and shared
/// by both sides.

#include <array>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_facts.h"
#include "quadric/classify.h"
#include "quadric/moments.h"
#include "quadric/quadric.h"

namespace qc {

/// How a seam's curve was obtained.
enum class SeamMethod {
  projection,  ///< mesh chain samples projected onto both surfaces (Gauss–Newton)
  exact,       ///< closed form (two planes: their line)
  marching,    ///< the thesis's tracing (comparison method)
  fallback,    ///< the surfaces are tangent or miss each other here: a curve close to the chain
  chain,       ///< the mesh chain's own vertices (a region printed on its mesh faces)
};
const char* to_string(SeamMethod m);

/// A seam: the boundary between two regions (or a region and the mesh's open border).
struct Seam {
  std::array<int, 2> regions{-1, -1};  ///< [a, b]; b = -1 on the mesh border; a < b otherwise
  /// The mesh vertices of the shared chain, in order, with region a on the left (the chain runs
  /// along a's boundary loop direction). For a closed seam the first vertex is not repeated.
  std::vector<int> chain;
  bool closed = false;
  std::array<int, 2> junctions{-1, -1};  ///< start and end junction (-1 for a closed seam)
  /// The curve, in the mesh's frame: ordered points from the start junction to the end junction
  /// (a closed curve does not repeat its first point). Both pieces use these very points.
  std::vector<Vec3> points;
  SeamMethod method = SeamMethod::projection;
  double max_residual = 0;   ///< largest distance of a point from either surface
  double max_deviation = 0;  ///< largest distance of a point from the mesh chain
  double length = 0;         ///< polyline length of `points`
  std::string failure;       ///< why the seam fell back (empty otherwise)
  /// The two surfaces touch tangentially along this seam and one was refitted through the
  /// other's curve (refit_tangent_surfaces): `points` were set there and lie on both.
  bool tangent = false;
};

/// A point where three or more regions meet, or two regions meet the mesh border.
struct Junction {
  std::vector<int> regions;  ///< sorted; -1 stands for the mesh border
  int mesh_vertex = -1;
  Vec3 point{};         ///< the corner of the curve network (solved, see compute_seam_curves)
  double residual = 0;  ///< largest distance from the surfaces of its regions
  bool solved = false;  ///< false: the surfaces do not meet near the vertex (kept near it)
};

/// One seam as it runs along a region's boundary.
struct SeamRef {
  int seam = -1;
  bool reversed = false;  ///< the region walks the seam from its end to its start
};

/// A region's boundary: closed loops of seams, each loop oriented with the region on its left.
/// The first loop is the longest (the outer one, for a region that is a disk with holes).
struct RegionBoundary {
  std::vector<std::vector<SeamRef>> loops;
  bool surface_refit = false;  ///< its surface was refitted through a tangent neighbour's seam
};

/// The curve network of a segmentation.
struct SeamGraph {
  std::vector<Seam> seams;
  std::vector<Junction> junctions;
  std::vector<RegionBoundary> regions;  ///< one per region
};

/// The topology of the seams: shared chains of mesh edges, split at junctions, and each
/// region's boundary loops. O(F). Curves are left empty (compute_seam_curves fills them).
/// \param face_region #F region per face, in [0, region_count)
SeamGraph build_seam_graph(const Mesh& mesh, const MeshFacts& facts,
                           const std::vector<int>& face_region, int region_count);

/// Parameters of compute_seam_curves. Lengths in normalised units (bbox diagonal 1).
struct SeamOptions {
  double spacing = 0.005;  ///< arc-length spacing of seam points
  /// Below this sine of the angle between the two surfaces (≈ 2°) their intersection is too
  /// ill-conditioned to follow: the seam falls back.
  double min_conditioning = 0.035;
  /// A projected point may move at most this far from its mesh sample (else: fallback): the
  /// intersection must lie near the mesh boundary, within 1 % of the model size, or within the
  /// two regions' reach (compute_seam_curves) where their proxies fit less tightly.
  double max_move = 0.01;
  /// However loosely the regions fit, no seam point or junction corner goes farther than this
  /// from the mesh (else: the fallback, on the mesh): the pieces' edges are the seams, so this
  /// bounds how far the kit strays from the model along them (evaluate's Hausdorff distance).
  double max_distance = 0.0075;
  double tolerance = 1e-12;     ///< Gauss–Newton residual target
  bool marching = false;        ///< use the thesis's marching instead of projection
  double marching_ratio = 0.5;  ///< δ_r: share of the traced curve inside each region's box
  /// A border seam keeps every mesh vertex where the border turns by more than this (radians,
  /// ≈ 20°) as one of its points: the corners of an open sheet are not cut off.
  double border_corner_angle = 0.35;
  /// A border seam's point goes onto its region's surface where that is within this of the
  /// mesh border (normalised units), stays on the border beyond twice it, and is blended between:
  /// the paper's edge is where the model's open edge is, whatever the fit does there.
  double border_reach = 0.001;
};

}  // namespace qc
