#pragma once
// CGAL's Surface_mesh_parameterization (LSCM and ARAP, free border), as timing and quality
// peers for the unfolding benchmark. Benchmark-only facade: no CGAL types in this header.
#include <string>
#include <vector>

#include "core/types.h"
#include "mesh/mesh.h"

namespace qc::bench {

struct ParamRun {
  std::vector<Vec2> uv;  ///< #V positions (CGAL's scale: its two pinned vertices)
  double seconds = 0;    ///< parameterize() only; building the Surface_mesh is not counted
  bool ok = false;       ///< CGAL reported success
  std::string status;    ///< CGAL's error-code text
};

/// LSCM_parameterizer_3 with its default border (Two_vertices_parameterizer_3) and solver.
ParamRun cgal_lscm(const Mesh& mesh);
/// ARAP_parameterizer_3 with its defaults: λ = 1000, 50 iterations, tolerance 1e-6, LSCM start.
ParamRun cgal_arap(const Mesh& mesh);

}  // namespace qc::bench
