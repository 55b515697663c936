#pragma once
/// \file mesh_distance.h
/// Sampled Hausdorff distances between triangle meshes.

#include "mesh/mesh.h"

namespace qc {

/// One-sided Hausdorff distance from `from` to `to`: the largest distance from a sample of
/// `from` to the nearest point of `to` (exact point–triangle distances). Samples: every vertex
/// and, on every face longer than `spacing`, rows along its longest edge sampled at most
/// `spacing` apart (the density of a triangular lattice of that edge, on a sliver as on a
/// well-shaped face), so the result is at most `spacing` below the true distance (distance to
/// a mesh is 1-Lipschitz). Units of the meshes. A sample farther than `max_distance` from `to`
/// counts as max_distance (the search stops there).
double sampled_hausdorff(const Mesh& from, const Mesh& to, double spacing, double max_distance);

/// Where sampled_hausdorff is attained: the sample of `from` farthest from `to`.
struct FarthestSample {
  double distance = 0;  ///< as sampled_hausdorff (capped at max_distance)
  Vec3 point{0, 0, 0};  ///< the sample on `from` (the first such in vertex, then face order)
};

/// sampled_hausdorff with the sample where it is attained; deterministic.
FarthestSample sampled_farthest(const Mesh& from, const Mesh& to, double spacing,
                                double max_distance);

/// Area-weighted mean distance from `from` to `to`: on every face of `from`, the mean distance
/// of the same samples, corners included (the centroid for faces no longer than `spacing`),
/// weighted by the face's area. Capped at max_distance like sampled_hausdorff. Summed in face
/// order, so the result does not depend on the thread count.
double sampled_mean_distance(const Mesh& from, const Mesh& to, double spacing, double max_distance);

}  // namespace qc
