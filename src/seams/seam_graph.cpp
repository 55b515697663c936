// Seam topology from a face labelling: boundary half-edges, region boundary loops, junctions,
// and the chains between them, each stored once and referenced by both regions.
#include "seams/seam_graph.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/errors.h"

namespace qc {

const char* to_string(SeamMethod m) {
  switch (m) {
    case SeamMethod::projection: return "projection";
    case SeamMethod::exact: return "exact";
    case SeamMethod::marching: return "marching";
    case SeamMethod::fallback: return "fallback";
  }
  return "unknown";
}

namespace {

/// A boundary half-edge: edge k of face f (from F[f][k] to F[f][k+1]) with the face's region
/// on its left and `neighbour` (a region, or -1 for the mesh border) on its right.
struct HalfEdge {
  int face, k, from, to, neighbour;
};

}  // namespace

SeamGraph build_seam_graph(const Mesh& mesh, const MeshFacts& facts,
                           const std::vector<int>& face_region, int region_count) {
  const int nf = static_cast<int>(mesh.F.size());
  const auto& across = facts.adjacency.across;
  auto neighbour_of = [&](int f, int k) {
    const int g = across[f][k];
    return g < 0 ? -1 : face_region[g];
  };
  auto is_boundary = [&](int f, int k) { return neighbour_of(f, k) != face_region[f]; };

  // Regions (and the border) around each vertex, to find junctions.
  std::vector<std::vector<int>> around(mesh.V.size());
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      auto& a = around[mesh.F[f][k]];
      a.push_back(face_region[f]);
      if (across[f][k] < 0) {
        around[mesh.F[f][k]].push_back(-1);
        around[mesh.F[f][(k + 1) % 3]].push_back(-1);
      }
    }
  std::vector<int> junction_of(mesh.V.size(), -1);
  SeamGraph g;
  g.regions.resize(static_cast<std::size_t>(region_count));
  for (std::size_t v = 0; v < around.size(); ++v) {
    auto& a = around[v];
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    if (a.size() >= 3) {
      junction_of[v] = static_cast<int>(g.junctions.size());
      Junction j;
      j.regions = a;
      j.mesh_vertex = static_cast<int>(v);
      j.point = mesh.V[v];
      g.junctions.push_back(j);
    }
  }

  // Boundary half-edges, and for each one the next along its region's boundary: rotate around
  // the end vertex through the region's faces until the next boundary edge.
  std::map<std::pair<int, int>, int> index;  // (face, k) -> half-edge id
  std::vector<HalfEdge> hes;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (is_boundary(f, k)) {
        index[{f, k}] = static_cast<int>(hes.size());
        hes.push_back({f, k, mesh.F[f][k], mesh.F[f][(k + 1) % 3], neighbour_of(f, k)});
      }
  auto next_of = [&](int h) {
    int f = hes[h].face, k = (hes[h].k + 1) % 3;  // edge leaving `to` in the same face
    for (std::size_t guard = 0; guard <= mesh.F.size(); ++guard) {
      if (is_boundary(f, k)) return index.at({f, k});
      const int gface = across[f][k];
      // Cross into the neighbour (same region) and take its edge leaving the same vertex.
      const int v = mesh.F[f][k];
      int j = 0;
      while (mesh.F[gface][j] != v) ++j;
      f = gface;
      k = j;
    }
    throw InternalError("build_seam_graph: no next boundary edge");
  };
  std::vector<int> next(hes.size());
  for (std::size_t h = 0; h < hes.size(); ++h) next[h] = next_of(static_cast<int>(h));

  // Which seam each undirected edge belongs to, once created.
  std::map<std::pair<int, int>, int> edge_seam;
  auto edge_key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };

  std::vector<char> used(hes.size(), 0);
  for (std::size_t h0 = 0; h0 < hes.size(); ++h0) {
    if (used[h0]) continue;
    // The loop through h0.
    std::vector<int> loop;
    for (int h = static_cast<int>(h0); !used[h]; h = next[h]) {
      used[h] = 1;
      loop.push_back(h);
    }
    const int region = face_region[hes[loop[0]].face];
    // Split the loop where a junction starts a half-edge (or where the neighbour changes, which
    // only happens at a junction).
    const std::size_t n = loop.size();
    std::size_t start = 0;
    bool has_break = false;
    for (std::size_t i = 0; i < n; ++i)
      if (junction_of[hes[loop[i]].from] >= 0) {
        start = i;
        has_break = true;
        break;
      }
    std::vector<SeamRef> refs;
    std::size_t i = 0;
    while (i < n) {
      // One piece: from loop[start + i] until the next junction.
      std::vector<int> piece;
      do {
        piece.push_back(loop[(start + i) % n]);
        ++i;
      } while (i < n && junction_of[hes[loop[(start + i) % n]].from] < 0);
      const HalfEdge& first = hes[piece.front()];
      const int other = first.neighbour;
      const auto key = edge_key(first.from, first.to);
      auto it = edge_seam.find(key);
      if (it != edge_seam.end()) {
        refs.push_back({it->second, true});  // the other side made it, running the other way
        continue;
      }
      Seam s;
      s.regions = {region, other};
      s.closed = !has_break;
      for (int h : piece) s.chain.push_back(hes[h].from);
      if (!s.closed) {
        s.chain.push_back(hes[piece.back()].to);
        s.junctions = {junction_of[s.chain.front()], junction_of[s.chain.back()]};
      }
      const int id = static_cast<int>(g.seams.size());
      for (int h : piece) edge_seam[edge_key(hes[h].from, hes[h].to)] = id;
      g.seams.push_back(std::move(s));
      refs.push_back({id, false});
    }
    g.regions[region].loops.push_back(std::move(refs));
  }
  // Seams are stored with a < b (border last): flip those made from the larger region's side.
  for (std::size_t s = 0; s < g.seams.size(); ++s) {
    Seam& seam = g.seams[s];
    if (seam.regions[1] >= 0 && seam.regions[1] < seam.regions[0]) {
      std::swap(seam.regions[0], seam.regions[1]);
      std::reverse(seam.chain.begin(), seam.chain.end());
      std::swap(seam.junctions[0], seam.junctions[1]);
      for (RegionBoundary& rb : g.regions)
        for (auto& loop : rb.loops)
          for (SeamRef& r : loop)
            if (r.seam == static_cast<int>(s)) r.reversed = !r.reversed;
    }
  }
  // The longest loop first.
  auto chain_length = [&](const Seam& seam) {
    double len = 0;
    for (std::size_t i = 0; i + 1 < seam.chain.size(); ++i)
      len += distance(mesh.V[seam.chain[i]], mesh.V[seam.chain[i + 1]]);
    if (seam.closed && seam.chain.size() > 1) len += distance(mesh.V[seam.chain.back()], mesh.V[seam.chain.front()]);
    return len;
  };
  for (RegionBoundary& rb : g.regions) {
    auto loop_length = [&](const std::vector<SeamRef>& loop) {
      double len = 0;
      for (const SeamRef& r : loop) len += chain_length(g.seams[r.seam]);
      return len;
    };
    std::stable_sort(rb.loops.begin(), rb.loops.end(), [&](const auto& a, const auto& b) {
      return loop_length(a) > loop_length(b);
    });
  }
  return g;
}

}  // namespace qc
