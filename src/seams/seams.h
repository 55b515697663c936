#pragma once
/// \file seams.h
/// The seam stage in one call: topology, tangent refits, curves.

#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_facts.h"
#include "quadric/moments.h"
#include "seams/seam_graph.h"
#include "segment/segmentation.h"

namespace qc {

/// The seam network and the surfaces it was computed on (the regions' proxies, with the
/// refits of refit_tangent_surfaces): later stages cut and lift on exactly these surfaces.
struct SeamNetwork {
  SeamGraph graph;
  std::vector<CanonicalQuadric> surfaces;  ///< one per region, normalised frame
};

/// build_seam_graph, then (projection method) refit_tangent_surfaces, then compute_seam_curves,
/// with each region's reach twice its worst face's RMS error.
/// \param moments per-face moments (face_moments)
SeamNetwork compute_seams(const Mesh& mesh, const MeshFacts& facts,
                          const std::vector<Moments>& moments, const Segmentation& segmentation,
                          const SeamOptions& options = {});

}  // namespace qc
