#include "cut/remove_folds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

#include "core/edge_key.h"

namespace qc {
namespace {

/// The least distance between segments pq and rs.
double segment_gap(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
  const Vec3 d1 = q - p, d2 = s - r, w = p - r;
  const double a = dot(d1, d1), b = dot(d1, d2), c = dot(d2, d2), d = dot(d1, w), e = dot(d2, w);
  const double den = a * c - b * b;
  double sc = den > 1e-300 ? std::clamp((b * e - c * d) / den, 0.0, 1.0) : 0.0;
  double tc = c > 1e-300 ? std::clamp((b * sc + e) / c, 0.0, 1.0) : 0.0;
  sc = a > 1e-300 ? std::clamp((b * tc - d) / a, 0.0, 1.0) : 0.0;
  return distance(p + sc * d1, r + tc * d2);
}

/// The piece's triangles with the faces of each edge, kept up to date through flips.
class FoldMesh {
 public:
  explicit FoldMesh(Piece& piece) : p_(piece), on_boundary_(piece.mesh.V.size(), 0) {
    for (const auto& loop : piece.boundary)
      for (const PieceEdge& e : loop) on_boundary_[e.from] = on_boundary_[e.to] = 1;
    for (int f = 0; f < static_cast<int>(p_.mesh.F.size()); ++f)
      for (int k = 0; k < 3; ++k)
        add(packed_edge_key(p_.mesh.F[f][k], p_.mesh.F[f][(k + 1) % 3]), f);
    star_.resize(p_.mesh.V.size());
    for (int f = 0; f < static_cast<int>(p_.mesh.F.size()); ++f)
      for (int v : p_.mesh.F[f]) star_[v].push_back(f);
  }

  Vec3 normal(int f) const {
    const Tri& t = p_.mesh.F[f];
    const Vec3 n = cross(p_.mesh.V[t[1]] - p_.mesh.V[t[0]], p_.mesh.V[t[2]] - p_.mesh.V[t[0]]);
    const double l = norm(n);
    return l > 0 ? (1 / l) * n : Vec3{0, 0, 0};
  }

  /// The other face across edge (a, b) from f, or -1.
  int across(int f, int a, int b) const {
    const auto it = faces_.find(packed_edge_key(a, b));
    if (it == faces_.end()) return -1;
    return it->second[0] == f ? it->second[1] : it->second[0];
  }

  /// Whether edge (a, b) of face f lies between two triangles and off the boundary.
  bool interior_edge(int f, int a, int b) const {
    return across(f, a, b) >= 0 && !(on_boundary_[a] && on_boundary_[b] && is_boundary_edge(a, b));
  }

  /// The least dot product of neighbouring normals over the edges of `faces`.
  template <typename Faces>
  double agreement(const Faces& faces) const {
    double least = std::numeric_limits<double>::infinity();
    for (int f : faces) {
      const Vec3 n = normal(f);
      const Tri& t = p_.mesh.F[f];
      for (int k = 0; k < 3; ++k)
        if (const int g = across(f, t[k], t[(k + 1) % 3]); g >= 0)
          least = std::min(least, dot(n, normal(g)));
    }
    return least;
  }

  /// Flips the edge from corner k of face f when that raises the agreement of the two faces
  /// above `least` (by default: above what it was).
  bool try_flip(int f, int k, double least = std::numeric_limits<double>::quiet_NaN()) {
    Tri& t1 = p_.mesh.F[f];
    const int a = t1[k], b = t1[(k + 1) % 3], c = t1[(k + 2) % 3];
    const int g = across(f, a, b);
    if (g < 0 || !interior_edge(f, a, b)) return false;
    Tri& t2 = p_.mesh.F[g];
    int d = -1;
    for (int v : t2)
      if (v != a && v != b) d = v;
    if (d < 0 || d == c || faces_.count(packed_edge_key(c, d))) return false;
    const std::array<int, 2> pair{f, g};
    const double before = std::isnan(least) ? agreement(pair) + 1e-12 : least;
    const Tri old1 = t1, old2 = t2;
    t1 = {a, d, c};
    t2 = {d, b, c};
    const auto& V = p_.mesh.V;
    const bool thin = is_sliver_triangle(V[a], V[d], V[c]) || is_sliver_triangle(V[d], V[b], V[c]);
    // The edge map as it would be after the flip.
    faces_.erase(packed_edge_key(a, b));
    faces_[packed_edge_key(c, d)] = {f, g};
    replace(packed_edge_key(b, c), f, g);
    replace(packed_edge_key(a, d), g, f);
    if (!thin && agreement(pair) > before) {
      move_star(a, g, f), move_star(b, f, g), star_[c].push_back(g), star_[d].push_back(f);
      std::sort(star_[c].begin(), star_[c].end()), std::sort(star_[d].begin(), star_[d].end());
      star_[c].erase(std::unique(star_[c].begin(), star_[c].end()), star_[c].end());
      star_[d].erase(std::unique(star_[d].begin(), star_[d].end()), star_[d].end());
      return true;
    }
    replace(packed_edge_key(a, d), f, g);
    replace(packed_edge_key(b, c), g, f);
    faces_.erase(packed_edge_key(c, d));
    faces_[packed_edge_key(a, b)] = {f, g};
    t1 = old1, t2 = old2;
    return false;
  }

  /// The angle at corner k of face f (radians).
  double angle(int f, int k) const {
    const Tri& t = p_.mesh.F[f];
    const Vec3& o = p_.mesh.V[t[k]];
    const Vec3 u = p_.mesh.V[t[(k + 1) % 3]] - o, w = p_.mesh.V[t[(k + 2) % 3]] - o;
    return std::atan2(norm(cross(u, w)), dot(u, w));
  }

  /// Flips the edge from corner k of face f when the two angles facing it sum to more than π
  /// (a Delaunay flip) and the four points lie nearly in one plane, so that the surface keeps its
  /// shape and the thin triangles a chart's lift leaves at a seam become two fuller ones.
  /// Returns the face across the flipped edge, or -1 when it is not flipped.
  int try_delaunay_flip(int f, int k) {
    const Tri t1 = p_.mesh.F[f];
    const int a = t1[k], b = t1[(k + 1) % 3];
    const int g = across(f, a, b);
    if (g < 0 || !interior_edge(f, a, b)) return -1;
    const Tri& t2 = p_.mesh.F[g];
    int kd = -1;
    for (int j = 0; j < 3; ++j)
      if (t2[j] != a && t2[j] != b) kd = j;
    if (kd < 0 || angle(f, (k + 2) % 3) + angle(g, kd) <= std::numbers::pi + 1e-9) return -1;
    const auto& V = p_.mesh.V;
    const int c = t1[(k + 2) % 3], d = t2[kd];
    // Nearly planar: the two diagonals pass within 2 % of their length of each other.
    const double gap = segment_gap(V[a], V[b], V[c], V[d]);
    if (!(gap <= 0.02 * std::max(distance(V[a], V[b]), distance(V[c], V[d])))) return -1;
    const std::array<int, 2> pair{f, g};
    const double before = agreement(pair);
    return try_flip(f, k, std::min(before, 0.5) - 1e-12) ? g : -1;
  }

  /// Moves interior vertex v to the centroid of its neighbours when that raises the agreement
  /// of its faces.
  bool try_move(int v) {
    if (on_boundary_[v] || star_[v].empty()) return false;
    Vec3 sum{0, 0, 0};
    Vec2 uv_sum{0, 0};
    int n = 0;
    for (int f : star_[v])
      for (int w : p_.mesh.F[f])
        if (w != v) {  // each neighbour twice (it is in two faces of the star)
          sum = sum + p_.mesh.V[w];
          uv_sum = {uv_sum[0] + uv(w)[0], uv_sum[1] + uv(w)[1]};
          ++n;
        }
    if (n == 0) return false;
    const double before = agreement(star_[v]);
    const Vec3 old = p_.mesh.V[v];
    p_.mesh.V[v] = (1.0 / n) * sum;
    if (agreement(star_[v]) > before + 1e-12) {
      if (v < static_cast<int>(p_.uv.size())) p_.uv[v] = {uv_sum[0] / n, uv_sum[1] / n};
      return true;
    }
    p_.mesh.V[v] = old;
    return false;
  }

  /// Delaunay flips (try_delaunay_flip) until no edge is left to flip: every face once, then the
  /// two faces of each flip again, at most `max_flips` in all; returns how many.
  int delaunay_flips(int max_flips) {
    const int nf = static_cast<int>(p_.mesh.F.size());
    std::vector<int> stack(nf);
    for (int f = 0; f < nf; ++f) stack[f] = nf - 1 - f;  // face 0 first
    std::vector<char> queued(nf, 1);
    int flips = 0;
    while (!stack.empty() && flips < max_flips) {
      const int f = stack.back();
      stack.pop_back();
      queued[f] = 0;
      for (int k = 0; k < 3; ++k) {
        const int g = try_delaunay_flip(f, k);
        if (g < 0) continue;
        ++flips;
        for (int h : {g, f})
          if (!queued[h]) queued[h] = 1, stack.push_back(h);
        break;
      }
    }
    return flips;
  }

  /// Interior edges whose faces are folded against each other, as (face, corner).
  std::vector<std::pair<int, int>> folded_edges() const {
    std::vector<std::pair<int, int>> out;
    for (int f = 0; f < static_cast<int>(p_.mesh.F.size()); ++f) {
      const Tri& t = p_.mesh.F[f];
      for (int k = 0; k < 3; ++k) {
        const int g = across(f, t[k], t[(k + 1) % 3]);
        if (g > f && interior_edge(f, t[k], t[(k + 1) % 3]) && dot(normal(f), normal(g)) < 0)
          out.emplace_back(f, k);
      }
    }
    return out;
  }

  bool folded(int f, int k) const {
    const Tri& t = p_.mesh.F[f];
    const int g = across(f, t[k], t[(k + 1) % 3]);
    return g >= 0 && interior_edge(f, t[k], t[(k + 1) % 3]) && dot(normal(f), normal(g)) < 0;
  }

 private:
  Vec2 uv(int w) const { return w < static_cast<int>(p_.uv.size()) ? p_.uv[w] : Vec2{0, 0}; }

  void add(std::uint64_t key, int f) {
    auto [it, fresh] = faces_.try_emplace(key, std::array<int, 2>{f, -1});
    if (!fresh) it->second[1] = f;
  }
  void replace(std::uint64_t key, int from, int to) {
    auto it = faces_.find(key);
    if (it == faces_.end()) return;
    for (int& x : it->second)
      if (x == from) x = to;
  }
  void move_star(int v, int from, int to) {
    auto& s = star_[v];
    s.erase(std::remove(s.begin(), s.end(), from), s.end());
    if (std::find(s.begin(), s.end(), to) == s.end()) s.push_back(to);
    std::sort(s.begin(), s.end());
  }
  bool is_boundary_edge(int a, int b) const {
    if (boundary_edges_.empty())
      for (const auto& loop : p_.boundary)
        for (const PieceEdge& e : loop) boundary_edges_.insert(packed_edge_key(e.from, e.to));
    return boundary_edges_.count(packed_edge_key(a, b)) > 0;
  }

  Piece& p_;
  std::vector<char> on_boundary_;
  std::unordered_map<std::uint64_t, std::array<int, 2>> faces_;
  std::vector<std::vector<int>> star_;
  mutable std::unordered_set<std::uint64_t> boundary_edges_;
};

}  // namespace

FoldRepair remove_folds(Piece& piece, int max_passes) {
  FoldRepair r;
  FoldMesh m(piece);
  std::vector<std::pair<int, int>> folded = m.folded_edges();
  r.folded_before = static_cast<int>(folded.size());
  r.delaunay_flips = m.delaunay_flips(4 * static_cast<int>(piece.mesh.F.size()) + 16);
  folded = m.folded_edges();
  for (int pass = 0; pass < max_passes && !folded.empty(); ++pass) {
    bool changed = false;
    for (const auto& [f, k] : folded)
      if (m.folded(f, k) && m.try_flip(f, k)) ++r.flips, changed = true;
    std::vector<int> vertices;
    for (const auto& [f, k] : m.folded_edges()) {
      const Tri& t = piece.mesh.F[f];
      for (int v : t) vertices.push_back(v);
      for (int v : piece.mesh.F[m.across(f, t[k], t[(k + 1) % 3])]) vertices.push_back(v);
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    for (int v : vertices)
      if (m.try_move(v)) ++r.moves, changed = true;
    folded = m.folded_edges();
    if (!changed) break;
  }
  r.folded_after = static_cast<int>(folded.size());
  return r;
}

}  // namespace qc
