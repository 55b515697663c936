#include "quadric/fit.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/errors.h"

namespace qc {
namespace {

using Mat10 = Eigen::Matrix<double, 10, 10>;

constexpr int kMonomial[10][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 0},
                                  {1, 1, 0}, {1, 0, 1}, {0, 2, 0}, {0, 1, 1}, {0, 0, 2}};

/// U with v(y) = U v(x) for y = (x − t) / h, v the ten monomials: row i holds the
/// coefficients of monomial i of y expanded in monomials of x.
Mat10 monomial_change(const Vec3& t, double h) {
  // A linear polynomial in x as coefficients on (1, x, y, z).
  auto lin = [&](int k) {
    std::array<double, 4> p{-t[k] / h, 0, 0, 0};
    p[1 + k] = 1 / h;
    return p;
  };
  // Index of x_i x_j among the ten monomials.
  auto quad_index = [](int i, int j) {
    if (i > j) std::swap(i, j);
    static const int idx[3][3] = {{4, 5, 6}, {5, 7, 8}, {6, 8, 9}};
    return idx[i][j];
  };
  Mat10 U = Mat10::Zero();
  U(0, 0) = 1;
  for (int k = 0; k < 3; ++k) {
    const auto p = lin(k);
    for (int a = 0; a < 4; ++a) U(1 + k, a) = p[a];
  }
  for (int r = 4; r < 10; ++r) {
    int i = -1, j = -1;  // monomial r = y_i y_j
    for (int d = 0; d < 3; ++d)
      for (int e = 0; e < kMonomial[r][d]; ++e) (i < 0 ? i : j) = d;
    const auto p = lin(i), q = lin(j);
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const double v = p[a] * q[b];
        if (v == 0) continue;
        int col;
        if (a == 0 && b == 0)
          col = 0;
        else if (a == 0)
          col = b;
        else if (b == 0)
          col = a;
        else
          col = quad_index(a - 1, b - 1);
        U(r, col) += v;
      }
  }
  return U;
}

/// The Taubin matrices of a region in its local frame y = (x − t) / h (t its centroid, h its RMS
/// radius), with the area scaled to 1; ok is false for a region with no area or no extent.
struct LocalTaubin {
  bool ok = false;
  Vec3 t{};
  double h = 0;
  Mat10 U, My, Ny;
};

LocalTaubin local_taubin(const Moments& m) {
  LocalTaubin L;
  const double area = m.area();
  if (!(area > 0)) return L;
  std::array<double, 100> Ma, Na;
  taubin_matrices(m, Ma, Na);
  const Mat10 Mx = Eigen::Map<const Eigen::Matrix<double, 10, 10, Eigen::RowMajor>>(Ma.data());
  const Mat10 Nx = Eigen::Map<const Eigen::Matrix<double, 10, 10, Eigen::RowMajor>>(Na.data());
  L.t = {m(1, 0, 0) / area, m(0, 1, 0) / area, m(0, 0, 1) / area};
  const double r2 = (m(2, 0, 0) + m(0, 2, 0) + m(0, 0, 2)) / area - dot(L.t, L.t);
  L.h = std::sqrt(std::max(r2, 0.0));
  if (!(L.h > 0)) return L;
  L.U = monomial_change(L.t, L.h);
  // Region area rescaled to 1 as well (the ratio does not care).
  L.My = L.U * Mx * L.U.transpose() / area;
  L.Ny = L.U * Nx * L.U.transpose() * (L.h * L.h / area);
  L.ok = true;
  return L;
}

/// The fit whose local-frame coefficients are s_y, with Taubin's ratio λ in the local frame:
/// f(x) = s_yᵀ v(y) = s_yᵀ U v(x), and λ (in units of h²) reported in the frame of the moments.
QuadricFit local_solution(const LocalTaubin& L, const Eigen::Matrix<double, 10, 1>& sy,
                          double lambda) {
  QuadricFit out;
  const Eigen::Matrix<double, 10, 1> sx = L.U.transpose() * sy;
  for (int i = 0; i < 10; ++i) out.quadric.c[i] = sx(i);
  out.quadric = out.quadric.normalized();
  out.lambda = std::max(lambda, 0.0) * L.h * L.h;
  out.valid = true;
  return out;
}

/// Taubin's fit restricted to the coefficient vectors Z a (Z: a basis in the local frame's
/// monomials, 10 × k): the smallest generalised eigenvector of Zᵀ M Z against Zᵀ N Z, with what
/// has no gradient on the region (the constants, and whatever else N vanishes on) eliminated by
/// minimising the energy over it.
QuadricFit solve_in_subspace(const LocalTaubin& L, const Eigen::MatrixXd& Z) {
  QuadricFit out;
  const Mat10& My = L.My;
  const Mat10& Ny = L.Ny;
  const Eigen::MatrixXd Mz = Z.transpose() * My * Z, Nz = Z.transpose() * Ny * Z;
  // Split the admissible space into N's range W and null space K, and eliminate K (the Schur
  // complement, as fit_quadric does for c0).
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> nes(0.5 * (Nz + Nz.transpose()));
  const double nmax = nes.eigenvalues().maxCoeff();
  if (!(nmax > 0)) return out;
  int null_dim = 0;
  while (null_dim < nes.eigenvalues().size() && nes.eigenvalues()(null_dim) < 1e-10 * nmax)
    ++null_dim;
  const Eigen::Index dim = Z.cols();
  const Eigen::MatrixXd K = nes.eigenvectors().leftCols(null_dim);
  const Eigen::MatrixXd W = nes.eigenvectors().rightCols(dim - null_dim);
  Eigen::MatrixXd Mw = W.transpose() * Mz * W;
  Eigen::MatrixXd elim = Eigen::MatrixXd::Zero(null_dim, dim - null_dim);  // b = elim · a
  if (null_dim > 0) {
    const Eigen::MatrixXd Mkk = K.transpose() * Mz * K, Mkw = K.transpose() * Mz * W;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> kes(0.5 * (Mkk + Mkk.transpose()));
    if (!(kes.eigenvalues().minCoeff() > 1e-14 * std::max(1.0, kes.eigenvalues().maxCoeff())))
      return out;
    elim = -Mkk.ldlt().solve(Mkw);
    Mw += Mkw.transpose() * elim;
  }
  const Eigen::MatrixXd Nw = W.transpose() * Nz * W;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(0.5 * (Mw + Mw.transpose()),
                                                                0.5 * (Nw + Nw.transpose()));
  if (ges.info() != Eigen::Success) return out;
  const Eigen::VectorXd a = ges.eigenvectors().col(0);
  return local_solution(L, Z * (W * a + K * (elim * a)), ges.eigenvalues()(0));
}

}  // namespace

QuadricFit fit_quadric(const Moments& m) {
  QuadricFit out;
  const LocalTaubin L = local_taubin(m);
  if (!L.ok) return out;
  const Mat10& My = L.My;
  const Mat10& Ny = L.Ny;

  const double m00 = My(0, 0);
  const Eigen::Matrix<double, 9, 9> Mrr = My.block<9, 9>(1, 1);
  const Eigen::Matrix<double, 9, 1> Mr0 = My.block<9, 1>(1, 0);
  const Eigen::Matrix<double, 9, 9> Mschur = Mrr - Mr0 * Mr0.transpose() / m00;
  const Eigen::Matrix<double, 9, 9> Nrr = Ny.block<9, 9>(1, 1);

  // N_rr is positive semi-definite; it is singular when all gradients of some quadric vanish
  // on the region (a plane region: the double plane (n·x + d)²). Refuse rather than divide.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> nes(Nrr);
  const double nmax = nes.eigenvalues().maxCoeff(), nmin = nes.eigenvalues().minCoeff();
  if (!(nmax > 0) || nmin < 1e-12 * nmax) return out;

  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> ges(
      0.5 * (Mschur + Mschur.transpose()), 0.5 * (Nrr + Nrr.transpose()));
  if (ges.info() != Eigen::Success) return out;
  const Eigen::Matrix<double, 9, 1> sr = ges.eigenvectors().col(0);
  Eigen::Matrix<double, 10, 1> sy;
  sy(0) = -Mr0.dot(sr) / m00;
  sy.tail<9>() = sr;
  return local_solution(L, sy, ges.eigenvalues()(0));
}

QuadricFit fit_quadric_through(const Moments& m, const std::vector<Vec3>& points,
                               double tolerance) {
  QuadricFit out;
  const LocalTaubin L = local_taubin(m);
  if (!L.ok) return out;
  const double h = L.h;
  const Vec3& t = L.t;

  // Constraint rows: the monomials of each point in the local frame.
  Eigen::MatrixXd A(static_cast<Eigen::Index>(points.size()), 10);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec3 y = (1.0 / h) * (points[k] - t);
    const double v[10] = {1,           y[0],        y[1],        y[2],        y[0] * y[0],
                          y[0] * y[1], y[0] * y[2], y[1] * y[1], y[1] * y[2], y[2] * y[2]};
    for (int i = 0; i < 10; ++i) A(static_cast<Eigen::Index>(k), i) = v[i];
  }
  Eigen::MatrixXd Z;  // basis of the admissible coefficient vectors (local frame)
  if (points.empty()) {
    Z = Mat10::Identity();
  } else {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    const auto& sv = svd.singularValues();
    int rank = 0;
    for (Eigen::Index i = 0; i < sv.size(); ++i) rank += sv(i) > tolerance * sv(0);
    if (rank >= 10) return out;
    Z = svd.matrixV().rightCols(10 - rank);
  }
  return solve_in_subspace(L, Z);
}

namespace {

/// The local-frame coefficients of the quadratic form S (symmetric 3 × 3, row-major).
Eigen::Matrix<double, 10, 1> quadratic_coefficients(const Eigen::Matrix3d& S) {
  Eigen::Matrix<double, 10, 1> c = Eigen::Matrix<double, 10, 1>::Zero();
  c(4) = S(0, 0), c(5) = 2 * S(0, 1), c(6) = 2 * S(0, 2), c(7) = S(1, 1), c(8) = 2 * S(1, 2),
  c(9) = S(2, 2);
  return c;
}

Eigen::Matrix<double, 10, 1> linear_coefficients(const Eigen::Vector3d& b) {
  Eigen::Matrix<double, 10, 1> c = Eigen::Matrix<double, 10, 1>::Zero();
  c(1) = b(0), c(2) = b(1), c(3) = b(2);
  return c;
}

/// A basis (columns, local-frame monomials) of the quadrics of `family` about the unit axis d.
/// Translating and scaling the frame keeps each family (it changes only the linear part and the
/// constant, and keeps a linear part perpendicular to d so).
Eigen::MatrixXd family_basis(QuadricFamily family, const Eigen::Vector3d& d) {
  Eigen::Vector3d p = d.unitOrthogonal(), q = d.cross(p);
  std::vector<Eigen::Matrix<double, 10, 1>> cols;
  Eigen::Matrix<double, 10, 1> one = Eigen::Matrix<double, 10, 1>::Zero();
  one(0) = 1;
  cols.push_back(one);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity(), D = d * d.transpose();
  switch (family) {
    case QuadricFamily::sphere:
      cols.push_back(quadratic_coefficients(I));
      for (int k = 0; k < 3; ++k) cols.push_back(linear_coefficients(I.col(k)));
      break;
    case QuadricFamily::circular_cylinder:
      cols.push_back(quadratic_coefficients(I - D));
      cols.push_back(linear_coefficients(p)), cols.push_back(linear_coefficients(q));
      break;
    case QuadricFamily::elliptic_cylinder:
      cols.push_back(quadratic_coefficients(p * p.transpose()));
      cols.push_back(quadratic_coefficients(q * q.transpose()));
      cols.push_back(quadratic_coefficients(p * q.transpose() + q * p.transpose()));
      cols.push_back(linear_coefficients(p)), cols.push_back(linear_coefficients(q));
      break;
    case QuadricFamily::revolution:
      cols.push_back(quadratic_coefficients(I - D));
      cols.push_back(quadratic_coefficients(D));
      for (int k = 0; k < 3; ++k) cols.push_back(linear_coefficients(I.col(k)));
      break;
  }
  Eigen::MatrixXd Z(10, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) Z.col(static_cast<Eigen::Index>(k)) = cols[k];
  // Orthonormal columns: the eliminations below compare eigenvalues against each other.
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(Z);
  return qr.householderQ() * Eigen::MatrixXd::Identity(10, Z.cols());
}

}  // namespace

const char* to_string(QuadricFamily f) {
  switch (f) {
    case QuadricFamily::sphere:
      return "sphere";
    case QuadricFamily::circular_cylinder:
      return "circular_cylinder";
    case QuadricFamily::elliptic_cylinder:
      return "elliptic_cylinder";
    case QuadricFamily::revolution:
      return "revolution";
  }
  return "unknown";
}

QuadricFit fit_quadric_family(const Moments& m, QuadricFamily family, const Vec3& axis) {
  const LocalTaubin L = local_taubin(m);
  const double n = norm(axis);
  if (!L.ok || !(n > 0)) return {};
  const Eigen::Vector3d d(axis[0] / n, axis[1] / n, axis[2] / n);
  return solve_in_subspace(L, family_basis(family, d));
}

PlaneFit fit_plane(const Moments& m) {
  PlaneFit out;
  const double area = m.area();
  QC_CHECK(area > 0, "plane fit of a region with no area");
  out.point = {m(1, 0, 0) / area, m(0, 1, 0) / area, m(0, 0, 1) / area};
  const Vec3& c = out.point;
  Eigen::Matrix3d C;
  C << m(2, 0, 0) / area - c[0] * c[0], m(1, 1, 0) / area - c[0] * c[1],
      m(1, 0, 1) / area - c[0] * c[2], 0, m(0, 2, 0) / area - c[1] * c[1],
      m(0, 1, 1) / area - c[1] * c[2], 0, 0, m(0, 0, 2) / area - c[2] * c[2];
  C(1, 0) = C(0, 1);
  C(2, 0) = C(0, 2);
  C(2, 1) = C(1, 2);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  const Eigen::Vector3d n = es.eigenvectors().col(0), u = es.eigenvectors().col(2);
  out.normal = {n(0), n(1), n(2)};
  out.axis_u = {u(0), u(1), u(2)};
  out.axis_v = cross(out.normal, out.axis_u);
  out.mean_sq_distance = std::max(es.eigenvalues()(0), 0.0);
  out.spread = {es.eigenvalues()(2), es.eigenvalues()(1), std::max(es.eigenvalues()(0), 0.0)};
  return out;
}

Quadric plane_quadric(const PlaneFit& p) {
  Quadric q;
  q.c[0] = -dot(p.normal, p.point);
  q.c[1] = p.normal[0];
  q.c[2] = p.normal[1];
  q.c[3] = p.normal[2];
  return q;
}

}  // namespace qc
