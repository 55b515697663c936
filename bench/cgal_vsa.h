#pragma once
#include <vector>
// CGAL's variational shape approximation (planar L21 proxies), as a timing peer for the
// segmentation benchmark. Benchmark-only facade: no CGAL types in this header.
#include "mesh/mesh.h"

namespace qc::bench {

struct VsaTiming {
  double seeding_seconds = 0;     ///< initialize_seeds (hierarchical, to `proxies`)
  double iterations_seconds = 0;  ///< run(iterations)
  int proxies = 0;                ///< proxies CGAL ended with
};

VsaTiming time_cgal_vsa(const Mesh& mesh, int proxies, int iterations);

/// The same run, also giving the proxy of every face (#F, in mesh.F order).
VsaTiming cgal_vsa_partition(const Mesh& mesh, int proxies, int iterations,
                             std::vector<int>& face_proxy);

}  // namespace qc::bench
