#include "quadric_fixtures.h"

#include <cmath>
#include <functional>
#include <numbers>

namespace qc::test {

Mat3 random_rotation(Rng& rng) {
  double q[4];
  double n = 0;
  do {
    n = 0;
    for (double& c : q) {
      c = rng.uniform(-1, 1);
      n += c * c;
    }
  } while (n > 1 || n < 1e-3);
  n = std::sqrt(n);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

namespace {

using Param = std::function<Vec3(double, double)>;

/// Triangulated grid of a parametrization over [u0,u1] x [v0,v1]; `periodic_u` closes the u
/// direction, `pole_v0`/`pole_v1` collapse a grid line to a single vertex.
Mesh grid(const Param& X, double u0, double u1, double v0, double v1, int nu, int nv,
          bool periodic_u, bool pole_v0 = false, bool pole_v1 = false) {
  Mesh m;
  const int cols = periodic_u ? nu : nu + 1;
  std::vector<std::vector<int>> id(static_cast<std::size_t>(nv + 1), std::vector<int>(cols));
  for (int j = 0; j <= nv; ++j) {
    const double v = v0 + (v1 - v0) * j / nv;
    const bool pole = (j == 0 && pole_v0) || (j == nv && pole_v1);
    for (int i = 0; i < cols; ++i) {
      if (pole && i > 0) {
        id[j][i] = id[j][0];
        continue;
      }
      const double u = u0 + (u1 - u0) * i / nu;
      id[j][i] = static_cast<int>(m.V.size());
      m.V.push_back(X(u, v));
    }
  }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = id[j][i], b = id[j][(i + 1) % cols], c = id[j + 1][(i + 1) % cols],
                d = id[j + 1][i];
      if (a != b && b != c && a != c) m.F.push_back({a, b, c});
      if (a != c && c != d && a != d) m.F.push_back({a, c, d});
    }
  return m;
}

}  // namespace

std::vector<QuadricFixture> quadric_fixtures(Rng& rng, double noise) {
  const double pi = std::numbers::pi;
  using std::cos, std::sin, std::cosh, std::sinh;
  std::vector<QuadricFixture> out;
  auto add = [&](std::string name, QuadricType type, std::vector<double> axes, Mesh m) {
    QuadricFixture f;
    f.name = std::move(name);
    f.type = type;
    f.axes = std::move(axes);
    f.rotation = random_rotation(rng);
    f.translation = {rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)};
    for (Vec3& p : m.V) p = mul(f.rotation, p) + f.translation;
    if (noise > 0) {
      Vec3 lo = m.V[0], hi = m.V[0];
      for (const Vec3& p : m.V)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
      const double amp = noise * distance(lo, hi);
      for (Vec3& p : m.V)
        for (int k = 0; k < 3; ++k) p[k] += rng.uniform(-amp, amp);
    }
    f.mesh = std::move(m);
    out.push_back(std::move(f));
  };
  {
    const double r = 1.0;
    add("sphere", QuadricType::ellipsoid, {r, r, r},
        grid(
            [&](double u, double v) {
              return Vec3{r * cos(v) * cos(u), r * cos(v) * sin(u), r * sin(v)};
            },
            -pi, pi, -pi / 2, pi / 2, 48, 24, true, true, true));
  }
  {
    const double a = 3, b = 2, c = 1.2;
    add("ellipsoid", QuadricType::ellipsoid, {a, b, c},
        grid(
            [&](double u, double v) {
              return Vec3{a * cos(v) * cos(u), b * cos(v) * sin(u), c * sin(v)};
            },
            -pi, pi, -pi / 2, pi / 2, 48, 24, true, true, true));
  }
  {
    const double a = 1, b = 0.8, c = 1.5;
    add("hyperboloid1", QuadricType::hyperboloid1, {a, b, c},
        grid(
            [&](double u, double v) {
              return Vec3{a * cosh(v) * cos(u), b * cosh(v) * sin(u), c * sinh(v)};
            },
            -pi, pi, -1, 1, 48, 20, true));
  }
  {
    const double a = 1.2, b = 1, c = 0.8;
    add("hyperboloid2", QuadricType::hyperboloid2, {a, b, c},
        grid(
            [&](double u, double v) {
              return Vec3{a * sinh(v) * cos(u), b * sinh(v) * sin(u), c * cosh(v)};
            },
            -pi, pi, 0, 1.3, 48, 20, true, true));
  }
  {
    const double a = 0.6, b = 0.4;
    add("cone", QuadricType::elliptic_cone, {a, b},
        grid(
            [&](double u, double v) {
              return Vec3{a * v * cos(u), b * v * sin(u), v};
            },
            -pi, pi, 0.5, 2, 48, 20, true));
  }
  {
    const double a = 1.5, b = 1;
    add("elliptic_paraboloid", QuadricType::elliptic_paraboloid, {a, b},
        grid(
            [&](double u, double v) {
              return Vec3{a * v * cos(u), b * v * sin(u), v * v};
            },
            -pi, pi, 0, 1.2, 48, 20, true, true));
  }
  {
    const double a = 1, b = 1.3;
    add("hyperbolic_paraboloid", QuadricType::hyperbolic_paraboloid, {a, b},
        grid(
            [&](double u, double v) {
              return Vec3{a * u, b * v, u * u - v * v};
            },
            -1, 1, -1, 1, 30, 30, false));
  }
  {
    const double a = 1, b = 0.6;
    add("elliptic_cylinder", QuadricType::elliptic_cylinder, {a, b},
        grid(
            [&](double u, double v) {
              return Vec3{a * cos(u), b * sin(u), v};
            },
            -pi, pi, -1.5, 1.5, 48, 12, true));
  }
  {
    const double a = 1, b = 0.7;
    add("hyperbolic_cylinder", QuadricType::hyperbolic_cylinder, {a, b},
        grid(
            [&](double u, double v) {
              return Vec3{a * cosh(u), b * sinh(u), v};
            },
            -1.2, 1.2, -1, 1, 30, 12, false));
  }
  {
    const double a = 1;
    add("parabolic_cylinder", QuadricType::parabolic_cylinder, {a},
        grid(
            [&](double u, double v) {
              return Vec3{u, v, u * u / (a * a)};
            },
            -1, 1, -1, 1, 30, 12, false));
  }
  add("plane", QuadricType::plane, {},
      grid(
          [](double u, double v) {
            return Vec3{u, v, 0};
          },
          -1, 1, -0.7, 0.7, 12, 8, false));
  return out;
}

}  // namespace qc::test
