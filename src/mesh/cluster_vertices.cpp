#include "mesh/cluster_vertices.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "core/edge_key.h"
#include "core/union_find.h"
#include "mesh/adjacency.h"
#include "mesh/mesh_facts.h"

namespace qc {
namespace {

// A coarse triangle is keyed by its three cluster numbers in 21 bits each; a grid for this many
// faces has far fewer than 2²¹ clusters.
constexpr int kMostTargetFaces = 1 << 20;

/// The clusters of one grid: a cluster index per vertex, and the cluster count.
struct Clusters {
  std::vector<int> of_vertex;
  int count = 0;
};

Clusters clusters_on_grid(const Mesh& mesh, const Vec3& origin, double cell) {
  const int nv = static_cast<int>(mesh.V.size());
  // A dense number per occupied cell: the cell's grid coordinates packed into 64 bits
  // (21 bits each; the grid of a normalised mesh at any useful cell size fits).
  std::unordered_map<std::uint64_t, int> cell_index;
  cell_index.reserve(static_cast<std::size_t>(nv));
  std::vector<int> cell_of(static_cast<std::size_t>(nv));
  for (int v = 0; v < nv; ++v) {
    std::uint64_t key = 0;
    for (int a = 0; a < 3; ++a) {
      const double t = std::floor((mesh.V[v][a] - origin[a]) / cell);
      const auto i = static_cast<std::uint64_t>(std::clamp(t, 0.0, double((1 << 21) - 1)));
      key = (key << 21) | i;
    }
    cell_of[v] = cell_index.try_emplace(key, static_cast<int>(cell_index.size())).first->second;
  }
  UnionFind sets(nv);
  for (const Tri& t : mesh.F)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (cell_of[a] == cell_of[b]) sets.unite(a, b);
    }
  Clusters c;
  c.of_vertex.assign(static_cast<std::size_t>(nv), -1);
  std::vector<int> of_root(static_cast<std::size_t>(nv), -1);
  for (int v = 0; v < nv; ++v) {
    int& r = of_root[sets.find(v)];
    if (r < 0) r = c.count++;
    c.of_vertex[v] = r;
  }
  return c;
}

/// The coarse faces of a clustering, each once, keeping every edge clean (at most two faces,
/// running opposite ways); the map from input faces to them.
void coarse_faces(const Mesh& mesh, const Clusters& c, ClusteredMesh& out) {
  std::unordered_set<std::uint64_t> directed;       // directed edges of the coarse faces
  std::unordered_map<std::uint64_t, int> triangle;  // sorted corner triple → coarse face
  directed.reserve(3 * mesh.F.size() / 4);
  triangle.reserve(mesh.F.size() / 4);
  out.face_of.assign(mesh.F.size(), -1);
  for (std::size_t f = 0; f < mesh.F.size(); ++f) {
    const Tri& t = mesh.F[f];
    const Tri q{c.of_vertex[t[0]], c.of_vertex[t[1]], c.of_vertex[t[2]]};
    if (q[0] == q[1] || q[1] == q[2] || q[2] == q[0]) continue;
    std::array<std::uint64_t, 3> s{std::uint64_t(q[0]), std::uint64_t(q[1]), std::uint64_t(q[2])};
    std::sort(s.begin(), s.end());
    const std::uint64_t tri_key = (s[0] << 42) | (s[1] << 21) | s[2];
    if (const auto it = triangle.find(tri_key); it != triangle.end()) {
      out.face_of[f] = it->second;
      continue;
    }
    // An edge keeps at most two faces running opposite ways: a face that would use a directed
    // edge already used (a third face, or a flipped neighbour) is left out.
    bool clean = true;
    for (int k = 0; k < 3; ++k)
      clean = clean && !directed.count(packed_directed_edge_key(q[k], q[(k + 1) % 3]));
    if (!clean) continue;
    const int id = static_cast<int>(out.mesh.F.size());
    for (int k = 0; k < 3; ++k) directed.insert(packed_directed_edge_key(q[k], q[(k + 1) % 3]));
    triangle.emplace(tri_key, id);
    out.mesh.F.push_back(q);
    out.face_of[f] = id;
  }
}

ClusteredMesh unchanged(const Mesh& mesh) {
  ClusteredMesh out;
  out.mesh = mesh;
  out.face_of.resize(mesh.F.size());
  std::iota(out.face_of.begin(), out.face_of.end(), 0);
  for (const Tri& t : mesh.F) {
    const Vec3 n = cross(mesh.V[t[1]] - mesh.V[t[0]], mesh.V[t[2]] - mesh.V[t[0]]);
    const double len = norm(n);
    out.normal.push_back(len > 0 ? (1.0 / len) * n : Vec3{0, 0, 0});
  }
  return out;
}

/// Drops the coarse faces turned more than 60° from the surface they stand for (the sum of
/// the area vectors of their input faces): where the means of a few clusters cross, a coarse
/// face folds over, and its edges would read as creases. Their input faces are mapped to −1.
void drop_turned(const Mesh& mesh, const std::vector<Vec3>& mean, ClusteredMesh& out) {
  const std::size_t nc = out.mesh.F.size();
  std::vector<Vec3> facing(nc, Vec3{0, 0, 0});
  for (std::size_t f = 0; f < mesh.F.size(); ++f) {
    const int cf = out.face_of[f];
    if (cf < 0) continue;
    const Tri& t = mesh.F[f];
    facing[cf] = facing[cf] + cross(mesh.V[t[1]] - mesh.V[t[0]], mesh.V[t[2]] - mesh.V[t[0]]);
  }
  std::vector<int> index(nc, -1);
  std::vector<Tri> kept;
  for (std::size_t f = 0; f < nc; ++f) {
    const Tri& t = out.mesh.F[f];
    const Vec3 n = cross(mean[t[1]] - mean[t[0]], mean[t[2]] - mean[t[0]]);
    if (dot(n, facing[f]) > 0.5 * norm(n) * norm(facing[f])) {
      index[f] = static_cast<int>(kept.size());
      kept.push_back(t);
    }
  }
  out.mesh.F = std::move(kept);
  for (int& cf : out.face_of)
    if (cf >= 0) cf = index[cf];
  out.normal.assign(out.mesh.F.size(), Vec3{0, 0, 0});
  for (std::size_t f = 0; f < nc; ++f)
    if (index[f] >= 0) out.normal[index[f]] = (1.0 / norm(facing[f])) * facing[f];
}

/// Keeps, of the coarse faces that come from one component of the mesh, only the largest
/// connected set: where the clean-edge rule left a face out, a few faces beyond it can hang on
/// by a corner or not at all, and each such scrap would be a component — a region — of its own.
/// Their input faces are mapped to −1 like the collapsed ones.
void drop_scraps(const Mesh& mesh, ClusteredMesh& out) {
  UnionFind whole(static_cast<int>(mesh.V.size()));
  for (const Tri& t : mesh.F) whole.unite(t[0], whole.unite(t[1], t[2]));
  const int nc = static_cast<int>(out.mesh.F.size());
  int nv = 0;
  for (const Tri& t : out.mesh.F) nv = std::max({nv, t[0] + 1, t[1] + 1, t[2] + 1});
  const std::vector<int> component = face_components(build_face_adjacency(nv, out.mesh.F));
  // The mesh component of each coarse face (that of the first input face it came from), and
  // the size of every coarse component.
  std::vector<int> source(static_cast<std::size_t>(nc), -1);
  for (std::size_t f = 0; f < mesh.F.size(); ++f) {
    const int cf = out.face_of[f];
    if (cf >= 0 && source[cf] < 0) source[cf] = whole.find(mesh.F[f][0]);
  }
  std::vector<int> size(static_cast<std::size_t>(nc), 0);
  for (int c : component) ++size[c];
  std::unordered_map<int, int> largest;  // mesh component → its largest coarse component
  for (int f = 0; f < nc; ++f) {
    const auto [it, added] = largest.try_emplace(source[f], component[f]);
    if (!added && size[component[f]] > size[it->second]) it->second = component[f];
  }
  std::vector<int> index(static_cast<std::size_t>(nc), -1);
  std::vector<Tri> kept;
  for (int f = 0; f < nc; ++f)
    if (largest.at(source[f]) == component[f]) {
      index[f] = static_cast<int>(kept.size());
      kept.push_back(out.mesh.F[f]);
    }
  if (kept.size() == out.mesh.F.size()) return;
  out.mesh.F = std::move(kept);
  std::vector<Vec3> normal;
  for (int f = 0; f < nc; ++f)
    if (index[f] >= 0) normal.push_back(out.normal[f]);
  out.normal = std::move(normal);
  for (int& cf : out.face_of)
    if (cf >= 0) cf = index[cf];
}

/// The coarse copy on one grid (cell size `cell`, from `origin`); false where the grid would
/// hold too many clusters for the triangles' keys.
bool cluster_on_grid(const Mesh& mesh, const Vec3& origin, double cell, ClusteredMesh& out) {
  const Clusters c = clusters_on_grid(mesh, origin, cell);
  if (c.count >= (1 << 21)) return false;
  out = ClusteredMesh{};
  out.cell = cell;
  std::vector<Vec3> mean(static_cast<std::size_t>(c.count), Vec3{0, 0, 0});
  std::vector<int> count(static_cast<std::size_t>(c.count), 0);
  for (std::size_t v = 0; v < mesh.V.size(); ++v) {
    mean[c.of_vertex[v]] = mean[c.of_vertex[v]] + mesh.V[v];
    ++count[c.of_vertex[v]];
  }
  for (int k = 0; k < c.count; ++k) mean[k] = (1.0 / count[k]) * mean[k];
  coarse_faces(mesh, c, out);
  drop_turned(mesh, mean, out);
  drop_scraps(mesh, out);
  // The vertices the coarse faces use, numbered in order.
  std::vector<int> index(static_cast<std::size_t>(c.count), -1);
  for (Tri& t : out.mesh.F)
    for (int& v : t) {
      if (index[v] < 0) {
        index[v] = static_cast<int>(out.mesh.V.size());
        out.mesh.V.push_back(mean[v]);
      }
      v = index[v];
    }
  return true;
}

}  // namespace

ClusteredMesh cluster_vertices(const Mesh& mesh, int target_faces) {
  target_faces = std::min(target_faces, kMostTargetFaces);
  if (static_cast<long long>(mesh.F.size()) <= target_faces || target_faces <= 0)
    return unchanged(mesh);
  Vec3 lo = mesh.V.empty() ? Vec3{0, 0, 0} : mesh.V[0];
  for (const Vec3& p : mesh.V)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]);
  const double area = surface_area(mesh);
  // A surface of area A crosses about 1.5 A / h² cells of size h, and a triangulation has about
  // twice as many faces as vertices: h = √(3A / target). Then up to twice more, scaled by the
  // count it gave, while that is more than 15 % off.
  double cell = std::sqrt(3 * area / target_faces);
  ClusteredMesh out;
  if (!cluster_on_grid(mesh, lo, cell, out)) return unchanged(mesh);  // a dust of components
  for (int round = 0; round < 2; ++round) {
    const double ratio = static_cast<double>(out.mesh.F.size()) / target_faces;
    if (out.mesh.F.empty() || std::abs(ratio - 1) <= 0.15) break;
    cell *= std::sqrt(ratio);
    if (!cluster_on_grid(mesh, lo, cell, out)) break;  // out is left as it was
  }
  return out;
}

}  // namespace qc
