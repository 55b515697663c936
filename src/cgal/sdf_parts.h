#pragma once
/// \file sdf_parts.h
/// Facade over CGAL Surface_mesh_segmentation (shape diameter function). No CGAL types leak out.

#include <vector>

#include "mesh/mesh.h"

namespace qc::cgal {

/// Part labels from CGAL's shape-diameter-function segmentation: sdf_values, then
/// segmentation_from_sdf_values with `clusters` SDF levels and smoothness `lambda` (CGAL's
/// defaults 5 and 0.26). Each part is a set of faces of similar thickness (a limb, a body).
/// \return #F part label per face, labels 0 … P−1
std::vector<int> sdf_parts(const Mesh& mesh, int clusters = 5, double lambda = 0.26);

}  // namespace qc::cgal
