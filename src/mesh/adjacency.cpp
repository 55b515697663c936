#include "mesh/adjacency.h"

namespace qc {

FaceAdjacency build_face_adjacency(int vertex_count, const std::vector<Tri>& F) {
  const int nf = static_cast<int>(F.size());
  // Vertex star in compressed rows: for vertex v, entries start[v] .. start[v+1] hold, for
  // every corner at v, the face and the vertex that follows v in it (the edge v -> next).
  struct StarEntry {
    int next;
    int face;
  };
  std::vector<int> start(static_cast<std::size_t>(vertex_count) + 1, 0);
  for (const Tri& t : F)
    for (int v : t) ++start[v + 1];
  for (int v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<StarEntry> star(static_cast<std::size_t>(start[vertex_count]));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) star[fill[F[f][k]]++] = {F[f][(k + 1) % 3], f};
  }

  FaceAdjacency adj;
  adj.across.assign(F.size(), {-1, -1, -1});
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F[f][k], b = F[f][(k + 1) % 3];
      int opposite = -1, opposite_count = 0;
      // Faces with the reversed edge b->a have b at some corner j and a at corner j+1.
      for (int s = start[b]; s < start[b + 1]; ++s)
        if (star[s].next == a) {
          opposite = star[s].face;
          ++opposite_count;
        }
      if (opposite_count == 1) {
        adj.across[f][k] = opposite;
      } else if (opposite_count > 1) {
        ++adj.bad_edges;
      }
    }
  }
  // A clean edge is seen the same way from both sides. Two faces with the same directed edge
  // a->b both name the face with b->a, which then sees two opposites: the check below (or the
  // count above) catches it. Two faces with a->b and no b->a stay border edges, and their common
  // vertex fails the fan test below.
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = adj.across[f][k];
      if (g < 0) continue;
      const int b = F[f][(k + 1) % 3];
      int j = 0;
      while (F[g][j] != b) ++j;
      if (adj.across[g][j] != f) {
        adj.across[f][k] = -1;
        ++adj.bad_edges;
      }
    }

  // A vertex is regular when walking across edges through it reaches all of its faces.
  std::vector<int> seen_mark(F.size(), -1);
  for (int v = 0; v < vertex_count; ++v) {
    const int n = start[v + 1] - start[v];
    if (n == 0) continue;
    const int f0 = star[start[v]].face;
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
      if (dir == 0 && f == f0) break;               // closed fan: all faces reached going one way
      if (dir == 0) seen_mark[f0] = -1, --visited;  // f0 is revisited by the second walk
    }
    if (visited != n) ++adj.singular_vertices;
  }
  return adj;
}

std::vector<int> face_components(const FaceAdjacency& adj) {
  const int nf = static_cast<int>(adj.across.size());
  std::vector<int> comp(adj.across.size(), -1);
  std::vector<int> queue;
  queue.reserve(adj.across.size());
  int next = 0;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (comp[f0] >= 0) continue;
    comp[f0] = next;
    queue.clear();
    queue.push_back(f0);
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (int g : adj.across[queue[q]])
        if (g >= 0 && comp[g] < 0) {
          comp[g] = next;
          queue.push_back(g);
        }
    ++next;
  }
  return comp;
}

}  // namespace qc
