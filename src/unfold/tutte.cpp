#include "unfold/tutte.h"

#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "core/errors.h"
#include "unfold/piece.h"
#include "unfold/sparse_solver.h"

namespace qc {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

std::vector<Vec2> tutte_embedding(const Mesh& mesh) {
  using namespace unfold_detail;
  const DiskPiece piece = make_disk_piece(mesh);
  const int nv = piece.vertex_count;
  const std::size_t nb = piece.boundary.size();
  std::vector<Vec2> uv(nv, Vec2{0, 0});

  // The boundary on a circle, by arc length. The boundary keeps the faces on its left, so
  // walking it counter-clockwise keeps the triangles counter-clockwise.
  std::vector<double> arc(nb + 1, 0.0);
  for (std::size_t i = 0; i < nb; ++i)
    arc[i + 1] = arc[i] + distance(mesh.V[piece.boundary[i]], mesh.V[piece.boundary[(i + 1) % nb]]);
  const double total = arc[nb];
  if (!(total > 0)) throw SolverError("unfold: the piece's boundary has no length");
  const double radius = total / (2 * kPi);
  for (std::size_t i = 0; i < nb; ++i) {
    const double a = 2 * kPi * arc[i] / total;
    uv[piece.boundary[i]] = {radius * std::cos(a), radius * std::sin(a)};
  }

  // Interior: each vertex at the mean of its neighbours.
  std::set<std::pair<int, int>> edges;
  for (const Tri& t : mesh.F)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  std::vector<int> index(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (piece.boundary_index[v] < 0) index[v] = n++;
  if (n == 0) return uv;
  Triplets t;
  std::vector<double> degree(n, 0.0), rhs(2 * static_cast<std::size_t>(n), 0.0);
  for (const auto& [a, b] : edges) {
    const int ia = index[a], ib = index[b];
    if (ia >= 0) degree[ia] += 1;
    if (ib >= 0) degree[ib] += 1;
    if (ia >= 0 && ib >= 0) {
      t.add(std::max(ia, ib), std::min(ia, ib), -1.0);
    } else if (ia >= 0) {
      rhs[ia] += uv[b][0], rhs[n + ia] += uv[b][1];
    } else if (ib >= 0) {
      rhs[ib] += uv[a][0], rhs[n + ib] += uv[a][1];
    }
  }
  for (int i = 0; i < n; ++i) t.add(i, i, degree[i]);
  SpdSolver solver;
  solver.compute(n, t.rows, t.cols, t.values);
  solver.solve(rhs, 2);
  for (int v = 0; v < nv; ++v)
    if (index[v] >= 0) uv[v] = {rhs[index[v]], rhs[n + index[v]]};
  for (const Vec2& p : uv)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) throw SolverError("unfold: Tutte's system is singular");
  return uv;
}

}  // namespace qc
