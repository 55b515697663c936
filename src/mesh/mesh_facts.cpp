#include "mesh/mesh_facts.h"

#include <algorithm>
#include <limits>

#include "core/errors.h"

namespace qc {

int MeshFacts::genus_total() const {
  int g = 0;
  for (const ComponentFacts& c : components) g += c.genus;
  return g;
}

MeshFacts compute_mesh_facts(const Mesh& mesh) {
  const auto& V = mesh.V;
  const auto& F = mesh.F;
  const int nf = static_cast<int>(F.size());
  const int nv = static_cast<int>(V.size());
  MeshFacts out;
  out.face_area.resize(F.size());
  out.face_normal.resize(F.size());
  out.face_centroid.resize(F.size());
  for (int f = 0; f < nf; ++f) {
    const Vec3 &a = V[F[f][0]], &b = V[F[f][1]], &c = V[F[f][2]];
    QC_CHECK(F[f][0] != F[f][1] && F[f][1] != F[f][2] && F[f][0] != F[f][2],
             "face with a repeated vertex");
    const Vec3 n = cross(b - a, c - a);
    const double len = norm(n);
    out.face_area[f] = 0.5 * len;
    out.face_normal[f] = len > 0 ? (1.0 / len) * n : Vec3{0, 0, 0};
    out.face_centroid[f] = (1.0 / 3.0) * (a + b + c);
    out.area += out.face_area[f];
  }
  const double inf = std::numeric_limits<double>::infinity();
  out.bbox_min = {inf, inf, inf};
  out.bbox_max = {-inf, -inf, -inf};
  for (const Vec3& p : V)
    for (int k = 0; k < 3; ++k) {
      out.bbox_min[k] = std::min(out.bbox_min[k], p[k]);
      out.bbox_max[k] = std::max(out.bbox_max[k], p[k]);
    }
  if (V.empty()) out.bbox_min = out.bbox_max = {0, 0, 0};

  out.adjacency = build_face_adjacency(nv, F);
  const auto& across = out.adjacency.across;

  out.face_component = face_components(out.adjacency);
  int nc = 0;
  for (int c : out.face_component) nc = std::max(nc, c + 1);
  out.components.resize(static_cast<std::size_t>(nc));

  // Counts per component. An interior edge is seen from both faces: count it once, from the
  // face with the smaller index. Border edges are counted from their only face.
  std::vector<int> vertex_component(V.size(), -1);
  double sigma_sum = 0;
  long long sigma_count = 0;
  std::vector<int> border_next(V.size(), -1);  // border edge a->b stored at a
  for (int f = 0; f < nf; ++f) {
    ComponentFacts& c = out.components[out.face_component[f]];
    ++c.faces;
    for (int k = 0; k < 3; ++k) {
      const int v = F[f][k];
      if (vertex_component[v] < 0) {
        vertex_component[v] = out.face_component[f];
        ++c.vertices;
      }
      const int g = across[f][k];
      if (g < 0) {
        ++c.edges;
        border_next[v] = F[f][(k + 1) % 3];
      } else if (f < g) {
        ++c.edges;
        const Vec3 mid = 0.5 * (V[v] + V[F[f][(k + 1) % 3]]);
        sigma_sum += distance(out.face_centroid[f], mid) + distance(mid, out.face_centroid[g]);
        ++sigma_count;
      }
    }
  }
  out.sigma = sigma_count > 0 ? sigma_sum / static_cast<double>(sigma_count) : 0.0;

  // Border loops: follow border_next from each unvisited border vertex. On a repaired mesh each
  // vertex has at most one outgoing border edge, so the loops are simple cycles.
  std::vector<char> visited(V.size(), 0);
  for (int v0 = 0; v0 < nv; ++v0) {
    if (border_next[v0] < 0 || visited[v0]) continue;
    std::vector<int> loop;
    int v = v0;
    while (v >= 0 && !visited[v]) {
      visited[v] = 1;
      loop.push_back(v);
      v = border_next[v];
    }
    ++out.components[vertex_component[v0]].boundary_loops;
    out.boundary_loops.push_back(std::move(loop));
  }
  for (ComponentFacts& c : out.components) {
    c.euler = c.vertices - c.edges + c.faces;
    c.genus = (2 - c.euler - c.boundary_loops) / 2;
  }
  return out;
}

double surface_area(const Mesh& mesh) {
  double area = 0;
  for (const Tri& t : mesh.F)
    area += 0.5 * norm(cross(mesh.V[t[1]] - mesh.V[t[0]], mesh.V[t[2]] - mesh.V[t[0]]));
  return area;
}

}  // namespace qc
