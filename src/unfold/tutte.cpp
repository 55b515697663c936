#include "unfold/tutte.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "unfold/piece.h"
#include "unfold/sparse_solver.h"

namespace qc {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

void mean_value_layout(const Mesh& mesh, std::vector<Vec2>& uv, const std::vector<char>& free) {
  using namespace unfold_detail;
  const std::size_t nv = mesh.V.size();
  if (uv.size() != nv || free.size() != nv)
    throw SolverError("unfold: the layout has not one point per vertex");
  // Each free vertex at the weighted mean of its neighbours, with Floater's mean value weights
  // w_ij = (tan(α/2) + tan(β/2)) / |x_i − x_j| (α, β the angles at i beside edge ij): positive
  // whatever the triangles, and far nearer to the surface's own shape than uniform weights,
  // which squeeze whatever lies far from the held vertices.
  std::vector<int> index(nv, -1);
  int n = 0;
  for (std::size_t v = 0; v < nv; ++v)
    if (free[v]) index[v] = n++;
  if (n == 0) return;
  // (i, j), i free, and one term of w_ij per corner of i beside edge ij; summed per edge below
  // in the order the corners come (stable sort), as a running sum per key would.
  std::vector<std::pair<std::pair<int, int>, double>> terms;
  terms.reserve(6 * mesh.F.size());
  for (const Tri& f : mesh.F)
    for (int k = 0; k < 3; ++k) {
      const int i = f[k];
      if (index[i] < 0) continue;
      const Vec3 u = mesh.V[f[(k + 1) % 3]] - mesh.V[i], w = mesh.V[f[(k + 2) % 3]] - mesh.V[i];
      const double half = 0.5 * std::atan2(norm(cross(u, w)), dot(u, w));
      const double t = std::tan(half);
      terms.push_back({{i, f[(k + 1) % 3]}, t / std::max(norm(u), 1e-300)});
      terms.push_back({{i, f[(k + 2) % 3]}, t / std::max(norm(w), 1e-300)});
    }
  std::stable_sort(terms.begin(), terms.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<std::pair<int, int>, double>> weight;  // (i, j): w_ij, by (i, j)
  for (const auto& [ij, term] : terms) {
    if (weight.empty() || weight.back().first != ij) weight.push_back({ij, 0.0});
    weight.back().second += term;
  }
  Triplets t;
  std::vector<double> diagonal(n, 0.0), rhs(2 * static_cast<std::size_t>(n), 0.0);
  for (const auto& [ij, w0] : weight) {
    const auto [i, j] = ij;
    // A corner without angle gives no weight; keep every weight positive and finite.
    const double w = std::isfinite(w0) ? std::max(w0, 1e-12) : 1e12;
    diagonal[index[i]] += w;
    if (index[j] >= 0)
      t.add(index[i], index[j], -w);
    else
      rhs[index[i]] += w * uv[j][0], rhs[n + index[i]] += w * uv[j][1];
  }
  for (int i = 0; i < n; ++i) {
    if (!(diagonal[i] > 0))
      throw SolverError("unfold: a free vertex of the layout is in no triangle");
    t.add(i, i, diagonal[i]);
  }
  solve_sparse_lu(n, t, rhs, 2);
  for (std::size_t v = 0; v < nv; ++v)
    if (index[v] >= 0) {
      uv[v] = {rhs[index[v]], rhs[n + index[v]]};
      if (!std::isfinite(uv[v][0]) || !std::isfinite(uv[v][1]))
        throw SolverError("unfold: Tutte's system is singular");
    }
}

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

  std::vector<char> free(nv, 0);
  for (int v = 0; v < nv; ++v) free[v] = piece.boundary_index[v] < 0;
  mean_value_layout(mesh, uv, free);
  return uv;
}

}  // namespace qc
