// Fuzzy regions (thesis §3.3). The thesis's weight formula is garbled in the OCR copy; we read it
// as w = 1 inside and w = 1.5 · 0.5^⌈d/σ⌉ in the band (0.75, 0.375, 0.19 for κ = 3), and add two
// safeguards: the band does not cross creases (crease_edges), because
// across a crease the neighbouring surface carries no information about this one and would only
// bend the proxy towards it (and the two proxies meet at a crease anyway); and the band's total
// weight is set to a fixed fraction of the region's area. The thesis's absolute weights make the
// band's pull shrink with the mesh resolution (κσ is a few rings of faces whatever their size):
// on a 60k-face blend of two ellipsoids the halves' fits still missed each other at κ = 3 and
// needed κ = 6–12 even with weight 1. A band normalised to 25 % of the region's mass made them
// meet at κ = 1 and 3, at every resolution tried, and it also cannot swamp a small region (the
// thesis's worst case, where "the number of triangles in this part and in its fuzzy region are
// nearly equal").
#include "segment/fuzzy.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

namespace qc {

void fuzzy_band(const Mesh& mesh, const MeshFacts& facts, const std::vector<int>& faces,
                const SegmentOptions& options, std::vector<int>& band,
                std::vector<double>& weights) {
  std::vector<char> member(mesh.F.size(), 0);
  for (int f : faces) member[f] = 1;
  fuzzy_band(
      mesh, facts, faces, [&](int f) { return member[f] != 0; }, crease_edges(mesh, facts, options),
      options, band, weights);
}

void fuzzy_band(const Mesh& mesh, const MeshFacts& facts, const std::vector<int>& faces,
                const std::function<bool(int)>& is_inside,
                const std::vector<std::array<char, 3>>& creases, const SegmentOptions& options,
                std::vector<int>& band, std::vector<double>& weights) {
  band.clear();
  weights.clear();
  const double sigma = facts.sigma;
  const double radius = options.kappa * sigma;
  if (!(radius > 0) || faces.empty()) return;
  // Multi-source Dijkstra on the dual graph from the region's faces, D_ij as edge lengths,
  // expanding only outside faces closer than κσ.
  std::unordered_map<int, double> dist;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  auto dual_length = [&](int f, int k) {
    const int g = facts.adjacency.across[f][k];
    const Tri& t = mesh.F[f];
    const Vec3 mid = 0.5 * (mesh.V[t[k]] + mesh.V[t[(k + 1) % 3]]);
    return distance(facts.face_centroid[f], mid) + distance(mid, facts.face_centroid[g]);
  };
  for (int f : faces)
    for (int k = 0; k < 3; ++k) {
      const int g = facts.adjacency.across[f][k];
      if (g < 0 || is_inside(g) || creases[f][k]) continue;
      const double d = dual_length(f, k);
      if (d >= radius) continue;
      auto it = dist.find(g);
      if (it == dist.end() || d < it->second) {
        dist[g] = d;
        pq.push({d, g});
      }
    }
  while (!pq.empty()) {
    const auto [d, f] = pq.top();
    pq.pop();
    if (d > dist[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const int g = facts.adjacency.across[f][k];
      if (g < 0 || is_inside(g) || creases[f][k]) continue;
      const double nd = d + dual_length(f, k);
      if (nd >= radius) continue;
      auto it = dist.find(g);
      if (it == dist.end() || nd < it->second) {
        dist[g] = nd;
        pq.push({nd, g});
      }
    }
  }
  // Deterministic order: by face index.
  std::vector<std::pair<int, double>> found(dist.begin(), dist.end());
  std::sort(found.begin(), found.end());
  double region_area = 0, band_area = 0;
  for (int f : faces) region_area += facts.face_area[f];
  for (const auto& [f, d] : found) {
    const double w = 1.5 * std::pow(0.5, std::max(1.0, std::ceil(d / sigma)));
    band.push_back(f);
    weights.push_back(w);
    band_area += w * facts.face_area[f];
  }
  if (band_area > 0)
    for (double& w : weights) w *= options.fuzzy_mass * region_area / band_area;
}

}  // namespace qc
