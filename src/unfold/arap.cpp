#include "unfold/arap.h"

#include <algorithm>
#include <cmath>

#include "core/deadline.h"
#include "core/errors.h"
#include "unfold/piece.h"
#include "unfold/sparse_solver.h"

namespace qc {

std::vector<Vec2> arap(const Mesh& mesh, const std::vector<Vec2>& initial,
                       const ArapOptions& options, ArapReport* report) {
  const unfold_detail::DiskPiece piece = unfold_detail::make_holed_piece(mesh);
  const int nv = piece.vertex_count;
  const std::size_t nf = mesh.F.size();
  if (static_cast<int>(initial.size()) != nv)
    throw SolverError("arap: the initial map needs one 2D position per vertex");

  // Each triangle in its own plane: x0 = 0, x1 on the x axis, x2 above it. Edge k is the one
  // opposite corner k, from corner k+1 to corner k+2; ex[f][k] is its vector.
  std::vector<std::array<Vec2, 3>> ex(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const Vec3& p0 = mesh.V[mesh.F[f][0]];
    const Vec3 e1 = mesh.V[mesh.F[f][1]] - p0, e2 = mesh.V[mesh.F[f][2]] - p0;
    const double l1 = norm(e1);
    const Vec2 x1{l1, 0}, x2{dot(e1, e2) / l1, norm(cross(e1, e2)) / l1};
    const std::array<Vec2, 3> x{Vec2{0, 0}, x1, x2};
    for (int k = 0; k < 3; ++k) {
      const Vec2& a = x[(k + 1) % 3];
      const Vec2& b = x[(k + 2) % 3];
      ex[f][k] = {a[0] - b[0], a[1] - b[1]};
    }
  }

  // Global matrix: the cotangent Laplacian with weights cot θ (the ½ of E cancels), the held
  // vertices (every boundary loop but the released vertices, or one boundary vertex) fixed.
  std::vector<char> held(nv, 0);
  if (options.hold_boundary) {
    for (int b : piece.boundary) held[b] = 1;
    for (const auto& hole : piece.holes)
      for (int b : hole) held[b] = 1;
    for (int v : options.released)
      if (v >= 0 && v < nv) held[v] = 0;
  }
  if (std::find(held.begin(), held.end(), 1) == held.end()) held[piece.boundary[0]] = 1;
  std::vector<int> index(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (!held[v]) index[v] = n++;
  if (n == 0) return initial;
  unfold_detail::Triplets t;
  t.reserve(nf * 9);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int ri = index[mesh.F[f][(k + 1) % 3]], rj = index[mesh.F[f][(k + 2) % 3]];
      const double w = piece.cot[f][k];
      if (ri >= 0) t.add(ri, ri, w);
      if (rj >= 0) t.add(rj, rj, w);
      if (ri >= 0 && rj >= 0) t.add(ri, rj, -w);
    }
  unfold_detail::SpdSolver solver;
  solver.compute(n, t.rows, t.cols, t.values);

  std::vector<Vec2> uv = initial;
  std::vector<std::array<double, 2>> rot(nf);  // cos, sin per triangle
  std::vector<double> rhs(static_cast<std::size_t>(2) * n);
  // Local step: best rotations for the current positions; returns the energy with them.
  auto local = [&]() {
    double energy = 0;
    for (std::size_t f = 0; f < nf; ++f) {
      std::array<Vec2, 3> eu;
      double s00 = 0, s01 = 0, s10 = 0, s11 = 0;
      for (int k = 0; k < 3; ++k) {
        const Vec2& a = uv[mesh.F[f][(k + 1) % 3]];
        const Vec2& b = uv[mesh.F[f][(k + 2) % 3]];
        eu[k] = {a[0] - b[0], a[1] - b[1]};
        const double w = piece.cot[f][k];
        s00 += w * eu[k][0] * ex[f][k][0], s01 += w * eu[k][0] * ex[f][k][1];
        s10 += w * eu[k][1] * ex[f][k][0], s11 += w * eu[k][1] * ex[f][k][1];
      }
      // argmax over rotations R of tr(Rᵀ S): angle atan2(S10 − S01, S00 + S11).
      const double angle = std::atan2(s10 - s01, s00 + s11);
      const double c = std::cos(angle), s = std::sin(angle);
      rot[f] = {c, s};
      for (int k = 0; k < 3; ++k) {
        const double rx = c * ex[f][k][0] - s * ex[f][k][1];
        const double ry = s * ex[f][k][0] + c * ex[f][k][1];
        const double dx = eu[k][0] - rx, dy = eu[k][1] - ry;
        energy += 0.5 * piece.cot[f][k] * (dx * dx + dy * dy);
      }
    }
    return energy;
  };
  // Global step: L u = Σ cot θ R_t (x_i − x_j) over the half-edges at i.
  auto global = [&]() {
    std::fill(rhs.begin(), rhs.end(), 0.0);
    for (std::size_t f = 0; f < nf; ++f) {
      const double c = rot[f][0], s = rot[f][1];
      for (int k = 0; k < 3; ++k) {
        const int i = mesh.F[f][(k + 1) % 3], j = mesh.F[f][(k + 2) % 3];
        const double w = piece.cot[f][k];
        const double rx = w * (c * ex[f][k][0] - s * ex[f][k][1]);
        const double ry = w * (s * ex[f][k][0] + c * ex[f][k][1]);
        if (index[i] >= 0) rhs[index[i]] += rx, rhs[n + index[i]] += ry;
        if (index[j] >= 0) rhs[index[j]] -= rx, rhs[n + index[j]] -= ry;
        // Couplings to held vertices move to the right-hand side.
        if (index[i] >= 0 && index[j] < 0)
          rhs[index[i]] += w * uv[j][0], rhs[n + index[i]] += w * uv[j][1];
        if (index[j] >= 0 && index[i] < 0)
          rhs[index[j]] += w * uv[i][0], rhs[n + index[j]] += w * uv[i][1];
      }
    }
    solver.solve(rhs, 2);
    for (int v = 0; v < nv; ++v)
      if (index[v] >= 0) uv[v] = {rhs[index[v]], rhs[n + index[v]]};
  };

  double energy = local();
  ArapReport r;
  r.initial_energy = energy;
  // An exact isometry has E = 0 up to rounding; stop there too (scale: the 3D area).
  double area = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const Vec3& p0 = mesh.V[mesh.F[f][0]];
    area += 0.5 * norm(cross(mesh.V[mesh.F[f][1]] - p0, mesh.V[mesh.F[f][2]] - p0));
  }
  const double floor = 1e-24 * area;
  for (int it = 0; it < options.max_iterations && energy > floor; ++it) {
    check_deadline("unfold");
    global();
    const double next = local();
    ++r.iterations;
    const double drop = energy - next;
    energy = next;
    if (drop <= options.relative_tolerance * energy) break;
  }
  r.energy = energy;
  for (const Vec2& q : uv)
    if (!std::isfinite(q[0]) || !std::isfinite(q[1]))
      throw SolverError("arap: the solution is not finite");
  unfold_detail::align_rigidly(uv);
  if (report) *report = r;
  return uv;
}

}  // namespace qc
