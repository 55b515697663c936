// Fuzzy regions (thesis §3.3). The thesis's weight formula is garbled in the OCR copy; we read it
// as w = 1 inside and w = 1.5 · 0.5^⌈d/σ⌉ in the band (0.75, 0.375, 0.19 for κ = 3), and add two
// safeguards: only faces the region's current proxy already fits (within a tolerance) join, so
// that a sharp crease does not drag a proxy towards the neighbouring surface; and the band's
// total weight is capped relative to the region's area, so that it cannot swamp a small region
// (the thesis's worst case, where "the number of triangles in this part and in its fuzzy region
// are nearly equal").
#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "quadric/distance.h"
#include "segment/segmentation.h"

namespace qc {

void fuzzy_band(const Mesh& mesh, const MeshFacts& facts, const std::vector<int>& faces,
                const Quadric* current, double fit_tolerance, const SegmentOptions& options,
                std::vector<int>& band, std::vector<double>& weights) {
  band.clear();
  weights.clear();
  const double sigma = facts.sigma;
  const double radius = options.kappa * sigma;
  if (!(radius > 0) || faces.empty()) return;
  std::unordered_set<int> inside(faces.begin(), faces.end());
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
      if (g < 0 || inside.count(g)) continue;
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
      if (g < 0 || inside.count(g)) continue;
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
    if (current) {
      const Tri& t = mesh.F[f];
      const double a = facts.face_area[f];
      const double e = a > 0 ? std::sqrt(triangle_error(*current, mesh.V[t[0]], mesh.V[t[1]], mesh.V[t[2]]) / a) : 0;
      if (e > fit_tolerance) continue;
    }
    const double w = 1.5 * std::pow(0.5, std::max(1.0, std::ceil(d / sigma)));
    band.push_back(f);
    weights.push_back(w);
    band_area += w * facts.face_area[f];
  }
  const double cap = options.max_fuzzy_fraction * region_area;
  if (band_area > cap && band_area > 0)
    for (double& w : weights) w *= cap / band_area;
}

}  // namespace qc
