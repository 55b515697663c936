// Seam topology from a face labelling: boundary half-edges, region boundary loops, junctions,
// and the chains between them, each stored once and referenced by both regions.
#include "seams/seam_graph.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "core/edge_key.h"
#include "core/errors.h"
#include "core/polyline.h"

namespace qc {

const char* to_string(SeamMethod m) {
  switch (m) {
    case SeamMethod::projection:
      return "projection";
    case SeamMethod::exact:
      return "exact";
    case SeamMethod::marching:
      return "marching";
    case SeamMethod::fallback:
      return "fallback";
    case SeamMethod::chain:
      return "chain";
  }
  return "unknown";
}

namespace {

/// A boundary half-edge: edge k of face f (from F[f][k] to F[f][k+1]) with the face's region
/// on its left and `neighbour` (a region, or -1 for the mesh border) on its right.
struct HalfEdge {
  int face, k, from, to, neighbour;
};

/// The labelling seen from the faces: which region lies across each edge, and whether the
/// edge is on a region's boundary.
struct Labelling {
  const Mesh& mesh;
  const std::vector<std::array<int, 3>>& across;
  const std::vector<int>& face_region;
  int neighbour_of(int f, int k) const {
    const int g = across[f][k];
    return g < 0 ? -1 : face_region[g];
  }
  bool is_boundary(int f, int k) const { return neighbour_of(f, k) != face_region[f]; }
};

/// The junctions (vertices where three or more regions, or two and the border, meet) into
/// g.junctions; returns each vertex's junction, or -1.
std::vector<int> find_junctions(const Labelling& l, SeamGraph& g) {
  const Mesh& mesh = l.mesh;
  // Regions (and the border) around each vertex.
  std::vector<std::vector<int>> around(mesh.V.size());
  for (std::size_t f = 0; f < mesh.F.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      around[mesh.F[f][k]].push_back(l.face_region[f]);
      if (l.across[f][k] < 0) {
        around[mesh.F[f][k]].push_back(-1);
        around[mesh.F[f][(k + 1) % 3]].push_back(-1);
      }
    }
  std::vector<int> junction_of(mesh.V.size(), -1);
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
  return junction_of;
}

/// Every boundary half-edge, and for each one the next along its region's boundary (rotating
/// around the end vertex through the region's faces until the next boundary edge).
std::vector<HalfEdge> boundary_half_edges(const Labelling& l, std::vector<int>& next) {
  const Mesh& mesh = l.mesh;
  std::map<std::pair<int, int>, int> index;  // (face, k) -> half-edge id
  std::vector<HalfEdge> hes;
  for (int f = 0; f < static_cast<int>(mesh.F.size()); ++f)
    for (int k = 0; k < 3; ++k)
      if (l.is_boundary(f, k)) {
        index[{f, k}] = static_cast<int>(hes.size());
        hes.push_back({f, k, mesh.F[f][k], mesh.F[f][(k + 1) % 3], l.neighbour_of(f, k)});
      }
  auto next_of = [&](int h) {
    int f = hes[h].face, k = (hes[h].k + 1) % 3;  // edge leaving `to` in the same face
    for (std::size_t guard = 0; guard <= mesh.F.size(); ++guard) {
      if (l.is_boundary(f, k)) return index.at({f, k});
      const int gface = l.across[f][k];
      // Cross into the neighbour (same region) and take its edge leaving the same vertex.
      const int v = mesh.F[f][k];
      int j = 0;
      while (mesh.F[gface][j] != v) ++j;
      f = gface;
      k = j;
    }
    throw InternalError("build_seam_graph: no next boundary edge");
  };
  next.resize(hes.size());
  for (std::size_t h = 0; h < hes.size(); ++h) next[h] = next_of(static_cast<int>(h));
  return hes;
}

/// Splits the boundary loops of every region into seams at the junctions: each seam is made
/// once, from the first side met, and referenced from both sides' loops.
void split_loops_into_seams(const std::vector<HalfEdge>& hes, const std::vector<int>& next,
                            const std::vector<int>& junction_of,
                            const std::vector<int>& face_region, SeamGraph& g) {
  std::map<EdgeKey, int> edge_seam;  // which seam each undirected edge belongs to, once made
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
      auto it = edge_seam.find(edge_key(first.from, first.to));
      if (it != edge_seam.end()) {
        refs.push_back({it->second, true});  // the other side made it, running the other way
        continue;
      }
      Seam s;
      s.regions = {region, first.neighbour};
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
}

/// Seams are stored with regions a < b (border last): flips those made from the larger
/// region's side, and the references to them.
void orient_seams(SeamGraph& g) {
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
}

/// Each region's longest boundary loop first.
void sort_loops_by_length(const Mesh& mesh, SeamGraph& g) {
  for (RegionBoundary& rb : g.regions) {
    auto loop_length = [&](const std::vector<SeamRef>& loop) {
      double len = 0;
      for (const SeamRef& r : loop)
        len += polyline_length(mesh.V, g.seams[r.seam].chain, g.seams[r.seam].closed);
      return len;
    };
    std::stable_sort(rb.loops.begin(), rb.loops.end(),
                     [&](const auto& a, const auto& b) { return loop_length(a) > loop_length(b); });
  }
}

}  // namespace

SeamGraph build_seam_graph(const Mesh& mesh, const MeshFacts& facts,
                           const std::vector<int>& face_region, int region_count) {
  const Labelling labelling{mesh, facts.adjacency.across, face_region};
  SeamGraph g;
  g.regions.resize(static_cast<std::size_t>(region_count));
  const std::vector<int> junction_of = find_junctions(labelling, g);
  std::vector<int> next;
  const std::vector<HalfEdge> hes = boundary_half_edges(labelling, next);
  split_loops_into_seams(hes, next, junction_of, face_region, g);
  orient_seams(g);
  sort_loops_by_length(mesh, g);
  return g;
}

}  // namespace qc
