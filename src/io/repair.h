#pragma once
/// \file repair.h
/// Turns a polygon soup as read from a file into a clean indexed triangle mesh, and records
/// every change made.

#include <string>
#include <utility>
#include <vector>

#include "io/polygon_soup.h"
#include "mesh/mesh.h"

namespace qc {

/// What repair changed, by kind. Every count is zero for a clean triangle mesh.
struct RepairReport {
  long long polygons_triangulated = 0;  ///< input polygons with more than 3 corners
  long long nonsimple_polygons = 0;     ///< of those, polygons with no valid ear (fanned instead)
  long long merged_vertices = 0;        ///< points welded into an earlier point at the same place
  long long degenerate_faces = 0;       ///< faces removed: a repeated vertex or zero area
  long long duplicate_faces = 0;        ///< faces removed: same three vertices as another face
  long long non_manifold_splits = 0;    ///< vertex copies made to split non-manifold edges/vertices
  long long flipped_faces = 0;          ///< faces reversed to agree with their neighbours
  long long reoriented_components = 0;  ///< closed components turned to face outward
  long long unreferenced_vertices = 0;  ///< points used by no face, dropped

  /// (name, count) for every kind, in a fixed order; names are the JSON keys.
  std::vector<std::pair<std::string, long long>> items() const;
  long long total() const;
};

/// A repaired mesh and where its faces came from.
struct RepairedMesh {
  Mesh mesh;
  std::vector<int> face_polygon;  ///< #F index of the input polygon each face came from
  RepairReport report;
};

/// Triangulates, welds and repairs a polygon soup.
///
/// Polygons are triangulated by ear clipping in their best-fit plane; points at exactly the same
/// position are merged; faces with a repeated vertex, zero area, or the same vertices as another
/// face are removed; non-manifold edges and vertices are split and the faces oriented
/// consistently (CGAL Polygon_mesh_processing); each closed component is turned to enclose
/// positive volume; unused points are dropped.
/// \param soup points and polygons with valid indices (as returned by the readers); taken by
///        value so that a caller done with it can move it in and save a copy
/// \return a mesh satisfying the invariants documented on qc::Mesh. May have no faces.
RepairedMesh repair_soup(PolygonSoup soup);

}  // namespace qc
