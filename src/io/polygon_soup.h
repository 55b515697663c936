#pragma once
/// \file polygon_soup.h
/// What a mesh file holds before repair: points and polygons, exactly as read.

#include <array>
#include <string>
#include <vector>

#include "core/types.h"
#include "io/surface_colour.h"

namespace qc {

/// Points and polygons as they were read from a file, before triangulation and repair.
///
/// Polygon k has the corners `corners[polygon_start[k] .. polygon_start[k+1])`, each an index
/// into `points` (already checked to be in range by the reader). Readers of formats with named
/// groups (OBJ `g`/`o`, one assimp mesh per group) fill `polygon_group` with one entry per polygon
/// and `group_names`; others leave both empty.
struct PolygonSoup {
  std::vector<Vec3> points;
  std::vector<int> corners;
  std::vector<int> polygon_start{0};
  std::vector<int> polygon_group;
  std::vector<std::string> group_names;
  /// Colour, where the file has it (all empty otherwise): RGB in [0, 1] per point (PLY red green
  /// blue, OBJ `v x y z r g b`); texture coordinates (OBJ `vt`) and per corner an index into
  /// them or −1; per polygon an index into `materials` or −1.
  std::vector<std::array<float, 3>> point_colour;
  std::vector<Vec2> uvs;
  std::vector<int> corner_uv;
  std::vector<int> polygon_material;
  std::vector<SurfaceMaterial> materials;
  std::vector<std::string> warnings;  ///< colour the reader could not read, one line each

  std::size_t polygon_count() const { return polygon_start.size() - 1; }
  /// Appends a polygon from its corner indices.
  void add_polygon(const int* c, std::size_t n) {
    corners.insert(corners.end(), c, c + n);
    polygon_start.push_back(static_cast<int>(corners.size()));
  }
};

}  // namespace qc
