#include "quadric/project.h"

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <limits>

namespace qc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

enum class RootAt { interior, left_end, right_end };

/// Root of a strictly decreasing g on (L, R) containing 0, by bracketing and safeguarded Newton.
/// When g keeps its sign up to an end of the interval, reports that end instead.
RootAt decreasing_root(const std::function<double(double)>& g,
                       const std::function<double(double)>& dg, double L, double R, double& root) {
  const double g0 = g(0);
  if (g0 == 0) {
    root = 0;
    return RootAt::interior;
  }
  double lo, hi;
  if (g0 > 0) {  // root to the right of 0
    lo = 0;
    hi = 0;
    bool found = false;
    if (std::isinf(R)) {
      double step = 1;
      for (int i = 0; i < 2100 && !found; ++i, step *= 2) {
        hi = step;
        if (g(hi) <= 0)
          found = true;
        else
          lo = hi;
      }
    } else {
      for (int i = 1; i <= 1100 && !found; ++i) {
        hi = R - R * std::ldexp(1.0, -i);
        if (hi >= R) break;
        if (g(hi) <= 0)
          found = true;
        else
          lo = hi;
      }
    }
    if (!found) {
      root = R;
      return RootAt::right_end;
    }
  } else {  // root to the left of 0
    hi = 0;
    lo = 0;
    bool found = false;
    if (std::isinf(L)) {
      double step = 1;
      for (int i = 0; i < 2100 && !found; ++i, step *= 2) {
        lo = -step;
        if (g(lo) >= 0)
          found = true;
        else
          hi = lo;
      }
    } else {
      for (int i = 1; i <= 1100 && !found; ++i) {
        lo = L - L * std::ldexp(1.0, -i);
        if (lo <= L) break;
        if (g(lo) >= 0)
          found = true;
        else
          hi = lo;
      }
    }
    if (!found) {
      root = L;
      return RootAt::left_end;
    }
  }
  // g(lo) >= 0 >= g(hi).
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double gx = g(x);
    if (gx == 0) break;
    if (gx > 0)
      lo = x;
    else
      hi = x;
    const double d = dg(x);
    double next = (d < 0 && std::isfinite(d)) ? x - gx / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == x ||
        hi - lo <= 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x))) {
      x = next;
      break;
    }
    x = next;
  }
  root = x;
  return RootAt::interior;
}

/// Foot point on Σ k_i x_i² = k0 (canonical frame).
Vec3 project_central(const double k[3], double k0, const Vec3& p) {
  double L = -kInf, R = kInf;
  for (int i = 0; i < 3; ++i) {
    if (k[i] > 0) L = std::max(L, -1 / k[i]);
    if (k[i] < 0) R = std::min(R, -1 / k[i]);
  }
  auto g = [&](double l) {
    double s = -k0;
    for (int i = 0; i < 3; ++i) {
      const double t = p[i] / (1 + l * k[i]);
      s += k[i] * t * t;
    }
    return s;
  };
  auto dg = [&](double l) {
    double s = 0;
    for (int i = 0; i < 3; ++i) {
      const double den = 1 + l * k[i];
      s += -2 * k[i] * k[i] * p[i] * p[i] / (den * den * den);
    }
    return s;
  };
  double lambda = 0;
  const RootAt at = decreasing_root(g, dg, L, R, lambda);
  Vec3 x{};
  if (at == RootAt::interior) {
    for (int i = 0; i < 3; ++i) x[i] = p[i] / (1 + lambda * k[i]);
    return x;
  }
  // The minimum is at the end of the interval: the coordinates whose 1 + λ k_i vanishes there
  // are free and take up what the constraint still needs.
  bool free_axis[3];
  double rhs = k0, kappa = 0, pfree = 0;
  for (int i = 0; i < 3; ++i) {
    free_axis[i] = k[i] != 0 && std::abs(1 + lambda * k[i]) <= 1e-12;
    if (free_axis[i]) {
      kappa = k[i];
      pfree += p[i] * p[i];
    } else {
      x[i] = p[i] / (1 + lambda * k[i]);
      rhs -= k[i] * x[i] * x[i];
    }
  }
  const double len = kappa != 0 ? std::sqrt(std::max(rhs / kappa, 0.0)) : 0.0;
  pfree = std::sqrt(pfree);
  bool first = true;
  for (int i = 0; i < 3; ++i) {
    if (!free_axis[i]) continue;
    if (pfree > 0)
      x[i] = len * p[i] / pfree;
    else
      x[i] = first ? len : 0.0;
    first = false;
  }
  return x;
}

/// Foot point on k1 x² + k2 y² = z (canonical frame).
Vec3 project_paraboloid(double k1, double k2, const Vec3& p) {
  const double k[2] = {k1, k2};
  double L = -kInf, R = kInf;
  for (double ki : k) {
    if (ki > 0) L = std::max(L, -1 / (2 * ki));
    if (ki < 0) R = std::min(R, -1 / (2 * ki));
  }
  auto h = [&](double mu) {
    double s = -p[2] - mu;
    for (int i = 0; i < 2; ++i) {
      const double t = p[i] / (1 + 2 * mu * k[i]);
      s += k[i] * t * t;
    }
    return s;
  };
  auto dh = [&](double mu) {
    double s = -1;
    for (int i = 0; i < 2; ++i) {
      const double den = 1 + 2 * mu * k[i];
      s += -4 * k[i] * k[i] * p[i] * p[i] / (den * den * den);
    }
    return s;
  };
  double mu = 0;
  const RootAt at = decreasing_root(h, dh, L, R, mu);
  Vec3 x{0, 0, p[2] + mu};
  if (at == RootAt::interior) {
    for (int i = 0; i < 2; ++i) x[i] = p[i] / (1 + 2 * mu * k[i]);
    return x;
  }
  int free_i = -1;
  double rest = x[2];
  for (int i = 0; i < 2; ++i) {
    if (k[i] != 0 && std::abs(1 + 2 * mu * k[i]) <= 1e-12) {
      free_i = i;
    } else {
      x[i] = p[i] / (1 + 2 * mu * k[i]);
      rest -= k[i] * x[i] * x[i];
    }
  }
  if (free_i >= 0) {
    const double len = std::sqrt(std::max(rest / k[free_i], 0.0));
    x[free_i] = p[free_i] < 0 ? -len : len;
  }
  return x;
}

}  // namespace

Vec3 project_to_quadric_newton(const Quadric& f, const Vec3& p, const Vec3& start,
                               int max_iterations) {
  Eigen::Vector3d x(start[0], start[1], start[2]);
  const Eigen::Vector3d pp(p[0], p[1], p[2]);
  const Mat3 Hm = f.hessian();
  Eigen::Matrix3d H;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) H(i, j) = Hm[i][j];
  auto grad = [&](const Eigen::Vector3d& y) {
    const Vec3 gg = f.gradient({y(0), y(1), y(2)});
    return Eigen::Vector3d(gg[0], gg[1], gg[2]);
  };
  auto value = [&](const Eigen::Vector3d& y) { return f.value({y(0), y(1), y(2)}); };
  // λ from the least-squares fit of x − p = −λ ∇f.
  Eigen::Vector3d gx = grad(x);
  double lambda = gx.squaredNorm() > 0 ? -(x - pp).dot(gx) / gx.squaredNorm() : 0.0;
  auto residual = [&](const Eigen::Vector3d& y, double l) {
    Eigen::Vector4d r;
    r.head<3>() = y - pp + l * grad(y);
    r(3) = value(y);
    return r;
  };
  Eigen::Vector4d r = residual(x, lambda);
  for (int it = 0; it < max_iterations && r.norm() > 0; ++it) {
    Eigen::Matrix4d J = Eigen::Matrix4d::Zero();
    J.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() + lambda * H;
    gx = grad(x);
    J.block<3, 1>(0, 3) = gx;
    J.block<1, 3>(3, 0) = gx.transpose();
    // The KKT matrix is symmetric and, away from degenerate points, well conditioned; a singular
    // one gives a non-finite step, and the loop stops.
    const Eigen::Vector4d step = J.partialPivLu().solve(-r);
    if (!step.allFinite()) break;
    double t = 1;
    bool improved = false;
    // Halved at most 10 times: a step that needs a shorter one is at rounding level.
    for (int k = 0; k < 10; ++k, t *= 0.5) {
      const Eigen::Vector3d xn = x + t * step.head<3>();
      const double ln = lambda + t * step(3);
      const Eigen::Vector4d rn = residual(xn, ln);
      if (rn.norm() < r.norm()) {
        x = xn;
        lambda = ln;
        r = rn;
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  return {x(0), x(1), x(2)};
}

Vec3 project_to_quadric(const CanonicalQuadric& q, const Vec3& p) {
  const Vec3 c = q.to_canonical(p);
  const auto& a = q.axes;
  auto inv2 = [&](std::size_t i) { return 1.0 / (a[i] * a[i]); };
  Vec3 x{};
  switch (q.type) {
    case QuadricType::plane:
      x = {c[0], c[1], 0};
      break;
    case QuadricType::coincident_planes:
      x = {0, c[1], c[2]};
      break;
    case QuadricType::ellipsoid: {
      const double k[3] = {inv2(0), inv2(1), inv2(2)};
      x = project_central(k, 1, c);
      break;
    }
    case QuadricType::hyperboloid1:
    case QuadricType::hyperboloid2: {
      const double k[3] = {inv2(0), inv2(1), -inv2(2)};
      x = project_central(k, q.type == QuadricType::hyperboloid1 ? 1 : -1, c);
      break;
    }
    case QuadricType::elliptic_cone: {
      const double k[3] = {inv2(0), inv2(1), -1};
      x = project_central(k, 0, c);
      break;
    }
    case QuadricType::elliptic_cylinder: {
      const double k[3] = {inv2(0), inv2(1), 0};
      x = project_central(k, 1, c);
      break;
    }
    case QuadricType::hyperbolic_cylinder: {
      const double k[3] = {inv2(0), -inv2(1), 0};
      x = project_central(k, 1, c);
      break;
    }
    case QuadricType::intersecting_planes: {
      const double k[3] = {inv2(0), -inv2(1), 0};
      x = project_central(k, 0, c);
      break;
    }
    case QuadricType::parallel_planes:
      x = {c[0] < 0 ? -a[0] : a[0], c[1], c[2]};
      break;
    case QuadricType::line:
      x = {0, 0, c[2]};
      break;
    case QuadricType::point:
      x = {0, 0, 0};
      break;
    case QuadricType::elliptic_paraboloid:
      x = project_paraboloid(inv2(0), inv2(1), c);
      break;
    case QuadricType::hyperbolic_paraboloid:
      x = project_paraboloid(inv2(0), -inv2(1), c);
      break;
    case QuadricType::parabolic_cylinder:
      x = project_paraboloid(inv2(0), 0, c);
      break;
    case QuadricType::empty:
      return p;
  }
  Vec3 out = q.from_canonical(x);
  // Polish when the 1D solve did not reach rounding level (it nearly always does).
  const Quadric f = q.to_quadric();
  const Vec3 gr = f.gradient(out);
  const double gn = norm(gr);
  if (gn > 0 && std::abs(f.value(out)) / gn > 1e-13 * (1 + norm(out - q.center))) {
    const Vec3 polished = project_to_quadric_newton(f, p, out);
    // Keep it only if it is better on the surface and no farther from p (Newton could drift to
    // another critical point of the distance).
    if (std::abs(f.value(polished)) < std::abs(f.value(out)) &&
        distance(polished, p) <= distance(out, p) * (1 + 1e-9) + 1e-15)
      out = polished;
  }
  return out;
}

}  // namespace qc
