#include "unfold/abf.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/deadline.h"
#include "core/errors.h"
#include "unfold/piece.h"
#include "unfold/sparse_solver.h"

namespace qc {

namespace {

constexpr double kPi = std::numbers::pi;
/// Angles below this (radians) get the weight of this angle, so a needle does not dominate.
constexpr double kMinWeightAngle = 1e-3;

/// The ABF++ Newton iteration on one disk piece: the angles α (3 per triangle), the Lagrange
/// multipliers of the triangle sums (λ1) and of the interior vertices' angle sums and wheels
/// (λ2), and the factorised reduced system, kept between steps.
class AbfSolver {
 public:
  AbfSolver(const Mesh& mesh, const unfold_detail::DiskPiece& piece)
      : mesh_(mesh),
        piece_(piece),
        nv_(piece.vertex_count),
        nf_(static_cast<int>(mesh.F.size())),
        nc_(3 * nf_) {
    number_interior_vertices();
    set_targets();
    analyze_pattern();
    alpha_ = beta_;
    lam_tri_.assign(nf_, 0.0);
    lam_vert_.assign(static_cast<std::size_t>(2) * ni_, 0.0);
    grad_.resize(nc_), hess_.resize(nc_), cot_.resize(nc_);
    c_tri_.resize(nf_), c_vert_.resize(static_cast<std::size_t>(2) * ni_);
    q_.resize(nc_), y_.resize(nc_), z_.resize(nc_), d_alpha_.resize(nc_);
    d_tri_.resize(nf_), mu_.resize(nf_), inv_sum_.resize(nf_);
    rhs_.resize(static_cast<std::size_t>(2) * ni_);
  }

  /// Gradient of the Lagrangian, its diagonal Hessian and the constraints at the current
  /// angles; returns the residual (radians).
  double evaluate();
  /// Solves the KKT system for the step (d_alpha_, d_tri_, and rhs_ = δλ2); factorises the
  /// reduced matrix anew when `refactor` (else reuses the last factorisation). Returns
  /// whether it factorised (a piece without interior vertices has no reduced system).
  bool newton_step(bool refactor);
  /// The largest step τ ≤ 1 (halving) that keeps every angle inside (0, π).
  /// \throw SolverError when 30 halvings do not
  double step_length() const;
  /// α, λ1, λ2 += τ · step.
  void apply(double tau);
  /// Each triangle's angles moved to sum to π exactly, by the change of least weighted norm
  /// (a no-op to the tolerance once converged), as cotangents for the layout.
  /// \throw SolverError when an angle leaves (0, π)
  std::vector<std::array<double, 3>> triangle_cotangents() const;

 private:
  void number_interior_vertices();
  void set_targets();
  void analyze_pattern();
  /// Constraint rows a triangle touches: angle sums of its three vertices, then their wheels.
  std::array<int, 6> rows_of(int f) const {
    std::array<int, 6> r;
    for (int k = 0; k < 3; ++k) {
      const int i = iv_[mesh_.F[f][k]];
      r[k] = i < 0 ? -1 : 2 * i;
      r[3 + k] = i < 0 ? -1 : 2 * i + 1;
    }
    return r;
  }
  /// Eliminates δα and δλ1 per triangle: q, y, μ and the reduced right-hand side (and, when
  /// `refactor`, the reduced matrix values).
  void assemble_reduced_system(bool refactor);
  /// z = Λ⁻¹ J2ᵀ δλ2, δλ1 = Λ*⁻¹(J1(q − z) − b2), δα = q − Λ⁻¹J1ᵀδλ1 − z.
  void back_substitute();

  const Mesh& mesh_;
  const unfold_detail::DiskPiece& piece_;
  int nv_, nf_, nc_, ni_ = 0;
  std::vector<int> iv_;  // interior vertex number, or -1
  std::vector<double> beta_, weight_, alpha_, lam_tri_, lam_vert_;
  std::vector<double> grad_, hess_, cot_, c_tri_, c_vert_;
  std::vector<double> q_, y_, z_, d_alpha_, d_tri_, mu_, inv_sum_, rhs_;
  unfold_detail::SpdSolver solver_;
  std::vector<double> values_;
};

void AbfSolver::number_interior_vertices() {
  // Interior vertices carry two constraints each: rows 2i (angle sum) and 2i+1 (wheel).
  iv_.assign(nv_, -1);
  for (int v = 0; v < nv_; ++v)
    if (piece_.boundary_index[v] < 0) iv_[v] = ni_++;
}

void AbfSolver::set_targets() {
  // Targets β (interior angle sums scaled to 2π) and weights w = 1/β².
  std::vector<double> angle_sum(nv_, 0.0);
  for (int f = 0; f < nf_; ++f)
    for (int k = 0; k < 3; ++k) angle_sum[mesh_.F[f][k]] += piece_.angle[f][k];
  beta_.resize(nc_), weight_.resize(nc_);
  for (int f = 0; f < nf_; ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh_.F[f][k];
      double b = piece_.angle[f][k];
      if (iv_[v] >= 0) b *= 2 * kPi / angle_sum[v];
      beta_[3 * f + k] = b;
      const double bw = std::max(b, kMinWeightAngle);
      weight_[3 * f + k] = 1.0 / (bw * bw);
    }
}

void AbfSolver::analyze_pattern() {
  // Pattern of the reduced matrix: the lower triangle of each triangle's 6×6 block.
  if (ni_ == 0) return;
  std::vector<int> pr, pc;
  pr.reserve(static_cast<std::size_t>(nf_) * 21);
  pc.reserve(static_cast<std::size_t>(nf_) * 21);
  for (int f = 0; f < nf_; ++f) {
    const auto r = rows_of(f);
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b <= a; ++b)
        if (r[a] >= 0 && r[b] >= 0) pr.push_back(r[a]), pc.push_back(r[b]);
  }
  solver_.analyze(2 * ni_, pr, pc);
  values_.resize(pr.size());
}

double AbfSolver::evaluate() {
  std::fill(c_vert_.begin(), c_vert_.end(), 0.0);
  for (int v = 0; v < nv_; ++v)
    if (iv_[v] >= 0) c_vert_[2 * iv_[v]] = -2 * kPi;
  double residual = 0;
  for (int f = 0; f < nf_; ++f) {
    c_tri_[f] = -kPi;
    for (int k = 0; k < 3; ++k) {
      const int c = 3 * f + k;
      const double a = alpha_[c], s = std::sin(a);
      cot_[c] = std::cos(a) / s;
      c_tri_[f] += a;
      // This corner is the "next" corner of the one at F[k+2] (log sin enters that vertex's
      // wheel with +) and the "previous" corner of the one at F[k+1] (with −).
      const int own = iv_[mesh_.F[f][k]];
      const int plus = iv_[mesh_.F[f][(k + 2) % 3]], minus = iv_[mesh_.F[f][(k + 1) % 3]];
      double g = 2 * weight_[c] * (a - beta_[c]) + lam_tri_[f];
      double lam_wheel = 0;
      if (own >= 0) {
        g += lam_vert_[2 * own];
        c_vert_[2 * own] += a;
      }
      const double log_sin = std::log(s);
      if (plus >= 0) {
        lam_wheel += lam_vert_[2 * plus + 1];
        c_vert_[2 * plus + 1] += log_sin;
      }
      if (minus >= 0) {
        lam_wheel -= lam_vert_[2 * minus + 1];
        c_vert_[2 * minus + 1] -= log_sin;
      }
      g += lam_wheel * cot_[c];
      grad_[c] = g;
      // d²/dα² log sin α = −1/sin² α. Keep the Hessian at least w so the step stays a descent.
      hess_[c] = std::max(2 * weight_[c] - lam_wheel / (s * s), weight_[c]);
      residual = std::max(residual, std::abs(g) / (2 * weight_[c]));
    }
    residual = std::max(residual, std::abs(c_tri_[f]));
  }
  for (double c : c_vert_) residual = std::max(residual, std::abs(c));
  return residual;
}

void AbfSolver::assemble_reduced_system(bool refactor) {
  // KKT step: [Λ J1ᵀ J2ᵀ; J1 0 0; J2 0 0] (δα, δλ1, δλ2) = (−∇L, −C_tri, −C_vert).
  // δα = Λ⁻¹(b1 − J1ᵀδλ1 − J2ᵀδλ2); Λ* = J1Λ⁻¹J1ᵀ is diagonal (per triangle). What remains
  // is (J2 P J2ᵀ) δλ2 = J2 y − b3 with P = Λ⁻¹ − Λ⁻¹J1ᵀΛ*⁻¹J1Λ⁻¹, block diagonal per triangle.
  std::size_t slot = 0;
  std::fill(rhs_.begin(), rhs_.end(), 0.0);
  for (int f = 0; f < nf_; ++f) {
    double s = 0, sq = 0;
    std::array<double, 3> dinv;
    for (int k = 0; k < 3; ++k) {
      const int c = 3 * f + k;
      dinv[k] = 1.0 / hess_[c];
      q_[c] = -grad_[c] * dinv[k];
      s += dinv[k];
      sq += q_[c];
    }
    inv_sum_[f] = 1.0 / s;
    mu_[f] = (sq + c_tri_[f]) * inv_sum_[f];  // (J1 q − b2) / Λ*, b2 = −C_tri
    for (int k = 0; k < 3; ++k) y_[3 * f + k] = q_[3 * f + k] - mu_[f] * dinv[k];
    if (ni_ == 0) continue;
    // J2 restricted to this triangle: 6 rows × 3 corners.
    std::array<std::array<double, 3>, 6> A{};
    for (int k = 0; k < 3; ++k) {
      A[k][k] = 1;
      A[3 + k][(k + 1) % 3] = cot_[3 * f + (k + 1) % 3];
      A[3 + k][(k + 2) % 3] = -cot_[3 * f + (k + 2) % 3];
    }
    const auto r = rows_of(f);
    std::array<double, 6> ad;
    for (int a = 0; a < 6; ++a) {
      ad[a] = A[a][0] * dinv[0] + A[a][1] * dinv[1] + A[a][2] * dinv[2];
      if (r[a] >= 0)
        rhs_[r[a]] += A[a][0] * y_[3 * f] + A[a][1] * y_[3 * f + 1] + A[a][2] * y_[3 * f + 2];
    }
    if (!refactor) continue;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b <= a; ++b)
        if (r[a] >= 0 && r[b] >= 0)
          values_[slot++] = A[a][0] * A[b][0] * dinv[0] + A[a][1] * A[b][1] * dinv[1] +
                            A[a][2] * A[b][2] * dinv[2] - ad[a] * ad[b] * inv_sum_[f];
  }
}

bool AbfSolver::newton_step(bool refactor) {
  assemble_reduced_system(refactor);
  if (ni_ > 0) {
    for (std::size_t i = 0; i < rhs_.size(); ++i) rhs_[i] += c_vert_[i];  // − b3
    if (refactor) solver_.factorize(values_);
    solver_.solve(rhs_);
  }
  back_substitute();
  return refactor && ni_ > 0;
}

void AbfSolver::back_substitute() {
  for (int f = 0; f < nf_; ++f) {
    double sum = 0;
    for (int k = 0; k < 3; ++k) {
      const int c = 3 * f + k;
      const int own = iv_[mesh_.F[f][k]];
      const int plus = iv_[mesh_.F[f][(k + 2) % 3]], minus = iv_[mesh_.F[f][(k + 1) % 3]];
      double jt = 0;
      if (own >= 0) jt += rhs_[2 * own];
      if (plus >= 0) jt += rhs_[2 * plus + 1] * cot_[c];
      if (minus >= 0) jt -= rhs_[2 * minus + 1] * cot_[c];
      z_[c] = jt / hess_[c];
      sum += q_[c] - z_[c];
    }
    d_tri_[f] = (sum + c_tri_[f]) * inv_sum_[f];
    for (int k = 0; k < 3; ++k) {
      const int c = 3 * f + k;
      d_alpha_[c] = q_[c] - d_tri_[f] / hess_[c] - z_[c];
    }
  }
}

double AbfSolver::step_length() const {
  // Full step unless an angle would leave (0, π).
  double tau = 1;
  for (int halvings = 0;; ++halvings) {
    bool inside = true;
    for (int c = 0; c < nc_ && inside; ++c) {
      const double a = alpha_[c] + tau * d_alpha_[c];
      inside = a > 1e-12 && a < kPi - 1e-12;
    }
    if (inside) return tau;
    if (halvings == 30) throw SolverError("abf: no step keeps the angles inside (0, π)");
    tau *= 0.5;
  }
}

void AbfSolver::apply(double tau) {
  for (int c = 0; c < nc_; ++c) alpha_[c] += tau * d_alpha_[c];
  for (int f = 0; f < nf_; ++f) lam_tri_[f] += tau * d_tri_[f];
  for (std::size_t i = 0; i < lam_vert_.size(); ++i) lam_vert_[i] += tau * rhs_[i];
}

std::vector<std::array<double, 3>> AbfSolver::triangle_cotangents() const {
  // A layout system built from angles that do not form triangles need not be positive definite.
  std::vector<std::array<double, 3>> cot3(nf_);
  for (int f = 0; f < nf_; ++f) {
    const double b2 = beta_[3 * f] * beta_[3 * f] + beta_[3 * f + 1] * beta_[3 * f + 1] +
                      beta_[3 * f + 2] * beta_[3 * f + 2];
    for (int k = 0; k < 3; ++k) {
      const int c = 3 * f + k;
      const double a = alpha_[c] - c_tri_[f] * beta_[c] * beta_[c] / b2;
      if (!(a > 0 && a < kPi)) throw SolverError("abf: an angle left (0, π)");
      cot3[f][k] = 1.0 / std::tan(a);
    }
  }
  return cot3;
}

}  // namespace

std::vector<Vec2> abf_plus_plus(const Mesh& mesh, const AbfOptions& options, AbfReport* report) {
  const unfold_detail::DiskPiece piece = unfold_detail::make_disk_piece(mesh);
  AbfSolver solver(mesh, piece);
  AbfReport rep;
  rep.residual = solver.evaluate();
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
    rep.factorizations += solver.newton_step(refactor);
    solver.apply(solver.step_length());
    ++rep.iterations;
    const double before = rep.residual;
    rep.residual = solver.evaluate();
    contraction = rep.residual / before;
    if (!std::isfinite(rep.residual)) throw SolverError("abf: Newton's method diverged");
  }
  rep.converged = rep.residual <= options.tolerance;
  // Lay out real triangles from the angles.
  std::vector<Vec2> uv = unfold_detail::conformal_map(mesh, piece, solver.triangle_cotangents());
  unfold_detail::scale_to_boundary_length(uv, mesh, piece);
  unfold_detail::align_rigidly(uv);
  if (report) *report = rep;
  return uv;
}

}  // namespace qc
