#pragma once
/// \file measure.h
/// How good a flattening is: stretch, boundary lengths, flips, overlap.

#include <array>
#include <vector>

#include "core/types.h"
#include "mesh/mesh.h"

namespace qc {

/// Quality of a 2D map of a piece (a disk, or a disk with holes). Per triangle, σ1 ≥ σ2 are the
/// singular values of the affine map from the 3D triangle (in its own plane) to the 2D one.
/// Means are weighted by 3D triangle area. Boundary edges are those of all its boundary loops.
struct UnfoldQuality {
  /// Stretch of a triangle: max(σ1, 1/σ2) − 1, the largest relative change of length of any
  /// direction in it (0 for an isometry, ∞ for a triangle collapsed to a segment).
  double mean_stretch = 0;
  double max_stretch = 0;
  /// Strain of a triangle: max(|σ1 − 1|, |σ2 − 1|), how far any direction in it is from its
  /// length on paper (evaluate's stretch, the figure paper takes or not: about 1–2 %).
  /// strain_p95: the area-weighted 95th percentile (95 % of the piece's 3D area strains no
  /// more); strain_max: the largest.
  double strain_p95 = 0;
  double strain_max = 0;
  /// Area-weighted mean of σ1/σ2 − 1 (0 where conformal).
  double mean_conformal = 0;
  /// Area-weighted mean of |log(σ1 σ2)| (0 where area is kept).
  double mean_area = 0;
  /// Σ 2D area / Σ 3D area (signed 2D areas).
  double area_ratio = 0;

  double boundary_length_3d = 0;  ///< Σ ℓ3D over boundary edges, the mesh's length unit
  double boundary_length_2d = 0;  ///< Σ ℓ2D over boundary edges
  /// Σ |ℓ2D − ℓ3D| / Σ ℓ3D: the relative boundary-length error at the map's own scale.
  double boundary_error = 0;
  /// max over boundary edges of |ℓ2D / ℓ3D − 1|.
  double max_boundary_error = 0;
  /// The thesis's boundary length distortion D: the 2D boundary scaled by
  /// s = Σ ℓ3D / Σ ℓ2D, then D = Σ |s ℓ2D − ℓ3D|, in the mesh's length unit.
  double D = 0;
  /// Mean over boundary edges of |s ℓ2D / ℓ3D − 1| (D per edge, relative; dimensionless).
  double D_mean = 0;

  int flipped = 0;  ///< triangles with signed 2D area ≤ 0
  /// Pairs of boundary edges of one loop that intersect (two consecutive edges count when they
  /// fold back onto each other), plus one per pair of loops that meet.
  int boundary_crossings = 0;
  bool overlap = false;  ///< boundary_crossings > 0: the piece's outline is not simple

  /// No flipped triangle and a simple outline: then the map is one-to-one.
  bool valid() const { return flipped == 0 && !overlap; }
};

/// Measures a flattening.
/// \param mesh a topological disk or a disk with holes, #V positions (any length unit), #F
///        triangles
/// \param uv #V 2D positions in the same unit
/// \throws SolverError if the mesh is not of genus 0 with a boundary, or uv has the wrong size
UnfoldQuality measure_unfolding(const Mesh& mesh, const std::vector<Vec2>& uv);

/// Number of pairs of edges of the closed polygon `loop` (edge i from loop[i] to loop[i+1],
/// the last back to loop[0]) that intersect or touch; consecutive edges count only when they
/// overlap along a segment. A uniform grid of about #loop cells: O(n) for outlines whose
/// edges have similar lengths, never all pairs.
int count_polygon_crossings(const std::vector<Vec2>& loop);

/// The crossing pairs themselves: (i, j) with i < j for each pair of edges counted by
/// count_polygon_crossings, sorted.
std::vector<std::array<int, 2>> polygon_crossings(const std::vector<Vec2>& loop);

/// Crossings of a piece's outline loops: count_polygon_crossings of each, plus one for every
/// pair of loops whose edges cross or touch (O(#a · #b) per pair, bounding boxes first).
int count_loop_crossings(const std::vector<std::vector<Vec2>>& loops);

}  // namespace qc
