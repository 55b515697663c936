#include "cgal_param.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <chrono>

namespace qc::bench {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = SurfaceMesh::Vertex_index;
namespace SMP = CGAL::Surface_mesh_parameterization;

template <typename Parameterizer>
ParamRun run(const Mesh& mesh, Parameterizer parameterizer) {
  SurfaceMesh sm;
  std::vector<VertexIndex> vid;
  vid.reserve(mesh.V.size());
  for (const Vec3& p : mesh.V) vid.push_back(sm.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  for (const Tri& t : mesh.F) sm.add_face(vid[t[0]], vid[t[1]], vid[t[2]]);
  auto uvmap = sm.add_property_map<VertexIndex, Kernel::Point_2>("v:uv").first;
  const auto bhd = CGAL::Polygon_mesh_processing::longest_border(sm).first;

  ParamRun r;
  const auto t0 = std::chrono::steady_clock::now();
  const SMP::Error_code err = SMP::parameterize(sm, parameterizer, bhd, uvmap);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.ok = err == SMP::OK;
  r.status = SMP::get_error_message(err);
  r.uv.resize(mesh.V.size());
  for (std::size_t v = 0; v < vid.size(); ++v) r.uv[v] = {uvmap[vid[v]].x(), uvmap[vid[v]].y()};
  return r;
}

}  // namespace

ParamRun cgal_lscm(const Mesh& mesh) { return run(mesh, SMP::LSCM_parameterizer_3<SurfaceMesh>()); }

ParamRun cgal_arap(const Mesh& mesh) { return run(mesh, SMP::ARAP_parameterizer_3<SurfaceMesh>()); }

}  // namespace qc::bench
