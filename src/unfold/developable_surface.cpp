#include "unfold/developable_surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "core/deadline.h"
#include "core/errors.h"
#include "unfold/piece.h"
#include "unfold/sparse_solver.h"

namespace qc {
namespace {

/// The least cotangent weight of an edge in the smoothness term: an obtuse angle would otherwise
/// give a negative one.
constexpr double kLeastCotangent = 1e-2;

/// Rounds over which ‖K‖² must fall by a tenth, or the rounds stop: the piece will not become
/// developable that way (a cone point its outline holds needs a dart).
constexpr std::size_t kStallRounds = 6;

/// A round whose least damped step lowers ‖K‖² by less than kConeGain of it and is refused only
/// for closing a corner below the least angle shows the rounds pressing on a cone point the
/// outline holds: the steps the angle bound lets through gain less still
/// (DevelopableOptions::cone_rounds).
constexpr double kConeGain = 0.1;

/// Damped solves tried per round before it gives up.
constexpr int kDampingTries = 12;

double corner_angle(const Vec3& o, const Vec3& a, const Vec3& b) {
  const Vec3 e1 = a - o, e2 = b - o;
  return std::atan2(norm(cross(e1, e2)), dot(e1, e2));
}

/// ∂θ/∂a and ∂θ/∂b for the angle θ at corner o of triangle (o, a, b) (the one at o is minus
/// their sum). Zero vectors for a degenerate triangle.
void angle_gradients(const Vec3& o, const Vec3& a, const Vec3& b, Vec3& da, Vec3& db) {
  const Vec3 e1 = a - o, e2 = b - o;
  const Vec3 nrm = cross(e1, e2);
  const double l = norm(nrm), l1 = dot(e1, e1), l2 = dot(e2, e2);
  if (!(l > 0) || !(l1 > 0) || !(l2 > 0)) {
    da = db = Vec3{0, 0, 0};
    return;
  }
  const Vec3 n = (1 / l) * nrm;
  // n × e1 turns e1 towards b: moving a that way closes the angle; n × e2 turns e2 away from a:
  // moving b that way opens it.
  da = (-1 / l1) * cross(n, e1);
  db = (1 / l2) * cross(n, e2);
}

double largest_abs(const std::vector<double>& v) {
  double m = 0;
  for (double a : v) m = std::max(m, std::abs(a));
  return m;
}

double sum_of_squares(const std::vector<double>& v) {
  double s = 0;
  for (double a : v) s += a * a;
  return s;
}

/// The rounds of developable_surface for one piece: its interior vertices (index ≥ 0), their
/// angle defects, and the smoothness term, kept between the rounds.
class DefectSolver {
 public:
  DefectSolver(const Mesh& mesh, const DevelopableOptions& options)
      : mesh_(mesh), options_(options), piece_(unfold_detail::make_disk_piece(mesh)), x_(mesh.V) {
    index_.assign(piece_.vertex_count, -1);
    for (int v = 0; v < piece_.vertex_count; ++v)
      if (piece_.boundary_index[v] < 0) index_[v] = n_++;
    double least = 0;
    k_ = defects(x_, &least);
    min_angle_ = options.least_angle_share * least;
    smoothness_term();
  }

  int interior() const { return n_; }
  const std::vector<Vec3>& positions() const { return x_; }
  double largest_defect() const { return largest_abs(k_); }

  /// Rounds with `dof` unknowns per vertex (1: along its normal; 3: free) until the defects
  /// are within tolerance, the rounds stall or a vertex moves too far (gave_up). Returns whether
  /// more rounds could still help (stalled, or out of rounds).
  bool run(int dof, int max_rounds, DevelopableReport& r) {
    unfold_detail::SpdSolver solver;
    bool analyzed = false;
    double mu = -1;
    std::vector<double> merits{sum_of_squares(k_)};
    const bool last_phase = dof == 1 && n_ > options_.max_free_vertices;
    int cone_rounds = 0;
    for (int it = 0; it < max_rounds; ++it) {
      if (largest_defect() <= options_.defect_tolerance) return false;
      check_deadline("unfold");
      ++r.iterations;
      bool at_cone = false;
      if (!round(dof, solver, analyzed, mu, at_cone)) return true;
      merits.push_back(sum_of_squares(k_));
      if (moved_too_far()) {
        r.gave_up = true;
        return false;
      }
      cone_rounds = at_cone ? cone_rounds + 1 : 0;
      if (last_phase && options_.cone_rounds > 0 && cone_rounds >= options_.cone_rounds) {
        r.cone = true;
        return true;
      }
      if (merits.size() > kStallRounds &&
          merits.back() > 0.9 * merits[merits.size() - 1 - kStallRounds])
        return true;
    }
    return largest_defect() > options_.defect_tolerance;
  }

 private:
  /// K_v = 2π − Σ θ at the interior vertices, in index order; with `least`, also the smallest
  /// corner of any triangle (from the same angles, measured once).
  std::vector<double> defects(const std::vector<Vec3>& x, double* least = nullptr) const {
    std::vector<double> k(n_, 2 * M_PI);
    double m = M_PI;
    for (const Tri& t : mesh_.F)
      for (int c = 0; c < 3; ++c) {
        const int row = index_[t[c]];
        if (row < 0 && !least) continue;
        const double a = corner_angle(x[t[c]], x[t[(c + 1) % 3]], x[t[(c + 2) % 3]]);
        if (row >= 0) k[row] -= a;
        m = std::min(m, a);
      }
    if (least) *least = m;
    return k;
  }

  bool moved_too_far() const {
    if (!std::isfinite(options_.max_displacement)) return false;
    for (std::size_t v = 0; v < x_.size(); ++v)
      if (distance(x_[v], mesh_.V[v]) > options_.max_displacement) return true;
    return false;
  }

  /// The model's cotangent Laplacian on the interior (weights at least kLeastCotangent), so that
  /// a step bends regions rather than single vertices.
  void smoothness_term() {
    for (std::size_t f = 0; f < mesh_.F.size(); ++f)
      for (int c = 0; c < 3; ++c) {
        const int i = index_[mesh_.F[f][(c + 1) % 3]], j = index_[mesh_.F[f][(c + 2) % 3]];
        const double w = std::max(kLeastCotangent, piece_.cot[f][c]);
        if (i >= 0) lap_.add(i, i, w), lap_trace_ += w;
        if (j >= 0) lap_.add(j, j, w), lap_trace_ += w;
        if (i >= 0 && j >= 0) lap_.add(std::min(i, j), std::max(i, j), -w);
      }
  }

  /// The directions each interior vertex moves in: its normal (dof 1) or x, y, z (dof 3).
  std::vector<std::array<Vec3, 3>> directions(int dof) const {
    std::vector<std::array<Vec3, 3>> basis(n_);
    if (dof == 3) {
      for (auto& b : basis) b = {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
      return basis;
    }
    std::vector<Vec3> normal(n_, Vec3{0, 0, 0});
    for (const Tri& t : mesh_.F) {
      const Vec3 fn = cross(x_[t[1]] - x_[t[0]], x_[t[2]] - x_[t[0]]);
      for (int v : t)
        if (index_[v] >= 0) normal[index_[v]] = normal[index_[v]] + fn;
    }
    for (int p = 0; p < n_; ++p) basis[p][0] = (1 / std::max(norm(normal[p]), 1e-300)) * normal[p];
    return basis;
  }

  /// rows[v]: (p, the derivatives of K_v along p's directions) for each interior p that K_v
  /// depends on.
  std::vector<std::vector<std::pair<int, Vec3>>> defect_jacobian(
      const std::vector<std::array<Vec3, 3>>& basis, int dof) const {
    std::vector<std::vector<std::pair<int, Vec3>>> rows(n_);
    auto add = [&](int row, int p, const Vec3& g) {
      Vec3 gb{0, 0, 0};
      for (int d = 0; d < dof; ++d) gb[d] = dot(g, basis[p][d]);
      for (auto& [q, v] : rows[row])
        if (q == p) {
          v = v + gb;
          return;
        }
      rows[row].emplace_back(p, gb);
    };
    for (const Tri& t : mesh_.F)
      for (int c = 0; c < 3; ++c) {
        const int o = t[c], a = t[(c + 1) % 3], b = t[(c + 2) % 3];
        const int row = index_[o];
        if (row < 0) continue;
        Vec3 da, db;
        angle_gradients(x_[o], x_[a], x_[b], da, db);
        // K = 2π − Σ θ: its gradient is minus the angles'.
        if (index_[a] >= 0) add(row, index_[a], -1.0 * da);
        if (index_[b] >= 0) add(row, index_[b], -1.0 * db);
        add(row, row, da + db);
      }
    return rows;
  }

  /// One Levenberg–Marquardt round on ‖K(x)‖²: (JᵀJ + μ L ⊗ I) dx = −Jᵀ K, μ raised until the
  /// step lowers ‖K‖² and keeps every corner above min_angle_, then lowered for the next round.
  /// As μ → 0 the step is the one of least Dirichlet energy that zeroes the linearised defects.
  /// Returns whether a step was taken; `at_cone`: whether the round's least damped step gained
  /// less than kConeGain of ‖K‖² and was refused only by the angle bound.
  bool round(int dof, unfold_detail::SpdSolver& solver, bool& analyzed, double& mu, bool& at_cone) {
    const std::vector<std::array<Vec3, 3>> basis = directions(dof);
    const auto rows = defect_jacobian(basis, dof);
    unfold_detail::Triplets jtj;
    double trace = 0;
    for (const auto& row : rows)
      for (const auto& [p, gp] : row)
        for (const auto& [q, gq] : row) {
          if (q < p) continue;
          for (int a = 0; a < dof; ++a)
            for (int b = (p == q ? a : 0); b < dof; ++b)
              jtj.add(dof * p + a, dof * q + b, gp[a] * gq[b]);
          if (p == q) trace += dot(gp, gp);
        }
    std::vector<double> rhs(static_cast<std::size_t>(dof) * n_, 0.0);
    for (int v = 0; v < n_; ++v)
      for (const auto& [p, gp] : rows[v])
        for (int a = 0; a < dof; ++a) rhs[dof * p + a] -= gp[a] * k_[v];
    const double scale = trace / lap_trace_;
    if (mu < 0) mu = options_.damping * scale;
    const std::size_t jtj_entries = jtj.values.size();
    for (std::size_t e = 0; e < lap_.rows.size(); ++e)
      for (int d = 0; d < dof; ++d) jtj.add(dof * lap_.rows[e] + d, dof * lap_.cols[e] + d, 0.0);
    if (!analyzed) solver.analyze(dof * n_, jtj.rows, jtj.cols), analyzed = true;
    const double merit = sum_of_squares(k_);
    for (int attempt = 0; attempt < kDampingTries; ++attempt) {
      for (std::size_t e = 0; e < lap_.rows.size(); ++e)
        for (int d = 0; d < dof; ++d) jtj.values[jtj_entries + e * dof + d] = mu * lap_.values[e];
      solver.factorize(jtj.values);
      std::vector<double> dx = rhs;
      solver.solve(dx);
      std::vector<Vec3> trial = x_;
      for (std::size_t v = 0; v < x_.size(); ++v)
        if (index_[v] >= 0)
          for (int d = 0; d < dof; ++d)
            trial[v] = trial[v] + dx[dof * index_[v] + d] * basis[index_[v]][d];
      double least = 0;
      std::vector<double> tk = defects(trial, &least);
      const double trial_merit = sum_of_squares(tk);
      if (attempt == 0)
        at_cone =
            trial_merit < merit && least < min_angle_ && trial_merit > (1 - kConeGain) * merit;
      if (trial_merit < merit && least >= min_angle_) {
        x_ = std::move(trial), k_ = std::move(tk);
        mu = std::max(mu / 3, 1e-12 * scale);
        return true;
      }
      mu *= 4;
    }
    return false;
  }

  const Mesh& mesh_;
  const DevelopableOptions& options_;
  unfold_detail::DiskPiece piece_;
  std::vector<Vec3> x_;
  std::vector<int> index_;
  int n_ = 0;
  std::vector<double> k_;
  double min_angle_ = 0;
  unfold_detail::Triplets lap_;
  double lap_trace_ = 0;
};

}  // namespace

std::vector<Vec3> developable_surface(const Mesh& mesh, const DevelopableOptions& options,
                                      DevelopableReport* report) {
  DefectSolver solver(mesh, options);
  DevelopableReport r;
  r.initial_defect = solver.largest_defect();
  if (solver.interior() > 0) {
    // Along the normals first (cheap); where that stalls, free rounds go on in a small piece.
    const bool more = solver.run(1, options.max_iterations, r);
    if (more && !r.gave_up && solver.interior() <= options.max_free_vertices)
      solver.run(3, options.max_iterations - r.iterations, r);
  }
  r.defect = solver.largest_defect();
  const std::vector<Vec3>& x = solver.positions();
  for (const Vec3& p : x)
    if (!is_finite(p)) throw SolverError("developable_surface: the solution is not finite");
  for (std::size_t v = 0; v < x.size(); ++v)
    r.max_displacement = std::max(r.max_displacement, distance(x[v], mesh.V[v]));
  if (report) *report = r;
  return x;
}

}  // namespace qc
