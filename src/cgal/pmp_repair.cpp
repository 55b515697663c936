// The only translation unit that includes CGAL Polygon_mesh_processing: it is costly to compile.
#include "cgal/pmp_repair.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>

namespace qc::cgal {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

Point to_point(const Vec3& p) { return Point(p[0], p[1], p[2]); }

/// True if triangle (a, b, c) lists the same corners as (x, y, z) in the same cyclic order,
/// comparing positions (orient_polygon_soup may have replaced an index by a copy of its point).
bool same_cycle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& x, const Vec3& y,
                const Vec3& z) {
  return (a == x && b == y && c == z) || (a == y && b == z && c == x) ||
         (a == z && b == x && c == y);
}

}  // namespace

bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  return CGAL::collinear(to_point(a), to_point(b), to_point(c));
}

void repair_triangle_soup(std::vector<Vec3>& points, std::vector<Tri>& tris,
                          std::vector<int>& tri_source, RepairReport& report) {
  std::vector<Point> pts;
  pts.reserve(points.size());
  for (const Vec3& p : points) pts.push_back(to_point(p));
  std::vector<std::vector<std::size_t>> polys(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i)
    polys[i] = {std::size_t(tris[i][0]), std::size_t(tris[i][1]), std::size_t(tris[i][2])};

  const std::size_t points_before = pts.size();
  PMP::orient_polygon_soup(pts, polys);
  report.non_manifold_splits += static_cast<long long>(pts.size() - points_before);
  auto pos = [&](std::size_t i) { return Vec3{pts[i].x(), pts[i].y(), pts[i].z()}; };
  for (std::size_t i = 0; i < polys.size(); ++i) {
    const Vec3 a = points[tris[i][0]], b = points[tris[i][1]], c = points[tris[i][2]];
    if (!same_cycle(a, b, c, pos(polys[i][0]), pos(polys[i][1]), pos(polys[i][2])))
      ++report.flipped_faces;
  }

  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(pts, polys, sm);
  // polygon_soup_to_polygon_mesh adds faces in soup order; tag each with its source.
  auto [fsrc, created] = sm.add_property_map<SurfaceMesh::Face_index, int>("f:source", -1);
  (void)created;
  {
    std::size_t i = 0;
    for (SurfaceMesh::Face_index f : sm.faces()) fsrc[f] = tri_source[i++];
  }
  // Count the zero-area faces first: a "cap" is repaired by an edge flip, which removes no face.
  std::vector<SurfaceMesh::Face_index> degenerate;
  PMP::degenerate_faces(sm, std::back_inserter(degenerate));
  report.degenerate_faces += static_cast<long long>(degenerate.size());
  if (!degenerate.empty()) PMP::remove_degenerate_faces(sm);
  report.non_manifold_splits += static_cast<long long>(PMP::duplicate_non_manifold_vertices(sm));

  // Back to plain arrays; collect_garbage compacts the indices and keeps the face tags.
  sm.collect_garbage();
  points.clear();
  for (SurfaceMesh::Vertex_index v : sm.vertices()) {
    const Point& p = sm.point(v);
    points.push_back({p.x(), p.y(), p.z()});
  }
  tris.clear();
  tri_source.clear();
  for (SurfaceMesh::Face_index f : sm.faces()) {
    Tri t{};
    int k = 0;
    for (SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(sm.halfedge(f), sm))
      if (k < 3) t[k++] = static_cast<int>(static_cast<std::size_t>(v));
    tris.push_back(t);
    tri_source.push_back(fsrc[f]);
  }
}

}  // namespace qc::cgal
