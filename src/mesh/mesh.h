#pragma once
/// \file mesh.h
/// The indexed triangle mesh every stage works on.

#include <vector>

#include "core/types.h"

namespace qc {

/// An indexed triangle mesh.
///
/// `V` is #V by 3 positions, `F` is #F by 3 vertex indices into `V`, counter-clockwise seen from
/// outside. After `read_mesh` the mesh is clean: every face has three distinct vertices and
/// non-zero area, no face is repeated, every edge has one or two faces, every vertex is manifold,
/// neighbouring faces are consistently oriented, and every vertex is used.
struct Mesh {
  std::vector<Vec3> V;  ///< #V positions
  std::vector<Tri> F;   ///< #F triangles
};

}  // namespace qc
