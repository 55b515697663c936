// Quadric algebra on analytic shapes: exact moments, fitting, type and axes, charts, foot points.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <numeric>
#include <random>
#include <set>

#include "core/errors.h"
#include "fixtures.h"
#include "io/read_mesh.h"
#include "mesh/adjacency.h"
#include "quadric/chart.h"
#include "quadric/classify.h"
#include "quadric/curvature.h"
#include "quadric/distance.h"
#include "quadric/fit.h"
#include "quadric/moments.h"
#include "quadric/project.h"
#include "quadric/proxy.h"
#include "quadric_fixtures.h"

namespace qc {
namespace {

using test::QuadricFixture;
using test::Rng;

std::vector<int> all_faces(const Mesh& m) {
  std::vector<int> f(m.F.size());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = static_cast<int>(i);
  return f;
}

/// z = h(x, y) over the square [−s/2, s/2]², on an nx × ny grid of quads split in two.
Mesh height_field(int nx, int ny, double s, const std::function<double(double, double)>& h) {
  Mesh m;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const double x = s * (-0.5 + 1.0 * i / nx), y = s * (-0.5 + 1.0 * j / ny);
      m.V.push_back({x, y, h(x, y)});
    }
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int a = i * (ny + 1) + j;
      m.F.push_back({a, a + ny + 1, a + ny + 2});
      m.F.push_back({a, a + ny + 2, a + 1});
    }
  return m;
}

// ------------------------------------------------------------------ representation

TEST(Quadric, MatrixFormAndGradientAgreeWithCoefficients) {
  Rng rng(1);
  Quadric q;
  for (double& c : q.c) c = rng.uniform(-1, 1);
  const Vec3 p{0.3, -0.7, 1.1};
  const Mat3 A = q.quadratic_part();
  const double direct = dot(p, mul(A, p)) + dot(q.linear_part(), p) + q.c[0];
  EXPECT_NEAR(q.value(p), direct, 1e-15);
  // Gradient by central differences.
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Vec3 a = p, b = p;
    a[k] += h;
    b[k] -= h;
    EXPECT_NEAR(q.gradient(p)[k], (q.value(a) - q.value(b)) / (2 * h), 1e-8);
  }
  const Quadric back = quadric_from_matrix_form(A, q.linear_part(), q.c[0]);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(back.c[i], q.c[i], 1e-15);
}

TEST(Quadric, AffineSubstitutionEvaluatesTheComposition) {
  Rng rng(2);
  Quadric f;
  for (double& c : f.c) c = rng.uniform(-1, 1);
  Mat3 M;
  for (auto& row : M)
    for (double& v : row) v = rng.uniform(-1, 1);
  const Vec3 t{0.2, -0.4, 0.9};
  const Quadric g = substitute_affine(f, M, t);
  for (int i = 0; i < 10; ++i) {
    const Vec3 y{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
    EXPECT_NEAR(g.value(y), f.value(mul(M, y) + t), 1e-12);
  }
}

// ------------------------------------------------------------------ moments

/// ∫ x^a y^b z^c over the triangle (0, p1, p2), exactly: with x = λ1 p1 + λ2 p2, expand the
/// monomial in λ1, λ2 and use ∫ λ1^i λ2^j dA = 2A i! j! / (i + j + 2)!.
double exact_moment(const Vec3& p1, const Vec3& p2, int a, int b, int c) {
  std::map<std::pair<int, int>, double> poly{{{0, 0}, 1.0}};
  auto times_linear = [&](double c1, double c2) {
    std::map<std::pair<int, int>, double> out;
    for (const auto& [e, v] : poly) {
      out[{e.first + 1, e.second}] += v * c1;
      out[{e.first, e.second + 1}] += v * c2;
    }
    poly = out;
  };
  for (int i = 0; i < a; ++i) times_linear(p1[0], p2[0]);
  for (int i = 0; i < b; ++i) times_linear(p1[1], p2[1]);
  for (int i = 0; i < c; ++i) times_linear(p1[2], p2[2]);
  const double area = 0.5 * norm(cross(p1, p2));
  auto fact = [](int n) { return std::tgamma(n + 1.0); };
  double sum = 0;
  for (const auto& [e, v] : poly)
    sum += v * 2 * area * fact(e.first) * fact(e.second) / fact(e.first + e.second + 2);
  return sum;
}

TEST(Moments, SixPointRuleIsExactUpToDegreeFour) {
  const Vec3 p1{0.7, 0.2, -0.3}, p2{-0.1, 0.9, 0.4};
  const Moments m = triangle_moments({0, 0, 0}, p1, p2);
  for (int a = 0; a <= 4; ++a)
    for (int b = 0; a + b <= 4; ++b)
      for (int c = 0; a + b + c <= 4; ++c) {
        const double exact = exact_moment(p1, p2, a, b, c);
        EXPECT_NEAR(m(a, b, c), exact, 1e-15 * (1 + std::abs(exact))) << a << b << c;
      }
}

TEST(Moments, TaubinMatricesMatchTheirDefinition) {
  const Moments m = triangle_moments({0.1, 0.2, 0.3}, {0.9, 0.1, 0.2}, {0.3, 0.8, -0.4});
  std::array<double, 100> M, N;
  taubin_matrices(m, M, N);
  EXPECT_DOUBLE_EQ(M[0], m.area());
  EXPECT_DOUBLE_EQ(M[4 * 10 + 4], m(4, 0, 0));
  EXPECT_DOUBLE_EQ(M[5 * 10 + 5], m(2, 2, 0));
  EXPECT_DOUBLE_EQ(M[6 * 10 + 9], m(1, 0, 3));
  for (int j = 0; j < 10; ++j) EXPECT_EQ(N[j], 0.0);  // the constant has no gradient
  EXPECT_DOUBLE_EQ(N[1 * 10 + 1], m.area());
  EXPECT_DOUBLE_EQ(N[1 * 10 + 4], 2 * m(1, 0, 0));
  EXPECT_DOUBLE_EQ(N[5 * 10 + 5], m(2, 0, 0) + m(0, 2, 0));
  EXPECT_DOUBLE_EQ(N[5 * 10 + 7], 2 * m(1, 1, 0));
  EXPECT_DOUBLE_EQ(N[8 * 10 + 9], 2 * m(0, 1, 1));
  EXPECT_DOUBLE_EQ(N[9 * 10 + 9], 4 * m(0, 0, 2));
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) EXPECT_DOUBLE_EQ(N[i * 10 + j], N[j * 10 + i]);
}

TEST(Moments, RunSumsEqualTheFaceByFaceSumsOfAnyFaceList) {
  // A torus of 1600 faces: runs of 32 faces grown across edges, and lists that hold whole runs,
  // parts of runs and scattered faces, in ascending and in shuffled order.
  const Mesh m = test::torus(1.0, 0.4, 40, 20);
  const auto fm = face_moments(m);
  const FaceAdjacency adjacency = build_face_adjacency(static_cast<int>(m.V.size()), m.F);
  const RunMoments runs(fm, adjacency.across);
  auto expect_same = [&](const std::vector<int>& faces, const char* what) {
    const Moments a = runs.sum(faces), b = region_moments(fm, faces);
    for (int i = 0; i < 35; ++i)
      EXPECT_NEAR(a.mu[i], b.mu[i], 1e-12 * (1 + std::abs(b.mu[i]))) << what << " mu " << i;
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(a.nn[i], b.nn[i], 1e-12 * (1 + std::abs(b.nn[i]))) << what << " nn " << i;
  };
  std::vector<int> all(m.F.size());
  std::iota(all.begin(), all.end(), 0);
  expect_same(all, "every face");
  std::vector<int> half;  // a band of the torus: faces with their centroid at x > 0.2
  for (int f : all) {
    const Tri& t = m.F[f];
    if (m.V[t[0]][0] + m.V[t[1]][0] + m.V[t[2]][0] > 0.6) half.push_back(f);
  }
  ASSERT_GT(half.size(), 200u);
  ASSERT_LT(half.size(), m.F.size() - 200);
  expect_same(half, "a band");
  std::vector<int> every_third;
  for (int f : all)
    if (f % 3 == 0) every_third.push_back(f);
  expect_same(every_third, "every third face");
  std::vector<int> shuffled = half;
  std::mt19937 random(7);
  std::shuffle(shuffled.begin(), shuffled.end(), random);
  expect_same(shuffled, "a band, shuffled");
  expect_same({5, 900, 17}, "a short list");
  expect_same({}, "no face");
  // The counts a sum keeps between calls are cleared: the same list twice gives the same sum.
  const Moments first = runs.sum(half), again = runs.sum(half);
  for (int i = 0; i < 35; ++i) EXPECT_EQ(first.mu[i], again.mu[i]);
}

TEST(Moments, RegionSumIsWeighted) {
  const Mesh cube = [] {
    Mesh m;
    m.V = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.F = {{0, 1, 2}, {0, 2, 3}};
    return m;
  }();
  const auto fm = face_moments(cube);
  const Moments both = region_moments(fm, {0, 1});
  EXPECT_DOUBLE_EQ(both.area(), 1.0);
  EXPECT_NEAR(both(1, 0, 0), 0.5, 1e-15);
  const Moments half = region_moments(fm, {0, 1}, {1.0, 0.5});
  EXPECT_DOUBLE_EQ(half.area(), 0.75);
}

// ------------------------------------------------------------------ distance

TEST(Distance, TaubinSecondOrderIsALowerBoundOnASphere) {
  // x² + y² + z² = 0.16, scaled arbitrarily: the distance must not depend on the scale.
  Quadric s;
  s.c = {-0.16 * 3, 0, 0, 0, 3, 0, 0, 3, 0, 3};
  EXPECT_NEAR(taubin_distance(s, {0.5, 0, 0}), 0.079150, 1e-6);  // true distance 0.1
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double truth = std::abs(norm(p) - 0.4);
    EXPECT_LE(taubin_distance(s, p), truth + 1e-12);
    EXPECT_TRUE(std::isfinite(taubin_distance(s, p)));
  }
  // At the centre (true distance 0.4): F1 = 0, so d = √(F0 / F2) = √(0.48 / √27).
  EXPECT_NEAR(taubin_distance(s, {0, 0, 0}), std::sqrt(0.48 / std::sqrt(27.0)), 1e-15);
}

TEST(Distance, PlaneDistanceIsExact) {
  Quadric p;
  p.c = {-2, 0, 0, 2, 0, 0, 0, 0, 0, 0};  // 2z - 2 = 0
  EXPECT_DOUBLE_EQ(taubin_distance(p, {5, 7, 3.5}), 2.5);
  // Region error of a unit square at height 1.5 is 0.5².
  Mesh m;
  m.V = {{0, 0, 1.5}, {1, 0, 1.5}, {1, 1, 1.5}, {0, 1, 1.5}};
  m.F = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_NEAR(region_error(m, p, {0, 1}), 0.25, 1e-15);
}

// ------------------------------------------------------------------ fitting and types

struct FitCase {
  QuadricFixture fixture;
  Normalization norm;
  Proxy proxy;
};

FitCase fit_fixture(QuadricFixture f) {
  FitCase c;
  c.norm = normalize_mesh(f.mesh);
  const auto fm = face_moments(f.mesh);
  c.proxy = fit_proxy(fm, all_faces(f.mesh), {});
  c.fixture = std::move(f);
  return c;
}

void expect_type_and_axes(const FitCase& c, const std::string& label) {
  const QuadricFixture& f = c.fixture;
  EXPECT_EQ(to_string(c.proxy.surface.type), std::string(to_string(f.type)))
      << label << " " << f.name;
  if (c.proxy.surface.type != f.type) return;
  std::vector<double> got = c.proxy.surface.axes_in_units(c.norm.scale);
  std::vector<double> want = f.axes;
  ASSERT_EQ(got.size(), want.size()) << f.name;
  // The ellipsoid and hyperboloids order their first two axes by size; compare as sorted where
  // the order is a convention (the z axis stays last).
  if (f.type == QuadricType::ellipsoid) {
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
  } else if (want.size() >= 2) {
    std::sort(got.begin(), got.begin() + 2);
    std::sort(want.begin(), want.begin() + 2);
  }
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_NEAR(got[i], want[i], 0.01 * want[i]) << label << " " << f.name << " axis " << i;
}

TEST(Fit, EveryTypeAndItsAxesUnderRandomRigidMotions) {
  for (unsigned seed : {11u, 12u, 13u}) {
    Rng rng(seed);
    for (QuadricFixture& f : test::quadric_fixtures(rng, 0.0))
      expect_type_and_axes(fit_fixture(std::move(f)), "exact seed " + std::to_string(seed));
  }
}

TEST(Fit, EveryTypeAndItsAxesWithNoiseOf1e4OfTheDiagonal) {
  for (unsigned seed : {21u, 22u, 23u}) {
    Rng rng(seed);
    for (QuadricFixture& f : test::quadric_fixtures(rng, 1e-4))
      expect_type_and_axes(fit_fixture(std::move(f)), "noisy seed " + std::to_string(seed));
  }
}

TEST(Fit, NearlyDevelopableAndPlanarRegionsKeepTheirTypeUnderNoise) {
  // Twenty noise draws each: the cylinder stays a cylinder, the cone a cone, the plane a plane.
  for (unsigned seed = 100; seed < 120; ++seed) {
    Rng rng(seed);
    for (QuadricFixture& f : test::quadric_fixtures(rng, 1e-4)) {
      if (f.name != "elliptic_cylinder" && f.name != "cone" && f.name != "plane" &&
          f.name != "parabolic_cylinder")
        continue;
      const FitCase c = fit_fixture(std::move(f));
      EXPECT_EQ(c.proxy.surface.type, c.fixture.type) << c.fixture.name << " seed " << seed;
    }
  }
}

TEST(Fit, CentreAndAxisDirectionsOfAnEllipsoid) {
  Rng rng(5);
  auto fixtures = test::quadric_fixtures(rng, 0.0);
  QuadricFixture f = fixtures[1];
  ASSERT_EQ(f.name, "ellipsoid");
  const FitCase c = fit_fixture(f);
  const Vec3 center = c.norm.to_input(c.proxy.surface.center);
  EXPECT_NEAR(distance(center, f.translation), 0.0, 1e-6);
  // Canonical z is the short axis 1.2 (the one that differs most), x the long one 3.
  const Vec3 z_true = column(f.rotation, 2), x_true = column(f.rotation, 0);
  EXPECT_NEAR(std::abs(dot(column(c.proxy.surface.rotation, 2), z_true)), 1.0, 1e-6);
  EXPECT_NEAR(std::abs(dot(column(c.proxy.surface.rotation, 0), x_true)), 1.0, 1e-6);
}

TEST(Fit, ConstrainedFitPassesExactlyThroughACircleOffTheSurface) {
  // A unit sphere mesh, constrained through the circle of radius 1.02 at z = 0.3: the best
  // quadric containing that circle is an ellipsoid of revolution close to the sphere, and every
  // point lies on it to rounding.
  const Mesh m = test::uv_sphere(1.0, 40, 80);
  const Moments mom = region_moments(face_moments(m), [&] {
    std::vector<int> f(m.F.size());
    for (std::size_t i = 0; i < f.size(); ++i) f[i] = static_cast<int>(i);
    return f;
  }());
  std::vector<Vec3> circle;
  for (int k = 0; k < 50; ++k) {
    const double t = 2 * std::numbers::pi * k / 50;
    circle.push_back({1.02 * std::cos(t), 1.02 * std::sin(t), 0.3});
  }
  const QuadricFit fit = fit_quadric_through(mom, circle);
  ASSERT_TRUE(fit.valid);
  for (const Vec3& p : circle)
    EXPECT_LT(std::abs(fit.quadric.value(p)) / norm(fit.quadric.gradient(p)), 1e-12);
  const CanonicalQuadric c = classify_quadric(fit.quadric, mom);
  EXPECT_EQ(c.type, QuadricType::ellipsoid);
  EXPECT_NEAR(c.axes[1] / c.axes[0], 1.0, 1e-9);  // still round about z
  // (1.02, 0.3) is 0.024 off the sphere; the best sphere through the circle (centre on z at
  // the origin) is 0.084 off everywhere: the refit bends less than that.
  EXPECT_LT(std::sqrt(fit.lambda), 0.05);
  // Unconstrained it is the plain fit.
  const QuadricFit free_fit = fit_quadric_through(mom, {});
  ASSERT_TRUE(free_fit.valid);
  EXPECT_NEAR(free_fit.lambda, fit_quadric(mom).lambda, 1e-12);
  // Points on no common quadric (a generic space curve) leave no solution.
  std::vector<Vec3> curve;
  for (int k = 0; k < 40; ++k) {
    const double t = 0.1 * k;
    curve.push_back({t, t * t * t, std::sin(3 * t) + t * t * t * t});
  }
  EXPECT_FALSE(fit_quadric_through(mom, curve).valid);
}

TEST(Fit, PlaneRegionIsSingularForTheQuadricAndChosenAsPlane) {
  Rng rng(6);
  auto fixtures = test::quadric_fixtures(rng, 0.0);
  const FitCase c = fit_fixture(fixtures.back());
  ASSERT_EQ(c.fixture.name, "plane");
  EXPECT_FALSE(c.proxy.fit.valid);  // N_rr singular: refused, not divided by
  EXPECT_TRUE(c.proxy.is_plane);
  EXPECT_LT(c.proxy.error, 1e-20);
}

TEST(Fit, PlanePreferenceTakesAFlatEnoughPatchAsPlane) {
  // A very shallow spherical cap (radius 50, 2 units wide): RMS off-plane 0.002 of the
  // diagonal, under δ_plane = 0.005; with δ_plane = 0 the curved fit wins. (So shallow a cap
  // differs from its osculating paraboloid by 1e-6 of its size: either type is supported.)
  const double R = 50;
  Mesh m = height_field(20, 20, 2.0,
                        [&](double x, double y) { return std::sqrt(R * R - x * x - y * y) - R; });
  normalize_mesh(m);
  const auto fm = face_moments(m);
  const Proxy lenient = fit_proxy(fm, all_faces(m), {});
  EXPECT_TRUE(lenient.is_plane);
  ProxyOptions strict;
  strict.delta_plane = 0;
  const Proxy picky = fit_proxy(fm, all_faces(m), {}, strict);
  EXPECT_FALSE(picky.is_plane);
  EXPECT_TRUE(picky.surface.type == QuadricType::ellipsoid ||
              picky.surface.type == QuadricType::elliptic_paraboloid)
      << to_string(picky.surface.type);
  EXPECT_LT(picky.error, lenient.error);
  EXPECT_LT(region_error(m, picky.quadric, all_faces(m)),
            region_error(m, lenient.quadric, all_faces(m)));
}

TEST(Fit, TwoPlanesAtAnAngleAreIntersectingPlanesAndTheProxyFallsBackToAPlane) {
  //   A "V" of two half-planes meeting along the y axis.
  Mesh m = height_field(20, 10, 2.0, [](double x, double) { return 0.7 * std::abs(x); });
  normalize_mesh(m);
  const auto fm = face_moments(m);
  const Moments mo = region_moments(fm, all_faces(m));
  const QuadricFit fit = fit_quadric(mo);
  ASSERT_TRUE(fit.valid);
  EXPECT_EQ(classify_quadric(fit.quadric, mo).type, QuadricType::intersecting_planes);
  EXPECT_TRUE(fit_proxy(fm, all_faces(m), {}).is_plane);
}

// ------------------------------------------------------------------ model selection

/// A surface of revolution about z made like a CSG export: one facet row per profile segment,
/// `segments` facets around (each facet two triangles), rotated by `tilt` radians about x and y.
Mesh revolved_facets(const std::vector<std::array<double, 2>>& profile, int segments,
                     double tilt = 0) {
  Mesh m;
  const double pi = std::numbers::pi;
  const double c = std::cos(tilt), s = std::sin(tilt);
  for (const auto& [r, z] : profile)
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * pi * j / segments;
      Vec3 p{r * std::cos(a), r * std::sin(a), z};
      p = {p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]};   // about x
      p = {c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]};  // about y
      m.V.push_back(p);
    }
  auto id = [&](std::size_t i, int j) { return static_cast<int>(i) * segments + (j % segments); };
  for (std::size_t i = 0; i + 1 < profile.size(); ++i)
    for (int j = 0; j < segments; ++j) {
      m.F.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      m.F.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  return m;
}

Proxy proxy_of(Mesh m) {
  normalize_mesh(m);
  return fit_proxy(face_moments(m), all_faces(m), {});
}

TEST(Fit, AnUprightBandNarrowerThanDeltaPlaneIsNotTakenForAPlane) {
  // A washer's rim: a cylinder band of radius 5 and height 0.1, 72 facets around. Across it,
  // the plane z = 0.05 is within δ_plane of every point (RMS 0.0045 of the diagonal), but it
  // stands across the band: every face's normal is at right angles to it.
  Mesh m = revolved_facets({{{5, 0}}, {{5, 0.1}}}, 72);
  normalize_mesh(m);
  const auto fm = face_moments(m);
  const Moments mo = region_moments(fm, all_faces(m));
  EXPECT_NEAR(normal_agreement(mo, {0, 0, 1}), 0, 1e-12);
  EXPECT_NEAR(normal_agreement(mo, {1, 0, 0}), 0.5, 1e-12);  // half the faces face x
  const Proxy rim = fit_proxy(fm, all_faces(m), {});
  ASSERT_LT(rim.plane_error, 0.005 * 0.005);
  EXPECT_FALSE(rim.is_plane);
  EXPECT_EQ(rim.surface.type, QuadricType::elliptic_cylinder) << to_string(rim.surface.type);
  // Without the test (90°) the plane stands for it, as distances alone would have it.
  ProxyOptions distances_only;
  distances_only.plane_normal_angle = 90;
  EXPECT_TRUE(fit_proxy(fm, all_faces(m), {}, distances_only).is_plane);
  // A flat ring of the same size faces the way its plane does: agreement 1, a plane.
  Mesh ring = revolved_facets({{{5, 0}}, {{5.1, 0}}}, 72);
  normalize_mesh(ring);
  const auto rm = face_moments(ring);
  EXPECT_NEAR(normal_agreement(region_moments(rm, all_faces(ring)), {0, 0, 1}), 1, 1e-12);
  EXPECT_TRUE(fit_proxy(rm, all_faces(ring), {}).is_plane);
}

TEST(ModelSelection, AFacetedCylinderOf12To200FacetsIsOneCircularCylinder) {
  for (int n : {12, 36, 72, 200}) {
    const Proxy p = proxy_of(revolved_facets({{{5, 0}}, {{5, 20}}}, n, 0.4));
    EXPECT_FALSE(p.is_plane) << n;
    EXPECT_EQ(p.surface.type, QuadricType::elliptic_cylinder) << n;
    ASSERT_EQ(p.surface.axes.size(), 2u) << n;
    EXPECT_NEAR(p.surface.axes[0] / p.surface.axes[1], 1.0, 1e-3) << n;  // circular
    // The candidates say what was weighed: the general fit among them, and a circular cylinder
    // within the slack of the best (the general fit, of the same type, is kept).
    ASSERT_GE(p.chosen_candidate, 0);
    double best = 1e300, circular = 1e300;
    bool general = false;
    for (const ModelCandidate& c : p.candidates) {
      general = general || c.family == "general";
      best = std::min(best, c.rms);
      if (c.family == "circular_cylinder") circular = c.rms;
    }
    EXPECT_TRUE(general);
    EXPECT_LE(circular, (1 + ModelOptions{}.slack) * best) << n;
  }
}

TEST(ModelSelection, AConeFrustumIsOneCone) {
  // r 13 → 9 over a height of 8 (a skirt), 72 facets, tilted.
  const Proxy p = proxy_of(revolved_facets({{{13, 0}}, {{9, 8}}}, 72, 0.3));
  EXPECT_EQ(p.surface.type, QuadricType::elliptic_cone);
  ASSERT_EQ(p.surface.axes.size(), 2u);
  EXPECT_NEAR(p.surface.axes[0], 0.5, 0.01);  // slope dr/dz of the frustum
  EXPECT_NEAR(p.surface.axes[1], 0.5, 0.01);
}

TEST(ModelSelection, ALongThinCylinderIsNotAnEllipsoid) {
  // r 3, 46 long, 72 facets: the general fit alone reads a slightly tapered ellipsoid.
  for (double tilt : {0.0, 0.5}) {
    const Proxy p = proxy_of(revolved_facets({{{3, 0}}, {{3, 46}}}, 72, tilt));
    EXPECT_EQ(p.surface.type, QuadricType::elliptic_cylinder) << tilt;
  }
}

TEST(ModelSelection, ANoisyPlaneStaysAPlane) {
  Rng rng(7);
  Mesh m = height_field(30, 30, 2.0, [&](double, double) { return 2e-4 * rng.uniform(-1, 1); });
  const Proxy p = proxy_of(m);
  EXPECT_TRUE(p.is_plane);
  EXPECT_EQ(p.surface.type, QuadricType::plane);
}

TEST(ModelSelection, RealCurvedSurfacesKeepTheirType) {
  // A hyperboloid of one sheet (waist 6, c 10) finely ringed, and an ellipsoid 12 × 8 × 5: no
  // simpler type comes near them.
  std::vector<std::array<double, 2>> waist;
  for (int i = 0; i <= 40; ++i) {
    const double z = -12 + 24.0 * i / 40;
    waist.push_back({6 * std::sqrt(1 + z * z / 100), z});
  }
  const Proxy h = proxy_of(revolved_facets(waist, 96, 0.2));
  EXPECT_EQ(h.surface.type, QuadricType::hyperboloid1);
  Mesh e = test::uv_sphere(1, 48, 96);
  for (Vec3& v : e.V) v = {12 * v[0], 8 * v[1], 5 * v[2]};
  const Proxy ep = proxy_of(e);
  EXPECT_EQ(ep.surface.type, QuadricType::ellipsoid);
  EXPECT_EQ(ep.candidates[ep.chosen_candidate].family, "general");
  // A sphere is one (its three axes equal), and the sphere family fits it as well.
  const Proxy sp = proxy_of(test::uv_sphere(3, 48, 96));
  EXPECT_EQ(sp.surface.type, QuadricType::ellipsoid);
  ASSERT_EQ(sp.surface.axes.size(), 3u);
  EXPECT_NEAR(sp.surface.axes[2] / sp.surface.axes[0], 1.0, 1e-3);
  for (const ModelCandidate& c : sp.candidates) {
    if (c.family == "sphere") {
      EXPECT_LE(c.rms, (1 + ModelOptions{}.slack) * sp.candidates[sp.chosen_candidate].rms);
    }
  }
}

TEST(ModelSelection, FamilyFitsAreExactOnTheirOwnSurfaces) {
  // A circular cylinder about a tilted axis, fitted by the family about that axis: distance 0.
  Mesh m = revolved_facets({{{1, -2}}, {{1, 2}}}, 400, 0.7);
  normalize_mesh(m);
  const Moments mo = region_moments(face_moments(m), all_faces(m));
  const Vec3 axis{std::sin(0.7) * std::cos(0.7), -std::sin(0.7), std::cos(0.7) * std::cos(0.7)};
  const QuadricFit f = fit_quadric_family(mo, QuadricFamily::circular_cylinder, axis);
  ASSERT_TRUE(f.valid);
  EXPECT_EQ(classify_quadric(f.quadric, mo).type, QuadricType::elliptic_cylinder);
  EXPECT_FALSE(fit_quadric_family(mo, QuadricFamily::revolution, {0, 0, 0}).valid);  // no axis
}

TEST(Classify, EveryTypeHasADistinctName) {
  std::set<std::string> names;
  for (QuadricType t : all_quadric_types()) {
    const std::string s = to_string(t);
    EXPECT_NE(s, "unknown");
    names.insert(s);
  }
  EXPECT_EQ(names.size(), all_quadric_types().size());
}

// ------------------------------------------------------------------ charts

/// A canonical quadric of each charted type with a random frame.
std::vector<CanonicalQuadric> charted_quadrics(Rng& rng) {
  std::vector<CanonicalQuadric> out;
  auto make = [&](QuadricType t, std::vector<double> axes, double branch = 1) {
    CanonicalQuadric q;
    q.type = t;
    q.axes = std::move(axes);
    q.rotation = test::random_rotation(rng);
    q.center = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    q.branch = branch;
    out.push_back(q);
  };
  make(QuadricType::plane, {});
  make(QuadricType::ellipsoid, {0.5, 0.3, 0.2});
  make(QuadricType::hyperboloid1, {0.3, 0.2, 0.4});
  make(QuadricType::hyperboloid2, {0.3, 0.25, 0.2}, -1);
  make(QuadricType::elliptic_cone, {0.7, 0.4}, 1);
  make(QuadricType::elliptic_paraboloid, {0.6, 0.4});
  make(QuadricType::hyperbolic_paraboloid, {0.5, 0.7});
  make(QuadricType::elliptic_cylinder, {0.3, 0.2});
  make(QuadricType::hyperbolic_cylinder, {0.3, 0.2}, -1);
  make(QuadricType::parabolic_cylinder, {0.4});
  return out;
}

TEST(Chart, RoundTripsAreExactAwayFromSingularities) {
  Rng rng(7);
  for (const CanonicalQuadric& q : charted_quadrics(rng)) {
    const ChartInfo info = chart_info(q);
    for (int i = 0; i < 200; ++i) {
      const double u = info.periodic_u ? rng.uniform(-3.1, 3.1) : rng.uniform(-1.5, 1.5);
      double v = std::isinf(info.v_min) ? rng.uniform(-1.5, 1.5)
                                        : rng.uniform(info.v_min, std::min(info.v_max, 1.5));
      bool near_singular = false;
      for (double s : info.singular_v) near_singular |= std::abs(v - s) < 1e-3;
      if (q.type == QuadricType::ellipsoid) v = std::clamp(v, -1.5, 1.5);
      if (near_singular) continue;
      const double u0 = rng.uniform(-3, 3);
      const Vec3 p = from_uv(q, {u, v}, u0);
      const Vec3 c = q.to_canonical(p);
      EXPECT_NEAR(q.canonical_value(c), 0.0, 1e-12) << to_string(q.type);
      const Vec2 back = to_uv(q, p, u0);
      const double du = info.periodic_u ? wrap_angle(back[0] - u) : back[0] - u;
      EXPECT_NEAR(du, 0.0, 1e-12) << to_string(q.type);
      EXPECT_NEAR(back[1], v, 1e-12) << to_string(q.type);
      EXPECT_NEAR(distance(from_uv(q, back, u0), p), 0.0, 1e-12) << to_string(q.type);
    }
  }
}

TEST(Chart, PeriodicUWrapsAndPolesCollapse) {
  Rng rng(8);
  const auto qs = charted_quadrics(rng);
  const CanonicalQuadric& ell = qs[1];
  EXPECT_NEAR(distance(from_uv(ell, {3.0, 0.2}), from_uv(ell, {3.0 - 2 * std::numbers::pi, 0.2})),
              0, 1e-14);
  // Every u at v = π/2 is the same point (the pole).
  EXPECT_NEAR(distance(from_uv(ell, {0.1, std::numbers::pi / 2}),
                       from_uv(ell, {2.0, std::numbers::pi / 2})),
              0, 1e-15);
  EXPECT_TRUE(chart_info(ell).periodic_u);
  EXPECT_FALSE(chart_info(qs[6]).periodic_u);  // hyperbolic paraboloid
  EXPECT_THROW(chart_info(CanonicalQuadric{}), SolverError);
}

// ------------------------------------------------------------------ projection

/// Checks that x is a foot point of p on q: on the surface, normal to it, and no farther from p
/// than any of `samples` (points on the surface).
void expect_foot_point(const CanonicalQuadric& q, const Vec3& p, const Vec3& x,
                       const std::vector<Vec3>& samples, const std::string& label) {
  const Quadric f = q.to_quadric();
  const Vec3 g = f.gradient(x);
  const double gn = norm(g);
  ASSERT_GT(gn, 0) << label;
  EXPECT_LT(std::abs(f.value(x)) / gn, 1e-10) << label << " off the surface";
  const Vec3 d = p - x;
  if (norm(d) > 1e-9) {
    EXPECT_LT(norm(cross(d, g)) / (norm(d) * gn), 1e-8) << label << " not normal";
  }
  for (const Vec3& s : samples)
    EXPECT_LE(distance(p, x), distance(p, s) + 1e-10) << label << " not closest";
}

TEST(Project, FootPointsOnEveryChartedType) {
  Rng rng(9);
  for (const CanonicalQuadric& q : charted_quadrics(rng)) {
    const ChartInfo info = chart_info(q);
    std::vector<Vec3> samples;
    for (int i = 0; i <= 60; ++i)
      for (int j = 0; j <= 60; ++j) {
        const double u =
            info.periodic_u ? -std::numbers::pi + 2 * std::numbers::pi * i / 60 : -2 + 4.0 * i / 60;
        const double v = q.type == QuadricType::ellipsoid ? -1.5707 + 3.1414 * j / 60
                         : std::isinf(info.v_min)         ? -2 + 4.0 * j / 60
                                                          : 2.0 * j / 60;
        samples.push_back(from_uv(q, {u, v}));
      }
    for (int i = 0; i < 100; ++i) {
      const Vec3 s = samples[static_cast<std::size_t>(
          rng.uniform(0, static_cast<double>(samples.size()) - 1))];
      const Vec3 p =
          s + Vec3{rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)};
      expect_foot_point(q, p, project_to_quadric(q, p), samples, to_string(q.type));
    }
  }
}

TEST(Project, SphereAndCylinderFootPointsMatchClosedForms) {
  CanonicalQuadric s;
  s.type = QuadricType::ellipsoid;
  s.axes = {0.4, 0.4, 0.4};
  s.rotation = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  s.center = {0.1, 0.2, 0.3};
  CanonicalQuadric cyl = s;
  cyl.type = QuadricType::elliptic_cylinder;
  cyl.axes = {0.3, 0.3};
  Rng rng(10);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const Vec3 d = p - s.center;
    EXPECT_LT(distance(project_to_quadric(s, p), s.center + (0.4 / norm(d)) * d), 1e-12);
    const Vec3 radial{d[0], d[1], 0};
    const Vec3 want = s.center + Vec3{0, 0, d[2]} + (0.3 / norm(radial)) * radial;
    EXPECT_LT(distance(project_to_quadric(cyl, p), want), 1e-12);
  }
}

TEST(Project, PointsOnAxesAndAtCentres) {
  // At an ellipsoid's centre the closest points are the ends of the shortest axis.
  CanonicalQuadric e;
  e.type = QuadricType::ellipsoid;
  e.axes = {0.5, 0.3, 0.2};
  e.rotation = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const Vec3 x = project_to_quadric(e, {0, 0, 0});
  EXPECT_NEAR(std::abs(x[2]), 0.2, 1e-12);
  EXPECT_NEAR(std::hypot(x[0], x[1]), 0.0, 1e-12);
  // On the long axis inside: the foot is off-axis (the evolute case) or the axis end.
  const Vec3 y = project_to_quadric(e, {0.45, 0, 0});
  EXPECT_NEAR(e.canonical_value(y), 0.0, 1e-12);
  EXPECT_LE(distance(y, {0.45, 0, 0}), 0.05 + 1e-12);
  // Cone apex projects to itself; a point on a cylinder's axis lands at the radius.
  CanonicalQuadric cone = e;
  cone.type = QuadricType::elliptic_cone;
  cone.axes = {0.5, 0.5};
  EXPECT_NEAR(norm(project_to_quadric(cone, {0, 0, 0})), 0.0, 1e-15);
  CanonicalQuadric cyl = e;
  cyl.type = QuadricType::elliptic_cylinder;
  cyl.axes = {0.3, 0.3};
  const Vec3 z = project_to_quadric(cyl, {0, 0, 0.7});
  EXPECT_NEAR(std::hypot(z[0], z[1]), 0.3, 1e-12);
  EXPECT_NEAR(z[2], 0.7, 1e-12);
}

TEST(Project, FittedProxiesProjectOntoTheirOwnSurface) {
  Rng rng(31);
  for (QuadricFixture& f : test::quadric_fixtures(rng, 1e-4)) {
    const FitCase c = fit_fixture(std::move(f));
    const Quadric q = c.proxy.surface.to_quadric();
    for (std::size_t i = 0; i < c.fixture.mesh.V.size(); i += 7) {
      const Vec3 p = c.fixture.mesh.V[i] + Vec3{0.01, -0.02, 0.015};
      const Vec3 x = project_to_quadric(c.proxy.surface, p);
      EXPECT_LT(std::abs(q.value(x)) / norm(q.gradient(x)), 1e-10) << c.fixture.name;
    }
  }
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

/// A canonical quadric of `type` and `axes` turned and moved at random (the curvature does not
/// depend on the frame).
CanonicalQuadric placed(QuadricType type, std::vector<double> axes, test::Rng& rng) {
  CanonicalQuadric q;
  q.type = type;
  q.axes = std::move(axes);
  q.rotation = test::random_rotation(rng);
  q.center = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
  return q;
}

TEST(GaussianCurvature, MatchesTheClosedFormsOfSpheresEllipsoidsHyperboloidsAndCylinders) {
  test::Rng rng(17);
  // A sphere of radius 2: 1/4 everywhere.
  const CanonicalQuadric sphere = placed(QuadricType::ellipsoid, {2, 2, 2}, rng);
  for (int i = 0; i < 20; ++i) {
    const Vec3 p = from_uv(sphere, {rng.uniform(-3, 3), rng.uniform(-1.5, 1.5)});
    EXPECT_NEAR(gaussian_curvature(sphere.to_quadric(), p), 0.25, 1e-9);
  }
  // An ellipsoid at the end of its a axis: a² / (b² c²); at the end of c: c² / (a² b²).
  const CanonicalQuadric e = placed(QuadricType::ellipsoid, {3, 2, 1.5}, rng);
  EXPECT_NEAR(gaussian_curvature(e.to_quadric(), e.from_canonical({3, 0, 0})), 9.0 / (4 * 2.25),
              1e-9);
  EXPECT_NEAR(gaussian_curvature(e.to_quadric(), e.from_canonical({0, 0, 1.5})), 2.25 / (9 * 4),
              1e-9);
  // x² + y² − z² = 1 at its waist: principal curvatures 1 and −1.
  const CanonicalQuadric h = placed(QuadricType::hyperboloid1, {1, 1, 1}, rng);
  EXPECT_NEAR(gaussian_curvature(h.to_quadric(), h.from_canonical({1, 0, 0})), -1, 1e-9);
  // Cylinders and cones are developable.
  const CanonicalQuadric c = placed(QuadricType::elliptic_cylinder, {1.5, 0.7}, rng);
  const CanonicalQuadric k = placed(QuadricType::elliptic_cone, {0.5, 0.8}, rng);
  for (int i = 0; i < 10; ++i) {
    const Vec2 uv{rng.uniform(-3, 3), rng.uniform(0.5, 2)};
    EXPECT_NEAR(gaussian_curvature(c.to_quadric(), from_uv(c, uv)), 0, 1e-9);
    EXPECT_NEAR(gaussian_curvature(k.to_quadric(), from_uv(k, uv)), 0, 1e-9);
  }
}

}  // namespace
}  // namespace qc
