#include "mesh/adjacency.h"

namespace qc {

FaceAdjacency build_face_adjacency(int vertex_count, const std::vector<Tri>& F) {
  const int nf = static_cast<int>(F.size());
  // Vertex star in compressed rows: for vertex v, star[start[v] .. start[v+1]) lists
  // face*3 + corner for every corner at v.
  std::vector<int> start(static_cast<std::size_t>(vertex_count) + 1, 0);
  for (const Tri& t : F)
    for (int v : t) ++start[v + 1];
  for (int v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<int> star(static_cast<std::size_t>(start[vertex_count]));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) star[fill[F[f][k]]++] = f * 3 + k;
  }

  FaceAdjacency adj;
  adj.across.assign(F.size(), {-1, -1, -1});
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F[f][k], b = F[f][(k + 1) % 3];
      int opposite = -1, opposite_count = 0, same_count = 0;
      // Faces with the reversed edge b->a have b at some corner j and a at corner j+1.
      for (int s = start[b]; s < start[b + 1]; ++s) {
        const int g = star[s] / 3, j = star[s] % 3;
        if (F[g][(j + 1) % 3] == a) {
          opposite = g;
          ++opposite_count;
        }
      }
      // Other faces with the same directed edge a->b.
      for (int s = start[a]; s < start[a + 1]; ++s) {
        const int g = star[s] / 3, j = star[s] % 3;
        if (g != f && F[g][(j + 1) % 3] == b) ++same_count;
      }
      if (opposite_count == 1 && same_count == 0) {
        adj.across[f][k] = opposite;
      } else if (opposite_count + same_count > 0) {
        ++adj.bad_edges;
      }
    }
  }

  // A vertex is regular when walking across edges through it reaches all of its faces.
  std::vector<int> seen_mark(F.size(), -1);
  for (int v = 0; v < vertex_count; ++v) {
    const int n = start[v + 1] - start[v];
    if (n == 0) continue;
    const int f0 = star[start[v]] / 3;
    int visited = 0;
    // Walk in both directions from f0: across the edge leaving v, and the edge entering v.
    for (int dir = 0; dir < 2; ++dir) {
      int f = f0;
      while (f >= 0) {
        if (seen_mark[f] == v) break;
        seen_mark[f] = v;
        ++visited;
        int corner = 0;
        while (F[f][corner] != v) ++corner;
        // dir 0: edge (v -> next) is edge `corner`; dir 1: edge (prev -> v) is edge corner-1.
        f = dir == 0 ? adj.across[f][corner] : adj.across[f][(corner + 2) % 3];
      }
      if (dir == 0 && f == f0) break;  // closed fan: all faces reached going one way
      if (dir == 0) seen_mark[f0] = -1, --visited;  // f0 is revisited by the second walk
    }
    if (visited != n) ++adj.singular_vertices;
  }
  return adj;
}

}  // namespace qc
