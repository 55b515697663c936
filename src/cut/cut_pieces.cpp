// Regions → paper pieces: planar charts, the thesis's cutting rules, Mesh_2 triangulation,
// lifting, splitting along the cuts.
#include "cut/cut_pieces.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "cgal/triangulate_domain.h"
#include "core/deadline.h"
#include "core/edge_key.h"
#include "core/errors.h"
#include "core/polyline.h"
#include "cut/discrete_chart.h"
#include "cut/piece_split.h"
#include "cut/remove_folds.h"
#include "cut/split_mesh.h"
#include "cut/stretch_rules.h"
#include "mesh/mesh_facts.h"
#include "mesh/triangle_grid.h"
#include "quadric/chart.h"
#include "quadric/fit.h"
#include "quadric/moments.h"
#include "quadric/project.h"
#include "seams/seam_curves.h"

namespace qc {

const char* to_string(EdgeKind k) {
  switch (k) {
    case EdgeKind::seam:
      return "seam";
    case EdgeKind::cut:
      return "cut";
    case EdgeKind::border:
      return "border";
  }
  return "unknown";
}

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
/// The thesis's rules (§3.5.3): a gore every 30°, level cuts at least δ_vs = 0.4 apart.
constexpr int kThesisGores = 12;
constexpr double kThesisVSpacing = 0.4;

std::vector<double> poles_of(QuadricType t) {
  switch (t) {
    case QuadricType::ellipsoid:
      return {kPi / 2, -kPi / 2};
    case QuadricType::hyperboloid2:
    case QuadricType::elliptic_cone:
    case QuadricType::elliptic_paraboloid:
      return {0.0};
    default:
      return {};
  }
}

bool gets_level_cuts(QuadricType t) {
  return t == QuadricType::hyperboloid1 || t == QuadricType::hyperboloid2 ||
         t == QuadricType::elliptic_paraboloid || t == QuadricType::hyperbolic_paraboloid;
}

/// A planar chart of a quadric: (u, v) ↔ plane point (s, t).
struct PlaneChart {
  const CanonicalQuadric* q = nullptr;
  enum Kind { plain, polar, stereographic, exponential, projected } kind = plain;
  Vec3 o{}, e1{1, 0, 0}, e2{0, 1, 0};  // projected: the region's best plane
  double su = 1, sv = 1;               // plain: (s, t) = (su u, sv v)
  double vc = 0, L = 1,
         dir = 1;  // polar: g = L dir (v − vc); stereographic: g = 2L tan(dir (v − vc) / 2)
  double R = 1, k = 1, vm = 0;  // exponential: g = R exp(k (v − vm))

  bool centred() const { return kind == polar || kind == stereographic; }
  double g(double v) const {
    if (kind == polar) return L * dir * (v - vc);
    if (kind == stereographic) return 2 * L * std::tan(0.5 * dir * (v - vc));
    return R * std::exp(k * (v - vm));
  }
  double v_of(double g) const {
    if (kind == polar) return vc + dir * g / L;
    if (kind == stereographic) return vc + dir * 2 * std::atan(0.5 * g / L);
    return vm + std::log(std::max(g, 1e-300) / R) / k;
  }
  Vec2 to_plane(const Vec2& uv) const {
    if (kind == plain) return {su * uv[0], sv * uv[1]};
    const double r = g(uv[1]);
    return {r * std::cos(uv[0]), r * std::sin(uv[0])};
  }
  Vec2 to_param(const Vec2& st) const {
    if (kind == plain) return {st[0] / su, st[1] / sv};
    if (kind == projected) return to_uv(*q, lift(st));
    return {std::atan2(st[1], st[0]), v_of(std::hypot(st[0], st[1]))};
  }
  Vec3 lift(const Vec2& st) const {
    if (kind == projected) return project_to_quadric(*q, o + st[0] * e1 + st[1] * e2);
    return from_uv(*q, to_param(st));
  }
  /// The plane point of a surface point.
  Vec2 plane_of(const Vec3& p) const {
    if (kind == projected) return {dot(p - o, e1), dot(p - o, e2)};
    return to_plane(to_uv(*q, p));
  }
};

/// Label of a domain boundary edge.
struct EdgeLabel {
  EdgeKind kind = EdgeKind::seam;
  int id = -1, side = 0;
  bool rim = false;  // the circle a far pole maps to (collapses to the pole)
};

struct Loop {
  std::vector<Vec3> points;       // 3D, exactly the seam points
  std::vector<EdgeLabel> labels;  // edge i → i+1 (cyclic)
};

/// A region's boundary loops as its seams' points, each with the label of its edge to the next,
/// walked as the seam graph orients them; consecutive points that coincide are kept once.
std::vector<Loop> seam_loops(const SeamGraph& graph, int r) {
  std::vector<Loop> loops;
  for (const auto& refs : graph.regions[r].loops) {
    Loop L;
    for (const SeamRef& ref : refs) {
      const Seam& s = graph.seams[ref.seam];
      std::vector<Vec3> pts = s.points;
      if (ref.reversed) std::reverse(pts.begin(), pts.end());
      EdgeLabel lab;
      lab.kind = s.regions[1] < 0 ? EdgeKind::border : EdgeKind::seam;
      lab.id = ref.seam;
      lab.side = s.regions[0] == r ? 0 : 1;
      const std::size_t n = pts.empty() ? 0 : s.closed ? pts.size() : pts.size() - 1;
      for (std::size_t i = 0; i < n; ++i) {
        L.points.push_back(pts[i]);
        L.labels.push_back(lab);
      }
    }
    // Consecutive repeats (a degenerate seam) would make zero-length constraints.
    Loop clean;
    for (std::size_t i = 0; i < L.points.size(); ++i) {
      const Vec3& nxt = L.points[(i + 1) % L.points.size()];
      if (distance(L.points[i], nxt) <= 1e-14) continue;
      clean.points.push_back(L.points[i]);
      clean.labels.push_back(L.labels[i]);
    }
    if (clean.points.size() >= 3) loops.push_back(std::move(clean));
  }
  return loops;
}

/// A crossing of a cut polyline with a boundary loop edge.
struct Crossing {
  double s;  // arc length along the cut polyline
  int loop, edge;
  double lambda;  // position on the boundary edge
};

/// The points of the domain's boundary, by loop, in the plane.
struct PlaneLoops {
  std::vector<std::vector<Vec2>> pts;
  std::vector<std::vector<int>> index;  // domain point index per loop point
};

bool inside(const PlaneLoops& loops, const Vec2& p) {
  bool in = false;
  for (const auto& L : loops.pts)
    for (std::size_t i = 0, n = L.size(); i < n; ++i) {
      const Vec2& a = L[i];
      const Vec2& b = L[(i + 1) % n];
      if ((a[1] > p[1]) != (b[1] > p[1])) {
        const double x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
        if (x > p[0]) in = !in;
      }
    }
  return in;
}

std::vector<Crossing> crossings(const PlaneLoops& loops, const std::vector<Vec2>& line) {
  std::vector<Crossing> out;
  double s0 = 0;
  for (std::size_t j = 0; j + 1 < line.size(); ++j) {
    if ((j & 63) == 63) check_deadline("cut");
    const Vec2 p = line[j], r = line[j + 1] - line[j];
    const double seg = std::hypot(r[0], r[1]);
    for (std::size_t l = 0; l < loops.pts.size(); ++l) {
      const auto& L = loops.pts[l];
      for (std::size_t i = 0, n = L.size(); i < n; ++i) {
        const Vec2 q = L[i], e = L[(i + 1) % n] - L[i];
        const double den = cross(r, e);
        if (std::abs(den) < 1e-300) continue;
        const Vec2 qp = q - p;
        const double t = cross(qp, e) / den, lam = cross(qp, r) / den;
        // Closed tolerances: a line through a loop vertex meets one of its two edges at least
        // (the duplicates are merged below).
        const double eps = 1e-9;
        if (t >= -eps && t <= 1 + eps && lam >= -eps && lam <= 1 + eps)
          out.push_back({s0 + std::clamp(t, 0.0, 1.0) * seg, static_cast<int>(l),
                         static_cast<int>(i), std::clamp(lam, 0.0, 1.0)});
      }
    }
    s0 += seg;
  }
  std::sort(out.begin(), out.end(), [](const Crossing& a, const Crossing& b) { return a.s < b.s; });
  std::vector<Crossing> unique;
  for (const Crossing& c : out)
    if (unique.empty() || c.s - unique.back().s > 1e-9 * (1 + std::abs(c.s))) unique.push_back(c);
  return unique;
}

/// One inside interval of a cut line: [s0, s1] with the loop edge each end crosses (-1: the
/// end lies inside the domain, e.g. at the chart's centre pole).
struct Interval {
  double s0, s1;
  const Crossing* c0;
  const Crossing* c1;
};

/// The point at arc length s along a chart polyline (clamped to its ends). Not core's
/// point_at_length: this one measures s from the start of each segment (s − the length before
/// it) rather than subtracting segment by segment, and the cut lines' points (hence the kits)
/// depend on that rounding.
Vec2 point_on_cut(const std::vector<Vec2>& line, double s) {
  double walked = 0;  // the length up to line[j]
  for (std::size_t j = 0; j + 1 < line.size(); ++j) {
    const double seg = distance(line[j], line[j + 1]);
    if (walked + seg >= s || j + 2 == line.size()) {
      const double a = seg > 0 ? std::clamp((s - walked) / seg, 0.0, 1.0) : 0.0;
      return line[j] + a * (line[j + 1] - line[j]);
    }
    walked += seg;
  }
  return line.back();
}

std::vector<Interval> inside_intervals(const PlaneLoops& loops, const std::vector<Vec2>& line,
                                       const std::vector<Crossing>& xs) {
  std::vector<double> cuts{0.0};
  for (const Crossing& c : xs) cuts.push_back(c.s);
  cuts.push_back(polyline_length(line));
  std::vector<Interval> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] - cuts[i] <= 1e-12) continue;
    if (!inside(loops, point_on_cut(line, 0.5 * (cuts[i] + cuts[i + 1])))) continue;
    out.push_back(
        {cuts[i], cuts[i + 1], i > 0 ? &xs[i - 1] : nullptr, i < xs.size() ? &xs[i] : nullptr});
  }
  return out;
}

/// Surface length of the chart polyline between arc lengths s0 and s1.
double surface_length(const PlaneChart& chart, const std::vector<Vec2>& line, double s0, double s1,
                      int samples = 32) {
  double len = 0;
  Vec3 prev = chart.lift(point_on_cut(line, s0));
  for (int i = 1; i <= samples; ++i) {
    const Vec3 p = chart.lift(point_on_cut(line, s0 + (s1 - s0) * i / samples));
    len += distance(prev, p);
    prev = p;
  }
  return len;
}

/// The arc length along the chart polyline, between s0 and s1, at which `share` of the
/// surface length from s0 to s1 lies behind.
double at_surface_share(const PlaneChart& chart, const std::vector<Vec2>& line, double s0,
                        double s1, double share, int samples = 256) {
  std::vector<double> acc{0};
  Vec3 prev = chart.lift(point_on_cut(line, s0));
  for (int i = 1; i <= samples; ++i) {
    const Vec3 p = chart.lift(point_on_cut(line, s0 + (s1 - s0) * i / samples));
    acc.push_back(acc.back() + distance(prev, p));
    prev = p;
  }
  const double want = share * acc.back();
  for (int i = 1; i <= samples; ++i)
    if (acc[i] >= want) {
      const double t = acc[i] > acc[i - 1] ? (want - acc[i - 1]) / (acc[i] - acc[i - 1]) : 0;
      return s0 + (s1 - s0) * (i - 1 + t) / samples;
    }
  return s1;
}

/// The cut polylines of a region, in the plane, before clipping to the domain.
struct CutCandidate {
  std::string rule;
  double parameter;
  std::vector<Vec2> line;
  bool bridged;         // gore: leave `bridge` uncut at the end nearer the chart centre
  bool is_ray = false;  // a meridian: line = g (cos u, sin u), g = g0 + arc length
  double g0 = 0;
  /// The point at arc length s, computed from the formula for rays (so that points a ray
  /// shares with a level circle are bit-identical).
  Vec2 at(double s) const {
    if (!is_ray) return point_on_cut(line, s);
    const double g = g0 + s;
    return {g * std::cos(parameter), g * std::sin(parameter)};
  }
};

struct RegionCutter {
  const TriangleGrid& grid;
  const Mesh& mesh;
  const Segmentation& seg;
  const SeamNetwork& net;
  const CutOptions& opt;
  PieceSet out;  // the current attempt's pieces (cut ids local to it)

  void note(int r, const std::string& s) {
    out.notes.push_back("region " + std::to_string(r) + ": " + s);
  }

  std::vector<Loop> region_loops(int r) const { return seam_loops(net.graph, r); }

  /// Whether the pole point (0, v) of the surface lies within the region: the nearest mesh vertex
  /// belongs to it and is close.
  bool pole_in_region(int r, const CanonicalQuadric& q, double v,
                      const std::vector<std::vector<int>>& vertex_faces) const {
    const Vec3 p = from_uv(q, {0.0, v});
    double best = kInf;
    int bv = -1;
    for (std::size_t i = 0; i < mesh.V.size(); ++i) {
      const double d = distance(mesh.V[i], p);
      if (d < best) best = d, bv = static_cast<int>(i);
    }
    if (bv < 0 || best > std::max(0.02, 4 * seg.regions[r].max_face_error)) return false;
    int mine = 0;
    for (int f : vertex_faces[bv]) mine += seg.face_region[f] == r;
    return 2 * mine > static_cast<int>(vertex_faces[bv].size());
  }

  void cut_region(int r, const std::vector<std::vector<int>>& vertex_faces, bool projected);
  void mesh_region(int r);
  void open_closed_piece(Piece& p, int r);
};

/// The last resort for a region no chart fits (organic models whose fallback seams wander): the
/// region's own mesh faces as its piece, its boundary edges tagged by the seam chains they
/// follow, boundary loops joined by shortest interior paths so that the piece is a disk. Its
/// seam edges are the mesh's chain edges; their vertices sit at the seams' points once the seams
/// are on the chains (seams_along_mesh_chains), at the mesh vertices before.
void RegionCutter::mesh_region(int r) {
  const Region& region = seg.regions[r];
  const CanonicalQuadric& q = net.surfaces[r];
  Piece p;
  p.region = r;
  p.surface = q;
  // Seams put on the chains (seams_along_mesh_chains) hold one point per chain vertex: the
  // outline's vertices go there, so that the neighbours' pieces share them.
  std::map<int, Vec3> on_seam;
  for (const Seam& sm : net.graph.seams)
    if ((sm.regions[0] == r || sm.regions[1] == r) && sm.method == SeamMethod::chain &&
        sm.points.size() == sm.chain.size())
      for (std::size_t i = 0; i < sm.chain.size(); ++i) on_seam[sm.chain[i]] = sm.points[i];
  std::map<int, int> local;
  std::vector<int> orig;
  for (int f : region.faces) {
    Tri t;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F[f][k];
      auto it = local.find(v);
      if (it == local.end()) {
        it = local.emplace(v, static_cast<int>(p.mesh.V.size())).first;
        const auto seam_point = on_seam.find(v);
        const Vec3 x = seam_point == on_seam.end() ? mesh.V[v] : seam_point->second;
        p.mesh.V.push_back(x);
        p.uv.push_back(to_uv(q, project_to_quadric(q, x)));
        orig.push_back(v);
      }
      t[k] = it->second;
    }
    p.mesh.F.push_back(t);
  }
  std::map<std::pair<int, int>, EdgeLabel> chain_label;
  for (std::size_t si = 0; si < net.graph.seams.size(); ++si) {
    const Seam& sm = net.graph.seams[si];
    if (sm.regions[0] != r && sm.regions[1] != r) continue;
    EdgeLabel lab;
    lab.kind = sm.regions[1] < 0 ? EdgeKind::border : EdgeKind::seam;
    lab.id = static_cast<int>(si);
    lab.side = sm.regions[0] == r ? 0 : 1;
    const std::size_t n = sm.chain.size();
    for (std::size_t i = 0; i + 1 < n + (sm.closed ? 1 : 0); ++i) {
      const int a = sm.chain[i], b = sm.chain[(i + 1) % n];
      chain_label[edge_key(a, b)] = lab;
    }
  }
  p.boundary = labelled_boundary(p.mesh.F, [&](int a, int b) {
    PieceEdge e;
    auto it = chain_label.find(edge_key(orig[a], orig[b]));
    if (it != chain_label.end())
      e.kind = it->second.kind, e.id = it->second.id, e.side = it->second.side;
    else
      e.kind = EdgeKind::border;
    return e;
  });
  if (p.boundary.empty() && euler_characteristic(p) == 2) open_closed_piece(p, r);
  // Join the loops: shortest interior path from loop 0 to any other loop, cut open, repeat.
  for (int round = 0; p.boundary.size() > 1 && round < 64; ++round) {
    const int nv = static_cast<int>(p.mesh.V.size());
    std::vector<int> loop_of(nv, -1);
    for (std::size_t l = 0; l < p.boundary.size(); ++l)
      for (const PieceEdge& e : p.boundary[l]) loop_of[e.from] = static_cast<int>(l);
    std::set<std::pair<int, int>> bedges;
    for (const auto& l : p.boundary)
      for (const PieceEdge& e : l) bedges.insert(edge_key(e.from, e.to));
    std::vector<std::vector<int>> nb(nv);
    for (const Tri& t : p.mesh.F)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        if (a < b && !bedges.count({a, b})) nb[a].push_back(b), nb[b].push_back(a);
      }
    std::vector<double> dist(nv, kInf);
    std::vector<int> prev(nv, -1);
    std::vector<std::pair<double, int>> heap;
    auto cmp = [](const auto& x, const auto& y) {
      return x.first > y.first || (x.first == y.first && x.second > y.second);
    };
    for (int v = 0; v < nv; ++v)
      if (loop_of[v] == 0) dist[v] = 0, heap.push_back({0.0, v});
    std::make_heap(heap.begin(), heap.end(), cmp);
    int hit = -1;
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), cmp);
      const auto [d, a] = heap.back();
      heap.pop_back();
      if (d > dist[a]) continue;
      if (loop_of[a] > 0) {
        hit = a;
        break;
      }
      if (loop_of[a] == 0 && d > 0) continue;
      for (int b : nb[a]) {
        const double nd = d + distance(p.mesh.V[a], p.mesh.V[b]);
        if (nd < dist[b])
          dist[b] = nd, prev[b] = a, heap.push_back({nd, b}),
          std::push_heap(heap.begin(), heap.end(), cmp);
      }
    }
    if (hit < 0) break;
    std::vector<int> path;
    for (int v = hit; v >= 0; v = prev[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    CutLine cl;
    cl.region = r;
    cl.rule = "disk";
    cl.length = polyline_length(p.mesh.V, path);
    const int cid = static_cast<int>(out.cuts.size());
    out.cuts.push_back(cl);
    std::vector<Piece> parts = split_piece(p, path, cid);
    if (parts.size() != 1) break;
    p = std::move(parts[0]);
  }
  const long long chi = euler_characteristic(p);
  p.notes.clear();
  if (chi != 1 || p.boundary.size() != 1)
    p.notes.push_back("not a disk: Euler characteristic " + std::to_string(chi) + ", " +
                      std::to_string(p.boundary.size()) + " boundary loops");
  for (const auto& l : p.boundary)
    for (const PieceEdge& e : l)
      if (e.kind == EdgeKind::cut)
        out.cuts[e.id].pieces[e.side] = static_cast<int>(out.pieces.size());
  p.cuts = boundary_cuts(p);
  out.pieces.push_back(std::move(p));
}

/// A closed region (a whole closed component, no seam) cut open to a disk along a tree
/// through its corners (cone_cut_tree), recorded as one cut of rule "disk".
void RegionCutter::open_closed_piece(Piece& p, int r) {
  const std::vector<int> walk = cone_cut_tree(p.mesh);
  if (walk.size() < 3) return;
  CutLine cl;
  cl.region = r;
  cl.rule = "disk";
  for (std::size_t i = 0; i + 1 < walk.size(); ++i)
    cl.length += 0.5 * distance(p.mesh.V[walk[i]], p.mesh.V[walk[i + 1]]);
  const int cid = static_cast<int>(out.cuts.size());
  std::vector<Piece> parts = split_piece(p, walk, cid);
  if (parts.size() != 1) return;
  out.cuts.push_back(cl);
  p = std::move(parts[0]);
}

/// The surface a region is cut on: its own, or for an ellipsoid whose gores come from the
/// stretch budget, the same ellipsoid in the frame its gores strain least in (gore_frame).
CanonicalQuadric cutting_surface(const RegionCutter& rc, int r) {
  const CanonicalQuadric& q = rc.net.surfaces[r];
  if (q.type != QuadricType::ellipsoid || rc.opt.gore_angle > 0) return q;
  std::vector<Vec3> points;
  for (int f : rc.seg.regions[r].faces) {
    const Tri& t = rc.mesh.F[f];
    points.push_back(
        project_to_quadric(q, (1.0 / 3) * (rc.mesh.V[t[0]] + rc.mesh.V[t[1]] + rc.mesh.V[t[2]])));
  }
  std::vector<std::vector<Vec3>> loops;
  for (const Loop& L : rc.region_loops(r)) loops.push_back(L.points);
  return gore_frame(q, points, loops);
}

/// A cut line in the chart: domain points in the cut's direction, and the cut record of each of
/// its edges.
struct CutPath {
  std::vector<int> points;    // domain point indices, in the cut's direction
  std::vector<int> edge_cut;  // cut id of each edge points[i] → points[i + 1]
};

/// One attempt at cutting a region in a planar chart of its quadric (RegionCutter::cut_region),
/// its steps in order: the region's middle and its poles, the chart, the boundary loops in it,
/// the rule cuts and the cuts that make it a disk, the triangulation and its lift, the pieces.
struct ChartCut {
  RegionCutter& rc;
  const int r;
  const bool projected;  ///< the projection onto the region's best plane instead of its own chart
  const Mesh& mesh;
  const CutOptions& opt;
  PieceSet& out;
  /// The region's surface, for an ellipsoid cut by the stretch budget in the frame its gores
  /// strain least in (gore_frame).
  const CanonicalQuadric q;
  const Region& region;
  std::vector<Loop> loops;

  // The region on its surface.
  bool periodic = false;
  double mu = 0, mv = 0;         // its middle in (u, v)
  std::vector<double> region_v;  // v of its faces' centroids
  std::vector<Vec2> region_uv;   // (u, v) of its faces' centroids
  int winding_loops = 0;         // loops that wind about the axis
  double winding_mean_v = 0;
  std::vector<double> poles_inside;
  // The chart and the domain in it.
  PlaneChart chart;
  double v_lo = kInf, v_hi = -kInf;
  bool far_pole = false;
  static constexpr double rim_v = -kPi / 2;
  /// Where the far pole's rim sits: at the pole, or for the stereographic chart (where the pole
  /// is at infinity) a quarter edge length short of it on the surface.
  double far_rim_v() const {
    if (chart.kind != PlaneChart::stereographic) return rim_v;
    return rim_v + 0.25 * opt.edge_length / std::max(chart_speeds(q, {0.0, rim_v})[1], 1e-9);
  }
  cgal::Domain dom;
  std::vector<Vec3> exact;  // per domain point: 3D position if fixed (seam point), else NaN
  std::vector<char> is_rim;
  std::map<std::pair<int, int>, EdgeLabel> boundary_label;  // directed (i, j) domain points
  PlaneLoops plane;
  double gmin = kInf, gmax = 0;
  Vec2 lo{kInf, kInf}, hi{-kInf, -kInf};
  double step = 0, ray_g0 = 0;
  // The cuts.
  bool band = false;
  std::vector<double> levels;
  bool level_rings = false;
  double inner_ring_g = kInf;
  double band_u = kInf;
  std::vector<CutPath> paths;
  std::set<int> used_ends;
  std::map<std::pair<long long, long long>, int> point_at;  // shared points of crossing cuts
  // The triangulation, lifted.
  cgal::DomainTriangulation tri;
  std::vector<Vec3> X;
  std::vector<Vec2> UV;
  std::vector<char> rim_vertex;
  std::map<std::pair<int, int>, EdgeLabel> label;  // on triangulation vertices, directed
  std::map<std::pair<int, int>, std::pair<int, bool>> cut_edge;  // undirected → (cut, forward?)

  ChartCut(RegionCutter& cutter, int region_index, bool in_plane)
      : rc(cutter),
        r(region_index),
        projected(in_plane),
        mesh(cutter.mesh),
        opt(cutter.opt),
        out(cutter.out),
        q(cutting_surface(cutter, region_index)),
        region(cutter.seg.regions[region_index]),
        loops(cutter.region_loops(region_index)) {}

  void find_middle();
  bool find_poles(const std::vector<std::vector<int>>& vertex_faces);
  void make_chart();
  bool add_boundary();
  void measure_extent();
  std::vector<Vec2> ray(double u) const;
  std::vector<Vec2> level_circle(double v, double a0) const;
  std::vector<CutCandidate> rule_candidates();
  int add_point(const Vec2& p);
  void add_rule_cuts(const std::vector<CutCandidate>& cands);
  void join_loops_by_cuts();
  bool triangulate_and_lift();
  std::vector<Tri> oriented_triangles() const;
  void split_into_pieces(const std::vector<Tri>& T);
  void add_piece(const SplitMesh& split, const std::vector<std::vector<int>>& origins,
                 const std::vector<Tri>& F2, const std::vector<int>& comp, int c);
};

/// The region's middle in (u, v), and its faces' v.
void ChartCut::find_middle() {
  // The region's middle in (u, v): from its faces' centroids on the surface.
  periodic = !projected && chart_info(q).periodic_u;
  double su = 0, cu = 0;
  for (int f : region.faces) {
    const Tri& t = mesh.F[f];
    const Vec3 c = (1.0 / 3) * (mesh.V[t[0]] + mesh.V[t[1]] + mesh.V[t[2]]);
    const Vec2 uv = to_uv(q, project_to_quadric(q, c));
    su += std::sin(uv[0]), cu += std::cos(uv[0]), mu += uv[0], mv += uv[1];
    region_v.push_back(uv[1]);
    region_uv.push_back(uv);
  }
  const double nf = static_cast<double>(std::max<std::size_t>(region.faces.size(), 1));
  mv /= nf;
  mu = periodic ? std::atan2(su, cu) : mu / nf;
}

/// How the loops wind about the axis and which poles the region holds. False when one loop
/// winds about an axis with no pole inside: the surface does not close there, so the region is
/// no band or cap of it (it is cut in its best plane instead).
bool ChartCut::find_poles(const std::vector<std::vector<int>>& vertex_faces) {
  // Windings of the loops about the axis.
  std::vector<int> winding(loops.size(), 0);
  for (std::size_t l = 0; l < loops.size() && periodic; ++l) {
    double total = 0, vsum = 0;
    const auto& P = loops[l].points;
    std::vector<Vec2> uv;
    for (const Vec3& p : P) uv.push_back(to_uv(q, p));
    for (std::size_t i = 0; i < uv.size(); ++i) {
      total += wrap_angle(uv[(i + 1) % uv.size()][0] - uv[i][0]);
      vsum += uv[i][1];
    }
    winding[l] = static_cast<int>(std::lround(total / (2 * kPi)));
    if (winding[l] != 0) ++winding_loops, winding_mean_v = vsum / static_cast<double>(uv.size());
  }

  // Which poles the region contains.
  if (!periodic) return true;
  const std::vector<double> poles = poles_of(q.type);
  if (winding_loops == 1 && !poles.empty()) {
    if (poles.size() == 2)
      poles_inside.push_back(mv > winding_mean_v ? poles[0] : poles[1]);
    else
      poles_inside.push_back(poles[0]);
  } else if (winding_loops == 0) {
    for (double v : poles)
      if (loops.empty() || rc.pole_in_region(r, q, v, vertex_faces)) poles_inside.push_back(v);
    if (poles.size() == 2 && poles_inside.size() == 1)
      poles_inside.clear();  // not a consistent topology
  }
  if (winding_loops > 2)
    rc.note(r, "its boundary winds about the axis " + std::to_string(winding_loops) + " times");
  if (winding_loops == 1 && poles_inside.empty()) {
    // One loop about an axis with no pole inside: the surface does not close there, so the
    // region is not a band or a cap of it.
    return false;
  }
  return true;
}

/// The planar chart: the best plane's projection, the scaled (u, v) plane, or an angular chart
/// (polar around a pole inside, exponential for bands and patches).
void ChartCut::make_chart() {
  // The chart.
  chart.q = &q;
  const auto speed = chart_speeds(q, {mu, mv});
  for (const Loop& L : loops)
    for (const Vec3& p : L.points) {
      const double v = to_uv(q, p)[1];
      v_lo = std::min(v_lo, v), v_hi = std::max(v_hi, v);
    }
  for (double v : region_v) v_lo = std::min(v_lo, v), v_hi = std::max(v_hi, v);
  for (double v : poles_inside) v_lo = std::min(v_lo, v), v_hi = std::max(v_hi, v);
  if (projected) {
    Moments m;
    for (int f : region.faces) {
      const Tri& t = mesh.F[f];
      m.add(triangle_moments(mesh.V[t[0]], mesh.V[t[1]], mesh.V[t[2]]));
    }
    const PlaneFit pf = fit_plane(m);
    chart.kind = PlaneChart::projected;
    chart.o = pf.point, chart.e1 = pf.axis_u, chart.e2 = pf.axis_v;
  } else if (!periodic) {
    chart.kind = PlaneChart::plain;
    chart.su = std::max(speed[0], 1e-9);
    chart.sv = std::max(speed[1], 1e-9);
  } else if (!poles_inside.empty()) {
    // Both poles inside (a closed ellipsoid): conformal about the near pole, so that the far
    // pole's neighbourhood, squeezed round the rim, still meshes into well-shaped triangles.
    chart.kind = poles_inside.size() == 2 ? PlaneChart::stereographic : PlaneChart::polar;
    chart.vc = poles_inside.size() == 2 ? kPi / 2 : poles_inside[0];
    chart.dir = mv >= chart.vc ? 1.0 : -1.0;
    chart.L = std::max(speed[1], 1e-9);
  } else {
    chart.kind = PlaneChart::exponential;
    chart.vm = mv;
    chart.R = std::max(speed[0], 1e-9);
    chart.k = std::max(speed[1], 1e-9) / chart.R;
    // Keep the chart's radius ratio bounded over the region (long thin bands).
    const double span = std::max(v_hi - v_lo, 1e-12);
    if (chart.k * span > 8) chart.k = 8 / span;
  }
  far_pole = poles_inside.size() == 2;
}

/// The seam loops (and a far pole's rim) as the domain's boundary. False if there is none.
bool ChartCut::add_boundary() {
  // Domain points: loops first, then the rim, then cut points.
  for (const Loop& L : loops) {
    std::vector<Vec2> pts;
    std::vector<int> idx;
    for (const Vec3& p : L.points) {
      idx.push_back(static_cast<int>(dom.points.size()));
      const Vec2 st = chart.plane_of(p);
      dom.points.push_back(st);
      pts.push_back(st);
      exact.push_back(p);
      is_rim.push_back(0);
    }
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const int a = idx[i], b = idx[(i + 1) % idx.size()];
      dom.segments.push_back({a, b});
      dom.is_boundary.push_back(1);
      boundary_label[{a, b}] = L.labels[i];
    }
    plane.pts.push_back(pts);
    plane.index.push_back(idx);
  }
  if (far_pole) {
    const double g = chart.g(far_rim_v());
    const double around =
        2 * kPi * chart_speeds(q, {0.0, far_rim_v()})[0];  // the rim's length on the surface
    const int n = std::max(
        64,
        static_cast<int>(std::ceil(
            (chart.kind == PlaneChart::stereographic ? around : 2 * kPi * g) / opt.edge_length)));
    std::vector<Vec2> pts;
    std::vector<int> idx;
    const Vec3 pole = from_uv(q, {0.0, rim_v});
    for (int i = 0; i < n; ++i) {
      const double a = -kPi + 2 * kPi * (i + 0.5) / n;  // off the gore meridians
      idx.push_back(static_cast<int>(dom.points.size()));
      dom.points.push_back({g * std::cos(a), g * std::sin(a)});
      pts.push_back(dom.points.back());
      exact.push_back(pole);
      is_rim.push_back(1);
    }
    for (int i = 0; i < n; ++i) {
      const int a = idx[i], b = idx[(i + 1) % n];
      dom.segments.push_back({a, b});
      dom.is_boundary.push_back(1);
      EdgeLabel lab;
      lab.rim = true;
      boundary_label[{a, b}] = lab;
    }
    plane.pts.push_back(pts);
    plane.index.push_back(idx);
  }
  if (plane.pts.empty()) {
    rc.note(r, "no boundary and no chart that closes it; region skipped");
    return false;
  }
  return true;
}

/// The domain's extent in the plane, and the cut lines' sampling step.
void ChartCut::measure_extent() {
  // Extent of the domain in the plane.
  for (const auto& L : plane.pts)
    for (const Vec2& p : L) {
      const double g = std::hypot(p[0], p[1]);
      gmin = std::min(gmin, g), gmax = std::max(gmax, g);
      lo = {std::min(lo[0], p[0]), std::min(lo[1], p[1])};
      hi = {std::max(hi[0], p[0]), std::max(hi[1], p[1])};
    }
  step = 0.5 * opt.edge_length;
  ray_g0 = chart.centred() ? 0.0 : 0.9 * gmin;
}

/// A meridian u = const of the angular chart, as a ray from ray_g0 past the domain.
std::vector<Vec2> ChartCut::ray(double u) const {
  const double g0 = ray_g0;
  const double g1 = 1.05 * gmax + step;
  std::vector<Vec2> line;
  if (chart.kind == PlaneChart::stereographic) {
    // Evenly in v, about `step` apart on the surface: the chart's scale grows without bound
    // towards the far pole.
    const double v0 = chart.v_of(g0), v1 = chart.v_of(g1);
    const int n = std::max(8, static_cast<int>(std::ceil(std::abs(v1 - v0) * chart.L / step)));
    for (int i = 0; i <= n; ++i) {
      const double g = chart.g(v0 + (v1 - v0) * i / n);
      line.push_back({g * std::cos(u), g * std::sin(u)});
    }
    return line;
  }
  const int n = std::max(8, static_cast<int>(std::ceil((g1 - g0) / step)));
  for (int i = 0; i <= n; ++i) {
    const double g = g0 + (g1 - g0) * i / n;
    line.push_back({g * std::cos(u), g * std::sin(u)});
  }
  return line;
}

/// The level circle v = const in the chart, from the angle a0 round once (its last point is its
/// first).
std::vector<Vec2> ChartCut::level_circle(double v, double a0) const {
  std::vector<Vec2> line;
  const double g = chart.g(v);
  // About `step` apart on the surface (in the stereographic chart g grows faster than the circle).
  const double around = chart.kind == PlaneChart::stereographic ? chart_speeds(q, {0.0, v})[0] : g;
  const int n = std::max(64, static_cast<int>(std::ceil(2 * kPi * around / step)));
  for (int i = 0; i <= n; ++i)
    line.push_back({g * std::cos(a0 + 2 * kPi * i / n), g * std::sin(a0 + 2 * kPi * i / n)});
  line.back() = line.front();
  return line;
}

/// The cut lines the thesis's rules ask for, before they are clipped to the domain.
std::vector<CutCandidate> ChartCut::rule_candidates() {
  // Cut candidates by the rules.
  std::vector<CutCandidate> cands;
  band = periodic && winding_loops == 2;
  const bool ellipsoid = q.type == QuadricType::ellipsoid;
  // An ellipsoid whose gores would have to be narrower than max_gores allows (a flattened
  // ellipsoid's rim, a long one's waist) is cut in rings by level cuts instead.
  const double target = opt.budget_share * opt.max_strain;
  int gores = 0;
  bool ellipsoid_rings = false;
  if (ellipsoid && !projected) {
    // From the budget, never fewer than the thesis's 30° gores: the estimate is of the
    // quadric, and a region that follows its mesh may bend more.
    gores = opt.gore_angle > 0
                ? std::max(1, static_cast<int>(std::lround(360.0 / opt.gore_angle)))
                : std::max(kThesisGores, gores_for_strain(q, region_uv, target, opt.max_gores));
    ellipsoid_rings = opt.gore_angle <= 0 && gore_strain(q, region_uv, gores) > target;
    if (ellipsoid_rings) gores = 0;
  }
  if ((gets_level_cuts(q.type) || ellipsoid_rings) && !projected) {
    // H: the surface length of the v-line across the region's v range, at the middle u.
    double H = 0;
    Vec3 prev = from_uv(q, {mu, v_lo});
    for (int i = 1; i <= 64; ++i) {
      const Vec3 p = from_uv(q, {mu, v_lo + (v_hi - v_lo) * i / 64});
      H += distance(prev, p);
      prev = p;
    }
    // The thesis's rule: N_H evenly spaced cuts, the largest N_H with δ_vs N_H < H. From the
    // budget, its cuts unless the thesis's δ_vs = 0.4 makes more.
    const double spacing = opt.min_vspacing > 0 ? opt.min_vspacing : kThesisVSpacing;
    const int nh = std::max(0, static_cast<int>(std::ceil(H / spacing)) - 1);
    for (int j = 1; j <= nh; ++j) levels.push_back(v_lo + (v_hi - v_lo) * j / (nh + 1));
    if (opt.min_vspacing <= 0) {
      std::vector<double> budget =
          levels_for_strain(q, region_uv, v_lo, v_hi, poles_inside, target, opt.max_levels);
      if (budget.size() > levels.size()) levels = std::move(budget);
    }
  }
  // Level circles about the axis that meet no boundary are whole rings.
  if (periodic)
    for (double v : levels) {
      const std::vector<Vec2> c = level_circle(v, -kPi);
      if (crossings(plane, c).empty() && inside(plane, c.front()))
        level_rings = true, inner_ring_g = std::min(inner_ring_g, chart.g(v));
    }
  std::vector<double> gore_u;
  for (int k = 0; k < gores; ++k) gore_u.push_back(-kPi + 2 * kPi * k / gores);
  if (ellipsoid_rings)
    rc.note(r, std::to_string(levels.size()) + " level cuts: gores would be narrower than " +
                   std::to_string(360 / opt.max_gores) + "°");
  // A closed band, or rings made by level cuts around the axis, needs one opening cut along
  // the shortest ruling (for an ellipsoid, the shortest of its gore meridians).
  // A cone cap holds the apex, where all the curvature is: like a band it opens along its
  // shortest ruling, from the apex to the boundary.
  const bool apex = q.type == QuadricType::elliptic_cone && !poles_inside.empty();
  if (band || level_rings || apex) {
    std::vector<double> candidates = gore_u;
    if (candidates.empty())
      for (int k = 0; k < 72; ++k) candidates.push_back(-kPi + 2 * kPi * k / 72);
    double best = kInf;
    for (double u : candidates) {
      const std::vector<Vec2> line = ray(u);
      double len = 0;
      for (const Interval& iv : inside_intervals(plane, line, crossings(plane, line)))
        len += surface_length(chart, line, iv.s0, iv.s1, 8);
      if (len > 0 && len < best) best = len, band_u = u;
    }
  }
  for (double u : gore_u)
    if (u != band_u) cands.push_back({"gore", u, ray(u), true, true, ray_g0});
  if (std::isfinite(band_u)) cands.push_back({"band", band_u, ray(band_u), false, true, ray_g0});
  for (double v : levels) {
    std::vector<Vec2> line;
    if (periodic) {
      line = level_circle(v, std::isfinite(band_u) ? band_u : -kPi);
    } else {
      const double t = chart.sv * v, s0 = lo[0] - step, s1 = hi[0] + step;
      const int n = std::max(8, static_cast<int>(std::ceil((s1 - s0) / step)));
      for (int i = 0; i <= n; ++i) line.push_back({s0 + (s1 - s0) * i / n, t});
    }
    cands.push_back({"level", v, line, false});
  }
  return cands;
}

/// A domain point for a cut (its 3D point is the chart's lift); points crossing cuts share
/// (equal to 10⁻¹²) are made once.
int ChartCut::add_point(const Vec2& p) {
  const std::pair<long long, long long> key{std::llround(p[0] * 1e12), std::llround(p[1] * 1e12)};
  auto it = point_at.find(key);
  if (it != point_at.end()) return it->second;
  const int id = static_cast<int>(dom.points.size());
  dom.points.push_back(p);
  exact.push_back({std::nan(""), 0, 0});
  is_rim.push_back(0);
  point_at[key] = id;
  return id;
}

/// Clips the rule cuts to the domain and adds them as constraints (with their cut records).
void ChartCut::add_rule_cuts(const std::vector<CutCandidate>& cands) {
  // Clip the candidates to the domain and add them as constraints.
  auto snap = [&](const Crossing& c) {
    const auto& idx = plane.index[c.loop];
    return c.lambda < 0.5 ? idx[c.edge] : idx[(c.edge + 1) % idx.size()];
  };
  const double min_cut = opt.min_cut_edges * opt.edge_length;
  for (const CutCandidate& cand : cands) {
    const std::vector<Crossing> xs = crossings(plane, cand.line);
    const bool closed_line = cand.rule == "level" && periodic;
    std::vector<Interval> ivs = inside_intervals(plane, cand.line, xs);
    for (const Interval& iv0 : ivs) {
      Interval iv = iv0;
      if (cand.rule == "band" && level_rings && !band && iv.c0 == nullptr) {
        // Rings around a pole: the opening cut starts at the innermost level circle.
        iv.s0 = std::max(iv.s0, inner_ring_g - cand.g0);
      }
      double s0 = iv.s0, s1 = iv.s1;
      const Crossing* start = iv.c0;
      const Crossing* end = iv.c1;
      if (cand.bridged) {
        // Leave the bridge at the end nearer the chart's centre (the start of the ray): a share
        // of the segment's length in the chart, on the surface where the chart's scale varies.
        s0 = chart.kind == PlaneChart::stereographic
                 ? at_surface_share(chart, cand.line, s0, s1, opt.bridge)
                 : s0 + opt.bridge * (s1 - s0);
        start = nullptr;
      }
      if (closed_line && xs.empty()) {
        s0 = 0, s1 = polyline_length(cand.line);
      }
      const double len3d = surface_length(chart, cand.line, s0, s1);
      if (len3d < min_cut) {
        rc.note(r, cand.rule + " cut at " + std::to_string(cand.parameter) +
                       " dropped: " + std::to_string(len3d) + " long, it would leave a sliver");
        continue;
      }
      CutPath path;
      if (start) {
        const int e = snap(*start);
        if (used_ends.count(e)) {
          rc.note(r, cand.rule + " cut dropped: it would meet another cut on the boundary");
          continue;
        }
        path.points.push_back(e);
      }
      // Samples along the cut, plus (for a ray) the exact points where level circles cross it.
      std::vector<double> at_s;
      if (chart.kind == PlaneChart::stereographic && cand.is_ray) {
        // The ray's own samples, `step` apart on the surface (the chart's are not).
        if (!start) at_s.push_back(s0);
        double acc = 0;
        for (std::size_t j = 0; j + 1 < cand.line.size(); ++j) {
          acc += distance(cand.line[j], cand.line[j + 1]);
          if (acc > s0 && acc < s1) at_s.push_back(acc);
        }
        if (!end) at_s.push_back(s1);
      } else {
        const int n = std::max(2, static_cast<int>(std::ceil((s1 - s0) / step)));
        for (int i = start ? 1 : 0; i <= (end ? n - 1 : n); ++i)
          at_s.push_back(s0 + (s1 - s0) * i / n);
      }
      if (cand.is_ray && cand.rule == "band")
        for (double v : levels) {
          const double sl = chart.g(v) - cand.g0;
          if (sl > s0 && sl < s1) at_s.push_back(sl);
        }
      std::sort(at_s.begin(), at_s.end());
      std::vector<double> kept;
      for (double x : at_s) {
        bool level_point = false;
        for (double v : levels)
          level_point =
              level_point || (cand.is_ray && cand.rule == "band" && x == chart.g(v) - cand.g0);
        if (!kept.empty() && x - kept.back() < 0.25 * step && !level_point) continue;
        if (!kept.empty() && x - kept.back() < 0.25 * step && level_point)
          kept.back() = x;
        else
          kept.push_back(x);
      }
      std::set<int> level_points;  // where a band cut crosses level rings: its records split there
      for (double x : kept) {
        path.points.push_back(add_point(cand.at(x)));
        for (double v : levels)
          if (cand.is_ray && cand.rule == "band" && x == chart.g(v) - cand.g0)
            level_points.insert(path.points.back());
      }
      if (end) {
        const int e = snap(*end);
        if (used_ends.count(e) || (start && e == path.points.front())) {
          rc.note(r, cand.rule + " cut dropped: it would meet another cut on the boundary");
          continue;
        }
        path.points.push_back(e);
      }
      if (closed_line && xs.empty() && path.points.size() > 2 &&
          path.points.back() != path.points.front()) {
        path.points.back() = path.points.front();  // the ring closes on itself
      }
      if (start) used_ends.insert(path.points.front());
      if (end) used_ends.insert(path.points.back());
      CutLine cl;
      cl.region = r;
      cl.rule = cand.rule;
      cl.parameter = cand.parameter;
      int current = -1;
      for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
        if (current < 0 || level_points.count(path.points[i])) {
          current = static_cast<int>(out.cuts.size());
          out.cuts.push_back(cl);
        }
        path.edge_cut.push_back(current);
        out.cuts[current].length += distance(chart.lift(dom.points[path.points[i]]),
                                             chart.lift(dom.points[path.points[i + 1]]));
        if (path.points[i] == path.points[i + 1]) continue;
        dom.segments.push_back({path.points[i], path.points[i + 1]});
        dom.is_boundary.push_back(0);
      }
      paths.push_back(std::move(path));
    }
  }
}

/// Straight cuts joining the boundary loops the rule cuts leave apart, so the domain is a disk.
void ChartCut::join_loops_by_cuts() {
  // A domain with holes is not a disk: connect the boundary loops (the far pole's rim aside,
  // which collapses to a point) by straight cuts between their nearest points, as few as there
  // are loops left unconnected by the rule cuts.
  {
    const int nloops = static_cast<int>(loops.size());
    std::map<int, int> loop_of;
    for (int l = 0; l < nloops; ++l)
      for (int id : plane.index[l]) loop_of[id] = l;
    std::vector<int> comp(nloops);
    for (int l = 0; l < nloops; ++l) comp[l] = l;
    std::function<int(int)> find = [&](int x) {
      return comp[x] == x ? x : comp[x] = find(comp[x]);
    };
    for (const CutPath& p : paths) {
      auto a = loop_of.find(p.points.front()), b = loop_of.find(p.points.back());
      if (a != loop_of.end() && b != loop_of.end()) comp[find(a->second)] = find(b->second);
    }
    auto crosses_boundary = [&](const Vec2& a, const Vec2& b, int ia, int ib) {
      for (std::size_t l = 0; l < plane.pts.size(); ++l) {
        const auto& L = plane.pts[l];
        const auto& I = plane.index[l];
        for (std::size_t i = 0, n = L.size(); i < n; ++i) {
          const int j0 = I[i], j1 = I[(i + 1) % n];
          if (j0 == ia || j1 == ia || j0 == ib || j1 == ib) continue;
          const Vec2 dir = b - a, e = L[(i + 1) % n] - L[i], qp = L[i] - a;
          const double den = cross(dir, e);
          if (std::abs(den) < 1e-300) continue;
          const double t = cross(qp, e) / den, lam = cross(qp, dir) / den;
          if (t >= 0 && t <= 1 && lam >= 0 && lam <= 1) return true;
        }
      }
      return !inside(plane, {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])});
    };
    for (int round = 0; round < nloops; ++round) {
      std::set<int> roots;
      for (int l = 0; l < nloops; ++l) roots.insert(find(l));
      if (roots.size() <= 1) break;
      // The nearest pair of free boundary points on loops of different components.
      struct Pair {
        double d;
        int a, b;
      };
      std::vector<Pair> pairs;
      for (int la = 0; la < nloops; ++la)
        for (int ia : plane.index[la]) {
          if (used_ends.count(ia)) continue;
          Pair best{kInf, -1, -1};
          for (int lb = 0; lb < nloops; ++lb) {
            if (find(lb) == find(la)) continue;
            for (int ib : plane.index[lb]) {
              if (used_ends.count(ib)) continue;
              const double d = distance(dom.points[ia], dom.points[ib]);
              if (d < best.d) best = {d, ia, ib};
            }
          }
          if (best.a >= 0) pairs.push_back(best);
        }
      std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
        return x.d < y.d || (x.d == y.d && x.a < y.a);
      });
      bool joined = false;
      for (const Pair& pr : pairs) {
        const Vec2 a = dom.points[pr.a], b = dom.points[pr.b];
        if (crosses_boundary(a, b, pr.a, pr.b)) continue;
        CutPath path;
        path.points.push_back(pr.a);
        const int n = std::max(1, static_cast<int>(std::ceil(pr.d / step)));
        for (int i = 1; i < n; ++i)
          path.points.push_back(
              add_point({a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n}));
        path.points.push_back(pr.b);
        used_ends.insert(pr.a), used_ends.insert(pr.b);
        CutLine cl;
        cl.region = r;
        cl.rule = "disk";
        std::vector<Vec2> seg{a, b};
        cl.length = surface_length(chart, seg, 0, pr.d);
        path.edge_cut.assign(path.points.size() - 1, static_cast<int>(out.cuts.size()));
        out.cuts.push_back(cl);
        for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
          dom.segments.push_back({path.points[i], path.points[i + 1]});
          dom.is_boundary.push_back(0);
        }
        comp[find(loop_of[pr.a])] = find(loop_of[pr.b]);
        paths.push_back(std::move(path));
        rc.note(r, "a cut joins two of its boundary loops so that the piece is a disk");
        joined = true;
        break;
      }
      if (!joined) {
        rc.note(r, "its boundary loops could not be joined by a straight cut");
        break;
      }
    }
  }
}

/// Mesh_2 on the domain, lifted by the inverse chart (seam points keep their own points).
/// False (with a note) when the domain has no area.
bool ChartCut::triangulate_and_lift() {
  // Triangulate and lift.
  const std::function<Vec3(const Vec2&)> lift = [&](const Vec2& st) { return chart.lift(st); };
  cgal::RefineCriteria crit;
  crit.max_edge = opt.edge_length;
  crit.shape_bound = opt.shape_bound;
  // A domain that maps to far more surface than the region has is a broken chart: stop early.
  crit.max_points =
      static_cast<std::size_t>(20 * region.area / (0.433 * opt.edge_length * opt.edge_length)) +
      20000 + dom.points.size();
  // Which components of the domain are the region: where the lifted surface lies over the
  // region's own faces (robust to boundary loops that cross themselves in the chart, as
  // fallback seams on organic models can).
  const double near = std::max({0.03, 4 * region.max_face_error, 3 * opt.edge_length});
  // A sample counts as the region's only where the chart is one-to-one: a plane point whose
  // lift maps back to another plane point lies beyond the chart's range (an ellipsoid chart
  // past its pole folds back onto the far side, which may be the region again).
  const double round_trip_tol = 1e-6 * std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-9});
  // Filling what the nesting calls a hole takes samples on the region's faces, within the
  // surface tolerance (or the fit's own error): a hole's inside lies within `near` of the
  // faces around it too (a hole of a plate, 3 % of the diagonal wide, is all within it).
  const double on_region = std::max(2 * opt.surface_tolerance, 4 * region.max_face_error);
  const cgal::ComponentFilter filter = [&](const std::vector<Vec2>& samples, bool nesting) {
    int mine = 0, other = 0;
    const double reach = nesting ? near : std::min(near, on_region);
    for (const Vec2& p : samples) {
      double d = 0;
      const Vec3 x = chart.lift(p);
      const bool one_to_one =
          chart.kind == PlaneChart::projected || distance(chart.plane_of(x), p) <= round_trip_tol;
      const int f = one_to_one ? rc.grid.nearest(x, near, d) : -1;
      (f >= 0 && d <= reach && rc.seg.face_region[f] == r ? mine : other) += 1;
    }
    // The nesting is right unless the loops cross themselves: overrule it only clearly.
    return nesting ? 2 * mine >= other : mine > 2 * other;
  };
  tri = cgal::triangulate_domain(dom, lift, crit, filter);
  if (tri.triangles.empty()) {
    rc.note(r, "its domain has no area in the chart; region skipped");
    return false;
  }
  const int nv = static_cast<int>(tri.points.size());
  auto vid = [&](int input) { return tri.input_vertex[input]; };
  X.assign(nv, Vec3{0, 0, 0});
  UV.assign(nv, Vec2{0, 0});
  rim_vertex.assign(nv, 0);
  for (int i = 0; i < nv; ++i) {
    UV[i] = chart.to_param(tri.points[i]);
    X[i] = from_uv(q, UV[i]);
  }
  for (std::size_t i = 0; i < dom.points.size(); ++i) {
    const int v = vid(static_cast<int>(i));
    if (!std::isnan(exact[i][0])) {
      X[v] = exact[i];
      if (!is_rim[i]) UV[v] = to_uv(q, exact[i]);
    }
    if (is_rim[i]) rim_vertex[v] = 1;
  }
  for (const auto& [e, lab] : boundary_label) label[{vid(e.first), vid(e.second)}] = lab;
  for (const CutPath& p : paths)
    for (std::size_t i = 0; i + 1 < p.points.size(); ++i) {
      const int a = vid(p.points[i]), b = vid(p.points[i + 1]);
      if (a == b) continue;
      cut_edge[edge_key(a, b)] = {p.edge_cut[i], a < b};
    }
  return true;
}

/// The triangles, turned if need be so that the lifted ones face like the region's mesh faces.
std::vector<Tri> ChartCut::oriented_triangles() const {
  std::vector<Tri> T = tri.triangles;
  const Quadric f = q.to_quadric();
  double region_sign = 0, chart_sign = 0;
  for (int face : region.faces) {
    const Tri& t = mesh.F[face];
    const Vec3 c = (1.0 / 3) * (mesh.V[t[0]] + mesh.V[t[1]] + mesh.V[t[2]]);
    region_sign +=
        dot(cross(mesh.V[t[1]] - mesh.V[t[0]], mesh.V[t[2]] - mesh.V[t[0]]), f.gradient(c));
  }
  for (const Tri& t : T) {
    const Vec3 c = (1.0 / 3) * (X[t[0]] + X[t[1]] + X[t[2]]);
    chart_sign += dot(cross(X[t[1]] - X[t[0]], X[t[2]] - X[t[0]]), f.gradient(c));
  }
  if ((region_sign < 0) != (chart_sign < 0))
    for (Tri& t : T) std::swap(t[1], t[2]);
  return T;
}

/// Splits along the cuts, collapses the far pole's rim, and makes each component a piece.
void ChartCut::split_into_pieces(const std::vector<Tri>& T) {
  const SplitMesh split =
      split_along_edges(T, [&](int a, int b) { return cut_edge.count(edge_key(a, b)) > 0; });
  std::vector<int> merged(split.origin.size());
  for (std::size_t i = 0; i < merged.size(); ++i) merged[i] = static_cast<int>(i);
  if (far_pole) {
    std::function<int(int)> find = [&](int x) {
      return merged[x] == x ? x : merged[x] = find(merged[x]);
    };
    for (const Tri& t : split.F)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        const int oa = split.origin[a], ob = split.origin[b];
        if (!rim_vertex[oa] || !rim_vertex[ob]) continue;
        auto it = label.find({oa, ob});
        if (it == label.end()) it = label.find({ob, oa});
        if (it != label.end() && it->second.rim) {
          const int ra = find(a), rb = find(b);
          if (ra != rb) merged[std::max(ra, rb)] = std::min(ra, rb);
        }
      }
    for (std::size_t i = 0; i < merged.size(); ++i) merged[i] = find(static_cast<int>(i));
  }
  std::vector<Tri> F2;
  for (const Tri& t : split.F) {
    const Tri m{merged[t[0]], merged[t[1]], merged[t[2]]};
    if (m[0] == m[1] || m[1] == m[2] || m[2] == m[0]) continue;
    F2.push_back(m);
  }
  // Per split vertex, the triangulation vertices it stands for (more than one where the rim
  // collapsed to the far pole).
  std::vector<std::vector<int>> origins(merged.size());
  for (std::size_t i = 0; i < merged.size(); ++i) origins[merged[i]].push_back(split.origin[i]);
  int ncomp = 0;
  const std::vector<int> comp = triangle_components(F2, ncomp);
  for (int c = 0; c < ncomp; ++c) add_piece(split, origins, F2, comp, c);
}

/// Component c of the split triangles as a piece, its boundary tagged.
void ChartCut::add_piece(const SplitMesh& split, const std::vector<std::vector<int>>& origins,
                         const std::vector<Tri>& F2, const std::vector<int>& comp, int c) {
  Piece piece;
  piece.region = r;
  piece.surface = q;
  std::map<int, int> local;
  for (std::size_t f = 0; f < F2.size(); ++f) {
    if (comp[f] != c) continue;
    Tri t;
    for (int k = 0; k < 3; ++k) {
      auto it = local.find(F2[f][k]);
      if (it == local.end()) {
        it = local.emplace(F2[f][k], static_cast<int>(piece.mesh.V.size())).first;
        const int orig = split.origin[F2[f][k]];
        piece.mesh.V.push_back(X[orig]);
        piece.uv.push_back(UV[orig]);
      }
      t[k] = it->second;
    }
    piece.mesh.F.push_back(t);
  }
  std::vector<int> orig_of(piece.mesh.V.size());
  std::vector<const std::vector<int>*> all_of(piece.mesh.V.size());
  for (const auto& [g, l] : local) orig_of[l] = split.origin[g], all_of[l] = &origins[g];
  // The cut an edge runs along: where the rim collapsed, a cut's last edge ends at one of the
  // rim vertices the pole stands for.
  auto find_cut = [&](int a, int b, int& oa, int& ob) {
    for (int x : *all_of[a])
      for (int y : *all_of[b]) {
        auto ce = cut_edge.find(edge_key(x, y));
        if (ce != cut_edge.end()) {
          oa = x, ob = y;
          return ce;
        }
      }
    return cut_edge.end();
  };
  // Boundary: directed edges without their reverse, chained into loops, tagged.
  piece.boundary = labelled_boundary(piece.mesh.F, [&](int a, int b) {
    PieceEdge e;
    int oa = orig_of[a], ob = orig_of[b];
    auto ce = find_cut(a, b, oa, ob);
    if (ce != cut_edge.end()) {
      e.kind = EdgeKind::cut;
      e.id = ce->second.first;
      e.side = ((oa < ob) == ce->second.second) ? 0 : 1;
    } else {
      auto it = label.find({oa, ob});
      if (it == label.end()) it = label.find({ob, oa});
      if (it != label.end()) {
        e.kind = it->second.kind, e.id = it->second.id, e.side = it->second.side;
      } else {
        e.kind = EdgeKind::border, e.id = -1;  // an edge made where boundary segments crossed
      }
    }
    return e;
  });
  if (periodic) unwrap_periodic_u(piece);
  const long long chi = euler_characteristic(piece);
  if (chi != 1 || piece.boundary.size() != 1)
    piece.notes.push_back("not a disk: Euler characteristic " + std::to_string(chi) + ", " +
                          std::to_string(piece.boundary.size()) + " boundary loops");
  piece.cuts = boundary_cuts(piece);
  const int pid = static_cast<int>(out.pieces.size());
  for (const auto& l : piece.boundary)
    for (const PieceEdge& e : l)
      if (e.kind == EdgeKind::cut) out.cuts[e.id].pieces[e.side] = pid;
  out.pieces.push_back(std::move(piece));
}

void RegionCutter::cut_region(int r, const std::vector<std::vector<int>>& vertex_faces,
                              bool projected) {
  const CanonicalQuadric& q = net.surfaces[r];
  if (!has_chart(q.type)) {
    note(r, std::string("no chart for a ") + to_string(q.type) + "; region skipped");
    return;
  }
  ChartCut c(*this, r, projected);
  c.find_middle();
  if (!c.find_poles(vertex_faces)) {
    cut_region(r, vertex_faces, true);
    note(r,
         "one boundary loop winds about the axis of a surface with no pole there: cut in its best "
         "plane");
    return;
  }
  c.make_chart();
  if (!c.add_boundary()) return;
  c.measure_extent();
  c.add_rule_cuts(c.rule_candidates());
  c.join_loops_by_cuts();
  if (!c.triangulate_and_lift()) return;
  c.split_into_pieces(c.oriented_triangles());
}

}  // namespace

Mesh merged_pieces(const std::vector<Piece>& pieces) {
  Mesh all;
  for (const Piece& p : pieces) {
    const int base = static_cast<int>(all.V.size());
    all.V.insert(all.V.end(), p.mesh.V.begin(), p.mesh.V.end());
    for (const Tri& t : p.mesh.F) all.F.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return all;
}

double estimated_piece_triangles(const Mesh& mesh, double edge_length) {
  return 10 * surface_area(mesh) / (edge_length * edge_length);
}

void check_triangle_budget(const Mesh& mesh, const CutOptions& options) {
  const double n = estimated_piece_triangles(mesh, options.edge_length);
  if (!(n <= options.max_triangles)) {
    const double least = options.edge_length * std::sqrt(n / options.max_triangles);
    char buf[320];
    std::snprintf(
        buf, sizeof buf,
        "--edge-length %g: the pieces would have about %.2g triangles, more than the %.2g one run "
        "may make; the least edge length for this mesh is %.2g",
        options.edge_length, n, options.max_triangles, std::ceil(least * 1e4) / 1e4);
    throw UsageError(buf);
  }
}

namespace {

/// Area of a piece's triangles (NaN if any is not finite).
double piece_area(const Piece& p) { return surface_area(p.mesh); }

/// Slivers made where boundary loops cross themselves in the chart are dropped (the check that
/// every seam edge is still there then sends the region to the next chart).
void drop_slivers(PieceSet& ps, const Region& region, int r) {
  std::vector<Piece> kept;
  for (Piece& p : ps.pieces) {
    if (piece_area(p) < 0.005 * region.area && p.mesh.F.size() < 50) continue;
    kept.push_back(std::move(p));
  }
  if (kept.size() < ps.pieces.size()) {
    ps.notes.push_back("region " + std::to_string(r) + ": " +
                       std::to_string(ps.pieces.size() - kept.size()) +
                       " sliver pieces dropped (its boundary crosses itself in the chart)");
    // Piece ids in the cut records refer to the old list: rebuild them.
    for (CutLine& c : ps.cuts) c.pieces = {-1, -1};
    for (std::size_t i = 0; i < kept.size(); ++i)
      for (const auto& loop : kept[i].boundary)
        for (const PieceEdge& e : loop)
          if (e.kind == EdgeKind::cut) ps.cuts[e.id].pieces[e.side] = static_cast<int>(i);
  }
  ps.pieces = std::move(kept);
}

/// How near a region's faces lie to its pieces: the share of them (every one, or an even sample
/// of 4000 on big regions) with a piece triangle within the component filter's distance of the
/// face's centre, and within twice the surface tolerance (1 % of the diagonal). One pass serves
/// both tests.
struct Nearness {
  double within_filter = 0;
  double within_tolerance = 0;
  /// The pieces cover the region: at least 90 % within the filter's distance. A chart can keep
  /// the area and still miss part of the region, laying chords across it instead.
  bool covers() const { return within_filter >= 0.9; }
  /// The pieces follow the region's faces: at least 99 % within the tolerance. A quadric chart
  /// lifts everything onto the quadric; where the quadric leaves the mesh (a region that took in
  /// a small neighbour, a fit that bends away at the region's edge) the discrete chart, which
  /// stays on the mesh there, is the better piece.
  bool follows() const { return within_tolerance >= 0.99 && stray <= stray_limit; }
  /// The farthest sampled piece vertex from the mesh (capped at the search radius), and how far
  /// one may be: the surface tolerance's band, 2 × surface_tolerance. A quadric that bulges
  /// away from the mesh between the region's faces keeps them all near and still strays.
  double stray = 0, stray_limit = 0;
};

Nearness nearness_to_pieces(const Mesh& mesh, const TriangleGrid& mesh_grid, const PieceSet& ps,
                            const Region& reg, const CutOptions& options) {
  Nearness n;
  const Mesh all = merged_pieces(ps.pieces);
  if (all.F.empty() || reg.faces.empty()) return n;
  const TriangleGrid pieces_grid(all, std::max(2 * options.edge_length, 1e-6));
  const double near = std::max({0.03, 4 * reg.max_face_error, 3 * options.edge_length});
  const double tolerance = 2 * options.surface_tolerance;
  const std::size_t stride = std::max<std::size_t>(1, reg.faces.size() / 4000);
  int filter = 0, close = 0, samples = 0;
  for (std::size_t i = 0; i < reg.faces.size(); i += stride) {
    const Tri& t = mesh.F[reg.faces[i]];
    double d = 0;
    const bool found = pieces_grid.nearest((1.0 / 3) * (mesh.V[t[0]] + mesh.V[t[1]] + mesh.V[t[2]]),
                                           std::max(near, tolerance), d) >= 0;
    filter += found && d <= near;
    close += found && d <= tolerance;
    ++samples;
  }
  n.within_filter = static_cast<double>(filter) / samples;
  n.within_tolerance = static_cast<double>(close) / samples;
  n.stray_limit = tolerance;
  const std::size_t vertex_stride = std::max<std::size_t>(1, all.V.size() / 4000);
  for (std::size_t v = 0; v < all.V.size(); v += vertex_stride) {
    double d = 0;
    if (mesh_grid.nearest(all.V[v], 2 * tolerance, d) < 0) d = 2 * tolerance;
    n.stray = std::max(n.stray, d);
  }
  return n;
}

/// Folded: lifted triangles facing against the rest (a chart that maps onto the surface twice).
bool folded(const Piece& p) {
  const Quadric f = p.surface.to_quadric();
  int with = 0, against = 0;
  for (const Tri& t : p.mesh.F) {
    const Vec3 c = (1.0 / 3) * (p.mesh.V[t[0]] + p.mesh.V[t[1]] + p.mesh.V[t[2]]);
    const double d =
        dot(cross(p.mesh.V[t[1]] - p.mesh.V[t[0]], p.mesh.V[t[2]] - p.mesh.V[t[0]]), f.gradient(c));
    (d >= 0 ? with : against) += 1;
  }
  return std::min(with, against) > 0.005 * static_cast<double>(p.mesh.F.size());
}

using PointKey = std::array<double, 6>;
PointKey edge_key(const Vec3& a, const Vec3& b) { return {a[0], a[1], a[2], b[0], b[1], b[2]}; }

}  // namespace

bool glues_exactly(const PieceSet& ps, const SeamGraph& graph, int r) {
  // The region's seam edges: consecutive seam points of its loops, in its direction.
  std::map<PointKey, int> expected;
  for (const Loop& loop : seam_loops(graph, r))
    for (std::size_t i = 0, n = loop.points.size(); i < n; ++i)
      expected[edge_key(loop.points[i], loop.points[(i + 1) % n])] = 0;
  std::map<int, std::array<double, 2>> cut_sides;  // length of each side
  for (const Piece& p : ps.pieces)
    for (const auto& loop : p.boundary)
      for (const PieceEdge& e : loop) {
        if (e.kind == EdgeKind::cut) {
          if (e.id < 0 || e.side < 0 || e.side > 1) {
            return false;
          }
          cut_sides[e.id][e.side] += distance(p.mesh.V[e.from], p.mesh.V[e.to]);
          continue;
        }
        auto it = expected.find(edge_key(p.mesh.V[e.from], p.mesh.V[e.to]));
        if (e.id < 0 || it == expected.end()) return false;
        ++it->second;
      }
  for (const auto& [key, count] : expected)
    if (count != 1) return false;
  for (const auto& [id, sides] : cut_sides)
    if (!(sides[0] > 0 && sides[1] > 0)) return false;
  return true;
}

namespace {

/// Pieces from one chart that are disks whose boundary is exactly the region's seam edges and
/// cuts, carry no notes, are not folded (when `check_folds`), are no more than the level cuts
/// and the cuts that divide a discrete chart (rule "chart") make, and whose area is within [lo, hi]
/// times the region's.
bool glue_as_disks(const PieceSet& ps, const SeamGraph& graph, int r, const Region& region,
                   double lo, double hi, bool check_folds) {
  if (ps.pieces.empty()) return false;
  double area = 0;
  int levels = 0;
  for (const CutLine& c : ps.cuts) levels += c.rule == "level" || c.rule == "chart";
  for (const Piece& p : ps.pieces) {
    if (!p.notes.empty() || (check_folds && folded(p))) return false;
    const double a = piece_area(p);
    if (!std::isfinite(a)) return false;
    area += a;
  }
  return area >= lo * region.area && area <= hi * region.area &&
         static_cast<int>(ps.pieces.size()) <= 1 + levels && glues_exactly(ps, graph, r);
}

/// A region's pieces from one chart are accepted when they glue as disks (glue_as_disks) with
/// about the region's area (half to twice it) and cover the region itself.
/// `nearness`, when given, gets the pieces' nearness to the region (if the test got that far).
bool acceptable(const Mesh& mesh, const TriangleGrid& mesh_grid, const PieceSet& ps,
                const SeamGraph& graph, int r, const Region& region, const CutOptions& options,
                bool check_folds, Nearness* nearness = nullptr) {
  if (!glue_as_disks(ps, graph, r, region, 0.5, 2.0, check_folds)) return false;
  const Nearness n = nearness_to_pieces(mesh, mesh_grid, ps, region, options);
  if (nearness) *nearness = n;
  return n.covers();
}

/// The last chart before a region's own faces: pieces that glue as disks (unfolded) with an
/// area within a factor of ten of the region's and lie on the mesh (no sampled vertex farther
/// from it than the surface tolerance's band), however little of the region they cover. Such
/// seams run across the region's faces (a neighbour's fit that took in part of them): the
/// neighbours' pieces, cut along the same seams, cover what this one leaves, and every edge
/// still glues, where the region's own faces would end at the mesh chains that no neighbour
/// follows.
bool glues_anyway(const Mesh& mesh, const TriangleGrid& mesh_grid, const PieceSet& ps,
                  const SeamGraph& graph, int r, const Region& region, const CutOptions& options) {
  if (!glue_as_disks(ps, graph, r, region, 0.1, 10.0, true)) return false;
  const Nearness n = nearness_to_pieces(mesh, mesh_grid, ps, region, options);
  return n.stray <= n.stray_limit;
}

/// Appends one region's pieces and cuts (ids local to them) to `out`, offsetting the ids.
void append_region(PieceSet& out, PieceSet&& part) {
  const int cut_base = static_cast<int>(out.cuts.size()),
            piece_base = static_cast<int>(out.pieces.size());
  for (Piece& p : part.pieces) {
    for (auto& loop : p.boundary)
      for (PieceEdge& e : loop)
        if (e.kind == EdgeKind::cut) e.id += cut_base;
    for (int& c : p.cuts) c += cut_base;
    out.pieces.push_back(std::move(p));
  }
  for (CutLine& c : part.cuts) {
    for (int& p : c.pieces)
      if (p >= 0) p += piece_base;
    out.cuts.push_back(c);
  }
  for (std::string& n : part.notes) out.notes.push_back(std::move(n));
}

/// Folds out of every piece of a region lifted from a chart (remove_folds). A region printed on
/// its own mesh faces keeps them as they are: its creases are the mesh's. (What folds remain
/// are mostly such creases inside a region, which a flattening opens along with the piece.)
void remove_all_folds(PieceSet& set) {
  tbb::parallel_for(std::size_t(0), set.pieces.size(),
                    [&](std::size_t i) { remove_folds(set.pieces[i]); });
}

/// A region's own mesh faces as its piece (RegionCutter::mesh_region), with `notes`.
PieceSet own_faces_pieces(const Mesh& mesh, const TriangleGrid& grid,
                          const Segmentation& segmentation, const SeamNetwork& network,
                          const CutOptions& options, int r, std::vector<std::string> notes) {
  RegionCutter cutter{grid, mesh, segmentation, network, options, {}};
  cutter.mesh_region(r);
  cutter.out.notes = std::move(notes);
  return std::move(cutter.out);
}

/// One region's pieces, and whether they are its own mesh faces (mesh_region).
struct RegionPieces {
  PieceSet set;
  bool own_faces = false;
};

/// One region's pieces: the quadric's own chart, then a discrete chart of the region's faces,
/// then the projection onto the region's best plane; then the own chart or the projection
/// that glues to the seams though it covers too little or too much of the region
/// (glues_anyway); the region's own faces only if none of them glues. Reads only what it is given,
/// so regions can be cut at the same time.
RegionPieces cut_one_region(const Mesh& mesh, const TriangleGrid& grid,
                            const Segmentation& segmentation, const SeamNetwork& network,
                            const CutOptions& options,
                            const std::vector<std::vector<int>>& vertex_faces, int r) {
  const Region& region = segmentation.regions[r];
  const SeamGraph& graph = network.graph;
  RegionCutter cutter{grid, mesh, segmentation, network, options, {}};
  cutter.cut_region(r, vertex_faces, false);
  drop_slivers(cutter.out, region, r);
  Nearness nearness;
  const bool own_chart =
      acceptable(mesh, grid, cutter.out, graph, r, region, options, true, &nearness);
  if (own_chart && nearness.follows()) {
    remove_all_folds(cutter.out);
    return {std::move(cutter.out)};
  }
  PieceSet own;
  if (own_chart) own = cutter.out;
  std::vector<std::string> tried = std::move(cutter.out.notes);
  PieceSet first = std::move(cutter.out);  // its own chart, for the last chance below
  PieceSet discrete = discrete_chart_pieces(mesh, segmentation, network, r, options);
  if (acceptable(mesh, grid, discrete, graph, r, region, options, false)) {
    remove_all_folds(discrete);
    return {std::move(discrete)};
  }
  if (own_chart) {
    // Its own chart glues but strays from the mesh; the discrete chart did not work: keep it.
    remove_all_folds(own);
    return {std::move(own)};
  }
  if (!discrete.pieces.empty())
    tried.push_back("region " + std::to_string(r) +
                    ": its discrete chart's piece is off its area, off the region "
                    "or does not glue to its seams");
  else
    for (std::string& n : discrete.notes) tried.push_back(std::move(n));
  cutter.out = {};
  cutter.cut_region(r, vertex_faces, true);
  drop_slivers(cutter.out, region, r);
  if (acceptable(mesh, grid, cutter.out, graph, r, region, options, true)) {
    cutter.note(r,
                "cut in the projection onto its best plane, without the type's rule cuts "
                "(neither its own chart nor a discrete chart glued to its seams)");
    remove_all_folds(cutter.out);
    return {std::move(cutter.out)};
  }
  for (PieceSet* chart : {&first, &cutter.out}) {
    if (!glues_anyway(mesh, grid, *chart, graph, r, region, options)) continue;
    for (std::string& n : tried) chart->notes.push_back(std::move(n));
    chart->notes.push_back(
        "region " + std::to_string(r) + ": " +
        (chart == &first ? "its own chart" : "the projection onto its best plane") +
        " glues to its seams but covers too little or too much of its faces "
        "(a neighbour's fit runs across them): kept, so that every edge glues");
    remove_all_folds(*chart);
    return {std::move(*chart)};
  }
  tried.push_back("region " + std::to_string(r) +
                  ": no chart fits it (pieces off its area, folded, not disks or not glued to "
                  "its seams): its own mesh faces are its piece, flat-faceted, its seams along "
                  "the mesh chains");
  return {own_faces_pieces(mesh, grid, segmentation, network, options, r, std::move(tried)), true};
}

}  // namespace

PieceSet cut_pieces(const Mesh& mesh, const Segmentation& segmentation, SeamNetwork& network,
                    const CutOptions& options) {
  QC_CHECK(network.surfaces.size() == segmentation.regions.size(), "one surface per region");
  if (!(options.edge_length > 0 && options.gore_angle >= 0 && options.min_vspacing >= 0 &&
        options.max_strain > 0 && options.budget_share > 0 && options.max_gores >= 1 &&
        options.max_levels >= 0) ||
      !std::isfinite(options.edge_length + options.gore_angle + options.min_vspacing +
                     options.bridge + options.max_strain + options.budget_share))
    throw UsageError("cut options must be finite, the edge length and the stretch budget positive");
  check_triangle_budget(mesh, options);
  std::vector<std::vector<int>> vertex_faces(mesh.V.size());
  for (std::size_t f = 0; f < mesh.F.size(); ++f)
    for (int v : mesh.F[f]) vertex_faces[v].push_back(static_cast<int>(f));
  const double mean_edge = mesh.F.empty() ? 0.01 : mean_edge_length(mesh);
  const TriangleGrid grid(mesh, std::clamp(2 * mean_edge, 0.005, 0.05));
  // Regions are independent: cut at the same time, one task each (they differ widely in
  // cost), and joined in region order, so the result does not depend on the threads.
  std::vector<RegionPieces> parts(segmentation.regions.size());
  auto cut_regions = [&](const std::vector<int>& regions) {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, regions.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) {
            check_deadline("cut");
            parts[regions[i]] = cut_one_region(mesh, grid, segmentation, network, options,
                                               vertex_faces, regions[i]);
          }
        },
        tbb::simple_partitioner());
  };
  std::vector<int> all(parts.size());
  for (std::size_t r = 0; r < all.size(); ++r) all[r] = static_cast<int>(r);
  cut_regions(all);
  // A region on its own faces ends at its mesh chains: its seams move onto them and the
  // regions round it are cut again along them, until no other region falls back so.
  for (std::size_t fallen = 0;;) {
    std::vector<int> own_faces;
    for (int r : all)
      if (parts[r].own_faces) own_faces.push_back(r);
    if (own_faces.size() == fallen) break;  // no region fell so far in the last round
    fallen = own_faces.size();
    std::vector<int> again;
    for (int r : seams_along_mesh_chains(network.graph, mesh, grid, segmentation.face_region,
                                         network.surfaces, own_faces))
      if (!parts[r].own_faces)
        again.push_back(r);
      else  // its faces again, their outline at the seams' new points; its notes kept
        parts[r].set = own_faces_pieces(mesh, grid, segmentation, network, options, r,
                                        std::move(parts[r].set.notes));
    cut_regions(again);
  }
  PieceSet out;
  for (RegionPieces& part : parts) append_region(out, std::move(part.set));
  return out;
}

}  // namespace qc
