#pragma once
/// \file marching.h
/// The thesis's seam method (§3.4), kept as a comparison for the projection method.

#include <string>
#include <vector>

#include "quadric/classify.h"

namespace qc {

/// An oriented bounding box (PCA axes) of a point set, for the thesis's branch test.
struct OrientedBox {
  Vec3 center{};
  Mat3 axes{};  ///< columns: unit axes
  Vec3 half_extent{};
  bool contains(const Vec3& p) const;
};

/// PCA box of the points, its half extents scaled by `scale`.
OrientedBox oriented_box(const std::vector<Vec3>& points, double scale);

/// Result of march_intersection.
struct MarchResult {
  bool ok = false;
  std::string failure;      ///< why it failed: "no start point", "did not close", "wrong branch"
  std::vector<Vec3> curve;  ///< the traced closed curve
  int steps = 0;
};

/// The thesis's marching: a start point by its Algorithm 3.1 from `start` (walk towards the
/// midpoint of the two feet until both surfaces' signs flip, repeated; the pencil P_i + λP_j
/// when it stalls), then steps of length `step` along N_i × N_j, each corrected by
/// p ← (p + p_i + p_j)/3, until the curve returns to its start (or `max_steps`: failure). The
/// curve is kept only if at least `ratio` of its length lies in each region's box (scaled 1.2
/// by the caller).
MarchResult march_intersection(const CanonicalQuadric& a, const CanonicalQuadric& b,
                               const Vec3& start, double step, int max_steps,
                               const OrientedBox& box_a, const OrientedBox& box_b, double ratio);

}  // namespace qc
