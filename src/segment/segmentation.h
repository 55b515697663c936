#pragma once
/// \file segmentation.h
/// Variational quadric segmentation (thesis §3.2–3.3, after Yan et al. 2006 and Cohen-Steiner
/// et al. 2004): regions of the mesh, each approximated by one quadric or plane.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_facts.h"
#include "quadric/moments.h"
#include "quadric/proxy.h"

namespace qc {

/// What segment_quadrics reports while it works.
struct SegmentProgress {
  std::string phase;  ///< "relax", "add", "merge", "teleport"
  int iteration = 0;  ///< Lloyd iterations so far (all phases)
  int regions = 0;
  double rms = 0;  ///< area-weighted RMS distance of the mesh to its proxies (normalised)
};

/// Parameters of segment_quadrics. Lengths are in normalised units (bounding-box diagonal 1).
struct SegmentOptions {
  /// Number of proxies; 0 chooses the number automatically from `max_error`.
  int proxies = 0;
  /// Automatic mode: a region is acceptable when its RMS distance to its proxy is at most
  /// max_error and no face's RMS distance exceeds max_face_error_factor · max_error. Proxies are
  /// added where regions are not acceptable and neighbours are merged while the merged region
  /// stays acceptable. 0.005 is half a percent of the model size.
  double max_error = 0.005;
  double max_face_error_factor = 3.0;
  /// Automatic mode: an acceptable region has no crease inside it: no chain of sharp edges
  /// (dihedral angle over `crease_angle` degrees, between two of its faces) longer than
  /// `max_crease_length` times the square root of its area. A paper piece cannot fold along a
  /// crease in its middle, however well a quadric rounds it; facets of a smooth surface meet at
  /// far smaller angles (5.6° for 64-gons, 15° for 24-gons), and the isolated sharp edges of a
  /// scanned surface form short chains. The fuzzy band does not cross sharp edges either.
  double crease_angle = 30.0;
  double max_crease_length = 0.5;
  /// An edge is also sharp where it kinks more than mild_crease_angle degrees, more than
  /// mild_crease_ratio times the sharpest of the four other edges of its two faces, and both
  /// faces reach across it at least mild_crease_run (normalised units) and twice its length
  /// (long strips, as CSG exports make their facets): where two smooth
  /// surfaces of a faceted model meet at a small angle (a 13° cone on a cylinder of 5° facets,
  /// each facet a long strip), which the absolute angle cannot tell from a coarser smooth
  /// surface's facets nor from the fine rings of a surface that turns fast.
  double mild_crease_angle = 10.0;
  double mild_crease_ratio = 2.0;
  double mild_crease_run = 0.02;
  /// Regions smaller than this (normalised units², 0 for none) are merged into the neighbour
  /// whose merged fit adds the least error, however well they fit on their own: a piece that
  /// small cannot be held, cut out or labelled. The command line sets it from 1 cm² of paper at
  /// the print size.
  double min_region_area = 0;
  /// Automatic mode never uses more proxies than this.
  int max_proxies = 100;
  /// Lloyd iterations per relaxation, at most (`--iterations`).
  int iterations = 30;
  /// κ (thesis §3.3, default 3): faces outside a region within κσ of it (dual-graph distance,
  /// σ the mean D_ij) join its fit with weight 1.5 · 0.5^⌈d/σ⌉ (0.75, 0.375, 0.19 for the first
  /// three σ). 0 turns fuzzy regions off. The band does not cross edges sharper than
  /// crease_angle and weighs fuzzy_mass of the region in all (docs/segmentation.md).
  double kappa = 3.0;
  /// The total weight of a region's fuzzy band, as a fraction of the region's own area: the
  /// band's faces keep the thesis's relative weights 1.5 · 0.5^⌈d/σ⌉ and are scaled together
  /// so that the band pulls as hard on any mesh resolution.
  double fuzzy_mass = 0.25;
  /// δ_plane and the classification tolerance (thesis default δ_plane = 0.005).
  ProxyOptions proxy;
  /// Optional pre-segmentation: one part label per face (empty: a single part). Regions never
  /// cross part boundaries.
  std::vector<int> face_part;
  /// Coarse to fine (docs/segmentation.md): a mesh with more faces than coarse_above (0: never)
  /// is segmented on a copy clustered down to about coarse_faces faces (cluster_vertices); its
  /// regions are carried to the mesh's faces and refined by at most refine_iterations Lloyd
  /// iterations on the mesh itself, restricted to bands along the region boundaries. A fixed
  /// proxy count above a quarter of coarse_faces segments the whole mesh instead.
  int coarse_above = 200000;
  int coarse_faces = 60000;
  int refine_iterations = 4;
  /// Called after every Lloyd iteration (may be empty).
  std::function<void(const SegmentProgress&)> progress;
};

/// One region and its proxy.
struct Region {
  Proxy proxy;
  std::vector<int> faces;     ///< sorted face indices
  int seed = -1;              ///< the face the region grows from: its lowest-error face
  double area = 0;            ///< normalised units²
  double error = 0;           ///< E': mean squared distance of its faces to the proxy
  double max_face_error = 0;  ///< largest per-face RMS distance
  /// Length of the longest chain of sharp edges inside the region, over √(region area).
  double crease_length = 0;
  /// Per face (aligned with `faces`): its mean squared distance to the proxy, d(t, P) / A_t.
  std::vector<double> face_error;
  int part = 0;
};

/// A segmentation of a mesh into connected regions.
struct Segmentation {
  std::vector<int> face_region;  ///< #F region index of each face
  std::vector<Region> regions;
  int iterations = 0;  ///< Lloyd iterations run in all
  /// Area-weighted mean squared distance of the whole mesh to its proxies, after every Lloyd
  /// iteration (normalised units²).
  std::vector<double> error_history;
  std::vector<int> region_history;  ///< the number of regions at each of those iterations
  double total_error = 0;           ///< the final value of that mean (normalised units²)
  /// Faces of the clustered copy the regions were found on (coarse to fine), 0 if on the mesh.
  int coarse_faces = 0;
  /// Coarse to fine: seconds on the copy (clustering included), seconds on the mesh itself
  /// (carrying the regions, refits, banded iterations, merges, types), and the Lloyd iterations
  /// run on the mesh itself. All 0 otherwise.
  double coarse_seconds = 0, fine_seconds = 0;
  int fine_iterations = 0;
  /// Seconds inside the Lloyd iterations on the mesh itself (each iteration's flood, refits
  /// and new seeds; not the proxies' seeding by splits, the merges or the final types), and
  /// how many there were: per iteration, the figure to set beside another Lloyd loop's.
  /// Coarse to fine, the copy's iterations are not among them (they are in coarse_seconds).
  double lloyd_seconds = 0;
  int lloyd_iterations = 0;
};

/// Segments a mesh into regions approximated by quadrics or planes.
///
/// Lloyd iterations: every proxy floods from its seed face through one global priority queue
/// keyed by d(t, P) (so every region is connected), then every region is refitted in parallel
/// (plane preference, fuzzy band), and its seed becomes its lowest-error face; a relaxation stops
/// when the partition repeats, the error stops dropping, or after `iterations`; the best
/// partition seen is kept. The count of proxies is fixed (`proxies`) or automatic (`max_error`).
/// Regions below `min_region_area` are then merged into a neighbour (smallest first).
/// \param mesh normalised mesh; \param facts its facts; \param moments face_moments(mesh)
/// \throw qc::InputError if face_part has the wrong size
/// \throw qc::UsageError if options.proxies exceeds the number of faces
Segmentation segment_quadrics(const Mesh& mesh, const MeshFacts& facts,
                              const std::vector<Moments>& moments, const SegmentOptions& options);

/// The creases of a mesh, per face edge (#F by 3, edge k from corner k to k + 1): edges whose
/// dihedral angle (between the two face normals) exceeds crease_angle, or exceeds
/// mild_crease_angle and mild_crease_ratio times the sharpest of the four other edges of its two
/// faces, both faces reaching mild_crease_run and twice its length across it (a kink between two
/// smooth surfaces of a faceted model). Border edges are not creases.
std::vector<std::array<char, 3>> crease_edges(const Mesh& mesh, const MeshFacts& facts,
                                              const SegmentOptions& options);

}  // namespace qc
