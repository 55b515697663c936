#include "unfold/piece.h"

#include <cmath>
#include <iterator>
#include <string>

#include "core/errors.h"
#include "core/polyline.h"
#include "mesh/adjacency.h"

namespace qc::unfold_detail {
namespace {

/// The cotangent weight of every corner of a sliver (is_sliver_triangle).
constexpr double kSliverCotangent = 1e-3;

/// The checks every piece passes: faces refer to vertices, a consistently oriented manifold in
/// one component, every vertex in a face. Returns the face adjacency.
FaceAdjacency checked_adjacency(const Mesh& mesh) {
  const int nv = static_cast<int>(mesh.V.size());
  if (mesh.F.empty()) throw SolverError("unfold: the piece has no faces");
  for (const Tri& t : mesh.F)
    for (int v : t)
      if (v < 0 || v >= nv) throw SolverError("unfold: a face refers to a missing vertex");

  FaceAdjacency adj = build_face_adjacency(nv, mesh.F);
  if (adj.bad_edges > 0 || adj.singular_vertices > 0)
    throw SolverError("unfold: the piece is not a consistently oriented manifold (" +
                      std::to_string(adj.bad_edges) + " bad edges, " +
                      std::to_string(adj.singular_vertices) + " pinched vertices)");
  for (int c : face_components(adj))
    if (c != 0) throw SolverError("unfold: the piece has more than one connected component");
  std::vector<int> used(nv, 0);
  for (const Tri& t : mesh.F)
    for (int v : t) used[v] = 1;
  for (int v = 0; v < nv; ++v)
    if (!used[v]) throw SolverError("unfold: vertex " + std::to_string(v) + " is in no face");
  return adj;
}

/// The boundary loops of a checked piece, each in the direction that keeps the faces on its
/// left, in the order their first half-edge comes in the faces; checks that the piece is of
/// genus 0 (Euler characteristic 2 − #loops) and, unless `holes_allowed`, a disk.
std::vector<std::vector<int>> boundary_loops(const Mesh& mesh, const FaceAdjacency& adj,
                                             bool holes_allowed) {
  const int nv = static_cast<int>(mesh.V.size());
  const int nf = static_cast<int>(mesh.F.size());
  // Border half-edges a -> b (face on the left). On a manifold piece each border vertex starts
  // exactly one of them.
  std::vector<int> next(nv, -1), starts;
  int border_edges = 0;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (adj.across[f][k] < 0) {
        const int a = mesh.F[f][k], b = mesh.F[f][(k + 1) % 3];
        if (next[a] >= 0) throw SolverError("unfold: a vertex starts two border edges");
        next[a] = b;
        ++border_edges;
        starts.push_back(a);
      }
  if (border_edges < 3) throw SolverError("unfold: the piece has no boundary (it is closed)");
  std::vector<std::vector<int>> loops;
  std::vector<char> seen(nv, 0);
  for (int first : starts) {
    if (seen[first]) continue;
    loops.emplace_back();
    for (int v = first;;) {
      seen[v] = 1;
      loops.back().push_back(v);
      v = next[v];
      if (v < 0) throw SolverError("unfold: the boundary does not close");
      if (v == first) break;
      if (seen[v]) throw SolverError("unfold: the boundary loop is pinched");
    }
  }
  if (!holes_allowed && loops.size() > 1)
    throw SolverError("unfold: the piece has more than one boundary loop");
  const long long edges = (3LL * nf + border_edges) / 2;
  const long long euler = static_cast<long long>(nv) - edges + nf;
  if (euler != 2 - static_cast<long long>(loops.size()))
    throw SolverError(std::string("unfold: the piece is not a ") +
                      (holes_allowed ? "disk with holes" : "disk") + " (Euler characteristic " +
                      std::to_string(euler) + ", " + std::to_string(loops.size()) +
                      " boundary loops)");
  return loops;
}

/// The piece of `make_disk_piece` and `make_holed_piece`.
DiskPiece make_piece(const Mesh& mesh, bool holes_allowed) {
  const int nv = static_cast<int>(mesh.V.size());
  const int nf = static_cast<int>(mesh.F.size());
  const FaceAdjacency adj = checked_adjacency(mesh);
  std::vector<std::vector<int>> loops = boundary_loops(mesh, adj, holes_allowed);

  DiskPiece p;
  p.vertex_count = nv;
  p.boundary = std::move(loops[0]);
  p.holes.assign(std::make_move_iterator(loops.begin() + 1), std::make_move_iterator(loops.end()));
  p.boundary_index.assign(nv, -1);
  for (std::size_t s = 0; s < p.boundary.size(); ++s)
    p.boundary_index[p.boundary[s]] = static_cast<int>(s);

  p.angle.resize(nf);
  p.cot.resize(nf);
  int slivers = 0;
  for (int f = 0; f < nf; ++f) {
    const Tri& t = mesh.F[f];
    // A sliver keeps its angles (they add up at its vertices) but almost no weight: its
    // cotangents would be unbounded, and it has no shape to keep. A small positive weight (a
    // graph Laplacian's) keeps a vertex that only slivers touch tied to its neighbours.
    const bool sliver = is_sliver_triangle(mesh.V[t[0]], mesh.V[t[1]], mesh.V[t[2]]);
    slivers += sliver;
    for (int k = 0; k < 3; ++k) {
      const Vec3& o = mesh.V[t[k]];
      const Vec3 a = mesh.V[t[(k + 1) % 3]] - o;
      const Vec3 b = mesh.V[t[(k + 2) % 3]] - o;
      const double s = norm(cross(a, b)), c = dot(a, b);
      if (!std::isfinite(s) || !std::isfinite(c))
        throw SolverError("unfold: face " + std::to_string(f) + " is not finite");
      p.angle[f][k] = std::atan2(s, c);
      p.cot[f][k] = sliver ? kSliverCotangent : c / s;
    }
  }
  if (slivers == nf) throw SolverError("unfold: every face of the piece has zero area");
  return p;
}

}  // namespace

DiskPiece make_disk_piece(const Mesh& mesh) { return make_piece(mesh, false); }

DiskPiece make_holed_piece(const Mesh& mesh) { return make_piece(mesh, true); }

double boundary_length_3d(const Mesh& mesh, const DiskPiece& piece) {
  return polyline_length(mesh.V, piece.boundary, true);
}

double boundary_length_2d(const std::vector<Vec2>& uv, const DiskPiece& piece) {
  return polyline_length(uv, piece.boundary, true);
}

void scale_to_boundary_length(std::vector<Vec2>& uv, const Mesh& mesh, const DiskPiece& piece) {
  const double l2 = boundary_length_2d(uv, piece);
  if (!(l2 > 0) || !std::isfinite(l2)) throw SolverError("unfold: the map collapses the boundary");
  const double s = boundary_length_3d(mesh, piece) / l2;
  for (Vec2& p : uv) p = {s * p[0], s * p[1]};
}

void align_rigidly(std::vector<Vec2>& uv) {
  if (uv.empty()) return;
  double cx = 0, cy = 0;
  for (const Vec2& p : uv) cx += p[0], cy += p[1];
  cx /= static_cast<double>(uv.size());
  cy /= static_cast<double>(uv.size());
  double sxx = 0, syy = 0, sxy = 0;
  for (const Vec2& p : uv) {
    const double x = p[0] - cx, y = p[1] - cy;
    sxx += x * x, syy += y * y, sxy += x * y;
  }
  // The principal axis is at angle θ = ½ atan2(2 sxy, sxx − syy); turn it onto x.
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const double c = std::cos(theta), s = std::sin(theta);
  for (Vec2& p : uv) {
    const double x = p[0] - cx, y = p[1] - cy;
    p = {c * x + s * y, -s * x + c * y};
  }
}

}  // namespace qc::unfold_detail
