#include "unfold/lscm.h"

#include <cmath>

#include "core/errors.h"
#include "unfold/piece.h"
#include "unfold/sparse_solver.h"

namespace qc {
namespace unfold_detail {

namespace {

/// Two boundary vertices far apart in 3D: the farthest from the first boundary vertex, then the
/// farthest from that one.
std::array<int, 2> far_boundary_pair(const Mesh& mesh, const DiskPiece& piece) {
  auto farthest = [&](int from) {
    int best = piece.boundary[0];
    double d_best = -1;
    for (int v : piece.boundary) {
      const double d = distance(mesh.V[v], mesh.V[from]);
      if (d > d_best) d_best = d, best = v;
    }
    return best;
  };
  const int a = farthest(piece.boundary[0]);
  return {a, farthest(a)};
}

}  // namespace

std::vector<Vec2> conformal_map(const Mesh& mesh, const DiskPiece& piece,
                                const std::vector<std::array<double, 3>>& cot) {
  const int nv = piece.vertex_count;
  const auto [pa, pb] = far_boundary_pair(mesh, piece);
  const double d = distance(mesh.V[pa], mesh.V[pb]);
  // Unknowns: u and v of each free vertex, interleaved; pinned vertices get -1.
  std::vector<int> index(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (v != pa && v != pb) index[v] = n++;
  const std::array<Vec2, 2> pin_pos{Vec2{0, 0}, Vec2{d, 0}};
  auto pinned = [&](int v) -> const Vec2& { return pin_pos[v == pa ? 0 : 1]; };

  // x = (u; v), E_C = ½ xᵀ L_C x with L_C = [L, −½B; −½Bᵀ, L], L the cotangent Laplacian
  // (L_ij = −w_ij, w_ij = ½ Σ cot of the opposite angles) and B_ij = 1, B_ji = −1 for each
  // boundary edge i -> j, so that ½ uᵀ B v is the signed area enclosed by the boundary.
  Triplets t;
  t.reserve(mesh.F.size() * 18 + piece.boundary.size() * 4);
  std::vector<double> rhs(static_cast<std::size_t>(2) * n, 0.0);
  // Adds a to L_C at (variable c of vertex i, variable e of vertex j), c, e ∈ {0 = u, 1 = v};
  // only called with the pair ordered so each symmetric entry is added once.
  auto entry = [&](int i, int c, int j, int e, double a) {
    const int ri = index[i], rj = index[j];
    if (ri >= 0 && rj >= 0) {
      t.add(2 * ri + c, 2 * rj + e, a);
    } else if (ri >= 0) {
      rhs[2 * ri + c] -= a * pinned(j)[e];
    }
  };
  for (std::size_t f = 0; f < mesh.F.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F[f][(k + 1) % 3], j = mesh.F[f][(k + 2) % 3];
      const double w = 0.5 * cot[f][k];
      for (int c = 0; c < 2; ++c) {
        entry(i, c, i, c, w);
        entry(j, c, j, c, w);
        // Off-diagonal: both (i, j) and (j, i) feed right-hand sides, but the matrix needs the
        // pair once.
        if (index[i] >= 0 && index[j] >= 0) {
          t.add(2 * index[i] + c, 2 * index[j] + c, -w);
        } else {
          entry(i, c, j, c, -w);
          entry(j, c, i, c, -w);
        }
      }
    }
  const std::size_t nb = piece.boundary.size();
  for (std::size_t s = 0; s < nb; ++s) {
    const int i = piece.boundary[s], j = piece.boundary[(s + 1) % nb];
    // −½ at (u_i, v_j) and +½ at (u_j, v_i), with their mirrors (v_j, u_i), (v_i, u_j).
    if (index[i] >= 0 && index[j] >= 0) {
      t.add(2 * index[i], 2 * index[j] + 1, -0.5);
      t.add(2 * index[j], 2 * index[i] + 1, 0.5);
    } else {
      entry(i, 0, j, 1, -0.5);
      entry(j, 1, i, 0, -0.5);
      entry(j, 0, i, 1, 0.5);
      entry(i, 1, j, 0, 0.5);
    }
  }
  SpdSolver solver;
  solver.compute(2 * n, t.rows, t.cols, t.values);
  solver.solve(rhs);
  std::vector<Vec2> uv(nv);
  for (int v = 0; v < nv; ++v)
    uv[v] = index[v] < 0 ? pinned(v) : Vec2{rhs[2 * index[v]], rhs[2 * index[v] + 1]};
  for (const Vec2& p : uv)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
      throw SolverError("lscm: the solution is not finite");
  return uv;
}

}  // namespace unfold_detail

std::vector<Vec2> lscm(const Mesh& mesh) {
  const unfold_detail::DiskPiece piece = unfold_detail::make_disk_piece(mesh);
  std::vector<Vec2> uv = unfold_detail::conformal_map(mesh, piece, piece.cot);
  unfold_detail::scale_to_boundary_length(uv, mesh, piece);
  unfold_detail::align_rigidly(uv);
  return uv;
}

}  // namespace qc
