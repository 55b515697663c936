// Triangulation, welding and duplicate removal are simple hashing and sorting done here in
// O(F log F); the topological repairs that need care (non-manifold splitting, consistent
// orientation, collapsing zero-area faces) are CGAL's, and run only when the fast checks find a
// problem, so that a clean 1M-face file does not pay for them.
#include "io/repair.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

#include "cgal/pmp_repair.h"
#include "mesh/mesh_facts.h"

namespace qc {

std::vector<std::pair<std::string, long long>> RepairReport::items() const {
  return {{"polygons_triangulated", polygons_triangulated},
          {"nonsimple_polygons", nonsimple_polygons},
          {"merged_vertices", merged_vertices},
          {"degenerate_faces", degenerate_faces},
          {"duplicate_faces", duplicate_faces},
          {"non_manifold_splits", non_manifold_splits},
          {"flipped_faces", flipped_faces},
          {"reoriented_components", reoriented_components},
          {"unreferenced_vertices", unreferenced_vertices}};
}

long long RepairReport::total() const {
  long long t = 0;
  for (const auto& [name, n] : items())
    if (name != "nonsimple_polygons") t += n;  // already counted in polygons_triangulated
  return t;
}

namespace {

struct PointHash {
  std::size_t operator()(const Vec3& p) const {
    std::uint64_t h = 1469598103934665603ull;
    for (double d : p) {
      if (d == 0) d = 0;  // +0 and -0 are the same place
      std::uint64_t u;
      std::memcpy(&u, &d, 8);
      h ^= u + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h);
  }
};

struct PointEqual {
  bool operator()(const Vec3& a, const Vec3& b) const {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  }
};

/// Merges points at exactly the same position; returns the old->new index map.
std::vector<int> weld_points(std::vector<Vec3>& points, long long& merged) {
  std::unordered_map<Vec3, int, PointHash, PointEqual> first;
  first.reserve(points.size());
  std::vector<int> remap(points.size());
  std::vector<Vec3> kept;
  kept.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    auto [it, inserted] = first.emplace(points[i], static_cast<int>(kept.size()));
    if (inserted) kept.push_back(points[i]);
    remap[i] = it->second;
  }
  merged += static_cast<long long>(points.size() - kept.size());
  points.swap(kept);
  return remap;
}

/// Removes faces whose vertex set repeats an earlier face's, in either orientation.
void remove_duplicate_faces(std::vector<Tri>& tris, std::vector<int>& src, long long& removed) {
  std::vector<std::pair<std::array<int, 3>, int>> keys(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i) {
    std::array<int, 3> k = tris[i];
    std::sort(k.begin(), k.end());
    keys[i] = {k, static_cast<int>(i)};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<char> drop(tris.size(), 0);
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first) drop[keys[i].second] = 1;
  std::size_t w = 0;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (drop[i]) {
      ++removed;
      continue;
    }
    tris[w] = tris[i];
    src[w] = src[i];
    ++w;
  }
  tris.resize(w);
  src.resize(w);
}

/// Drops unused points and renumbers the faces.
void drop_unreferenced(std::vector<Vec3>& points, std::vector<Tri>& tris, long long& dropped) {
  std::vector<int> remap(points.size(), -1);
  for (const Tri& t : tris)
    for (int v : t) remap[v] = 0;
  int next = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (remap[i] == 0) {
      points[next] = points[i];
      remap[i] = next++;
    }
  dropped += static_cast<long long>(points.size()) - next;
  points.resize(static_cast<std::size_t>(next));
  for (Tri& t : tris)
    for (int& v : t) v = remap[v];
}

/// Reverses every closed component that encloses negative volume.
void orient_closed_components_outward(Mesh& m, long long& reoriented) {
  const MeshFacts facts = compute_mesh_facts(m);
  const std::size_t nc = facts.components.size();
  std::vector<double> volume(nc, 0.0);
  // Signed volume relative to the bounding-box centre keeps the sum well conditioned.
  const Vec3 o = 0.5 * (facts.bbox_min + facts.bbox_max);
  for (std::size_t f = 0; f < m.F.size(); ++f) {
    const Vec3 a = m.V[m.F[f][0]] - o, b = m.V[m.F[f][1]] - o, c = m.V[m.F[f][2]] - o;
    volume[facts.face_component[f]] += dot(a, cross(b, c)) / 6.0;
  }
  for (std::size_t c = 0; c < nc; ++c) {
    if (facts.components[c].boundary_loops != 0 || volume[c] >= 0) continue;
    ++reoriented;
    for (std::size_t f = 0; f < m.F.size(); ++f)
      if (facts.face_component[f] == static_cast<int>(c)) std::swap(m.F[f][1], m.F[f][2]);
  }
}

}  // namespace

RepairedMesh repair_soup(const PolygonSoup& soup) {
  RepairedMesh out;
  RepairReport& rep = out.report;
  std::vector<Vec3> points = soup.points;
  std::vector<Tri> tris;
  std::vector<int> src;
  tris.reserve(soup.polygon_count());
  src.reserve(soup.polygon_count());
  for (std::size_t p = 0; p < soup.polygon_count(); ++p) {
    const int n = soup.polygon_start[p + 1] - soup.polygon_start[p];
    const int* c = soup.corners.data() + soup.polygon_start[p];
    if (n < 3) {
      ++rep.degenerate_faces;
      continue;
    }
    if (n > 3) ++rep.polygons_triangulated;
    const std::size_t before = tris.size();
    if (!triangulate_polygon(points, c, n, tris)) ++rep.nonsimple_polygons;
    src.resize(tris.size(), static_cast<int>(p));
    (void)before;
  }

  const std::vector<int> remap = weld_points(points, rep.merged_vertices);
  {
    std::size_t w = 0;
    for (std::size_t i = 0; i < tris.size(); ++i) {
      Tri t{remap[tris[i][0]], remap[tris[i][1]], remap[tris[i][2]]};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        ++rep.degenerate_faces;
        continue;
      }
      tris[w] = t;
      src[w] = src[i];
      ++w;
    }
    tris.resize(w);
    src.resize(w);
  }
  remove_duplicate_faces(tris, src, rep.duplicate_faces);

  // Fast checks; CGAL only when they find something to repair.
  bool needs_cgal = false;
  for (const Tri& t : tris)
    if (cgal::is_degenerate_triangle(points[t[0]], points[t[1]], points[t[2]])) {
      needs_cgal = true;
      break;
    }
  if (!needs_cgal) {
    const FaceAdjacency adj = build_face_adjacency(static_cast<int>(points.size()), tris);
    needs_cgal = adj.bad_edges > 0 || adj.singular_vertices > 0;
  }
  if (needs_cgal) cgal::repair_triangle_soup(points, tris, src, rep);

  drop_unreferenced(points, tris, rep.unreferenced_vertices);
  out.mesh.V = std::move(points);
  out.mesh.F = std::move(tris);
  out.face_polygon = std::move(src);
  orient_closed_components_outward(out.mesh, rep.reoriented_components);
  return out;
}

}  // namespace qc
