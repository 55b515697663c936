#include "unfold/abf.h"
#include "core/deadline.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/errors.h"
#include "unfold/piece.h"
#include "unfold/sparse_solver.h"

namespace qc {

namespace {

constexpr double kPi = std::numbers::pi;
/// Angles below this (radians) get the weight of this angle, so a needle does not dominate.
constexpr double kMinWeightAngle = 1e-3;

}  // namespace

std::vector<Vec2> abf_plus_plus(const Mesh& mesh, const AbfOptions& options, AbfReport* report) {
  const unfold_detail::DiskPiece piece = unfold_detail::make_disk_piece(mesh);
  const int nv = piece.vertex_count;
  const int nf = static_cast<int>(mesh.F.size());
  const int nc = 3 * nf;

  // Interior vertices carry two constraints each: rows 2i (angle sum) and 2i+1 (wheel).
  std::vector<int> iv(nv, -1);
  int ni = 0;
  for (int v = 0; v < nv; ++v)
    if (piece.boundary_index[v] < 0) iv[v] = ni++;

  // Targets β and weights w = 1/β².
  std::vector<double> angle_sum(nv, 0.0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) angle_sum[mesh.F[f][k]] += piece.angle[f][k];
  std::vector<double> beta(nc), weight(nc);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F[f][k];
      double b = piece.angle[f][k];
      if (iv[v] >= 0) b *= 2 * kPi / angle_sum[v];
      beta[3 * f + k] = b;
      const double bw = std::max(b, kMinWeightAngle);
      weight[3 * f + k] = 1.0 / (bw * bw);
    }

  // Constraint rows a triangle touches: angle sums of its three vertices, then their wheels.
  auto rows_of = [&](int f) {
    std::array<int, 6> r;
    for (int k = 0; k < 3; ++k) {
      const int i = iv[mesh.F[f][k]];
      r[k] = i < 0 ? -1 : 2 * i;
      r[3 + k] = i < 0 ? -1 : 2 * i + 1;
    }
    return r;
  };
  // Pattern of the reduced matrix: the lower triangle of each triangle's 6×6 block.
  unfold_detail::SpdSolver solver;
  std::vector<double> values;
  if (ni > 0) {
    std::vector<int> pr, pc;
    pr.reserve(static_cast<std::size_t>(nf) * 21);
    pc.reserve(static_cast<std::size_t>(nf) * 21);
    for (int f = 0; f < nf; ++f) {
      const auto r = rows_of(f);
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b <= a; ++b)
          if (r[a] >= 0 && r[b] >= 0) pr.push_back(r[a]), pc.push_back(r[b]);
    }
    solver.analyze(2 * ni, pr, pc);
    values.resize(pr.size());
  }

  std::vector<double> alpha = beta;
  std::vector<double> lam_tri(nf, 0.0), lam_vert(static_cast<std::size_t>(2) * ni, 0.0);
  std::vector<double> grad(nc), hess(nc), cot(nc);
  std::vector<double> c_tri(nf), c_vert(static_cast<std::size_t>(2) * ni);

  // Gradient of the Lagrangian, its diagonal Hessian, the constraints; returns the residual.
  auto evaluate = [&]() {
    std::fill(c_vert.begin(), c_vert.end(), 0.0);
    for (int v = 0; v < nv; ++v)
      if (iv[v] >= 0) c_vert[2 * iv[v]] = -2 * kPi;
    double residual = 0;
    for (int f = 0; f < nf; ++f) {
      c_tri[f] = -kPi;
      for (int k = 0; k < 3; ++k) {
        const int c = 3 * f + k;
        const double a = alpha[c], s = std::sin(a);
        cot[c] = std::cos(a) / s;
        c_tri[f] += a;
        // This corner is the "next" corner of the one at F[k+2] (log sin enters that vertex's
        // wheel with +) and the "previous" corner of the one at F[k+1] (with −).
        const int own = iv[mesh.F[f][k]];
        const int plus = iv[mesh.F[f][(k + 2) % 3]], minus = iv[mesh.F[f][(k + 1) % 3]];
        double g = 2 * weight[c] * (a - beta[c]) + lam_tri[f];
        double lam_wheel = 0;
        if (own >= 0) {
          g += lam_vert[2 * own];
          c_vert[2 * own] += a;
        }
        const double log_sin = std::log(s);
        if (plus >= 0) {
          lam_wheel += lam_vert[2 * plus + 1];
          c_vert[2 * plus + 1] += log_sin;
        }
        if (minus >= 0) {
          lam_wheel -= lam_vert[2 * minus + 1];
          c_vert[2 * minus + 1] -= log_sin;
        }
        g += lam_wheel * cot[c];
        grad[c] = g;
        // d²/dα² log sin α = −1/sin² α. Keep the Hessian at least w so the step stays a descent.
        hess[c] = std::max(2 * weight[c] - lam_wheel / (s * s), weight[c]);
        residual = std::max(residual, std::abs(g) / (2 * weight[c]));
      }
      residual = std::max(residual, std::abs(c_tri[f]));
    }
    for (double c : c_vert) residual = std::max(residual, std::abs(c));
    return residual;
  };

  AbfReport rep;
  rep.residual = evaluate();
  std::vector<double> q(nc), y(nc), z(nc), d_alpha(nc), d_tri(nf), mu(nf), inv_sum(nf);
  std::vector<double> rhs(static_cast<std::size_t>(2) * ni);
  // The reduced matrix changes little once the angles are close: after a step with a fresh
  // factorisation the next one reuses it (a simplified Newton step), and reuse goes on while
  // each such step cuts the residual by at least `kReuseContraction`; otherwise the next step
  // factorises anew.
  constexpr double kReuseContraction = 0.25;
  double contraction = 1;
  bool fresh = false;  // the last step had its own factorisation
  while (rep.residual > options.tolerance && rep.iterations < options.max_iterations) {
    check_deadline("unfold");
    const bool refactor = rep.factorizations == 0 || (!fresh && contraction > kReuseContraction);
    fresh = refactor;
    // KKT step: [Λ J1ᵀ J2ᵀ; J1 0 0; J2 0 0] (δα, δλ1, δλ2) = (−∇L, −C_tri, −C_vert).
    // δα = Λ⁻¹(b1 − J1ᵀδλ1 − J2ᵀδλ2); Λ* = J1Λ⁻¹J1ᵀ is diagonal (per triangle). What remains
    // is (J2 P J2ᵀ) δλ2 = J2 y − b3 with P = Λ⁻¹ − Λ⁻¹J1ᵀΛ*⁻¹J1Λ⁻¹, block diagonal per triangle.
    std::size_t slot = 0;
    std::fill(rhs.begin(), rhs.end(), 0.0);
    for (int f = 0; f < nf; ++f) {
      double s = 0, sq = 0;
      std::array<double, 3> dinv;
      for (int k = 0; k < 3; ++k) {
        const int c = 3 * f + k;
        dinv[k] = 1.0 / hess[c];
        q[c] = -grad[c] * dinv[k];
        s += dinv[k];
        sq += q[c];
      }
      inv_sum[f] = 1.0 / s;
      mu[f] = (sq + c_tri[f]) * inv_sum[f];  // (J1 q − b2) / Λ*, b2 = −C_tri
      for (int k = 0; k < 3; ++k) y[3 * f + k] = q[3 * f + k] - mu[f] * dinv[k];
      if (ni == 0) continue;
      // J2 restricted to this triangle: 6 rows × 3 corners.
      std::array<std::array<double, 3>, 6> A{};
      for (int k = 0; k < 3; ++k) {
        A[k][k] = 1;
        A[3 + k][(k + 1) % 3] = cot[3 * f + (k + 1) % 3];
        A[3 + k][(k + 2) % 3] = -cot[3 * f + (k + 2) % 3];
      }
      const auto r = rows_of(f);
      std::array<double, 6> ad;
      for (int a = 0; a < 6; ++a) {
        ad[a] = A[a][0] * dinv[0] + A[a][1] * dinv[1] + A[a][2] * dinv[2];
        if (r[a] >= 0) rhs[r[a]] += A[a][0] * y[3 * f] + A[a][1] * y[3 * f + 1] + A[a][2] * y[3 * f + 2];
      }
      if (!refactor) continue;
      if (!refactor) continue;
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b <= a; ++b)
          if (r[a] >= 0 && r[b] >= 0)
            values[slot++] = A[a][0] * A[b][0] * dinv[0] + A[a][1] * A[b][1] * dinv[1] +
                             A[a][2] * A[b][2] * dinv[2] - ad[a] * ad[b] * inv_sum[f];
    }
    if (ni > 0) {
      for (std::size_t i = 0; i < rhs.size(); ++i) rhs[i] += c_vert[i];  // − b3
      if (refactor) {
        solver.factorize(values);
        ++rep.factorizations;
      }
      solver.solve(rhs);
    }
    // Back substitution: z = Λ⁻¹ J2ᵀ δλ2, δλ1 = Λ*⁻¹(J1(q − z) − b2), δα = q − Λ⁻¹J1ᵀδλ1 − z.
    for (int f = 0; f < nf; ++f) {
      double sum = 0;
      for (int k = 0; k < 3; ++k) {
        const int c = 3 * f + k;
        const int own = iv[mesh.F[f][k]];
        const int plus = iv[mesh.F[f][(k + 2) % 3]], minus = iv[mesh.F[f][(k + 1) % 3]];
        double jt = 0;
        if (own >= 0) jt += rhs[2 * own];
        if (plus >= 0) jt += rhs[2 * plus + 1] * cot[c];
        if (minus >= 0) jt -= rhs[2 * minus + 1] * cot[c];
        z[c] = jt / hess[c];
        sum += q[c] - z[c];
      }
      d_tri[f] = (sum + c_tri[f]) * inv_sum[f];
      for (int k = 0; k < 3; ++k) {
        const int c = 3 * f + k;
        d_alpha[c] = q[c] - d_tri[f] / hess[c] - z[c];
      }
    }
    // Full step unless an angle would leave (0, π).
    double tau = 1;
    for (int halvings = 0;; ++halvings) {
      bool inside = true;
      for (int c = 0; c < nc && inside; ++c) {
        const double a = alpha[c] + tau * d_alpha[c];
        inside = a > 1e-12 && a < kPi - 1e-12;
      }
      if (inside) break;
      if (halvings == 30) throw SolverError("abf: no step keeps the angles inside (0, π)");
      tau *= 0.5;
    }
    for (int c = 0; c < nc; ++c) alpha[c] += tau * d_alpha[c];
    for (int f = 0; f < nf; ++f) lam_tri[f] += tau * d_tri[f];
    for (std::size_t i = 0; i < lam_vert.size(); ++i) lam_vert[i] += tau * rhs[i];
    ++rep.iterations;
    const double before = rep.residual;
    rep.residual = evaluate();
    contraction = rep.residual / before;
    if (!std::isfinite(rep.residual)) throw SolverError("abf: Newton's method diverged");
  }
  rep.converged = rep.residual <= options.tolerance;

  // Lay out real triangles: each triangle's angles moved to sum to π exactly, by the change of
  // least weighted norm (a no-op to the tolerance once converged). A layout system built from
  // angles that do not form triangles need not be positive definite.
  std::vector<std::array<double, 3>> cot3(nf);
  for (int f = 0; f < nf; ++f) {
    const double b2 = beta[3 * f] * beta[3 * f] + beta[3 * f + 1] * beta[3 * f + 1] +
                      beta[3 * f + 2] * beta[3 * f + 2];
    for (int k = 0; k < 3; ++k) {
      const int c = 3 * f + k;
      const double a = alpha[c] - c_tri[f] * beta[c] * beta[c] / b2;
      if (!(a > 0 && a < kPi)) throw SolverError("abf: an angle left (0, π)");
      cot3[f][k] = 1.0 / std::tan(a);
    }
  }
  std::vector<Vec2> uv = unfold_detail::conformal_map(mesh, piece, cot3);
  unfold_detail::scale_to_boundary_length(uv, mesh, piece);
  unfold_detail::align_rigidly(uv);
  if (report) *report = rep;
  return uv;
}

}  // namespace qc
