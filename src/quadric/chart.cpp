#include "quadric/chart.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/errors.h"

namespace qc {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

[[noreturn]] void no_chart(QuadricType t) {
  throw SolverError(std::string("no (u,v) chart for a quadric of type ") + to_string(t));
}

}  // namespace

double wrap_angle(double u) {
  double w = std::remainder(u, 2 * kPi);  // in [−π, π]
  if (w >= kPi) w -= 2 * kPi;
  return w;
}

bool has_chart(QuadricType t) {
  switch (t) {
    case QuadricType::plane:
    case QuadricType::ellipsoid:
    case QuadricType::hyperboloid1:
    case QuadricType::hyperboloid2:
    case QuadricType::elliptic_cone:
    case QuadricType::elliptic_paraboloid:
    case QuadricType::hyperbolic_paraboloid:
    case QuadricType::elliptic_cylinder:
    case QuadricType::hyperbolic_cylinder:
    case QuadricType::parabolic_cylinder:
      return true;
    default:
      return false;
  }
}

ChartInfo chart_info(const CanonicalQuadric& q) {
  ChartInfo c;
  switch (q.type) {
    case QuadricType::plane:
    case QuadricType::hyperbolic_paraboloid:
    case QuadricType::parabolic_cylinder:
      c = {false, -kInf, kInf, -kInf, kInf, {}};
      break;
    case QuadricType::ellipsoid:
      c = {true, -kPi, kPi, -kPi / 2, kPi / 2, {-kPi / 2, kPi / 2}};
      break;
    case QuadricType::hyperboloid1:
      c = {true, -kPi, kPi, -kInf, kInf, {}};
      break;
    case QuadricType::hyperboloid2:
      c = {true, -kPi, kPi, 0, kInf, {0.0}};
      break;
    case QuadricType::elliptic_cone:
      c = {true, -kPi, kPi, -kInf, kInf, {0.0}};
      break;
    case QuadricType::elliptic_paraboloid:
      c = {true, -kPi, kPi, 0, kInf, {0.0}};
      break;
    case QuadricType::elliptic_cylinder:
      c = {true, -kPi, kPi, -kInf, kInf, {}};
      break;
    case QuadricType::hyperbolic_cylinder:
      c = {false, -kInf, kInf, -kInf, kInf, {}};
      break;
    default:
      no_chart(q.type);
  }
  return c;
}

Vec3 from_uv(const CanonicalQuadric& q, const Vec2& uv, double u_origin) {
  const double v = uv[1];
  const auto& ax = q.axes;
  Vec3 c{};
  const double u = uv[0] + u_origin;
  switch (q.type) {
    case QuadricType::plane:
      c = {uv[0], v, 0};
      break;
    case QuadricType::ellipsoid:
      c = {ax[0] * std::cos(v) * std::cos(u), ax[1] * std::cos(v) * std::sin(u),
           ax[2] * std::sin(v)};
      break;
    case QuadricType::hyperboloid1:
      c = {ax[0] * std::cosh(v) * std::cos(u), ax[1] * std::cosh(v) * std::sin(u),
           ax[2] * std::sinh(v)};
      break;
    case QuadricType::hyperboloid2:
      c = {ax[0] * std::sinh(v) * std::cos(u), ax[1] * std::sinh(v) * std::sin(u),
           q.branch * ax[2] * std::cosh(v)};
      break;
    case QuadricType::elliptic_cone:
      c = {ax[0] * v * std::cos(u), ax[1] * v * std::sin(u), v};
      break;
    case QuadricType::elliptic_paraboloid:
      c = {ax[0] * v * std::cos(u), ax[1] * v * std::sin(u), v * v};
      break;
    case QuadricType::hyperbolic_paraboloid:
      c = {ax[0] * uv[0], ax[1] * v, uv[0] * uv[0] - v * v};
      break;
    case QuadricType::elliptic_cylinder:
      c = {ax[0] * std::cos(u), ax[1] * std::sin(u), v};
      break;
    case QuadricType::hyperbolic_cylinder:
      c = {q.branch * ax[0] * std::cosh(uv[0]), ax[1] * std::sinh(uv[0]), v};
      break;
    case QuadricType::parabolic_cylinder:
      c = {uv[0], v, uv[0] * uv[0] / (ax[0] * ax[0])};
      break;
    default:
      no_chart(q.type);
  }
  return q.from_canonical(c);
}

Vec2 to_uv(const CanonicalQuadric& q, const Vec3& p, double u_origin) {
  const Vec3 c = q.to_canonical(p);
  const auto& ax = q.axes;
  const double x = c[0], y = c[1], z = c[2];
  auto angle = [&](double ya, double xa) { return wrap_angle(std::atan2(ya, xa) - u_origin); };
  switch (q.type) {
    case QuadricType::plane:
      return {x, y};
    case QuadricType::ellipsoid: {
      // v from the ratio of the in-plane radius and z: accurate near the poles and the equator.
      const double rho = std::hypot(x / ax[0], y / ax[1]);
      return {angle(y / ax[1], x / ax[0]), std::atan2(z / ax[2], rho)};
    }
    case QuadricType::hyperboloid1:
      return {angle(y / ax[1], x / ax[0]), std::asinh(z / ax[2])};
    case QuadricType::hyperboloid2: {
      const double rho = std::hypot(x / ax[0], y / ax[1]);
      return {angle(y / ax[1], x / ax[0]), std::asinh(rho)};
    }
    case QuadricType::elliptic_cone: {
      const double s = z < 0 ? -1.0 : 1.0;
      return {angle(s * y / ax[1], s * x / ax[0]), z};
    }
    case QuadricType::elliptic_paraboloid:
      return {angle(y / ax[1], x / ax[0]), std::hypot(x / ax[0], y / ax[1])};
    case QuadricType::hyperbolic_paraboloid:
      return {x / ax[0], y / ax[1]};
    case QuadricType::elliptic_cylinder:
      return {angle(y / ax[1], x / ax[0]), z};
    case QuadricType::hyperbolic_cylinder:
      return {std::asinh(y / ax[1]), z};
    case QuadricType::parabolic_cylinder:
      return {x, y};
    default:
      no_chart(q.type);
  }
}

std::array<double, 2> chart_speeds(const CanonicalQuadric& q, const Vec2& uv) {
  const double h = 1e-6;
  const Vec3 du = from_uv(q, {uv[0] + h, uv[1]}) - from_uv(q, {uv[0] - h, uv[1]});
  const Vec3 dv = from_uv(q, {uv[0], uv[1] + h}) - from_uv(q, {uv[0], uv[1] - h});
  return {norm(du) / (2 * h), norm(dv) / (2 * h)};
}

}  // namespace qc
