#pragma once
/// \file pmp_repair.h
/// Facade over CGAL Polygon_mesh_processing's soup and mesh repair. No CGAL types leak out.

#include <vector>

#include "core/types.h"
#include "io/repair.h"

namespace qc::cgal {

/// Makes a triangle soup a clean, consistently oriented manifold mesh.
///
/// Runs CGAL's orient_polygon_soup (splits non-manifold edges and vertices by duplicating
/// points, orients faces consistently), converts to a Surface_mesh, removes zero-area faces with
/// remove_degenerate_faces (edge collapses and flips that keep the surface closed) and splits any
/// non-manifold vertex left with duplicate_non_manifold_vertices.
/// \param[in,out] points positions; points may be added
/// \param[in,out] tris triangles with distinct, in-range indices; replaced by the result
/// \param[in,out] tri_source per triangle, a caller's tag (input polygon); kept in step
/// \param[in,out] report the counts of flipped faces, splits and removed degenerate faces
void repair_triangle_soup(std::vector<Vec3>& points, std::vector<Tri>& tris,
                          std::vector<int>& tri_source, RepairReport& report);

/// True if the triangle's three points are exactly collinear (exact predicate).
bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace qc::cgal
