// Triangulation, welding and duplicate removal are simple hashing and sorting done here in
// O(F log F); the topological repairs that need care (non-manifold splitting, consistent
// orientation, collapsing zero-area faces) are CGAL's, and run only when the fast checks find a
// problem, so that a clean 1M-face file does not pay for them.
#include "io/repair.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>

#include "cgal/pmp_repair.h"
#include "io/triangulate_polygon.h"
#include "mesh/adjacency.h"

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

std::uint64_t hash_point(const Vec3& p) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (double d : p) {
    if (d == 0) d = 0;  // +0 and -0 are the same place
    std::uint64_t u;
    std::memcpy(&u, &d, 8);
    h = (h ^ u) * 0xff51afd7ed558ccdull;
    h ^= h >> 32;
  }
  return h;
}

/// Merges points at exactly the same position (first occurrence kept, order preserved);
/// returns the old->new index map. The points are dealt by hash into buckets, each bucket welded
/// in parallel in index order with its own open-addressing table (a point's first occurrence
/// found within its bucket, since equal points hash alike), then the first occurrences are
/// numbered in order: the same result as one table over all points.
std::vector<int> weld_points(std::vector<Vec3>& points, long long& merged) {
  const std::size_t n = points.size();
  constexpr int kBucketBits = 8;
  constexpr std::size_t kBuckets = std::size_t(1) << kBucketBits;
  std::vector<std::uint64_t> hash(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 14), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) hash[i] = hash_point(points[i]);
  });
  // The points of each bucket in index order (a counting sort by the hash's top bits).
  std::vector<std::size_t> start(kBuckets + 1, 0);
  for (std::uint64_t h : hash) ++start[(h >> (64 - kBucketBits)) + 1];
  for (std::size_t b = 0; b < kBuckets; ++b) start[b + 1] += start[b];
  std::vector<int> order(n);
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[next[hash[i] >> (64 - kBucketBits)]++] = int(i);
  }
  std::vector<int> first(n);  // the index of each point's first occurrence
  tbb::parallel_for(std::size_t(0), kBuckets, [&](std::size_t b) {
    const std::size_t count = start[b + 1] - start[b];
    std::size_t cap = 16;
    while (cap < 2 * count) cap <<= 1;
    std::vector<int> table(cap, -1);
    for (std::size_t q = start[b]; q < start[b + 1]; ++q) {
      const int i = order[q];
      const Vec3& p = points[i];
      std::size_t slot = hash[i] & (cap - 1);
      for (;;) {
        const int k = table[slot];
        if (k < 0) {
          table[slot] = first[i] = i;
          break;
        }
        const Vec3& o = points[k];
        if (o[0] == p[0] && o[1] == p[1] && o[2] == p[2]) {
          first[i] = k;
          break;
        }
        slot = (slot + 1) & (cap - 1);
      }
    }
  });
  std::vector<int> remap(n);
  std::vector<Vec3> kept;
  kept.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (first[i] == static_cast<int>(i)) {
      remap[i] = static_cast<int>(kept.size());
      kept.push_back(points[i]);
    } else {
      remap[i] = remap[first[i]];
    }
  }
  merged += static_cast<long long>(n - kept.size());
  points.swap(kept);
  return remap;
}

/// Removes faces whose vertex set repeats an earlier face's, in either orientation (the first
/// is kept). Open addressing on the sorted vertex triple.
void remove_duplicate_faces(std::vector<Tri>& tris, std::vector<int>& src, long long& removed) {
  std::size_t cap = 16;
  while (cap < 2 * tris.size()) cap <<= 1;
  std::vector<int> table(cap, -1);
  std::vector<std::array<int, 3>> keys(tris.size());
  std::size_t w = 0;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    std::array<int, 3> k = tris[i];
    if (k[0] > k[1]) std::swap(k[0], k[1]);
    if (k[1] > k[2]) std::swap(k[1], k[2]);
    if (k[0] > k[1]) std::swap(k[0], k[1]);
    keys[i] = k;
    std::uint64_t h = (static_cast<std::uint64_t>(k[0]) * 0x9e3779b97f4a7c15ull) ^
                      (static_cast<std::uint64_t>(k[1]) * 0xc2b2ae3d27d4eb4full) ^
                      (static_cast<std::uint64_t>(k[2]) * 0x165667b19e3779f9ull);
    h ^= h >> 29;
    std::size_t slot = h & (cap - 1);
    bool duplicate = false;
    while (table[slot] >= 0) {
      if (keys[table[slot]] == k) {
        duplicate = true;
        break;
      }
      slot = (slot + 1) & (cap - 1);
    }
    if (duplicate) {
      ++removed;
      continue;
    }
    table[slot] = static_cast<int>(i);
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
void orient_closed_components_outward(Mesh& m, const FaceAdjacency& adj, long long& reoriented) {
  const std::vector<int> comp = face_components(adj);
  const int nc = comp.empty() ? 0 : 1 + *std::max_element(comp.begin(), comp.end());
  std::vector<double> volume(static_cast<std::size_t>(nc), 0.0);
  std::vector<char> closed(static_cast<std::size_t>(nc), 1);
  // Signed volume relative to a point near the mesh keeps the sum well conditioned.
  const Vec3 o = m.V.empty() ? Vec3{0, 0, 0} : m.V[0];
  for (std::size_t f = 0; f < m.F.size(); ++f) {
    const Vec3 a = m.V[m.F[f][0]] - o, b = m.V[m.F[f][1]] - o, c = m.V[m.F[f][2]] - o;
    volume[comp[f]] += dot(a, cross(b, c)) / 6.0;
    for (int g : adj.across[f])
      if (g < 0) closed[comp[f]] = 0;
  }
  std::vector<char> flip(static_cast<std::size_t>(nc), 0);
  for (int c = 0; c < nc; ++c)
    if (closed[c] && volume[c] < 0) {
      flip[c] = 1;
      ++reoriented;
    }
  for (std::size_t f = 0; f < m.F.size(); ++f)
    if (flip[comp[f]]) std::swap(m.F[f][1], m.F[f][2]);
}

}  // namespace

RepairedMesh repair_soup(PolygonSoup soup) {
  RepairedMesh out;
  RepairReport& rep = out.report;
  std::vector<Vec3> points = std::move(soup.points);
  std::vector<Tri> tris;
  std::vector<int> src;
  tris.reserve(soup.corners.size() - 2 * soup.polygon_count());
  src.reserve(soup.polygon_count());
  for (std::size_t p = 0; p < soup.polygon_count(); ++p) {
    const int n = soup.polygon_start[p + 1] - soup.polygon_start[p];
    const int* c = soup.corners.data() + soup.polygon_start[p];
    if (n < 3) {
      ++rep.degenerate_faces;
      continue;
    }
    if (n > 3) ++rep.polygons_triangulated;
    if (!triangulate_polygon(points, c, n, tris)) ++rep.nonsimple_polygons;
    src.resize(tris.size(), static_cast<int>(p));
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
  FaceAdjacency adj;
  if (!needs_cgal) {
    adj = build_face_adjacency(static_cast<int>(points.size()), tris);
    needs_cgal = adj.bad_edges > 0 || adj.singular_vertices > 0;
  }
  if (needs_cgal) {
    cgal::repair_triangle_soup(points, tris, src, rep);
    adj = build_face_adjacency(static_cast<int>(points.size()), tris);
  }

  // Renumbering vertices leaves face indices, and so the adjacency, unchanged.
  drop_unreferenced(points, tris, rep.unreferenced_vertices);
  out.mesh.V = std::move(points);
  out.mesh.F = std::move(tris);
  out.face_polygon = std::move(src);
  orient_closed_components_outward(out.mesh, adj, rep.reoriented_components);
  return out;
}

}  // namespace qc
