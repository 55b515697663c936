#include "seams/seams.h"

#include "seams/seam_curves.h"

namespace qc {

SeamNetwork compute_seams(const Mesh& mesh, const MeshFacts& facts,
                          const std::vector<Moments>& moments, const Segmentation& seg,
                          const SeamOptions& options) {
  SeamNetwork out;
  std::vector<double> reach;
  std::vector<Moments> region_moments;
  for (const Region& r : seg.regions) {
    out.surfaces.push_back(r.proxy.surface);
    reach.push_back(2 * r.max_face_error);
    region_moments.push_back(qc::region_moments(moments, r.faces));
  }
  out.graph = build_seam_graph(mesh, facts, seg.face_region, static_cast<int>(seg.regions.size()));
  if (!options.marching)
    refit_tangent_surfaces(out.graph, mesh, region_moments, out.surfaces, reach, options);
  compute_seam_curves(out.graph, mesh, out.surfaces, reach, options, seg.face_region);
  return out;
}

}  // namespace qc
