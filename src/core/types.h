#pragma once
/// \file types.h
/// Plain geometric types shared by every stage. No Eigen, no CGAL: this header is cheap to
/// include everywhere.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace qc {

/// A point or vector in 3D, in whatever units the owner documents.
using Vec3 = std::array<double, 3>;
/// A point or vector in 2D.
using Vec2 = std::array<double, 2>;
/// A triangle as three vertex indices, counter-clockwise seen from outside.
using Tri = std::array<int, 3>;
/// A 3x3 matrix, row-major: m[row][col].
using Mat3 = std::array<std::array<double, 3>, 3>;

inline Vec2 operator+(const Vec2& a, const Vec2& b) { return {a[0] + b[0], a[1] + b[1]}; }
inline Vec2 operator-(const Vec2& a, const Vec2& b) { return {a[0] - b[0], a[1] - b[1]}; }
inline Vec2 operator*(double s, const Vec2& a) { return {s * a[0], s * a[1]}; }
inline double dot(const Vec2& a, const Vec2& b) { return a[0] * b[0] + a[1] * b[1]; }
/// The z component of the cross product of a and b (twice the signed area of o, a, b).
inline double cross(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }
/// Euclidean length of a 2D vector.
inline double length(const Vec2& a) { return std::hypot(a[0], a[1]); }
inline double distance(const Vec2& a, const Vec2& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}
inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline Vec3 operator*(const Vec3& a, double s) { return s * a; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double distance(const Vec3& a, const Vec3& b) { return norm(a - b); }
inline bool is_finite(const Vec3& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

/// Whether the triangle abc has no area to speak of: twice its area (|ab × ac|) at most 10⁻¹⁰
/// of its longest edge squared, i.e. its height below 10⁻¹⁰ of its length (a needle or a cap
/// of three nearly collinear points). Such a sliver has no shape to keep on paper: the
/// flattenings give it no weight, and neither the pipeline's measures nor `evaluate` count
/// it as flipped. Scale-free.
inline bool is_sliver_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double l = std::max({dot(b - a, b - a), dot(c - b, c - b), dot(a - c, a - c)});
  return !(norm(cross(b - a, c - a)) > 1e-10 * l);
}

/// m · v
inline Vec3 mul(const Mat3& m, const Vec3& v) { return {dot(m[0], v), dot(m[1], v), dot(m[2], v)}; }
/// mᵀ · v
inline Vec3 mul_transposed(const Mat3& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
          m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
          m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2]};
}
/// Column k of m.
inline Vec3 column(const Mat3& m, int k) { return {m[0][k], m[1][k], m[2][k]}; }

}  // namespace qc
