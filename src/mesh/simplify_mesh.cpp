#include "mesh/simplify_mesh.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "core/deadline.h"
#include "mesh/adjacency.h"

namespace qc {
namespace {

/// Σ wᵢ (nᵢ·p + dᵢ)² over planes nᵢ·p + dᵢ = 0 as the ten entries of its symmetric 4 × 4
/// matrix (a², ab, ac, ad, b², bc, bd, c², cd, d²), with the planes' summed weight.
struct PlaneQuadric {
  std::array<double, 10> q{};
  double weight = 0;

  void add_plane(const Vec3& n, double d, double w) {
    const double a = n[0], b = n[1], c = n[2];
    const std::array<double, 10> t = {a * a, a * b, a * c, a * d, b * b,
                                      b * c, b * d, c * c, c * d, d * d};
    for (int i = 0; i < 10; ++i) q[i] += w * t[i];
    weight += w;
  }
  void add(const PlaneQuadric& o) {
    for (int i = 0; i < 10; ++i) q[i] += o.q[i];
    weight += o.weight;
  }
  /// The weighted sum of squared distances from p to the planes.
  double at(const Vec3& p) const {
    const double x = p[0], y = p[1], z = p[2];
    return q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x + q[4] * y * y +
           2 * q[5] * y * z + 2 * q[6] * y + q[7] * z * z + 2 * q[8] * z + q[9];
  }
};

/// 4√3·area / sum of squared edges: 1 for an equilateral triangle, 0 for a sliver.
double triangle_quality(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double s = dot(b - a, b - a) + dot(c - b, c - b) + dot(a - c, a - c);
  if (!(s > 0)) return 0;
  return 2 * std::sqrt(3.0) * norm(cross(b - a, c - a)) / s;
}

/// The cheapest collapse found for a vertex, into its neighbour `to`; an estimate (by the cost
/// alone) until it is checked.
struct Collapse {
  double cost = 0;  // root mean square plane distance, mesh units
  int to = -1;
  bool checked = false;
};

/// A binary min-heap of at most one collapse per vertex, by cost and then vertex number, whose
/// entries are changed in place. The heap holds each entry's cost beside its vertex, so that
/// sifting reads no other memory.
class CollapseHeap {
 public:
  explicit CollapseHeap(std::size_t vertices) : at_(vertices, -1), entry_(vertices) {}
  bool empty() const { return heap_.empty(); }
  bool contains(int v) const { return at_[v] >= 0; }
  int top() const { return heap_.front().second; }
  const Collapse& entry(int v) const { return entry_[v]; }
  /// Queues v's collapse c, or changes it to c.
  void set(int v, const Collapse& c) {
    entry_[v] = c;
    if (at_[v] < 0) {
      at_[v] = static_cast<int>(heap_.size());
      heap_.push_back({c.cost, v});
    }
    heap_[at_[v]].first = c.cost;
    sift_down(sift_up(at_[v]));
  }
  /// Takes v out, if it is in.
  void erase(int v) {
    const int i = at_[v];
    if (i < 0) return;
    at_[v] = -1;
    const Item last = heap_.back();
    heap_.pop_back();
    if (last.second == v) return;
    heap_[i] = last;
    at_[last.second] = i;
    sift_down(sift_up(i));
  }

 private:
  using Item = std::pair<double, int>;  // cost, vertex: compared in that order

  void place(int i, const Item& x) {
    heap_[i] = x;
    at_[x.second] = i;
  }
  int sift_up(int i) {
    const Item x = heap_[i];
    while (i > 0) {
      const int parent = (i - 1) / 2;
      if (!(x < heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, x);
    return i;
  }
  void sift_down(int i) {
    const Item x = heap_[i];
    const int n = static_cast<int>(heap_.size());
    for (;;) {
      int child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && heap_[child + 1] < heap_[child]) ++child;
      if (!(heap_[child] < x)) break;
      place(i, heap_[child]);
      i = child;
    }
    place(i, x);
  }

  std::vector<Item> heap_;
  std::vector<int> at_;
  std::vector<Collapse> entry_;
};

/// The mesh as it is simplified: faces keep their input numbers, and dead ones stay in place.
class Simplifier {
 public:
  /// `quadric` (#V) and `normal` (#F) carry those of an earlier pass on (the vertices'
  /// collapsed planes, the input faces' normals); empty: from `mesh` itself.
  Simplifier(const Mesh& mesh, const std::vector<char>& locked, const SimplifyOptions& o,
             std::vector<PlaneQuadric> quadric = {}, std::vector<Vec3> normal = {})
      : V_(mesh.V), F_(mesh.F), o_(o), heap_(mesh.V.size()) {
    const std::size_t nv = mesh.V.size(), nf = mesh.F.size();
    alive_.assign(nf, 1);
    live_faces_ = static_cast<long long>(nf);
    removed_.assign(nv, 0);
    locked_ = locked;
    locked_.resize(nv, 0);
    faces_of_.resize(nv);
    const bool carried = !quadric.empty();
    quadric_ = std::move(quadric);
    normal_ = std::move(normal);
    quadric_.resize(nv);
    normal_.resize(nf);
    cos_turn_ = std::cos(o.max_normal_turn_deg * M_PI / 180);
    for (std::size_t f = 0; f < nf; ++f) {
      const Tri& t = F_[f];
      for (int v : t) faces_of_[v].push_back(static_cast<int>(f));
      if (carried) continue;
      const Vec3 c = cross(V_[t[1]] - V_[t[0]], V_[t[2]] - V_[t[0]]);
      const double l = norm(c);
      normal_[f] = l > 0 ? (1 / l) * c : Vec3{0, 0, 0};
      const double d = -dot(normal_[f], V_[t[0]]);
      for (int v : t) quadric_[v].add_plane(normal_[f], d, l / 6);
    }
    const FaceAdjacency adj = build_face_adjacency(static_cast<int>(nv), mesh.F);
    for (std::size_t f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
        if (adj.across[f][k] < 0)
          for (int v : {F_[f][k], F_[f][(k + 1) % 3]}) locked_[v] = std::max<char>(locked_[v], 1);
  }

  void run() {
    for (int v = 0; v < static_cast<int>(V_.size()); ++v) push_estimate(v);
    for (long long step = 1; live_faces_ > o_.target_faces && !heap_.empty(); ++step) {
      if (step % 65536 == 0) check_deadline("simplify");
      const int v = heap_.top();
      const Collapse c = heap_.entry(v);
      if (!c.checked) {
        push_best(v);  // the estimate's turn: the cheapest collapse allowed, if any
        continue;
      }
      heap_.erase(v);
      collapse(v, c.to);
      largest_error_ = std::max(largest_error_, c.cost);
      ++collapses_;
    }
  }

  SimplifiedMesh result() const {
    SimplifiedMesh out;
    std::vector<int> index(V_.size(), -1);
    for (std::size_t v = 0; v < V_.size(); ++v)
      if (!removed_[v]) {
        index[v] = static_cast<int>(out.mesh.V.size());
        out.mesh.V.push_back(V_[v]);
        out.vertex_of.push_back(static_cast<int>(v));
      }
    for (std::size_t f = 0; f < F_.size(); ++f)
      if (alive_[f]) {
        const Tri& t = F_[f];
        out.mesh.F.push_back({index[t[0]], index[t[1]], index[t[2]]});
        out.face_of.push_back(static_cast<int>(f));
      }
    out.largest_error = largest_error_;
    out.collapses = collapses_;
    return out;
  }

  /// The quadric of each vertex of result(), in its order.
  std::vector<PlaneQuadric> kept_quadrics() const {
    std::vector<PlaneQuadric> q;
    for (std::size_t v = 0; v < V_.size(); ++v)
      if (!removed_[v]) q.push_back(quadric_[v]);
    return q;
  }

 private:
  /// The vertices sharing a face with v, in ascending order.
  void neighbours(int v, std::vector<int>& out) const {
    out.clear();
    for (int f : faces_of_[v])
      for (int w : F_[f])
        if (w != v && std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
    std::sort(out.begin(), out.end());
  }

  /// Whether v can go into its neighbour u (nv: v's neighbours): the link condition (the two
  /// share no neighbour but the far corners of their two faces), no face made twice, and every
  /// face moved within the turn and quality bounds.
  bool collapse_allowed(int v, int u, const std::vector<int>& nv) {
    if (locked_[u] == 2) return false;
    neighbours(u, scratch_);
    int common = 0;
    for (int w : nv) common += std::find(scratch_.begin(), scratch_.end(), w) != scratch_.end();
    if (common != 2) return false;
    double worst_before = 1;
    for (int f : faces_of_[v]) {
      const Tri& t = F_[f];
      worst_before = std::min(worst_before, triangle_quality(V_[t[0]], V_[t[1]], V_[t[2]]));
    }
    const double least_quality = std::min(o_.min_quality, worst_before);
    for (int f : faces_of_[v]) {
      Tri t = F_[f];
      if (t[0] == u || t[1] == u || t[2] == u) continue;
      for (int& w : t)
        if (w == v) w = u;
      const Vec3 c = cross(V_[t[1]] - V_[t[0]], V_[t[2]] - V_[t[0]]);
      const double l = norm(c);
      if (!(l > 0) || dot(c, normal_[f]) < cos_turn_ * l) return false;
      if (triangle_quality(V_[t[0]], V_[t[1]], V_[t[2]]) < least_quality) return false;
      // A vertex of three faces whose far side is already a face of u (a tetrahedron).
      if (nv.size() == 3)
        for (int g : faces_of_[u]) {
          const Tri& s = F_[g];
          int shared = 0;
          for (int w : s) shared += (w == t[0] || w == t[1] || w == t[2]);
          if (shared == 3) return false;
        }
    }
    return true;
  }

  /// The error of collapsing v into u (root mean square plane distance).
  double collapse_cost(int v, int u) const {
    const PlaneQuadric &qv = quadric_[v], &qu = quadric_[u];
    const double sum = qv.at(V_[u]) + qu.at(V_[u]);
    return std::sqrt(std::max(0.0, sum) / std::max(qv.weight + qu.weight, 1e-300));
  }

  /// Queues v's cheapest collapse within the bound by its cost alone, to be checked when it
  /// comes up (most of the vertices whose neighbourhood changes are not collapsed before it
  /// changes again, so their checks would be wasted).
  void push_estimate(int v) {
    if (locked_[v] || removed_[v]) return;
    neighbours(v, around_);
    push_estimate(v, around_);
  }

  /// push_estimate with v's neighbours (`around`, as neighbours gives them) already found.
  void push_estimate(int v, const std::vector<int>& around) {
    if (locked_[v] || removed_[v]) return;
    heap_.erase(v);
    Collapse least{std::numeric_limits<double>::infinity(), -1, false};
    for (int u : around) {
      const double cost = collapse_cost(v, u);
      if (cost < least.cost) least = {cost, u, false};
    }
    if (least.cost <= o_.max_error) heap_.set(v, least);
  }

  /// After v went into u, the estimate of u's neighbour w: found again if it was a collapse into
  /// v or u, else the cheaper of it and the collapse into u (no other of w's collapses changed
  /// its cost), and to be checked again (w's faces may have changed).
  void update_estimate(int w, int v, int u) {
    if (locked_[w]) return;
    if (!heap_.contains(w) || heap_.entry(w).to == v || heap_.entry(w).to == u) {
      push_estimate(w);
      return;
    }
    Collapse e = heap_.entry(w);
    const double cost = collapse_cost(w, u);
    if (cost < e.cost || (cost == e.cost && u < e.to)) e = {cost, u, false};
    e.checked = false;
    heap_.set(w, e);
  }

  /// Queues v's cheapest allowed collapse within the error bound, if it has one.
  void push_best(int v) {
    heap_.erase(v);
    if (locked_[v] || removed_[v]) return;
    neighbours(v, around_);
    // Cheapest first (the neighbours are sorted, so ties go to the lower number); only those
    // within the bound are tried.
    candidates_.clear();
    for (int u : around_) {
      const double cost = collapse_cost(v, u);
      if (cost <= o_.max_error) candidates_.push_back({cost, u});
    }
    std::stable_sort(candidates_.begin(), candidates_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [cost, u] : candidates_)
      if (collapse_allowed(v, u, around_)) {
        heap_.set(v, {cost, u, true});
        return;
      }
  }

  void remove_face_from(int w, int f) {
    auto& list = faces_of_[w];
    list.erase(std::find(list.begin(), list.end(), f));
  }

  /// Moves v's corners to u, removes the two faces on edge uv, and queues again the collapses
  /// of u and its neighbours, whose neighbourhoods changed.
  void collapse(int v, int u) {
    for (int f : faces_of_[v]) {
      Tri& t = F_[f];
      if (t[0] == u || t[1] == u || t[2] == u) {
        alive_[f] = 0;
        --live_faces_;
        for (int w : t)
          if (w != v) remove_face_from(w, f);
      } else {
        for (int& w : t)
          if (w == v) w = u;
        faces_of_[u].push_back(f);
      }
    }
    std::vector<int>().swap(faces_of_[v]);
    removed_[v] = 1;
    quadric_[u].add(quadric_[v]);
    neighbours(u, changed_);
    for (int w : changed_) update_estimate(w, v, u);
    push_estimate(u, changed_);  // every collapse of u costs more now
  }

  const std::vector<Vec3>& V_;
  std::vector<Tri> F_;
  const SimplifyOptions& o_;
  std::vector<char> alive_, removed_, locked_;
  std::vector<std::vector<int>> faces_of_;
  std::vector<PlaneQuadric> quadric_;
  std::vector<Vec3> normal_;
  std::vector<int> scratch_, around_, changed_;
  std::vector<std::pair<double, int>> candidates_;
  CollapseHeap heap_;
  double cos_turn_ = 0;
  double largest_error_ = 0;
  long long live_faces_ = 0;
  int collapses_ = 0;
};

/// 21 bits of x spread to every third bit.
std::uint64_t spread_bits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

/// The vertices in the order of a Morton curve through their bounding box (ties by number):
/// neighbours on the surface come near each other in memory.
std::vector<int> morton_order(const std::vector<Vec3>& V) {
  Vec3 lo = V.at(0), hi = lo;
  for (const Vec3& p : V)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
  std::vector<std::pair<std::uint64_t, int>> key(V.size());
  for (std::size_t v = 0; v < V.size(); ++v) {
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
      const double t = std::clamp((V[v][k] - lo[k]) / extent, 0.0, 1.0);
      code |= spread_bits(static_cast<std::uint64_t>(t * 2097151.0)) << k;
    }
    key[v] = {code, static_cast<int>(v)};
  }
  std::sort(key.begin(), key.end());
  std::vector<int> order(V.size());
  for (std::size_t i = 0; i < V.size(); ++i) order[i] = key[i].second;
  return order;
}

/// The first pass takes each block to this many times its share of the target, so that the
/// last collapses are chosen over the whole mesh: with the share alone, the faces along the
/// runs' edges were left for last and came out worse (a twentieth of the 832k armadillo's copy
/// below quality 0.37 instead of 0.49, twice its largest error).
constexpr long long kFirstPassShare = 2;

/// One part of the first pass: the faces with a corner in one run of vertices, on the vertices
/// they use (in ascending order), with those of faces that leave the run locked.
struct Block {
  Mesh mesh;
  std::vector<char> locked;
  std::vector<int> vertex, face;  ///< the mesh's vertex and face numbers of each of its own
  long long inner_faces = 0;      ///< faces with every corner in the run
};

/// The part of `mesh` whose run is number `index` (`part`: each vertex's run number).
Block block_of(const Mesh& mesh, const std::vector<char>& locked, const std::vector<int>& part,
               int index) {
  Block b;
  std::vector<int> local(mesh.V.size(), -1);
  std::vector<char> spans;
  for (std::size_t f = 0; f < mesh.F.size(); ++f) {
    const Tri& t = mesh.F[f];
    if (part[t[0]] != index && part[t[1]] != index && part[t[2]] != index) continue;
    b.face.push_back(static_cast<int>(f));
    const bool inner = part[t[0]] == index && part[t[1]] == index && part[t[2]] == index;
    spans.push_back(!inner);
    b.inner_faces += inner;
    for (int v : t) local[v] = 0;
  }
  for (std::size_t v = 0; v < mesh.V.size(); ++v)
    if (local[v] == 0) {
      local[v] = static_cast<int>(b.vertex.size());
      b.vertex.push_back(static_cast<int>(v));
      b.mesh.V.push_back(mesh.V[v]);
      // Vertices of the other runs are neither removed nor collapsed into.
      b.locked.push_back(part[v] == index ? (locked.empty() ? 0 : locked[v]) : 2);
    }
  for (std::size_t k = 0; k < b.face.size(); ++k) {
    const Tri& t = mesh.F[b.face[k]];
    b.mesh.F.push_back({local[t[0]], local[t[1]], local[t[2]]});
    // A face leaving the run stays as it is: its corners in the run are not removed.
    if (spans[k])
      for (int v : b.mesh.F.back()) b.locked[v] = std::max<char>(b.locked[v], 1);
  }
  return b;
}

/// The first pass's parts, simplified side by side, put together again with their quadrics and
/// the normals of the input faces; `vertex` and `face` hold the input's number of each of its own.
struct Merged {
  Mesh mesh;
  std::vector<char> locked;
  std::vector<PlaneQuadric> quadric;
  std::vector<Vec3> normal;
  std::vector<int> vertex, face;
  double largest_error = 0;
  int collapses = 0;
};

Merged simplify_in_blocks(const Mesh& mesh, const std::vector<char>& locked,
                          const SimplifyOptions& o) {
  const int count = std::max(2, o.blocks);
  const int nv = static_cast<int>(mesh.V.size());
  std::vector<int> part(mesh.V.size());
  for (int v = 0; v < nv; ++v) part[v] = static_cast<int>(static_cast<long long>(v) * count / nv);
  std::vector<Block> blocks(count);
  std::vector<SimplifiedMesh> done(count);
  std::vector<std::vector<PlaneQuadric>> quadrics(count);
  const long long faces = static_cast<long long>(mesh.F.size());
  tbb::parallel_for(0, count, [&](int i) {
    blocks[i] = block_of(mesh, locked, part, i);
    const Block& b = blocks[i];
    SimplifyOptions bo = o;
    // Twice its share of the target, and the faces that leave the run, which stay.
    bo.target_faces =
        static_cast<int>(kFirstPassShare * o.target_faces * b.inner_faces / std::max(faces, 1LL) +
                         (static_cast<long long>(b.mesh.F.size()) - b.inner_faces));
    Simplifier s(b.mesh, b.locked, bo);
    s.run();
    done[i] = s.result();
    quadrics[i] = s.kept_quadrics();
  });
  // The kept vertices of each run and the faces left, by their numbers in `mesh`.
  Merged m;
  std::vector<int> index(mesh.V.size(), -1);
  std::vector<int> slot(mesh.V.size(), -1);  // a kept vertex's place in its block's result
  for (int i = 0; i < count; ++i) {
    m.largest_error = std::max(m.largest_error, done[i].largest_error);
    m.collapses += done[i].collapses;
    for (std::size_t k = 0; k < done[i].vertex_of.size(); ++k) {
      const int v = blocks[i].vertex[done[i].vertex_of[k]];
      if (part[v] == i) slot[v] = static_cast<int>(k);
    }
  }
  for (int v = 0; v < nv; ++v)
    if (slot[v] >= 0) {
      index[v] = static_cast<int>(m.vertex.size());
      m.vertex.push_back(v);
      m.mesh.V.push_back(mesh.V[v]);
      m.locked.push_back(locked.empty() ? 0 : locked[v]);
      m.quadric.push_back(quadrics[part[v]][slot[v]]);
    }
  std::vector<std::pair<int, Tri>> kept;  // (face, its corners in `mesh`)
  for (int i = 0; i < count; ++i)
    for (std::size_t k = 0; k < done[i].face_of.size(); ++k) {
      const int f = blocks[i].face[done[i].face_of[k]];
      const Tri& t = mesh.F[f];
      // A face that leaves a run is in two parts, unchanged: kept from its first corner's.
      if (part[std::min({t[0], t[1], t[2]})] != i) continue;
      Tri c = done[i].mesh.F[k];
      for (int& v : c) v = blocks[i].vertex[done[i].vertex_of[v]];
      kept.push_back({f, c});
    }
  std::sort(kept.begin(), kept.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [f, c] : kept) {
    m.face.push_back(f);
    m.mesh.F.push_back({index[c[0]], index[c[1]], index[c[2]]});
    const Tri& t = mesh.F[f];
    const Vec3 n = cross(mesh.V[t[1]] - mesh.V[t[0]], mesh.V[t[2]] - mesh.V[t[0]]);
    const double l = norm(n);
    m.normal.push_back(l > 0 ? (1 / l) * n : Vec3{0, 0, 0});
  }
  return m;
}

/// simplify_mesh on a mesh in Morton order: in blocks first where it is large, then whole.
SimplifiedMesh simplify_ordered(const Mesh& mesh, const std::vector<char>& locked,
                                const SimplifyOptions& o) {
  if (o.parallel_above <= 0 || static_cast<long long>(mesh.F.size()) <= o.parallel_above) {
    Simplifier s(mesh, locked, o);
    s.run();
    return s.result();
  }
  Merged m = simplify_in_blocks(mesh, locked, o);
  Simplifier s(m.mesh, m.locked, o, std::move(m.quadric), std::move(m.normal));
  s.run();
  SimplifiedMesh out = s.result();
  for (int& v : out.vertex_of) v = m.vertex[v];
  for (int& f : out.face_of) f = m.face[f];
  out.largest_error = std::max(out.largest_error, m.largest_error);
  out.collapses += m.collapses;
  return out;
}

}  // namespace

SimplifiedMesh simplify_mesh(const Mesh& mesh, const std::vector<char>& locked,
                             const SimplifyOptions& options) {
  if (mesh.V.empty()) return {mesh, {}, {}, 0, 0};
  // The mesh renumbered along the curve (vertices, and faces by their first corner's new
  // number), simplified, and numbered back to the input.
  const std::vector<int> order = morton_order(mesh.V);
  std::vector<int> rank(mesh.V.size());
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = static_cast<int>(i);
  Mesh local;
  local.V.reserve(mesh.V.size());
  for (int v : order) local.V.push_back(mesh.V[v]);
  std::vector<std::pair<int, int>> face_key(mesh.F.size());
  for (std::size_t f = 0; f < mesh.F.size(); ++f)
    face_key[f] = {std::min({rank[mesh.F[f][0]], rank[mesh.F[f][1]], rank[mesh.F[f][2]]}),
                   static_cast<int>(f)};
  std::sort(face_key.begin(), face_key.end());
  local.F.reserve(mesh.F.size());
  for (const auto& [first, f] : face_key)
    local.F.push_back({rank[mesh.F[f][0]], rank[mesh.F[f][1]], rank[mesh.F[f][2]]});
  std::vector<char> local_locked;
  if (!locked.empty())
    for (int v : order) local_locked.push_back(locked[v]);
  SimplifiedMesh out = simplify_ordered(local, local_locked, options);
  for (int& v : out.vertex_of) v = order[v];
  for (int& f : out.face_of) f = face_key[f].second;
  return out;
}

}  // namespace qc
