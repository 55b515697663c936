#include "cut/split_mesh.h"

#include <algorithm>
#include <tuple>

#include "core/union_find.h"

namespace qc {
namespace {

/// One use of an undirected edge: its triangle and the corner of the edge's first vertex.
struct EdgeUse {
  int a, b;  ///< the edge's vertices, a < b
  int f, k;
};

/// Every edge use, grouped by edge: sorted by (a, b), then by triangle and corner.
std::vector<EdgeUse> edge_uses(const std::vector<Tri>& F) {
  std::vector<EdgeUse> uses;
  uses.reserve(3 * F.size());
  for (std::size_t f = 0; f < F.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F[f][k], b = F[f][(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f), k});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.a, x.b, x.f, x.k) < std::tie(y.a, y.b, y.f, y.k);
  });
  return uses;
}

/// Calls fn(first, count) for each edge's run of uses.
template <typename Fn>
void for_each_edge(const std::vector<EdgeUse>& uses, Fn&& fn) {
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    fn(&uses[i], j - i);
    i = j;
  }
}

}  // namespace

SplitMesh split_along_edges(const std::vector<Tri>& F,
                            const std::function<bool(int, int)>& is_cut) {
  // Corners are (triangle, k) → 3f + k; corners of the same vertex across an uncut edge unite.
  UnionFind uf(static_cast<int>(3 * F.size()));
  for_each_edge(edge_uses(F), [&](const EdgeUse* use, std::size_t n) {
    if (n != 2 || is_cut(use[0].a, use[0].b)) return;
    const int f0 = use[0].f, f1 = use[1].f;
    // Corner of vertex x in triangle f.
    auto corner = [&](int f, int x) {
      for (int k = 0; k < 3; ++k)
        if (F[f][k] == x) return 3 * f + k;
      return -1;
    };
    for (int x : {use[0].a, use[0].b}) uf.unite(corner(f0, x), corner(f1, x));
  });
  SplitMesh out;
  out.F.resize(F.size());
  std::vector<int> root_vertex(3 * F.size(), -1);
  for (std::size_t f = 0; f < F.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int root = uf.find(static_cast<int>(3 * f + k));
      if (root_vertex[root] < 0) {
        root_vertex[root] = static_cast<int>(out.origin.size());
        out.origin.push_back(F[f][k]);
      }
      out.F[f][k] = root_vertex[root];
    }
  return out;
}

std::vector<int> triangle_components(const std::vector<Tri>& F, int& count) {
  UnionFind uf(static_cast<int>(F.size()));
  for_each_edge(edge_uses(F), [&](const EdgeUse* use, std::size_t n) {
    for (std::size_t i = 1; i < n; ++i) uf.unite(use[0].f, use[i].f);
  });
  std::vector<int> comp(F.size()), ids(F.size(), -1);
  count = 0;
  for (std::size_t f = 0; f < F.size(); ++f) {
    const int r = uf.find(static_cast<int>(f));
    if (ids[r] < 0) ids[r] = count++;
    comp[f] = ids[r];
  }
  return comp;
}

}  // namespace qc
