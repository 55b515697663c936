#pragma once
/// \file triangle_grid.h
/// Nearest-triangle queries on a uniform grid.

#include <array>
#include <vector>

#include "mesh/mesh.h"

namespace qc {

/// The mean length of the triangles' first edges: a cheap measure of a mesh's edge length, for
/// sizing grids and tolerances (0 for a mesh without triangles).
double mean_edge_length(const Mesh& mesh);

/// The point of triangle (a, b, c) closest to p (Ericson, Real-Time Collision Detection, §5.1.5).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Whether triangle (a, b, c) meets the axis-aligned box of that centre and half extents
/// (closed sets): the separating-axis test of Akenine-Möller (2001) — the box's three axes, the
/// triangle's normal and the nine cross products of its edges with the axes. A triangle without
/// area is tested on the axes alone and its edges' (a point or segment is kept where its box
/// meets the box: conservative).
bool triangle_meets_box(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& centre,
                        const Vec3& half);

/// A mesh's triangles bucketed in a uniform grid over their bounding box: each triangle is
/// listed in every cell of its bounding box, or where that box spans more than two cells along
/// an axis, in every cell it meets (triangle_meets_box, each cell grown by a hair so that no
/// rounding leaves a touching triangle out): long thin CAD triangles are found from anywhere
/// along them and crowd no cell they only pass by. The cells are one flat array (the cell edge
/// grows if the box would need more than 16 cells per triangle, at least 2²⁰ cells).
class TriangleGrid {
 public:
  /// \param cell edge of a grid cell, in the mesh's units (> 0)
  TriangleGrid(const Mesh& mesh, double cell);

  /// The triangle nearest to p within `radius` and its distance, or −1 (dist = radius) when
  /// none is that close. Exact point–triangle distances over the cells within the radius.
  /// With `enough` > 0 the search stops at the first triangle nearer than that: then `dist`
  /// is that triangle's distance, below `enough` but maybe not the least (what a farthest
  /// sample needs to know: this point is not it).
  int nearest(const Vec3& p, double radius, double& dist, double enough = 0) const;

 private:
  const Mesh& mesh_;
  double cell_;
  Vec3 lo_{0, 0, 0}, hi_{0, 0, 0};  ///< bounding box of the triangles; cell (0, 0, 0) starts at lo_
  std::array<long long, 3> dims_{0, 0, 0};
  /// Cell c's triangles are tris_[start_[c] .. start_[c + 1]) (cells in x-fastest order).
  std::vector<long long> start_;
  std::vector<int> tris_;
  /// Per triangle, a bounding sphere: a cheap lower bound on the distance before the exact one.
  std::vector<Vec3> centre_;
  std::vector<double> radius_;
};

}  // namespace qc
