#include "cgal_vsa.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_shape_approximation.h>

#include <chrono>

namespace qc::bench {

VsaTiming time_cgal_vsa(const Mesh& mesh, int proxies, int iterations) {
  std::vector<int> unused;
  return cgal_vsa_partition(mesh, proxies, iterations, unused);
}

VsaTiming cgal_vsa_partition(const Mesh& mesh, int proxies, int iterations,
                             std::vector<int>& face_proxy) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vid;
  for (const Vec3& p : mesh.V) vid.push_back(sm.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  for (const Tri& t : mesh.F) sm.add_face(vid[t[0]], vid[t[1]], vid[t[2]]);
  using Vpm = boost::property_map<SurfaceMesh, boost::vertex_point_t>::type;
  namespace VSA = CGAL::Surface_mesh_approximation;
  using Metric = VSA::L21_metric_plane_proxy<SurfaceMesh>;
  using Vsa = CGAL::Variational_shape_approximation<SurfaceMesh, Vpm, Metric>;
  const Metric metric(sm, get(boost::vertex_point, sm));
  Vsa vsa(sm, get(boost::vertex_point, sm), metric);
  using clock = std::chrono::steady_clock;
  VsaTiming t;
  const auto t0 = clock::now();
  vsa.initialize_seeds(CGAL::parameters::seeding_method(VSA::HIERARCHICAL)
                           .max_number_of_proxies(static_cast<std::size_t>(proxies)));
  const auto t1 = clock::now();
  vsa.run(static_cast<std::size_t>(iterations));
  const auto t2 = clock::now();
  t.seeding_seconds = std::chrono::duration<double>(t1 - t0).count();
  t.iterations_seconds = std::chrono::duration<double>(t2 - t1).count();
  t.proxies = static_cast<int>(vsa.number_of_proxies());
  auto fmap = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:proxy", 0).first;
  vsa.proxy_map(fmap);
  face_proxy.assign(mesh.F.size(), -1);
  std::size_t k = 0;
  for (SurfaceMesh::Face_index f : sm.faces()) face_proxy[k++] = static_cast<int>(fmap[f]);
  return t;
}

}  // namespace qc::bench
