#include "unfold/untangle.h"

#include <algorithm>

#include "core/errors.h"
#include "core/polygon2d.h"
#include "unfold/piece.h"
#include "unfold/tutte.h"

namespace qc {

namespace {

bool is_flipped(const std::vector<Vec2>& uv, const Tri& t) {
  return orient2d(uv[t[0]], uv[t[1]], uv[t[2]]) <= 0;
}

int count_flipped(const Mesh& mesh, const std::vector<Vec2>& uv) {
  int n = 0;
  for (const Tri& t : mesh.F) n += is_flipped(uv, t);
  return n;
}

}  // namespace

UntangleResult untangle_flips(const Mesh& mesh, std::vector<Vec2>& uv, int max_rings) {
  using namespace unfold_detail;
  UntangleResult res;
  res.flipped_before = res.flipped_after = count_flipped(mesh, uv);
  if (res.flipped_before == 0) return res;
  const DiskPiece piece = make_disk_piece(mesh);
  const std::size_t nv = mesh.V.size();
  std::vector<std::vector<int>> nb(nv);
  for (const Tri& t : mesh.F)
    for (int k = 0; k < 3; ++k)
      nb[t[k]].push_back(t[(k + 1) % 3]), nb[t[k]].push_back(t[(k + 2) % 3]);
  // Distance in rings from the flipped triangles' vertices.
  std::vector<int> ring(nv, -1);
  std::vector<int> front;
  for (const Tri& t : mesh.F)
    if (is_flipped(uv, t))
      for (int v : t)
        if (ring[v] < 0) ring[v] = 0, front.push_back(v);
  const int widest = std::max(1, max_rings);
  for (int d = 1; d <= widest && !front.empty(); ++d) {
    std::vector<int> next;
    for (int v : front)
      for (int w : nb[v])
        if (ring[w] < 0) ring[w] = d, next.push_back(w);
    front = std::move(next);
  }
  for (int k = 1;; k = std::min(2 * k, widest)) {
    std::vector<char> free(nv, 0);
    int moved = 0;
    for (std::size_t v = 0; v < nv; ++v)
      if (ring[v] >= 0 && ring[v] <= k && piece.boundary_index[v] < 0) free[v] = 1, ++moved;
    if (moved > 0) {
      std::vector<Vec2> tried = uv;
      try {
        mean_value_layout(mesh, tried, free);
        if (count_flipped(mesh, tried) == 0) {
          uv = std::move(tried);
          res.flipped_after = 0, res.moved = moved, res.rings = k;
          return res;
        }
      } catch (const SolverError&) {
        // A wider neighbourhood may still solve.
      }
    }
    if (k == widest) return res;
  }
}

}  // namespace qc
