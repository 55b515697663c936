#include "cut/discrete_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <tuple>
#include <unordered_map>

#include "cgal/triangulate_domain.h"
#include "core/edge_key.h"
#include "core/errors.h"
#include "cut/piece_split.h"
#include "cut/remove_folds.h"
#include "cut/split_mesh.h"
#include "mesh/mesh_facts.h"
#include "mesh/triangle_grid.h"
#include "quadric/chart.h"
#include "quadric/project.h"
#include "unfold/arap.h"
#include "unfold/lscm.h"
#include "unfold/measure.h"
#include "unfold/tutte.h"

namespace qc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// How many times a disk whose chart fails is divided in two, at most (up to 8 parts).
constexpr int kMostDivisions = 3;

/// The point of segment ab nearest p, as the fraction along it.
double nearest_fraction(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = dot(d, d);
  return dd > 0 ? std::clamp(dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
}

/// A seam point on a region's boundary, with what its boundary edge to the next point glues to.
struct BoundaryPoint {
  Vec3 x;
  EdgeKind kind = EdgeKind::seam;
  int id = -1, side = 0;  ///< seam id and side (PieceEdge's meaning)
  int a = -1, b = -1;  ///< mesh vertices of the chain edge it sits on (a → b, region on the left)
  double t = 0;        ///< fraction along that edge
};

/// The region's boundary loops as seam points placed on their mesh chains. Consecutive points
/// that coincide are kept once (as the analytic charts do).
std::vector<std::vector<BoundaryPoint>> located_loops(const Mesh& mesh, const SeamGraph& graph,
                                                      int r) {
  std::vector<std::vector<BoundaryPoint>> loops;
  for (const auto& refs : graph.regions[r].loops) {
    std::vector<BoundaryPoint> loop;
    for (const SeamRef& ref : refs) {
      const Seam& s = graph.seams[ref.seam];
      std::vector<int> chain = s.chain;
      std::vector<Vec3> pts = s.points;
      if (ref.reversed) {
        std::reverse(chain.begin(), chain.end());
        std::reverse(pts.begin(), pts.end());
      }
      if (chain.size() < 2 || pts.empty()) continue;
      if (s.closed) {
        // Start the chain at the vertex nearest the first point, and close it.
        std::size_t best = 0;
        for (std::size_t i = 1; i < chain.size(); ++i)
          if (distance(mesh.V[chain[i]], pts[0]) < distance(mesh.V[chain[best]], pts[0])) best = i;
        std::rotate(chain.begin(), chain.begin() + static_cast<long>(best), chain.end());
        chain.push_back(chain[0]);
      } else {
        pts.pop_back();  // the end junction starts the next seam
      }
      if (pts.empty()) continue;
      std::vector<Vec3> chain_pts;
      for (int v : chain) chain_pts.push_back(mesh.V[v]);
      const std::vector<ChainPosition> at = positions_on_chain(chain_pts, pts);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        BoundaryPoint p;
        p.x = pts[i];
        p.kind = s.regions[1] < 0 ? EdgeKind::border : EdgeKind::seam;
        p.id = ref.seam;
        p.side = s.regions[0] == r ? 0 : 1;
        p.a = chain[at[i].edge], p.b = chain[at[i].edge + 1];
        p.t = at[i].t;
        loop.push_back(p);
      }
    }
    std::vector<BoundaryPoint> clean;
    for (std::size_t i = 0; i < loop.size(); ++i)
      if (distance(loop[i].x, loop[(i + 1) % loop.size()].x) > 1e-14) clean.push_back(loop[i]);
    if (clean.size() >= 3) loops.push_back(std::move(clean));
  }
  return loops;
}

/// The region's faces as a mesh of their own, pinched vertices split (each fan of faces around a
/// vertex gets its own copy).
struct RegionMesh {
  Mesh mesh;
  std::vector<int> vertex;  ///< per vertex: the input mesh vertex it copies
};

RegionMesh region_mesh(const Mesh& mesh, const std::vector<int>& faces) {
  std::vector<int> local(mesh.V.size(), -1);  // per mesh vertex: its region vertex
  std::vector<int> of_local;
  std::vector<Tri> F;
  F.reserve(faces.size());
  for (int f : faces) {
    Tri t;
    for (int k = 0; k < 3; ++k) {
      int& l = local[static_cast<std::size_t>(mesh.F[f][k])];
      if (l < 0) {
        l = static_cast<int>(of_local.size());
        of_local.push_back(mesh.F[f][k]);
      }
      t[k] = l;
    }
    F.push_back(t);
  }
  const SplitMesh split = split_along_edges(F, [](int, int) { return false; });
  RegionMesh out;
  out.mesh.F = split.F;
  for (int o : split.origin) {
    out.vertex.push_back(of_local[o]);
    out.mesh.V.push_back(mesh.V[of_local[o]]);
  }
  return out;
}

/// Per vertex, the vertices it shares an edge with (each once per triangle side: an interior
/// edge lists its ends twice, which weighs every neighbour alike).
std::vector<std::vector<int>> vertex_neighbours(const std::vector<Tri>& T, std::size_t vertices) {
  std::vector<std::vector<int>> nb(vertices);
  for (const Tri& t : T)
    for (int k = 0; k < 3; ++k)
      nb[t[k]].push_back(t[(k + 1) % 3]), nb[t[(k + 1) % 3]].push_back(t[k]);
  return nb;
}

/// Directed boundary edges (faces on the left) as successor per vertex (-1 inside).
std::vector<int> boundary_successor(const Mesh& m) {
  // The directed edges sorted and unique (a vertex with two boundary edges out keeps the larger
  // successor, the last in that order).
  std::vector<EdgeKey> directed;
  directed.reserve(3 * m.F.size());
  for (const Tri& t : m.F)
    for (int k = 0; k < 3; ++k) directed.push_back({t[k], t[(k + 1) % 3]});
  std::sort(directed.begin(), directed.end());
  directed.erase(std::unique(directed.begin(), directed.end()), directed.end());
  std::vector<int> next(m.V.size(), -1);
  for (const auto& [a, b] : directed)
    if (!std::binary_search(directed.begin(), directed.end(), EdgeKey{b, a})) next[a] = b;
  return next;
}

/// Cut paths that make a region mesh a disk, each as a vertex path (a tree's walk for a closed
/// mesh), and for every cut edge its path and the direction the path first walks it.
struct DiskCuts {
  std::vector<std::vector<int>> paths;
  std::map<EdgeKey, std::pair<int, bool>> edge;  ///< undirected → (path, first walked low → high)
  void add(std::vector<int> path) {
    const int id = static_cast<int>(paths.size());
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
      edge.emplace(edge_key(path[i], path[i + 1]), std::make_pair(id, path[i] < path[i + 1]));
    paths.push_back(std::move(path));
  }
  /// Drops the paths from `count` on (and their edges).
  void truncate(std::size_t count) {
    for (auto it = edge.begin(); it != edge.end();)
      it = it->second.first >= static_cast<int>(count) ? edge.erase(it) : std::next(it);
    paths.resize(std::min(count, paths.size()));
  }
};

/// Joins the boundary loops of `m` by shortest interior edge paths between `eligible` boundary
/// vertices (from the loops joined so far to another loop), one path per loop beyond the first;
/// a path passes through no boundary vertex and no earlier path. False if a loop cannot be reached.
bool join_loops(const Mesh& m, const std::vector<int>& next, const std::vector<char>& eligible,
                DiskCuts& cuts) {
  const int nv = static_cast<int>(m.V.size());
  std::vector<int> loop_of(nv, -1);
  int loops = 0;
  for (int v = 0; v < nv; ++v) {
    if (next[v] < 0 || loop_of[v] >= 0) continue;
    for (int w = v; loop_of[w] < 0; w = next[w]) loop_of[w] = loops;
    ++loops;
  }
  // ab is a boundary edge when the boundary walks it either way.
  auto on_boundary = [&](int a, int b) { return next[a] == b || next[b] == a; };
  std::vector<std::vector<int>> nb(nv);
  for (const Tri& t : m.F)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b && !on_boundary(a, b)) nb[a].push_back(b), nb[b].push_back(a);
    }
  std::vector<char> joined(loops, 0), blocked(nv, 0), used(nv, 0);
  if (loops > 0) joined[0] = 1;
  for (int round = 1; round < loops; ++round) {
    std::vector<double> dist(nv, kInf);
    std::vector<int> prev(nv, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    for (int v = 0; v < nv; ++v)
      if (loop_of[v] >= 0 && joined[loop_of[v]] && eligible[v] && !used[v])
        dist[v] = 0, heap.push({0.0, v});
    int hit = -1;
    while (!heap.empty()) {
      const auto [d, a] = heap.top();
      heap.pop();
      if (d > dist[a]) continue;
      if (loop_of[a] >= 0 && !joined[loop_of[a]]) {
        hit = a;
        break;
      }
      if (loop_of[a] >= 0 && d > 0) continue;  // another boundary vertex of the joined loops
      for (int b : nb[a]) {
        if (blocked[b]) continue;
        if (loop_of[b] >= 0 && (joined[loop_of[b]] || !eligible[b] || used[b])) continue;
        const double nd = d + distance(m.V[a], m.V[b]);
        if (nd < dist[b]) dist[b] = nd, prev[b] = a, heap.push({nd, b});
      }
    }
    if (hit < 0) return false;
    std::vector<int> path;
    for (int v = hit; v >= 0; v = prev[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    used[path.front()] = used[path.back()] = 1;
    for (int v : path) blocked[v] = 1;
    joined[loop_of[hit]] = 1;
    cuts.add(std::move(path));
  }
  return true;
}

/// A chart point lifted through the region's mesh: the point with the same barycentric
/// coordinates in the nearest chart triangle.
class ChartLift {
 public:
  ChartLift(const Mesh& region, const std::vector<Vec2>& chart) : region_(region) {
    plane_.F = region.F;
    for (const Vec2& p : chart) plane_.V.push_back({p[0], p[1], 0});
    Vec2 lo{kInf, kInf}, hi{-kInf, -kInf};
    double edges = 0;
    for (const Tri& t : region.F) edges += distance(chart[t[0]], chart[t[1]]);
    for (const Vec2& p : chart)
      lo = {std::min(lo[0], p[0]), std::min(lo[1], p[1])},
      hi = {std::max(hi[0], p[0]), std::max(hi[1], p[1])};
    reach_ = distance(lo, hi) + 1e-12;
    const double mean = region.F.empty() ? reach_ : edges / static_cast<double>(region.F.size());
    grid_.emplace(plane_, std::max(2 * mean, 1e-9 * reach_));
  }
  /// The lifted point; `face` (if given) gets the region-mesh face it was lifted through. Beyond
  /// the chart's boundary `extrapolate` carries the nearest triangle's plane on (for the
  /// vertices' places); without it the point lifts as its nearest chart point does, which is
  /// continuous (for Mesh_2's size test: a lift that jumps between neighbouring triangles'
  /// planes would make it refine without end there).
  Vec3 operator()(const Vec2& p, int* face = nullptr, bool extrapolate = true) const {
    const Vec3 x{p[0], p[1], 0};
    double d = 0;
    const int f = grid_->nearest(x, reach_, d);
    if (face) *face = f;
    if (f < 0) return region_.V[region_.F[0][0]];
    const Tri& t = plane_.F[f];
    // Barycentric coordinates of p in the nearest chart triangle: inside the chart the point
    // under p; beyond its boundary (a seam that runs outside the region's faces) the nearest
    // triangle's plane carried on, at most one triangle beyond it (each coordinate ≥ −1), so a
    // point beyond a part of the chart the map has shrunk does not lift far away.
    const Vec3 at =
        extrapolate ? x
                    : closest_point_on_triangle(x, plane_.V[t[0]], plane_.V[t[1]], plane_.V[t[2]]);
    const Vec3 e1 = plane_.V[t[1]] - plane_.V[t[0]], e2 = plane_.V[t[2]] - plane_.V[t[0]],
               w = at - plane_.V[t[0]];
    const double det = e1[0] * e2[1] - e1[1] * e2[0];
    double b1 = 0, b2 = 0;
    if (std::abs(det) > 0)
      b1 = (w[0] * e2[1] - w[1] * e2[0]) / det, b2 = (e1[0] * w[1] - e1[1] * w[0]) / det;
    std::array<double, 3> b{1 - b1 - b2, b1, b2};
    double sum = 0;
    for (double& c : b) c = std::max(c, -1.0), sum += c;
    for (double& c : b) c /= sum;
    return b[0] * region_.V[t[0]] + b[1] * region_.V[t[1]] + b[2] * region_.V[t[2]];
  }

 private:
  const Mesh& region_;
  Mesh plane_;
  double reach_ = 1;
  std::optional<TriangleGrid> grid_;
};

/// A mesh point moved onto the quadric where the quadric is within `tol` of it, left on the mesh
/// beyond 2·tol, blended between (so the piece has no step where the two part).
Vec3 onto_surface(const CanonicalQuadric& q, const Vec3& x, double tol) {
  const Vec3 foot = project_to_quadric(q, x);
  if (!is_finite(foot)) return x;
  const double d = distance(foot, x);
  const double w = tol > 0 ? std::clamp((2 * tol - d) / tol, 0.0, 1.0) : 0.0;
  return x + w * (foot - x);
}

/// A point of the domain's boundary polygon.
struct DomainPoint {
  Vec2 st;              ///< in the chart: between `on_chain` and `offset` (untangle)
  Vec2 on_chain{0, 0};  ///< its place along the chain (a cut vertex: its chart point)
  Vec2 offset{0, 0};    ///< where the face beside its chain edge maps it
  Vec3 x;
  int seam_point = -1;     ///< index into the flat list of boundary points, or -1 (a cut vertex)
  int vertex = -1;         ///< region-mesh vertex it stands at (a cut vertex or cut end), or -1
  bool cut_after = false;  ///< the polygon edge to the next point runs along a cut
};

/// Whether the chart's boundary loop crosses itself (a map can keep every triangle's orientation
/// and still lay one part of the region over another, e.g. where the region is pinched).
/// `next`: the mesh's boundary_successor.
bool chart_overlaps_itself(const std::vector<int>& next, const std::vector<Vec2>& uv) {
  int start = -1;
  for (std::size_t v = 0; v < next.size() && start < 0; ++v)
    if (next[v] >= 0) start = static_cast<int>(v);
  if (start < 0) return false;
  std::vector<Vec2> loop;
  for (int v = start;;) {
    loop.push_back(uv[v]);
    v = next[v];
    if (v == start || v < 0 || loop.size() > next.size()) break;
  }
  return !polygon_crossings(loop).empty();
}

/// Whether every triangle of the chart keeps its orientation (slivers aside).
bool chart_is_one_to_one(const Mesh& m, const std::vector<Vec2>& uv) {
  for (const Tri& t : m.F) {
    const double a = (uv[t[1]][0] - uv[t[0]][0]) * (uv[t[2]][1] - uv[t[0]][1]) -
                     (uv[t[1]][1] - uv[t[0]][1]) * (uv[t[2]][0] - uv[t[0]][0]);
    if (!(a > 0) && !is_sliver_triangle(m.V[t[0]], m.V[t[1]], m.V[t[2]])) return false;
    if (!std::isfinite(a)) return false;
  }
  return true;
}

/// Everything one region's discrete chart needs, built step by step.
struct DiscreteChart {
  const Mesh& mesh;
  const CanonicalQuadric& q;
  CutOptions opt;  ///< a copy: its edge length is refined where the lift folds
  int r;
  std::vector<BoundaryPoint> points;            ///< all loops' points, flat
  std::vector<int> successor;                   ///< per point: the next point of its loop
  RegionMesh region;                            ///< the region's faces, pinches split
  double area = 0;                              ///< the region mesh's area
  double mean_edge = 0;                         ///< the region mesh's mean edge length
  std::optional<TriangleGrid> grid;             ///< over the region mesh, cell 2 · mean_edge
  std::map<EdgeKey, std::vector<int>> on_edge;  ///< region-mesh directed edge → its points, by t
  std::vector<int> snap;  ///< per region-mesh vertex: the point it may end a cut at, or -1
  DiskCuts cuts;
  /// One disk to chart: the region mesh cut open (cut_to_disk), or a part of it (divide).
  struct Disk {
    Mesh mesh;
    std::vector<int> origin;  ///< per vertex: region-mesh vertex
    std::vector<int> next;    ///< the mesh's boundary_successor
  };
  Disk disk;                     ///< the disk being charted
  std::size_t divided_from = 0;  ///< cuts.paths from here on divide the disk (divide)
  std::string failure;

  /// A disk's pieces, which seam points' edges they hold, and the maps that made them.
  struct Charted {
    PieceSet set;
    std::vector<int> seam_edges;
    std::string maps;
  };

  bool locate(const std::vector<std::vector<BoundaryPoint>>& loops);
  bool cut_to_disk();
  /// The current disk's pieces: by LSCM; where that fails, ARAP from Tutte's embedding; then
  /// the disk divided in two (up to `divisions` times more) and each part charted so; last
  /// Tutte's embedding. Empty set on failure (`failure` says why).
  Charted chart_pieces(int divisions);
  /// The current disk divided in two (divide), each part's chart_pieces(divisions) in one set,
  /// the cuts' sides on the pieces that hold them; empty where a part has none.
  Charted chart_parts(int divisions);
  /// Cuts the current disk in two along the shortest interior mesh path between two of its
  /// boundary vertices that end a cut at a seam point, about halfway round its boundary from
  /// each other and as close as can be (its waist); adds the path to `cuts`.
  bool divide(std::vector<Disk>& parts);
  std::vector<DomainPoint> boundary_polygon(const std::vector<Vec2>& chart);
  PieceSet triangulate(const std::vector<DomainPoint>& poly, const ChartLift& lift,
                       std::vector<int>& seam_edges);
  void relax_interior(std::vector<Vec3>& X, const std::vector<char>& fixed,
                      const std::vector<std::vector<int>>& nb) const;
  void lift_onto_quadric(std::vector<Vec3>& X, const std::vector<char>& fixed,
                         const std::vector<std::vector<int>>& nb) const;
  void smooth_within_tolerance(std::vector<Vec3>& X, const std::vector<char>& fixed,
                               const std::vector<std::vector<int>>& nb) const;
  /// The most triangles a piece of the region may have (4 times what its area needs at the
  /// edge length, and 2000 more): more means the chart squeezes part of the region.
  std::size_t most_triangles() const;
  /// Whether `triangles` is within most_triangles(); sets the failure if not.
  bool not_too_many(std::size_t triangles);
  bool faces_like_the_mesh(const std::vector<Vec3>& X, const std::vector<Vec2>& chart_points,
                           const std::vector<Tri>& triangles, const ChartLift& lift);
};

/// Flattens the loops, finds each point's region-mesh edge, and which point each boundary vertex
/// would end a cut at (its nearest point on the two edges beside it: one point per vertex, each
/// point at most one vertex).
bool DiscreteChart::locate(const std::vector<std::vector<BoundaryPoint>>& loops) {
  // Mesh directed edge (packed_directed_edge_key) → region-mesh directed edge.
  std::unordered_map<std::uint64_t, EdgeKey> local_edge;
  local_edge.reserve(3 * region.mesh.F.size());
  for (const Tri& t : region.mesh.F)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      local_edge[packed_directed_edge_key(region.vertex[a], region.vertex[b])] = {a, b};
    }
  for (const auto& loop : loops) {
    const int base = static_cast<int>(points.size());
    for (std::size_t i = 0; i < loop.size(); ++i) {
      points.push_back(loop[i]);
      successor.push_back(base + static_cast<int>((i + 1) % loop.size()));
    }
  }
  snap.assign(region.mesh.V.size(), -1);
  std::vector<double> snap_d(region.mesh.V.size(), kInf);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const BoundaryPoint& p = points[i];
    auto it = local_edge.find(packed_directed_edge_key(p.a, p.b));
    if (it == local_edge.end()) {
      failure = "a seam point's chain edge is not on the region's boundary";
      return false;
    }
    const auto [a, b] = it->second;
    on_edge[{a, b}].push_back(static_cast<int>(i));
    const int v = p.t <= 0.5 ? a : b;
    const double d = (p.t <= 0.5 ? p.t : 1 - p.t) * distance(region.mesh.V[a], region.mesh.V[b]);
    if (d < snap_d[v]) snap_d[v] = d, snap[v] = static_cast<int>(i);
  }
  for (auto& [e, list] : on_edge)
    std::stable_sort(list.begin(), list.end(),
                     [&](int x, int y) { return points[x].t < points[y].t; });
  return true;
}

/// Whether `m` (with its boundary_successor `next`) is one disk: one component, one boundary
/// loop, Euler characteristic 1. Sets `failure` when not.
bool is_one_disk(const Mesh& m, const std::vector<int>& next, std::string& failure) {
  int nb = 0, loops = 0;
  std::vector<char> seen(m.V.size(), 0);
  for (std::size_t v = 0; v < m.V.size(); ++v) {
    if (next[v] < 0) continue;
    ++nb;
    if (seen[v]) continue;
    ++loops;
    for (int w = static_cast<int>(v); !seen[w] && w >= 0; w = next[w]) seen[w] = 1;
  }
  const long long nf = static_cast<long long>(m.F.size());
  const long long chi = static_cast<long long>(m.V.size()) - (3 * nf + nb) / 2 + nf;
  int comps = 0;
  triangle_components(m.F, comps);
  if (chi != 1 || loops != 1 || comps != 1) {
    failure = "its faces do not open to one disk (Euler characteristic " + std::to_string(chi) +
              ", " + std::to_string(loops) + " boundary loops)";
    return false;
  }
  return true;
}

/// Cuts the region mesh to a disk: a closed mesh along a tree through its corners, a mesh with
/// several boundary loops along paths joining them.
bool DiscreteChart::cut_to_disk() {
  const Mesh& m = region.mesh;
  const std::vector<int> next = boundary_successor(m);
  int boundary_vertices = 0;
  for (int v : next) boundary_vertices += v >= 0;
  if (boundary_vertices == 0) {
    std::vector<int> walk = cone_cut_tree(m);
    if (walk.size() < 3) {
      failure = "a closed region with no cut that opens it";
      return false;
    }
    cuts.add(std::move(walk));
  } else {
    std::vector<char> eligible(m.V.size(), 0);
    for (std::size_t v = 0; v < m.V.size(); ++v) eligible[v] = snap[v] >= 0;
    if (!join_loops(m, next, eligible, cuts)) {
      failure = "its boundary loops cannot be joined inside it";
      return false;
    }
  }
  const SplitMesh split =
      split_along_edges(m.F, [&](int a, int b) { return cuts.edge.count(edge_key(a, b)) > 0; });
  disk.mesh.F = split.F;
  disk.origin = split.origin;
  for (int o : split.origin) disk.mesh.V.push_back(m.V[o]);
  disk.next = boundary_successor(disk.mesh);
  return is_one_disk(disk.mesh, disk.next, failure);
}

/// The domain's boundary in the chart: the disk's boundary walked once, each chain edge replaced
/// by the seam points on it, each cut vertex kept, each cut's end on a seam at that seam's point.
std::vector<DomainPoint> DiscreteChart::boundary_polygon(const std::vector<Vec2>& chart) {
  // Where the seam points go in the chart: by the affine map of the face beside their chain
  // edge (a point the smoothed seam holds a little inside the region, or beyond it over the
  // neighbour, keeps that offset in the chart, so the triangles at the boundary do not fold), or
  // at their place along the chain.
  // Directed disk edge (packed_directed_edge_key) → its face.
  std::unordered_map<std::uint64_t, int> face_of;
  face_of.reserve(3 * disk.mesh.F.size());
  for (std::size_t f = 0; f < disk.mesh.F.size(); ++f)
    for (int k = 0; k < 3; ++k)
      face_of[packed_directed_edge_key(disk.mesh.F[f][k], disk.mesh.F[f][(k + 1) % 3])] =
          static_cast<int>(f);
  auto affine = [&](const Vec3& p, int f) -> Vec2 {
    const Tri& t = disk.mesh.F[f];
    const Vec3 e1 = disk.mesh.V[t[1]] - disk.mesh.V[t[0]],
               e2 = disk.mesh.V[t[2]] - disk.mesh.V[t[0]], w = p - disk.mesh.V[t[0]];
    // Barycentric coordinates of p's projection onto the face's plane (normal equations).
    const double a11 = dot(e1, e1), a12 = dot(e1, e2), a22 = dot(e2, e2), r1 = dot(w, e1),
                 r2 = dot(w, e2);
    const double det = a11 * a22 - a12 * a12;
    if (!(std::abs(det) > 1e-300)) return {kInf, kInf};
    const double b1 = (r1 * a22 - r2 * a12) / det, b2 = (a11 * r2 - a12 * r1) / det;
    const Vec2& c0 = chart[t[0]];
    return {c0[0] + b1 * (chart[t[1]][0] - c0[0]) + b2 * (chart[t[2]][0] - c0[0]),
            c0[1] + b1 * (chart[t[1]][1] - c0[1]) + b2 * (chart[t[2]][1] - c0[1])};
  };
  const std::vector<int>& next = disk.next;
  std::vector<int> prev(disk.mesh.V.size(), -1);
  int start = -1;
  for (std::size_t v = 0; v < next.size(); ++v)
    if (next[v] >= 0)
      prev[next[v]] = static_cast<int>(v), start = start < 0 ? static_cast<int>(v) : start;
  auto is_cut = [&](int x, int y) {
    return cuts.edge.count(edge_key(disk.origin[x], disk.origin[y])) > 0;
  };
  // Points that stand at a cut's end are placed there, not on their edge.
  std::set<int> at_cut_end;
  for (int x = start;;) {
    if (is_cut(prev[x], x) != is_cut(x, next[x])) {
      const int sp = snap[disk.origin[x]];
      if (sp < 0) {
        failure = "a cut ends on the boundary where no seam point is";
        return {};
      }
      at_cut_end.insert(sp);
    }
    x = next[x];
    if (x == start) break;
  }
  std::vector<DomainPoint> poly;
  for (int x = start;;) {
    const int y = next[x];
    const bool cut_in = is_cut(prev[x], x), cut_out = is_cut(x, y);
    const int o = disk.origin[x];
    if (cut_in || cut_out) {
      DomainPoint p;
      p.st = p.on_chain = p.offset = chart[x];
      p.vertex = o;
      p.cut_after = cut_out;
      if (cut_in && cut_out) {
        p.x = onto_surface(q, region.mesh.V[o], opt.surface_tolerance);
      } else {
        p.seam_point = snap[o];
        p.x = points[p.seam_point].x;
      }
      poly.push_back(p);
    }
    if (!cut_out) {
      auto it = on_edge.find({o, disk.origin[y]});
      if (it != on_edge.end())
        for (int sp : it->second) {
          if (at_cut_end.count(sp)) continue;
          const double t = points[sp].t;
          DomainPoint p;
          p.on_chain = {(1 - t) * chart[x][0] + t * chart[y][0],
                        (1 - t) * chart[x][1] + t * chart[y][1]};
          auto f = face_of.find(packed_directed_edge_key(x, y));
          const Vec2 st = f == face_of.end() ? Vec2{kInf, kInf} : affine(points[sp].x, f->second);
          p.offset = std::isfinite(st[0]) && std::isfinite(st[1]) ? st : p.on_chain;
          p.st = p.offset;
          p.x = points[sp].x;
          p.seam_point = sp;
          poly.push_back(p);
        }
    }
    x = y;
    if (x == start) break;
  }
  if (poly.size() < 3) failure = "its boundary has fewer than three points";
  return poly;
}

/// Makes the boundary polygon simple: each seam point goes where the face beside its chain edge
/// maps it (its offset from the chain kept, so the triangles at the boundary do not fold), but
/// where the polygon crosses itself the points around the crossing are drawn halfway back to
/// their place along the chain, round after round (after eight, all the way). False if it still
/// crosses itself.
bool untangle(std::vector<DomainPoint>& poly) {
  const std::size_t n = poly.size();
  std::vector<double> weight(n, 1.0);
  std::vector<Vec2> loop(n);
  for (int round = 0; round <= 8; ++round) {
    for (std::size_t i = 0; i < n; ++i) {
      const double w = weight[i];
      poly[i].st = {poly[i].on_chain[0] + w * (poly[i].offset[0] - poly[i].on_chain[0]),
                    poly[i].on_chain[1] + w * (poly[i].offset[1] - poly[i].on_chain[1])};
      loop[i] = poly[i].st;
    }
    const std::vector<std::array<int, 2>> crossings = polygon_crossings(loop);
    if (crossings.empty()) return true;
    for (const auto& pair : crossings)
      for (int e : pair)
        for (int k = -1; k <= 2; ++k) {
          const std::size_t i = (static_cast<std::size_t>(e) + n + static_cast<std::size_t>(k)) % n;
          weight[i] = round == 7 ? 0.0 : 0.5 * weight[i];
        }
  }
  return false;
}

/// The mean of the points of `X` at the indices `nb` (not empty).
Vec3 neighbour_mean(const std::vector<Vec3>& X, const std::vector<int>& nb) {
  Vec3 m{0, 0, 0};
  for (int w : nb) m = m + X[w];
  return (1.0 / static_cast<double>(nb.size())) * m;
}

/// Evens out the lifted interior vertices on the region's mesh: three rounds of moving each to the
/// mean of its neighbours and back onto the mesh (nearest point). The boundary vertices (the seam
/// points and cut vertices) stay; the fans around a seam point that the seam holds off the chain
/// then lie between it and the inside instead of folding over.
void DiscreteChart::relax_interior(std::vector<Vec3>& X, const std::vector<char>& fixed,
                                   const std::vector<std::vector<int>>& nb) const {
  const std::size_t nv = X.size();
  const double mean = mean_edge;
  for (int round = 0; round < 3; ++round) {
    std::vector<Vec3> next = X;
    for (std::size_t v = 0; v < nv; ++v) {
      if (fixed[v] || nb[v].empty()) continue;
      const Vec3 m = neighbour_mean(X, nb[v]);
      double d = 0;
      const int f = grid->nearest(m, 4 * opt.edge_length + 4 * mean, d);
      if (f < 0) continue;
      const Tri& t = region.mesh.F[f];
      next[v] = closest_point_on_triangle(m, region.mesh.V[t[0]], region.mesh.V[t[1]],
                                          region.mesh.V[t[2]]);
    }
    X = std::move(next);
  }
}

/// Moves the interior vertices from the mesh towards the quadric: each by onto_surface's move,
/// the moves then averaged with their neighbours' five times (the boundary's moves held at zero:
/// the seam points stay), so the piece passes smoothly from where it lies on the quadric to where
/// it stays on the mesh instead of stepping (a step folds triangles where the quadric leaves the
/// mesh steeply).
void DiscreteChart::lift_onto_quadric(std::vector<Vec3>& X, const std::vector<char>& fixed,
                                      const std::vector<std::vector<int>>& nb) const {
  const std::size_t nv = X.size();
  std::vector<Vec3> move(nv, Vec3{0, 0, 0});
  for (std::size_t v = 0; v < nv; ++v)
    if (!fixed[v]) move[v] = onto_surface(q, X[v], opt.surface_tolerance) - X[v];
  for (int round = 0; round < 5; ++round) {
    std::vector<Vec3> next = move;
    for (std::size_t v = 0; v < nv; ++v) {
      if (fixed[v] || nb[v].empty()) continue;
      next[v] = 0.5 * move[v] + 0.5 * neighbour_mean(move, nb[v]);
    }
    move = std::move(next);
  }
  for (std::size_t v = 0; v < nv; ++v)
    if (!fixed[v]) X[v] = X[v] + move[v];
}

/// Smooths the lifted interior where it follows the mesh's own bumps: ten rounds of Taubin's
/// λ|μ smoothing (λ = 0.5, μ = −0.53: it takes out the ripples of a scan at the scale of its
/// edges without shrinking the shape), each vertex held within surface_tolerance of where the
/// lift put it. Paper does not follow ripples finer than the pieces' triangles; left in, they
/// are area the flattening has to stretch away, and folds. The boundary (the seam points and cut
/// vertices) stays; where the piece lies on its quadric the smoothing moves it by about the
/// curvature times the squared edge length, far inside the tolerance.
void DiscreteChart::smooth_within_tolerance(std::vector<Vec3>& X, const std::vector<char>& fixed,
                                            const std::vector<std::vector<int>>& nb) const {
  const std::size_t nv = X.size();
  const std::vector<Vec3> start = X;
  const double reach = 0.5 * opt.surface_tolerance;
  if (!(reach > 0)) return;
  for (int round = 0; round < 20; ++round) {
    const double factor = round % 2 == 0 ? 0.5 : -0.53;
    std::vector<Vec3> next = X;
    for (std::size_t v = 0; v < nv; ++v) {
      if (fixed[v] || nb[v].empty()) continue;
      const Vec3 m = neighbour_mean(X, nb[v]);
      Vec3 p = X[v] + factor * (m - X[v]);
      const Vec3 away = p - start[v];
      const double d = norm(away);
      if (d > reach) p = start[v] + (reach / d) * away;
      next[v] = p;
    }
    X = std::move(next);
  }
}

std::size_t DiscreteChart::most_triangles() const {
  const double expected = 10 * area / (opt.edge_length * opt.edge_length);
  return static_cast<std::size_t>(std::floor(4 * expected + 2000));
}

bool DiscreteChart::not_too_many(std::size_t triangles) {
  if (triangles <= most_triangles()) return true;
  failure =
      "its chart squeezes part of it (over " + std::to_string(most_triangles()) + " triangles)";
  return false;
}

/// The lifted triangles must lie like the region's mesh: no more than 5 % of them (slivers
/// aside) facing against the mesh face under their centre, and no more than four times the
/// triangles 10·A/h² estimates (a chart that squeezes part of the region refines without end
/// there). Sets `failure` when not.
bool DiscreteChart::faces_like_the_mesh(const std::vector<Vec3>& X,
                                        const std::vector<Vec2>& chart_points,
                                        const std::vector<Tri>& triangles, const ChartLift& lift) {
  if (!not_too_many(triangles.size())) return false;
  int against = 0, counted = 0;
  for (const Tri& t : triangles) {
    if (is_sliver_triangle(X[t[0]], X[t[1]], X[t[2]])) continue;
    const Vec2 c{(chart_points[t[0]][0] + chart_points[t[1]][0] + chart_points[t[2]][0]) / 3,
                 (chart_points[t[0]][1] + chart_points[t[1]][1] + chart_points[t[2]][1]) / 3};
    int f = -1;
    lift(c, &f);
    if (f < 0) continue;
    const Tri& m = disk.mesh.F[f];
    const Vec3 nm =
        cross(disk.mesh.V[m[1]] - disk.mesh.V[m[0]], disk.mesh.V[m[2]] - disk.mesh.V[m[0]]);
    const Vec3 np = cross(X[t[1]] - X[t[0]], X[t[2]] - X[t[0]]);
    ++counted;
    against += dot(nm, np) < 0;
  }
  if (against > 0.05 * counted) {
    failure = "its lifted triangles fold (" + std::to_string(against) + " of " +
              std::to_string(counted) + ")";
    return false;
  }
  return true;
}

/// Triangulates the polygon (Mesh_2, edges measured on the mesh), lifts it, labels its boundary.
PieceSet DiscreteChart::triangulate(const std::vector<DomainPoint>& poly, const ChartLift& lift,
                                    std::vector<int>& seam_edges) {
  PieceSet out;
  const std::size_t n = poly.size();
  // The polygon's edges and what they glue to.
  std::vector<PieceEdge> labels(n);
  for (std::size_t i = 0; i < n; ++i) {
    const DomainPoint& a = poly[i];
    const DomainPoint& b = poly[(i + 1) % n];
    PieceEdge& e = labels[i];
    if (a.cut_after) {
      auto it = cuts.edge.find(edge_key(a.vertex, b.vertex));
      if (b.vertex < 0 || it == cuts.edge.end()) {
        failure = "a cut edge of the boundary is not on its cut";
        return out;
      }
      e.kind = EdgeKind::cut;
      e.id = it->second.first;
      e.side = ((a.vertex < b.vertex) == it->second.second) ? 0 : 1;
    } else {
      if (a.seam_point < 0 || b.seam_point != successor[a.seam_point]) {
        failure = "its seam points do not follow each other on the chart's boundary";
        return out;
      }
      const BoundaryPoint& p = points[a.seam_point];
      e.kind = p.kind, e.id = p.id, e.side = p.side;
    }
  }
  // No seam edge twice on the polygon (each once on the parts of the region together:
  // discrete_chart_pieces checks that).
  seam_edges.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (!poly[i].cut_after) seam_edges.push_back(poly[i].seam_point);
  std::sort(seam_edges.begin(), seam_edges.end());
  if (std::adjacent_find(seam_edges.begin(), seam_edges.end()) != seam_edges.end()) {
    failure = "its boundary polygon passes a seam point twice";
    return out;
  }
  cgal::Domain dom;
  for (std::size_t i = 0; i < n; ++i) {
    dom.points.push_back(poly[i].st);
    dom.segments.push_back({static_cast<int>(i), static_cast<int>((i + 1) % n)});
    dom.is_boundary.push_back(1);
  }
  cgal::RefineCriteria crit;
  crit.max_edge = opt.edge_length;
  crit.shape_bound = opt.shape_bound;
  // Every Steiner point adds at least one triangle, so past n + most_triangles() points the
  // piece has more triangles than faces_like_the_mesh allows: refinement stops there, and the
  // count, which the lift and the fold repair below do not change, refuses it at once.
  crit.max_points = std::min(
      static_cast<std::size_t>(20 * area / (0.433 * opt.edge_length * opt.edge_length)) + 20000 + n,
      n + most_triangles() + 1);
  const cgal::DomainTriangulation tri = cgal::triangulate_domain(
      dom, [&](const Vec2& p) { return lift(p, nullptr, false); }, crit);
  if (tri.triangles.empty()) {
    failure = "its boundary polygon has no area in the chart";
    return out;
  }
  if (!not_too_many(tri.triangles.size())) return out;
  const int nv = static_cast<int>(tri.points.size());
  std::vector<Vec3> X(nv);
  std::vector<char> fixed(nv, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int v = tri.input_vertex[i];
    if (fixed[v]) {
      failure = "two boundary points fall on one chart point";
      return out;
    }
    fixed[v] = 1;
    X[v] = poly[i].x;
  }
  for (int v = 0; v < nv; ++v)
    if (!fixed[v]) X[v] = lift(tri.points[v]);
  const std::vector<std::vector<int>> nb = vertex_neighbours(tri.triangles, X.size());
  relax_interior(X, fixed, nb);
  lift_onto_quadric(X, fixed, nb);
  smooth_within_tolerance(X, fixed, nb);
  // Folds the lift left are undone before they are counted (the boundary stays).
  std::vector<Tri> triangles = tri.triangles;
  {
    Piece probe;
    probe.mesh.V = std::move(X);
    probe.mesh.F = std::move(triangles);
    probe.boundary = labelled_boundary(probe.mesh.F, [](int, int) { return PieceEdge{}; });
    remove_folds(probe);
    X = std::move(probe.mesh.V);
    triangles = std::move(probe.mesh.F);
  }
  if (!faces_like_the_mesh(X, tri.points, triangles, lift)) return out;
  std::map<EdgeKey, PieceEdge> label;
  for (std::size_t i = 0; i < n; ++i)
    label[{tri.input_vertex[i], tri.input_vertex[(i + 1) % n]}] = labels[i];

  Piece piece;
  piece.region = r;
  piece.surface = q;
  // Keep only the vertices the triangles use.
  std::vector<int> local(nv, -1);
  for (const Tri& t : triangles) {
    Tri u;
    for (int k = 0; k < 3; ++k) {
      if (local[t[k]] < 0) {
        local[t[k]] = static_cast<int>(piece.mesh.V.size());
        piece.mesh.V.push_back(X[t[k]]);
        piece.uv.push_back(to_uv(q, project_to_quadric(q, X[t[k]])));
      }
      u[k] = local[t[k]];
    }
    piece.mesh.F.push_back(u);
  }
  std::vector<int> global(piece.mesh.V.size());
  for (int v = 0; v < nv; ++v)
    if (local[v] >= 0) global[local[v]] = v;
  bool unlabelled = false;
  piece.boundary = labelled_boundary(piece.mesh.F, [&](int a, int b) {
    auto it = label.find({global[a], global[b]});
    if (it == label.end()) {
      unlabelled = true;
      return PieceEdge{};
    }
    return it->second;
  });
  std::size_t boundary_edges = 0;
  for (const auto& l : piece.boundary) boundary_edges += l.size();
  if (unlabelled || piece.boundary.size() != 1 || boundary_edges != n ||
      euler_characteristic(piece) != 1) {
    failure = "its triangulation is not one disk bounded by the polygon";
    return out;
  }
  if (chart_info(q).periodic_u) unwrap_periodic_u(piece);
  piece.cuts = boundary_cuts(piece);
  // Every cut of the region, with this piece on the sides it has here (-1 on the others).
  for (std::size_t c = 0; c < cuts.paths.size(); ++c) {
    CutLine cl;
    cl.region = r;
    cl.rule = c < divided_from ? "disk" : "chart";
    for (std::size_t i = 0; i < n; ++i)
      if (labels[i].kind == EdgeKind::cut && labels[i].id == static_cast<int>(c)) {
        cl.pieces[labels[i].side] = 0;
        if (labels[i].side == 0) cl.length += distance(poly[i].x, poly[(i + 1) % n].x);
      }
    out.cuts.push_back(cl);
  }
  out.pieces.push_back(std::move(piece));
  return out;
}

bool DiscreteChart::divide(std::vector<Disk>& parts) {
  const std::vector<int>& next = disk.next;
  std::vector<int> prev(disk.mesh.V.size(), -1), loop;
  for (std::size_t v = 0; v < next.size(); ++v)
    if (next[v] >= 0) prev[next[v]] = static_cast<int>(v);
  for (std::size_t v = 0; v < next.size() && loop.empty(); ++v)
    if (next[v] >= 0)
      for (int w = static_cast<int>(v); loop.empty() || w != loop.front(); w = next[w])
        loop.push_back(w);
  auto is_cut = [&](int x, int y) {
    return cuts.edge.count(edge_key(disk.origin[x], disk.origin[y])) > 0;
  };
  // Where a new cut may end: at a seam point, not on a cut.
  std::vector<double> arc(loop.size() + 1, 0.0);
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const int x = loop[i];
    arc[i + 1] = arc[i] + distance(disk.mesh.V[x], disk.mesh.V[next[x]]);
    if (snap[disk.origin[x]] >= 0 && !is_cut(prev[x], x) && !is_cut(x, next[x])) ends.push_back(i);
  }
  const double total = arc.back();
  // The waist: pairs 30–70 % of the boundary apart, closest first.
  std::vector<std::tuple<double, int, int>> pairs;
  for (std::size_t i = 0; i < ends.size(); ++i)
    for (std::size_t j = i + 1; j < ends.size(); ++j) {
      const double share = (arc[ends[j]] - arc[ends[i]]) / total;
      if (share < 0.3 || share > 0.7) continue;
      pairs.emplace_back(distance(disk.mesh.V[loop[ends[i]]], disk.mesh.V[loop[ends[j]]]),
                         loop[ends[i]], loop[ends[j]]);
    }
  const std::size_t tries = std::min<std::size_t>(8, pairs.size());
  std::partial_sort(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(tries), pairs.end());
  const std::vector<std::vector<int>> nb = vertex_neighbours(disk.mesh.F, disk.mesh.V.size());
  for (std::size_t k = 0; k < tries; ++k) {
    const int a = std::get<1>(pairs[k]), b = std::get<2>(pairs[k]);
    // Dijkstra from a to b through interior vertices.
    std::vector<double> dist(disk.mesh.V.size(), kInf);
    std::vector<int> from(disk.mesh.V.size(), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    dist[a] = 0;
    heap.push({0.0, a});
    while (!heap.empty()) {
      const auto [du, u] = heap.top();
      heap.pop();
      if (du > dist[u]) continue;
      if (u == b) break;
      if (u != a && next[u] >= 0) continue;  // a boundary vertex other than the ends
      for (int w : nb[u]) {
        if (u == a && w == b) continue;  // at least one interior vertex
        if (w != b && next[w] >= 0) continue;
        const double dw = du + distance(disk.mesh.V[u], disk.mesh.V[w]);
        if (dw < dist[w]) dist[w] = dw, from[w] = u, heap.push({dw, w});
      }
    }
    if (from[b] < 0) continue;
    std::vector<int> path;
    for (int v = b; v >= 0; v = from[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    std::set<EdgeKey> on_path;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
      on_path.insert(edge_key(path[i], path[i + 1]));
    const SplitMesh split = split_along_edges(
        disk.mesh.F, [&](int x, int y) { return on_path.count(edge_key(x, y)) > 0; });
    int count = 0;
    const std::vector<int> comp = triangle_components(split.F, count);
    if (count != 2) continue;
    std::vector<Disk> made(2);
    std::vector<int> local(split.origin.size(), -1);
    bool disks = true;
    for (int c = 0; c < 2 && disks; ++c) {
      Disk& part = made[c];
      for (std::size_t f = 0; f < split.F.size(); ++f) {
        if (comp[f] != c) continue;
        Tri t;
        for (int i = 0; i < 3; ++i) {
          const int v = split.F[f][i];
          if (local[v] < 0) {
            local[v] = static_cast<int>(part.mesh.V.size());
            part.mesh.V.push_back(disk.mesh.V[split.origin[v]]);
            part.origin.push_back(disk.origin[split.origin[v]]);
          }
          t[i] = local[v];
        }
        part.mesh.F.push_back(t);
      }
      part.next = boundary_successor(part.mesh);
      disks = is_one_disk(part.mesh, part.next, failure);
    }
    if (!disks) continue;
    for (int& v : path) v = disk.origin[v];
    cuts.add(std::move(path));
    parts = std::move(made);
    return true;
  }
  failure = "it has no cut that divides it in two";
  return false;
}

DiscreteChart::Charted DiscreteChart::chart_pieces(int divisions) {
  // LSCM first (conformal: Mesh_2's angles hold on the surface too); where it folds or lays one
  // part of the disk over another, ARAP started from Tutte's embedding (one-to-one, but its
  // triangles far from the mesh's shapes); where that fails too, the disk in two parts, each
  // charted so; and last Tutte's embedding itself.
  static const char* const kMaps[] = {"LSCM", "ARAP from Tutte", "in parts", "Tutte"};
  std::string failures;
  auto failed_map = [&](int attempt) {
    failures += std::string(failures.empty() ? "" : "; ") + kMaps[attempt] + ": " + failure;
  };
  for (int attempt = 0; attempt < 4; ++attempt) {
    if (attempt == 2) {
      if (divisions <= 0) continue;
      Charted parts = chart_parts(divisions - 1);
      if (!parts.set.pieces.empty()) return parts;
      failed_map(attempt);
      continue;
    }
    std::vector<Vec2> chart;
    try {
      chart = attempt == 0 ? lscm(disk.mesh) : tutte_embedding(disk.mesh);
      if (attempt == 1) chart = arap(disk.mesh, chart);
    } catch (const SolverError& e) {
      failure = e.what();
      failed_map(attempt);
      continue;
    }
    if (!chart_is_one_to_one(disk.mesh, chart)) {
      failure = "its chart folds";
      failed_map(attempt);
      continue;
    }
    if (chart_overlaps_itself(disk.next, chart)) {
      failure = "its chart lays one part of it over another";
      failed_map(attempt);
      continue;
    }
    const ChartLift lift(disk.mesh, chart);
    std::vector<DomainPoint> poly = boundary_polygon(chart);
    if (poly.empty()) {
      failed_map(attempt);
      break;
    }
    if (!untangle(poly)) {
      failure = "its boundary polygon crosses itself in the chart";
      failed_map(attempt);
      continue;
    }
    // Where the lifted triangles fold, the region's shape is finer than the pieces' triangles
    // (a claw, a narrow ridge): finer triangles, down to half the region mesh's own edges.
    const double finest = 0.5 * mean_edge;
    const double edge_length = opt.edge_length;
    Charted out;
    out.set = triangulate(poly, lift, out.seam_edges);
    for (int finer = 0; out.set.pieces.empty() && finer < 2 &&
                        failure.find("fold") != std::string::npos && opt.edge_length / 2 >= finest;
         ++finer) {
      opt.edge_length /= 2;
      out.set = triangulate(poly, lift, out.seam_edges);
    }
    opt.edge_length = edge_length;
    if (!out.set.pieces.empty()) {
      out.maps = kMaps[attempt];
      return out;
    }
    failed_map(attempt);
  }
  failure = failures;
  return {};
}

DiscreteChart::Charted DiscreteChart::chart_parts(int divisions) {
  std::vector<Disk> parts;
  const std::size_t paths = cuts.paths.size();
  if (!divide(parts)) return {};
  Disk whole = std::move(disk);
  Charted out;
  std::vector<std::string> maps;
  for (Disk& part : parts) {
    disk = std::move(part);
    Charted one = chart_pieces(divisions);
    if (one.set.pieces.empty()) {
      out = {};
      break;
    }
    // The parts' pieces in one set: each cut's sides on the pieces that have them.
    const int base = static_cast<int>(out.set.pieces.size());
    for (Piece& p : one.set.pieces) out.set.pieces.push_back(std::move(p));
    out.set.cuts.resize(cuts.paths.size());
    for (std::size_t c = 0; c < one.set.cuts.size(); ++c) {
      CutLine& cl = out.set.cuts[c];
      const CutLine& add = one.set.cuts[c];
      cl.region = add.region;
      cl.rule = add.rule;
      cl.length += add.length;
      for (int side = 0; side < 2; ++side)
        if (add.pieces[side] >= 0) cl.pieces[side] = base + add.pieces[side];
    }
    out.seam_edges.insert(out.seam_edges.end(), one.seam_edges.begin(), one.seam_edges.end());
    maps.push_back(one.maps);
  }
  disk = std::move(whole);
  if (out.set.pieces.empty()) {
    cuts.truncate(paths);
    return {};
  }
  out.maps = "in parts: ";
  for (std::size_t i = 0; i < maps.size(); ++i) out.maps += (i ? ", " : "") + maps[i];
  return out;
}

}  // namespace

std::vector<ChainPosition> positions_on_chain(const std::vector<Vec3>& chain,
                                              const std::vector<Vec3>& points) {
  const std::size_t m = chain.size() - 1;  // edges
  std::vector<double> arc(chain.size(), 0.0);
  for (std::size_t i = 0; i < m; ++i) arc[i + 1] = arc[i] + distance(chain[i], chain[i + 1]);
  std::vector<double> along(points.size(), 0.0);
  for (std::size_t j = 1; j < points.size(); ++j)
    along[j] = along[j - 1] + distance(points[j - 1], points[j]);
  // The polyline's length to its end (the chain's end) is not known from `points` alone when the
  // last point is left out: scale by the chain's length over the polyline's, with the last gap
  // taken as the mean gap.
  const double gap =
      points.size() > 1 ? along.back() / static_cast<double>(points.size() - 1) : arc[m];
  const double total = along.back() + gap;
  const double window =
      0.2 * arc[m] + 2 * arc[m] / static_cast<double>(std::max<std::size_t>(m, 1));
  std::vector<double> s(points.size(), 0.0);  // edge + t
  for (std::size_t j = 1; j < points.size(); ++j) {
    const double target = along[j] / total * arc[m];
    double best = kInf, best_s = s[j - 1];
    for (std::size_t i = static_cast<std::size_t>(s[j - 1]); i < m; ++i) {
      if (arc[i] > target + window) break;
      if (arc[i + 1] < target - window) continue;
      double t = nearest_fraction(points[j], chain[i], chain[i + 1]);
      if (static_cast<double>(i) + t < s[j - 1]) t = s[j - 1] - static_cast<double>(i);
      const Vec3 c = chain[i] + t * (chain[i + 1] - chain[i]);
      const double d = distance(points[j], c);
      if (d < best) best = d, best_s = static_cast<double>(i) + t;
    }
    s[j] = best_s;
  }
  // Strictly increasing, within [0, m).
  const double eps = 1e-4;
  for (std::size_t j = 1; j < s.size(); ++j) s[j] = std::max(s[j], s[j - 1] + eps);
  const double cap = static_cast<double>(m) - eps;
  for (std::size_t j = s.size(); j-- > 1;) {
    const double limit = cap - eps * static_cast<double>(s.size() - 1 - j);
    if (s[j] > limit) s[j] = limit;
  }
  std::vector<ChainPosition> out(points.size());
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double e = std::clamp(std::floor(s[j]), 0.0, static_cast<double>(m - 1));
    out[j].edge = static_cast<int>(e);
    out[j].t = std::clamp(s[j] - e, 0.0, 1.0);
  }
  return out;
}

PieceSet discrete_chart_pieces(const Mesh& mesh, const Segmentation& segmentation,
                               const SeamNetwork& network, int r, const CutOptions& options) {
  const Region& reg = segmentation.regions[r];
  DiscreteChart dc{mesh,
                   network.surfaces[r],
                   options,
                   r,
                   {},
                   {},
                   region_mesh(mesh, reg.faces),
                   0,
                   0,
                   {},
                   {},
                   {},
                   {},
                   {},
                   {},
                   {}};
  dc.area = surface_area(dc.region.mesh);
  PieceSet failed;
  auto fail = [&](const std::string& why) {
    failed.pieces.clear();
    failed.notes.push_back("region " + std::to_string(r) + ": no discrete chart: " + why);
    return failed;
  };
  if (dc.region.mesh.F.empty()) return fail("it has no faces");
  if (!dc.locate(located_loops(mesh, network.graph, r))) return fail(dc.failure);
  if (!dc.cut_to_disk()) return fail(dc.failure);
  dc.mean_edge = mean_edge_length(dc.region.mesh);
  dc.grid.emplace(dc.region.mesh, std::max(2 * dc.mean_edge, 1e-9));
  dc.divided_from = dc.cuts.paths.size();
  DiscreteChart::Charted charted = dc.chart_pieces(kMostDivisions);
  if (charted.set.pieces.empty()) return fail(dc.failure);
  // Every seam edge of the region on exactly one of its pieces' polygons.
  std::sort(charted.seam_edges.begin(), charted.seam_edges.end());
  for (std::size_t i = 0; i < dc.points.size(); ++i)
    if (i >= charted.seam_edges.size() || charted.seam_edges[i] != static_cast<int>(i))
      return fail("its boundary polygons do not pass every seam point once");
  if (charted.seam_edges.size() != dc.points.size())
    return fail("its boundary polygons pass a seam point twice");
  charted.set.notes.push_back("region " + std::to_string(r) +
                              ": cut in a discrete chart of its own mesh faces (" + charted.maps +
                              "), lifted onto its surface where it fits the mesh");
  return std::move(charted.set);
}

}  // namespace qc
