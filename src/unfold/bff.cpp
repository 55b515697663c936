#include "unfold/bff.h"

#include <cmath>
#include <numbers>

#include "core/errors.h"
#include "unfold/piece.h"
#include "unfold/sparse_solver.h"

namespace qc {

using unfold_detail::DiskPiece;

namespace {

struct Coupling {
  int interior, boundary;
  double w;
};

/// The first step of BFF: the interior log scale factors of the conformal flattening with
/// u = 0 on the boundary, and what the later steps reuse.
struct ScaleFactors {
  std::vector<int> index;          ///< #V: interior unknown of a vertex, −1 on the boundary
  int ni = 0;                      ///< number of interior vertices
  std::vector<double> angle_sum;   ///< #V: Σ of the 3D corner angles
  std::vector<Coupling> coupling;  ///< L_IB as a list
  std::vector<double> u;           ///< ni interior scale factors
};

ScaleFactors solve_scale_factors(const Mesh& mesh, const DiskPiece& piece,
                                 unfold_detail::SpdSolver& solver) {
  const int nv = piece.vertex_count;
  const double pi = std::numbers::pi;
  ScaleFactors sf;
  // Interior unknowns, numbered in vertex order.
  sf.index.assign(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (piece.boundary_index[v] < 0) sf.index[v] = sf.ni++;

  // Angle sums; the discrete curvature is 2π − Σθ inside and π − Σθ on the boundary.
  sf.angle_sum.assign(nv, 0.0);
  for (std::size_t f = 0; f < mesh.F.size(); ++f)
    for (int k = 0; k < 3; ++k) sf.angle_sum[mesh.F[f][k]] += piece.angle[f][k];

  // L_II (cotangent Laplacian, positive semidefinite sign) and the coupling L_IB as a list.
  unfold_detail::Triplets t;
  t.reserve(mesh.F.size() * 9);
  for (std::size_t f = 0; f < mesh.F.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F[f][(k + 1) % 3], j = mesh.F[f][(k + 2) % 3];
      const double w = 0.5 * piece.cot[f][k];
      const int ri = sf.index[i], rj = sf.index[j];
      if (ri >= 0) t.add(ri, ri, w);
      if (rj >= 0) t.add(rj, rj, w);
      if (ri >= 0 && rj >= 0) {
        t.add(ri, rj, -w);
      } else if (ri >= 0) {
        sf.coupling.push_back({ri, j, w});
      } else if (rj >= 0) {
        sf.coupling.push_back({rj, i, w});
      }
    }

  sf.u.assign(sf.ni, 0.0);
  if (sf.ni > 0) {
    solver.compute(sf.ni, t.rows, t.cols, t.values);
    // Flat target: K̃ = K + L u = 0 inside, with u = 0 on the boundary.
    for (int v = 0; v < nv; ++v)
      if (sf.index[v] >= 0) sf.u[sf.index[v]] = -(2 * pi - sf.angle_sum[v]);
    solver.solve(sf.u);
  }
  return sf;
}

}  // namespace

std::vector<double> bff_scale_factors(const Mesh& mesh) {
  const DiskPiece piece = unfold_detail::make_disk_piece(mesh);
  unfold_detail::SpdSolver solver;
  const ScaleFactors sf = solve_scale_factors(mesh, piece, solver);
  std::vector<double> u(piece.vertex_count, 0.0);
  for (int v = 0; v < piece.vertex_count; ++v)
    if (sf.index[v] >= 0) u[v] = sf.u[sf.index[v]];
  return u;
}

std::vector<Vec2> bff(const Mesh& mesh, const BffOptions& options) {
  const DiskPiece piece = unfold_detail::make_disk_piece(mesh);
  const int nv = piece.vertex_count;
  const int nb = static_cast<int>(piece.boundary.size());
  const double pi = std::numbers::pi;
  unfold_detail::SpdSolver solver;
  const ScaleFactors sf = solve_scale_factors(mesh, piece, solver);
  const std::vector<int>& index = sf.index;
  const int ni = sf.ni;
  const std::vector<double>& angle_sum = sf.angle_sum;
  const std::vector<Coupling>& coupling = sf.coupling;
  const std::vector<double>& u = sf.u;

  // Target turning angles k̃_b = k_b + (L u)_b; with u_B = 0 only the interior neighbours count:
  // (L u)_b = −Σ_j w_bj u_j.
  std::vector<double> turn(nb);
  for (int s = 0; s < nb; ++s) turn[s] = pi - angle_sum[piece.boundary[s]];
  for (const Coupling& c : coupling) turn[piece.boundary_index[c.boundary]] -= c.w * u[c.interior];

  // Edge s runs from boundary[s] to boundary[s+1] with its 3D length; its tangent angle is the
  // sum of the turns at boundary[1..s]. The turns add up to 2π (discrete Gauss–Bonnet), so the
  // tangent comes back to itself; the positions close only up to discretisation error.
  std::vector<double> len(nb), phi(nb);
  double total = 0;
  for (int s = 0; s < nb; ++s) {
    len[s] = distance(mesh.V[piece.boundary[s]], mesh.V[piece.boundary[(s + 1) % nb]]);
    total += len[s];
    phi[s] = s == 0 ? 0.0 : phi[s - 1] + turn[s];
  }
  // Close the polygon, lengths fixed: Newton steps δφ of least Σ ℓ_s δφ_s² with
  // Σ ℓ_s T⊥_s δφ_s = −r, r = Σ ℓ_s T_s the gap. The minimiser is δφ_s = T⊥_s · μ with
  // (Σ ℓ_s T⊥_s T⊥_sᵀ) μ = −r.
  bool closed = false;
  for (int it = 0; it <= options.max_closure_iterations; ++it) {
    double rx = 0, ry = 0, a = 0, b = 0, c = 0;
    for (int s = 0; s < nb; ++s) {
      const double cs = std::cos(phi[s]), sn = std::sin(phi[s]);
      rx += len[s] * cs, ry += len[s] * sn;
      // T⊥ = (−sin, cos)
      a += len[s] * sn * sn, b += -len[s] * sn * cs, c += len[s] * cs * cs;
    }
    if (std::hypot(rx, ry) <= options.closure_tolerance * total) {
      closed = true;
      break;
    }
    if (it == options.max_closure_iterations) break;
    const double det = a * c - b * b;
    if (!(std::abs(det) > 0)) break;
    const double mx = (-c * rx + b * ry) / det, my = (b * rx - a * ry) / det;
    for (int s = 0; s < nb; ++s) phi[s] += -std::sin(phi[s]) * mx + std::cos(phi[s]) * my;
  }
  if (!closed) throw SolverError("bff: the boundary curve with the 3D edge lengths does not close");

  std::vector<Vec2> uv(nv, Vec2{0, 0});
  {
    Vec2 p{0, 0};
    for (int s = 0; s < nb; ++s) {
      uv[piece.boundary[s]] = p;
      p = {p[0] + len[s] * std::cos(phi[s]), p[1] + len[s] * std::sin(phi[s])};
    }
  }
  if (ni > 0) {
    // Harmonic extension of both coordinates: L_II x_I = −L_IB x_B = Σ w x_b.
    std::vector<double> xy(static_cast<std::size_t>(2) * ni, 0.0);
    for (const Coupling& c : coupling) {
      xy[c.interior] += c.w * uv[c.boundary][0];
      xy[ni + c.interior] += c.w * uv[c.boundary][1];
    }
    solver.solve(xy, 2);
    for (int v = 0; v < nv; ++v)
      if (index[v] >= 0) uv[v] = {xy[index[v]], xy[ni + index[v]]};
  }
  for (const Vec2& q : uv)
    if (!std::isfinite(q[0]) || !std::isfinite(q[1]))
      throw SolverError("bff: the solution is not finite");
  unfold_detail::align_rigidly(uv);
  return uv;
}

}  // namespace qc
