#pragma once
/// \file fuzzy.h
/// The fuzzy band of a region (thesis §3.3): the faces just outside it that its proxy fit
/// also sees, with weights falling off with their distance.

#include <array>
#include <functional>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_facts.h"
#include "segment/segmentation.h"

namespace qc {

/// A region's fuzzy band and its weights (thesis §3.3): the faces outside `faces` within κσ of it
/// (dual-graph distance over the D_ij, not crossing creases: crease_edges), weighted
/// 1.5 · 0.5^⌈d/σ⌉ and scaled together so that Σ w·area = fuzzy_mass · (region area). Faces
/// come out in increasing index order.
void fuzzy_band(const Mesh& mesh, const MeshFacts& facts, const std::vector<int>& faces,
                const SegmentOptions& options, std::vector<int>& band,
                std::vector<double>& weights);

/// The same, with membership of the region given as a predicate (O(1) per test) and the
/// creases given (crease_edges of the same mesh and options).
void fuzzy_band(const Mesh& mesh, const MeshFacts& facts, const std::vector<int>& faces,
                const std::function<bool(int)>& is_inside,
                const std::vector<std::array<char, 3>>& creases, const SegmentOptions& options,
                std::vector<int>& band, std::vector<double>& weights);

}  // namespace qc
