#pragma once
/// \file triangle_grid.h
/// Nearest-triangle queries on a uniform grid.

#include <array>
#include <unordered_map>
#include <vector>

#include "mesh/mesh.h"

namespace qc {

/// The point of triangle (a, b, c) closest to p (Ericson, Real-Time Collision Detection, §5.1.5).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// A mesh's triangles bucketed in a uniform grid: each triangle is listed in every cell its
/// bounding box meets, so long thin CAD triangles are found from anywhere along them.
class TriangleGrid {
 public:
  /// \param cell edge of a grid cell, in the mesh's units (> 0)
  TriangleGrid(const Mesh& mesh, double cell);

  /// The triangle nearest to p within `radius` and its distance, or −1 (dist = radius) when
  /// none is that close. Exact point–triangle distances over the cells within the radius.
  int nearest(const Vec3& p, double radius, double& dist) const;

 private:
  struct KeyHash {
    std::size_t operator()(const std::array<long long, 3>& k) const {
      // Unsigned: wraps instead of overflowing.
      return static_cast<std::size_t>(static_cast<unsigned long long>(k[0]) * 73856093ULL ^
                                      static_cast<unsigned long long>(k[1]) * 19349663ULL ^
                                      static_cast<unsigned long long>(k[2]) * 83492791ULL);
    }
  };
  std::array<long long, 3> key(const Vec3& p) const;
  const Mesh& mesh_;
  double cell_;
  Vec3 lo_{0, 0, 0}, hi_{0, 0, 0};  ///< bounding box of the triangles
  std::unordered_map<std::array<long long, 3>, std::vector<int>, KeyHash> cells_;
};

}  // namespace qc
