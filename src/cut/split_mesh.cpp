#include "cut/split_mesh.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace qc {
namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

/// Undirected edge → the (triangle, corner of the edge's first vertex) pairs that use it.
std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edge_uses(const std::vector<Tri>& F) {
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> uses;
  for (std::size_t f = 0; f < F.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F[f][k], b = F[f][(k + 1) % 3];
      uses[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(f), k});
    }
  return uses;
}

}  // namespace

SplitMesh split_along_edges(const std::vector<Tri>& F, const std::function<bool(int, int)>& is_cut) {
  // Corners are (triangle, k) → 3f + k; corners of the same vertex across an uncut edge unite.
  UnionFind uf(static_cast<int>(3 * F.size()));
  for (const auto& [edge, list] : edge_uses(F)) {
    if (list.size() != 2 || is_cut(edge.first, edge.second)) continue;
    const int f0 = list[0].first, f1 = list[1].first;
    // Corner of vertex x in triangle f.
    auto corner = [&](int f, int x) {
      for (int k = 0; k < 3; ++k)
        if (F[f][k] == x) return 3 * f + k;
      return -1;
    };
    for (int x : {edge.first, edge.second}) uf.unite(corner(f0, x), corner(f1, x));
  }
  SplitMesh out;
  out.F.resize(F.size());
  std::map<int, int> root_vertex;
  for (std::size_t f = 0; f < F.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int root = uf.find(static_cast<int>(3 * f + k));
      auto it = root_vertex.find(root);
      if (it == root_vertex.end()) {
        it = root_vertex.emplace(root, static_cast<int>(out.origin.size())).first;
        out.origin.push_back(F[f][k]);
      }
      out.F[f][k] = it->second;
    }
  return out;
}

std::vector<int> triangle_components(const std::vector<Tri>& F, int& count) {
  UnionFind uf(static_cast<int>(F.size()));
  for (const auto& [edge, list] : edge_uses(F))
    for (std::size_t i = 1; i < list.size(); ++i) uf.unite(list[0].first, list[i].first);
  std::vector<int> comp(F.size());
  std::map<int, int> ids;
  for (std::size_t f = 0; f < F.size(); ++f) {
    const int r = uf.find(static_cast<int>(f));
    auto it = ids.emplace(r, static_cast<int>(ids.size())).first;
    comp[f] = it->second;
  }
  count = static_cast<int>(ids.size());
  return comp;
}

}  // namespace qc
