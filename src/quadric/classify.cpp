#include "quadric/classify.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace qc {

const char* to_string(QuadricType t) {
  switch (t) {
    case QuadricType::plane:
      return "plane";
    case QuadricType::ellipsoid:
      return "ellipsoid";
    case QuadricType::hyperboloid1:
      return "hyperboloid1";
    case QuadricType::hyperboloid2:
      return "hyperboloid2";
    case QuadricType::elliptic_cone:
      return "elliptic_cone";
    case QuadricType::elliptic_paraboloid:
      return "elliptic_paraboloid";
    case QuadricType::hyperbolic_paraboloid:
      return "hyperbolic_paraboloid";
    case QuadricType::elliptic_cylinder:
      return "elliptic_cylinder";
    case QuadricType::hyperbolic_cylinder:
      return "hyperbolic_cylinder";
    case QuadricType::parabolic_cylinder:
      return "parabolic_cylinder";
    case QuadricType::intersecting_planes:
      return "intersecting_planes";
    case QuadricType::parallel_planes:
      return "parallel_planes";
    case QuadricType::coincident_planes:
      return "coincident_planes";
    case QuadricType::line:
      return "line";
    case QuadricType::point:
      return "point";
    case QuadricType::empty:
      return "empty";
  }
  return "unknown";
}

const std::vector<QuadricType>& all_quadric_types() {
  static const std::vector<QuadricType> all = {QuadricType::plane,
                                               QuadricType::ellipsoid,
                                               QuadricType::hyperboloid1,
                                               QuadricType::hyperboloid2,
                                               QuadricType::elliptic_cone,
                                               QuadricType::elliptic_paraboloid,
                                               QuadricType::hyperbolic_paraboloid,
                                               QuadricType::elliptic_cylinder,
                                               QuadricType::hyperbolic_cylinder,
                                               QuadricType::parabolic_cylinder,
                                               QuadricType::intersecting_planes,
                                               QuadricType::parallel_planes,
                                               QuadricType::coincident_planes,
                                               QuadricType::line,
                                               QuadricType::point,
                                               QuadricType::empty};
  return all;
}

Vec3 CanonicalQuadric::to_canonical(const Vec3& p) const {
  return mul_transposed(rotation, p - center);
}

Vec3 CanonicalQuadric::from_canonical(const Vec3& q) const { return center + mul(rotation, q); }

double CanonicalQuadric::canonical_value(const Vec3& q) const {
  const double x = q[0], y = q[1], z = q[2];
  auto ax = [&](int i) { return axes[static_cast<std::size_t>(i)]; };
  auto sq = [](double v) { return v * v; };
  switch (type) {
    case QuadricType::plane:
      return z;
    case QuadricType::ellipsoid:
      return sq(x / ax(0)) + sq(y / ax(1)) + sq(z / ax(2)) - 1;
    case QuadricType::hyperboloid1:
      return sq(x / ax(0)) + sq(y / ax(1)) - sq(z / ax(2)) - 1;
    case QuadricType::hyperboloid2:
      return sq(x / ax(0)) + sq(y / ax(1)) - sq(z / ax(2)) + 1;
    case QuadricType::elliptic_cone:
      return sq(x / ax(0)) + sq(y / ax(1)) - sq(z);
    case QuadricType::elliptic_paraboloid:
      return sq(x / ax(0)) + sq(y / ax(1)) - z;
    case QuadricType::hyperbolic_paraboloid:
      return sq(x / ax(0)) - sq(y / ax(1)) - z;
    case QuadricType::elliptic_cylinder:
      return sq(x / ax(0)) + sq(y / ax(1)) - 1;
    case QuadricType::hyperbolic_cylinder:
      return sq(x / ax(0)) - sq(y / ax(1)) - 1;
    case QuadricType::parabolic_cylinder:
      return sq(x / ax(0)) - z;
    case QuadricType::intersecting_planes:
      return sq(x / ax(0)) - sq(y / ax(1));
    case QuadricType::parallel_planes:
      return sq(x) - sq(ax(0));
    case QuadricType::coincident_planes:
      return x;
    case QuadricType::line:
      return sq(x / ax(0)) + sq(y / ax(1));
    case QuadricType::point:
      return sq(x) + sq(y) + sq(z);
    case QuadricType::empty:
      return 1;
  }
  return 1;
}

Quadric CanonicalQuadric::to_quadric() const {
  // The canonical equation as a quadric in q, then q = Rᵀ (p − center).
  Quadric g;
  auto inv2 = [&](int i) {
    return 1.0 / (axes[static_cast<std::size_t>(i)] * axes[static_cast<std::size_t>(i)]);
  };
  switch (type) {
    case QuadricType::plane:
      g.c[3] = 1;
      break;
    case QuadricType::ellipsoid:
      g.c = {-1, 0, 0, 0, inv2(0), 0, 0, inv2(1), 0, inv2(2)};
      break;
    case QuadricType::hyperboloid1:
      g.c = {-1, 0, 0, 0, inv2(0), 0, 0, inv2(1), 0, -inv2(2)};
      break;
    case QuadricType::hyperboloid2:
      g.c = {1, 0, 0, 0, inv2(0), 0, 0, inv2(1), 0, -inv2(2)};
      break;
    case QuadricType::elliptic_cone:
      g.c = {0, 0, 0, 0, inv2(0), 0, 0, inv2(1), 0, -1};
      break;
    case QuadricType::elliptic_paraboloid:
      g.c = {0, 0, 0, -1, inv2(0), 0, 0, inv2(1), 0, 0};
      break;
    case QuadricType::hyperbolic_paraboloid:
      g.c = {0, 0, 0, -1, inv2(0), 0, 0, -inv2(1), 0, 0};
      break;
    case QuadricType::elliptic_cylinder:
      g.c = {-1, 0, 0, 0, inv2(0), 0, 0, inv2(1), 0, 0};
      break;
    case QuadricType::hyperbolic_cylinder:
      g.c = {-1, 0, 0, 0, inv2(0), 0, 0, -inv2(1), 0, 0};
      break;
    case QuadricType::parabolic_cylinder:
      g.c = {0, 0, 0, -1, inv2(0), 0, 0, 0, 0, 0};
      break;
    case QuadricType::intersecting_planes:
      g.c = {0, 0, 0, 0, inv2(0), 0, 0, -inv2(1), 0, 0};
      break;
    case QuadricType::parallel_planes:
      g.c = {-axes[0] * axes[0], 0, 0, 0, 1, 0, 0, 0, 0, 0};
      break;
    case QuadricType::coincident_planes:
      g.c[1] = 1;
      break;
    case QuadricType::line:
      g.c = {0, 0, 0, 0, inv2(0), 0, 0, inv2(1), 0, 0};
      break;
    case QuadricType::point:
      g.c = {0, 0, 0, 0, 1, 0, 0, 1, 0, 1};
      break;
    case QuadricType::empty:
      g.c = {1, 0, 0, 0, 1, 0, 0, 1, 0, 1};
      break;
  }
  Mat3 Rt{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Rt[i][j] = rotation[j][i];
  return substitute_affine(g, Rt, -1.0 * mul_transposed(rotation, center));
}

std::vector<double> CanonicalQuadric::axes_in_units(double scale) const {
  std::vector<double> out = axes;
  switch (type) {
    case QuadricType::elliptic_cone:
    case QuadricType::intersecting_planes:
    case QuadricType::line:
      break;  // slopes and ratios have no unit
    case QuadricType::elliptic_paraboloid:
    case QuadricType::hyperbolic_paraboloid:
    case QuadricType::parabolic_cylinder:
      for (double& a : out) a /= std::sqrt(scale);  // z = x²/a²: a² is a length
      break;
    default:
      for (double& a : out) a /= scale;
  }
  return out;
}

namespace {

Mat3 frame_from_columns(Vec3 x, Vec3 y, Vec3 z) {
  if (dot(cross(x, y), z) < 0) x = -1.0 * x;
  Mat3 R{};
  for (int i = 0; i < 3; ++i) {
    R[i][0] = x[i];
    R[i][1] = y[i];
    R[i][2] = z[i];
  }
  return R;
}

/// A unit vector perpendicular to n.
Vec3 any_perpendicular(const Vec3& n) {
  const Vec3 t = std::abs(n[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = cross(n, t);
  return (1.0 / norm(u)) * u;
}

}  // namespace

CanonicalQuadric canonical_plane(const PlaneFit& plane) {
  CanonicalQuadric cq;
  cq.type = QuadricType::plane;
  cq.rotation = frame_from_columns(plane.axis_u, plane.axis_v, plane.normal);
  cq.center = plane.point;
  return cq;
}

namespace {

/// A quadric in the eigenframe of its quadratic part, its negligible terms snapped away: the
/// first step of classify_quadric. In that frame f = Σ d_i Y_i² + Σ e_i Y_i + c0, with
/// Y_i = r_i · p.
struct PrincipalForm {
  Vec3 centroid;      ///< of the region
  Eigen::Matrix3d C;  ///< the region's covariance
  double tol = 0;     ///< |Δf| below this moves the surface by < relative_tolerance · h
  double d[3], e[3], cy[3], var[3];  ///< eigenvalues, linear terms, centroid coordinates, spreads
  Vec3 r[3];                         ///< eigenvectors
  double c0 = 0;
  bool sig[3];            ///< quadratic term i is significant
  int rank = 0;           ///< how many are
  std::vector<int> s, z;  ///< significant and null axes
  /// Centre coordinates along significant axes (the centroid's along null ones), and
  /// r_const = Σ d y0² − c0 so that Σ d Y² = r_const.
  double y0[3];
  double r_const = 0;
  Vec3 point(const double* yc) const { return yc[0] * r[0] + yc[1] * r[1] + yc[2] * r[2]; }
};

/// The region's centroid and covariance, and the tolerance on f: relative_tolerance of the
/// region's RMS radius times the quadric's RMS gradient over it.
void region_frame(const Quadric& q, const Moments& m, const ClassifyOptions& options,
                  PrincipalForm& f) {
  const double area = m.area();
  QC_CHECK(area > 0, "classify_quadric: region has no area");
  f.centroid = {m(1, 0, 0) / area, m(0, 1, 0) / area, m(0, 0, 1) / area};
  const Vec3& centroid = f.centroid;
  Eigen::Matrix3d& C = f.C;
  C(0, 0) = m(2, 0, 0) / area - centroid[0] * centroid[0];
  C(1, 1) = m(0, 2, 0) / area - centroid[1] * centroid[1];
  C(2, 2) = m(0, 0, 2) / area - centroid[2] * centroid[2];
  C(0, 1) = C(1, 0) = m(1, 1, 0) / area - centroid[0] * centroid[1];
  C(0, 2) = C(2, 0) = m(1, 0, 1) / area - centroid[0] * centroid[2];
  C(1, 2) = C(2, 1) = m(0, 1, 1) / area - centroid[1] * centroid[2];
  const double h = std::sqrt(std::max(C.trace(), 0.0));  // RMS radius of the region

  // RMS gradient norm over the region: sᵀ N s / area.
  std::array<double, 100> Mm, Nm;
  taubin_matrices(m, Mm, Nm);
  double g2 = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) g2 += q.c[i] * Nm[i * 10 + j] * q.c[j];
  const double g = std::sqrt(std::max(g2 / area, 0.0));
  // |Δf| below tol moves the surface by less than relative_tolerance · h.
  f.tol = options.relative_tolerance * h * g;
}

/// The quadric in its eigenframe, insignificant terms snapped, and its centre.
PrincipalForm principal_form(const Quadric& q, const Moments& m, const ClassifyOptions& options) {
  PrincipalForm f;
  region_frame(q, m, options, f);
  const Mat3 Aq = q.quadratic_part();
  Eigen::Matrix3d A;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A(i, j) = Aq[i][j];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(A);
  f.c0 = q.c[0];
  const Vec3 b = q.linear_part();
  for (int i = 0; i < 3; ++i) {
    f.d[i] = es.eigenvalues()(i);
    f.r[i] = {es.eigenvectors()(0, i), es.eigenvectors()(1, i), es.eigenvectors()(2, i)};
    f.e[i] = dot(f.r[i], b);
    f.cy[i] = dot(f.r[i], f.centroid);
    const Eigen::Vector3d ri(f.r[i][0], f.r[i][1], f.r[i][2]);
    f.var[i] = std::max(ri.dot(f.C * ri), 0.0);
  }
  // Snap insignificant quadratic terms to their tangent line at the region centroid.
  for (int i = 0; i < 3; ++i) {
    f.sig[i] = std::abs(f.d[i]) * f.var[i] > f.tol && f.d[i] != 0;
    if (!f.sig[i]) {
      f.e[i] += 2 * f.d[i] * f.cy[i];
      f.c0 -= f.d[i] * f.cy[i] * f.cy[i];
      f.d[i] = 0;
    } else {
      ++f.rank;
    }
  }
  // Snap insignificant linear terms along null axes to their value at the centroid.
  for (int i = 0; i < 3; ++i)
    if (!f.sig[i] && std::abs(f.e[i]) * std::sqrt(f.var[i]) <= f.tol) {
      f.c0 += f.e[i] * f.cy[i];
      f.e[i] = 0;
    }
  for (int i = 0; i < 3; ++i) (f.sig[i] ? f.s : f.z).push_back(i);
  f.r_const = -f.c0;
  for (int i = 0; i < 3; ++i) f.y0[i] = f.cy[i];
  for (int i : f.s) {
    f.y0[i] = -f.e[i] / (2 * f.d[i]);
    f.r_const += f.d[i] * f.y0[i] * f.y0[i];
  }
  return f;
}

/// Three significant quadratic terms: ellipsoid, hyperboloids, cone, point or empty.
void classify_rank3(PrincipalForm& f, CanonicalQuadric& cq) {
  double* d = f.d;
  const Vec3* r = f.r;
  const double tol = f.tol;
  double& r_const = f.r_const;
  int npos = 0;
  for (int i = 0; i < 3; ++i) npos += d[i] > 0;
  if (npos < 2) {  // make positive terms the majority
    for (int i = 0; i < 3; ++i) d[i] = -d[i];
    r_const = -r_const;
    npos = 3 - npos;
  }
  cq.center = f.point(f.y0);
  if (npos == 3) {
    if (std::abs(r_const) <= tol)
      cq.type = QuadricType::point;
    else if (r_const < 0)
      cq.type = QuadricType::empty;
    else {
      cq.type = QuadricType::ellipsoid;
      double sa[3];
      for (int i = 0; i < 3; ++i) sa[i] = std::sqrt(r_const / d[i]);
      int order[3] = {0, 1, 2};
      std::sort(order, order + 3, [&](int a, int bb) { return sa[a] < sa[bb]; });
      // z: the semi-axis that differs most (in ratio) from the other two.
      int iz, ix, iy;
      if (std::log(sa[order[1]] / sa[order[0]]) <= std::log(sa[order[2]] / sa[order[1]])) {
        iz = order[2], ix = order[1], iy = order[0];
      } else {
        iz = order[0], ix = order[2], iy = order[1];
      }
      cq.rotation = frame_from_columns(r[ix], r[iy], r[iz]);
      cq.axes = {sa[ix], sa[iy], sa[iz]};
    }
    return;
  }
  int in = 0;
  while (d[in] > 0) ++in;
  int ip[2], k = 0;
  for (int i = 0; i < 3; ++i)
    if (i != in) ip[k++] = i;
  if (d[ip[0]] > d[ip[1]]) std::swap(ip[0], ip[1]);  // x: the larger semi-axis
  cq.rotation = frame_from_columns(r[ip[0]], r[ip[1]], r[in]);
  if (std::abs(r_const) <= tol) {
    cq.type = QuadricType::elliptic_cone;
    const double dz = -d[in];
    cq.axes = {std::sqrt(dz / d[ip[0]]), std::sqrt(dz / d[ip[1]])};
  } else {
    const double rr = std::abs(r_const);
    cq.type = r_const > 0 ? QuadricType::hyperboloid1 : QuadricType::hyperboloid2;
    cq.axes = {std::sqrt(rr / d[ip[0]]), std::sqrt(rr / d[ip[1]]), std::sqrt(rr / -d[in])};
  }
}

/// Two significant quadratic terms and a linear term along the third axis: the paraboloids.
void classify_paraboloid(const PrincipalForm& f, CanonicalQuadric& cq) {
  const double* d = f.d;
  const double* e = f.e;
  const double* y0 = f.y0;
  const Vec3* r = f.r;
  const int i = f.s[0], j = f.s[1], k = f.z[0];
  // d_i Y_i² + d_j Y_j² + e_k (y_k − y_k0) = 0.
  const double cprime = f.c0 - d[i] * y0[i] * y0[i] - d[j] * y0[j] * y0[j];
  double yc[3];
  yc[i] = y0[i];
  yc[j] = y0[j];
  yc[k] = -cprime / e[k];
  cq.center = f.point(yc);
  double ai = -d[i] / e[k], aj = -d[j] / e[k];  // Z = ai X² + aj Y², Z along r_k
  Vec3 zdir = r[k];
  if (ai + aj < 0) {  // open towards +z
    ai = -ai;
    aj = -aj;
    zdir = -1.0 * zdir;
  }
  if (ai > 0 && aj > 0) {
    cq.type = QuadricType::elliptic_paraboloid;
    int ix = i, iy = j;
    if (ai > aj) std::swap(ix, iy), std::swap(ai, aj);  // x: the wider opening
    cq.rotation = frame_from_columns(r[ix], r[iy], zdir);
    cq.axes = {1 / std::sqrt(ai), 1 / std::sqrt(aj)};
  } else {
    cq.type = QuadricType::hyperbolic_paraboloid;
    int ix = ai > 0 ? i : j, iy = ai > 0 ? j : i;
    const double ax = std::max(ai, aj), ay = std::min(ai, aj);
    cq.rotation = frame_from_columns(r[ix], r[iy], zdir);
    cq.axes = {1 / std::sqrt(ax), 1 / std::sqrt(-ay)};
  }
}

/// Two significant quadratic terms and none linear along the third axis: the cylinders over a
/// conic, a line, two crossing planes or empty.
void classify_cylinder(const PrincipalForm& f, CanonicalQuadric& cq) {
  const Vec3* r = f.r;
  const int i = f.s[0], j = f.s[1], k = f.z[0];
  double di = f.d[i], dj = f.d[j], rc = f.r_const;
  if ((di < 0 && dj < 0) || (di * dj < 0 && rc < 0)) di = -di, dj = -dj, rc = -rc;
  cq.center = f.point(f.y0);
  if (di > 0 && dj > 0) {
    int ix = i, iy = j;
    if (di > dj) std::swap(ix, iy), std::swap(di, dj);
    cq.rotation = frame_from_columns(r[ix], r[iy], r[k]);
    if (std::abs(rc) <= f.tol) {
      cq.type = QuadricType::line;
      cq.axes = {1.0, std::sqrt(di / dj)};
    } else if (rc < 0) {
      cq.type = QuadricType::empty;
    } else {
      cq.type = QuadricType::elliptic_cylinder;
      cq.axes = {std::sqrt(rc / di), std::sqrt(rc / dj)};
    }
    return;
  }
  const int ix = di > 0 ? i : j, iy = di > 0 ? j : i;
  const double dx = std::max(di, dj), dy = std::min(di, dj);
  cq.rotation = frame_from_columns(r[ix], r[iy], r[k]);
  if (std::abs(rc) <= f.tol) {
    cq.type = QuadricType::intersecting_planes;
    cq.axes = {1.0, std::sqrt(dx / -dy)};
  } else {
    cq.type = QuadricType::hyperbolic_cylinder;
    cq.axes = {std::sqrt(rc / dx), std::sqrt(rc / -dy)};
  }
}

/// One significant quadratic term: the parabolic cylinder, or parallel, coincident or no planes.
void classify_rank1(const PrincipalForm& f, CanonicalQuadric& cq) {
  const double* d = f.d;
  const double* e = f.e;
  const Vec3* r = f.r;
  const int i = f.s[0], j = f.z[0], k = f.z[1];
  const double wn = std::hypot(e[j], e[k]);
  if (wn > 0) {
    // Parabolic cylinder: d_i Y_i² + |w| t + c'' = 0, t along ŵ in the null plane.
    const Vec3 w = (1.0 / wn) * (e[j] * r[j] + e[k] * r[k]);
    const double cpp = f.c0 - d[i] * f.y0[i] * f.y0[i];
    const double t0 = -cpp / wn;
    const Vec3 ruling = cross(w, r[i]);
    cq.center = f.y0[i] * r[i] + t0 * w + dot(f.centroid, ruling) * ruling;
    const Vec3 zdir = d[i] > 0 ? -1.0 * w : w;  // z = |d_i|/|w| x²
    cq.type = QuadricType::parabolic_cylinder;
    cq.rotation = frame_from_columns(r[i], cross(zdir, r[i]), zdir);
    cq.axes = {std::sqrt(wn / std::abs(d[i]))};
    return;
  }
  double di = d[i], rc = f.r_const;
  if (di < 0) di = -di, rc = -rc;
  cq.center = f.point(f.y0);
  cq.rotation = frame_from_columns(r[i], r[j], r[k]);
  if (std::abs(rc) <= f.tol)
    cq.type = QuadricType::coincident_planes;
  else if (rc < 0)
    cq.type = QuadricType::empty;
  else {
    cq.type = QuadricType::parallel_planes;
    cq.axes = {std::sqrt(rc / di)};
  }
}

/// No significant quadratic term: a plane (or nothing).
void classify_rank0(const PrincipalForm& f, CanonicalQuadric& cq) {
  const Vec3 lin = f.e[0] * f.r[0] + f.e[1] * f.r[1] + f.e[2] * f.r[2];
  const double ln = norm(lin);
  const Vec3& centroid = f.centroid;
  if (ln == 0) {
    cq.type = QuadricType::empty;
    cq.center = centroid;
    return;
  }
  // n·p + c0/|lin| = 0, origin at the centroid's foot point.
  const Vec3 n = (1.0 / ln) * lin;
  cq.type = QuadricType::plane;
  cq.center = centroid - ((dot(n, centroid) * ln + f.c0) / ln) * n;
  // In-plane x: the region's direction of largest spread, projected.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> cs(f.C);
  Vec3 u{cs.eigenvectors()(0, 2), cs.eigenvectors()(1, 2), cs.eigenvectors()(2, 2)};
  u = u - dot(u, n) * n;
  if (norm(u) < 1e-9) u = any_perpendicular(n);
  u = (1.0 / norm(u)) * u;
  cq.rotation = frame_from_columns(u, cross(n, u), n);
}

}  // namespace

CanonicalQuadric classify_quadric(const Quadric& q_in, const Moments& m,
                                  const ClassifyOptions& options) {
  PrincipalForm f = principal_form(q_in.normalized(), m, options);
  CanonicalQuadric cq;
  cq.rotation = frame_from_columns(f.r[0], f.r[1], f.r[2]);  // refined by each case below
  if (f.rank == 3)
    classify_rank3(f, cq);
  else if (f.rank == 2 && f.e[f.z[0]] != 0)
    classify_paraboloid(f, cq);
  else if (f.rank == 2)
    classify_cylinder(f, cq);
  else if (f.rank == 1)
    classify_rank1(f, cq);
  else
    classify_rank0(f, cq);
  // The sheet (or half) the region lies on, for the surfaces of two.
  const Vec3 qc_centroid = cq.to_canonical(f.centroid);
  if (cq.type == QuadricType::hyperboloid2 || cq.type == QuadricType::elliptic_cone)
    cq.branch = qc_centroid[2] < 0 ? -1 : 1;
  if (cq.type == QuadricType::hyperbolic_cylinder) cq.branch = qc_centroid[0] < 0 ? -1 : 1;
  return cq;
}

}  // namespace qc
