#pragma once
/// \file triangulate_polygon.h
/// One polygon of a mesh file into triangles.

#include <vector>

#include "core/types.h"

namespace qc {

/// Splits one polygon (corner indices into `points`) into triangles by ear clipping in the plane
/// of its Newell normal; appends the triangles to `out`. Returns false when the polygon has no
/// valid ear at some step (self-intersecting or degenerate) and was finished as a fan.
bool triangulate_polygon(const std::vector<Vec3>& points, const int* corners, int n,
                         std::vector<Tri>& out);

}  // namespace qc
