#pragma once
/// \file simplify_mesh.h
/// A dense mesh simplified within a distance bound by half-edge collapses ordered by the
/// quadric error metric (Garland and Heckbert 1997): every vertex kept is one of the input's, so
/// the simplified surface's corners lie on the input surface, and each face kept is an input
/// face with some corners moved along its edges (docs/simplify.md).

#include <vector>

#include "mesh/mesh.h"

namespace qc {

/// How far to simplify.
struct SimplifyOptions {
  /// Stop at this many faces (or fewer).
  int target_faces = 100000;
  /// Largest root mean square distance, in the mesh's units, of the input faces a kept vertex
  /// stands for (the faces of the vertices collapsed into it, weighted by their area) from
  /// that vertex, measured by their planes; no collapse goes past it (0: only collapses within
  /// a plane).
  double max_error = 0;
  /// No face turns further than this from the input face it was, in degrees.
  double max_normal_turn_deg = 45;
  /// No collapse makes a face of a shape quality below this, or below the worst face it
  /// changes had before (quality 4√3·area / sum of squared edges: 1 for an equilateral
  /// triangle, 0 for a sliver).
  double min_quality = 0.2;
  /// A mesh of more faces than this is simplified first in `blocks` parts at once (runs of
  /// vertices along a Morton curve, each with the faces it touches; the vertices of faces
  /// that span two parts kept), then whole. The result depends on neither the machine nor its
  /// threads. 0: never.
  long long parallel_above = 200000;
  int blocks = 4;  ///< parts of the first pass, at least 2
};

/// A simplified mesh and how it stands to the input.
struct SimplifiedMesh {
  Mesh mesh;
  /// #V of `mesh`: the input vertex each vertex is (its position is that vertex's).
  std::vector<int> vertex_of;
  /// #F of `mesh`: the input face each face was (the same corners but those moved).
  std::vector<int> face_of;
  /// The largest error of a collapse made (as SimplifyOptions::max_error), in mesh units.
  double largest_error = 0;
  /// Collapses made.
  int collapses = 0;
};

/// Simplifies `mesh` by collapsing a vertex into a neighbour, cheapest first by the quadric
/// error of the kept vertex, while there are more than `target_faces` faces and the next
/// collapse keeps within `max_error`. Border vertices, and those with `locked[v]` 1 or 2 (the
/// caller's group boundaries, colour seams), are never removed, and nothing is collapsed into
/// a vertex with `locked[v]` 2 (one whose corners carry different values); a collapse is made only
/// if it keeps the mesh manifold with the same topology (the link condition), makes no face that
/// exists already, turns no face past max_normal_turn_deg and makes no face below
/// min_quality. Deterministic (ties go to the vertex first along a Morton curve).
/// \pre `mesh` as read_mesh leaves it (clean, manifold, oriented); `locked` empty or #V.
/// \throw TimeLimitError when the time limit (set_time_limit) passes.
/// O(F log F) time, O(F) memory.
SimplifiedMesh simplify_mesh(const Mesh& mesh, const std::vector<char>& locked,
                             const SimplifyOptions& options);

}  // namespace qc
