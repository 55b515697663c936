#pragma once
/// \file triangulate_domain.h
/// Constrained Delaunay triangulation with refinement of a planar domain (CGAL Mesh_2, the
/// substitute for Shewchuk's Triangle), with the size criterion measured on a lifted surface.

#include <array>
#include <functional>
#include <vector>

#include "core/types.h"

namespace qc::cgal {

/// A planar straight-line graph: points and the segments between them that must be edges.
struct Domain {
  std::vector<Vec2> points;
  std::vector<std::array<int, 2>> segments;  ///< indices into points
  /// Per segment: true for the domain's boundary (loops), false for a constraint inside it (a
  /// cut). The meshed part is where the boundary segments nest an odd number of times (even–odd
  /// rule), whatever the inner constraints do.
  std::vector<char> is_boundary;
};

/// The triangulation of the domain's meshed components.
struct DomainTriangulation {
  /// The input points first, in input order (an input point that repeats another is mapped to
  /// it: see `input_vertex`), then the Steiner points refinement added.
  std::vector<Vec2> points;
  std::vector<int> input_vertex;  ///< #input points: the vertex each input point became
  std::vector<Tri> triangles;     ///< counter-clockwise in the plane
};

/// Refinement criteria of triangulate_domain.
struct RefineCriteria {
  /// Largest allowed edge length measured between lifted points (|lift(p) − lift(q)|), in the
  /// lifted space's units; 0 for none.
  double max_edge = 0;
  /// Bound on sin² of the smallest angle in the plane (0.125: about 20.7°, CGAL's default with
  /// guaranteed termination).
  double shape_bound = 0.125;
  std::size_t max_points = 2'000'000;  ///< refinement stops adding Steiner points here
};

/// Triangulates the domain: constrained Delaunay of the points and segments, refined until
/// every triangle meets the criteria. Input segments are never split (CGAL's mesher without edge
/// refinement), so every input segment is an edge of the output, and Steiner points lie
/// strictly inside the meshed components. Crossing input segments are split at their crossing
/// (the new vertex is a Steiner point).
/// Decides whether a component of the unrefined triangulation (bounded by any segments) is
/// meshed, from sample points inside it (centroids of its largest triangles) and its even–odd
/// nesting by the boundary segments. Empty: the nesting decides.
using ComponentFilter = std::function<bool(const std::vector<Vec2>& samples, bool odd_nesting)>;

/// \param lift maps a plane point to the surface the size criterion is measured on
DomainTriangulation triangulate_domain(const Domain& domain,
                                       const std::function<Vec3(const Vec2&)>& lift,
                                       const RefineCriteria& criteria,
                                       const ComponentFilter& filter = {});

}  // namespace qc::cgal
