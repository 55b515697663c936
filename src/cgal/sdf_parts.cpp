// The only translation unit that includes CGAL's Surface_mesh_segmentation.
#include "cgal/sdf_parts.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

namespace qc::cgal {

std::vector<int> sdf_parts(const Mesh& mesh, int clusters, double lambda) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
  using Face = SurfaceMesh::Face_index;
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vid;
  vid.reserve(mesh.V.size());
  for (const Vec3& p : mesh.V) vid.push_back(sm.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  std::vector<Face> fid;
  fid.reserve(mesh.F.size());
  for (const Tri& t : mesh.F) fid.push_back(sm.add_face(vid[t[0]], vid[t[1]], vid[t[2]]));
  auto sdf = sm.add_property_map<Face, double>("f:sdf", 0.0).first;
  auto seg = sm.add_property_map<Face, std::size_t>("f:segment", 0).first;
  CGAL::sdf_values(sm, sdf);
  CGAL::segmentation_from_sdf_values(sm, sdf, seg, static_cast<std::size_t>(clusters), lambda);
  std::vector<int> out(mesh.F.size(), 0);
  for (std::size_t f = 0; f < fid.size(); ++f)
    out[f] = fid[f] == SurfaceMesh::null_face() ? 0 : static_cast<int>(seg[fid[f]]);
  return out;
}

}  // namespace qc::cgal
