// Unfolding methods: isometric on developable pieces, exact boundary lengths for BFF, ABF++
// better than LSCM on a gore, the measures against hand-computed values, the overlap detector.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <set>

#include "core/errors.h"
#include "core/polygon2d.h"
#include "cut/piece_split.h"
#include "io/read_mesh.h"
#include "mesh/mesh_facts.h"
#include "quadric/moments.h"
#include "seams/seams.h"
#include "segment/segmentation.h"
#include "unfold/abf.h"
#include "unfold/arap.h"
#include "unfold/bff.h"
#include "unfold/choose.h"
#include "unfold/close_cuts.h"
#include "unfold/developable_surface.h"
#include "unfold/flatten_pieces.h"
#include "unfold/lscm.h"
#include "unfold/measure.h"
#include "unfold/method.h"
#include "unfold/tutte.h"
#include "unfold/untangle.h"

namespace qc {
namespace {

constexpr double kPi = std::numbers::pi;
using Surface = std::function<Vec3(double, double)>;

/// A (nu × nv)-quad grid over [0,1]² mapped by `f`, two triangles per quad, counter-clockwise
/// in (s, t).
Mesh grid_surface(int nu, int nv, const Surface& f) {
  Mesh m;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
      m.V.push_back(f(static_cast<double>(i) / nu, static_cast<double>(j) / nv));
  auto id = [&](int i, int j) { return j * (nu + 1) + i; };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

/// A disk of `rings` concentric rings (ring k has 6k vertices) around a centre vertex, mapped
/// by `f(ρ, φ)` with ρ ∈ [0, 1] the ring radius and φ the angle. Well-shaped triangles.
Mesh disk_surface(int rings, const Surface& f) {
  Mesh m;
  m.V.push_back(f(0, 0));
  std::vector<int> first{0}, count{1};
  for (int k = 1; k <= rings; ++k) {
    first.push_back(static_cast<int>(m.V.size()));
    count.push_back(6 * k);
    for (int j = 0; j < 6 * k; ++j)
      m.V.push_back(f(static_cast<double>(k) / rings, 2 * kPi * j / (6 * k)));
  }
  for (int k = 1; k <= rings; ++k) {
    const int na = count[k - 1], nb = count[k];
    auto a = [&](int i) { return first[k - 1] + i % na; };
    auto b = [&](int j) { return first[k] + j % nb; };
    int i = 0, j = 0;
    while (i < na || j < nb) {
      // Advance on the inner ring when its next vertex comes first by angle.
      const bool inner = k > 1 && i < na && (j == nb || (i + 1) * nb < (j + 1) * na);
      if (inner) {
        m.F.push_back({a(i), b(j), a(i + 1)});
        ++i;
      } else {
        m.F.push_back({a(i), b(j), b(j + 1)});
        ++j;
        if (k == 1) i = na;  // the centre is one vertex
      }
    }
  }
  return m;
}

/// A flat piece: a 2 × 1 rectangle with jittered inner vertices, turned and moved in space.
Mesh plane_piece() {
  Mesh m = grid_surface(20, 10, [](double s, double t) { return Vec3{2 * s, t, 0}; });
  for (std::size_t v = 0; v < m.V.size(); ++v) {
    const double x = m.V[v][0], y = m.V[v][1];
    if (x <= 0 || x >= 2 || y <= 0 || y >= 1) continue;
    // Deterministic jitter of up to 0.3 of a cell.
    m.V[v][0] += 0.03 * std::sin(12.9898 * static_cast<double>(v));
    m.V[v][1] += 0.03 * std::cos(78.233 * static_cast<double>(v));
  }
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (Vec3& p : m.V) p = {c * p[0] - s * p[2] + 3, p[1] + 1, s * p[0] + c * p[2] - 2};
  return m;
}

/// A cylinder of radius 1.5 cut open along a generator: 270° of it, height 2.
Mesh cylinder_patch() {
  return grid_surface(36, 12, [](double s, double t) {
    const double a = 1.5 * kPi * s;
    return Vec3{1.5 * std::cos(a), 1.5 * std::sin(a), 2 * t};
  });
}

/// A cone of half-angle 30° between 0.5 and 2 from its apex along the generators, 270° of it.
Mesh cone_patch() {
  const double half = kPi / 6;
  return grid_surface(36, 12, [&](double s, double t) {
    const double a = 1.5 * kPi * s, r = 0.5 + 1.5 * t;
    return Vec3{r * std::sin(half) * std::cos(a), r * std::sin(half) * std::sin(a),
                r * std::cos(half)};
  });
}

/// The upper half of a sphere of radius 2 (boundary on the equator).
Mesh hemisphere_cap() {
  return disk_surface(16, [](double rho, double phi) {
    const double th = 0.5 * kPi * rho;
    return Vec3{2 * std::sin(th) * std::cos(phi), 2 * std::sin(th) * std::sin(phi),
                2 * std::cos(th)};
  });
}

/// A 30° lune of the ellipsoid with semi-axes (1, 0.7, 0.5) from 5° to 175° of polar angle.
Mesh ellipsoid_gore() {
  return grid_surface(8, 60, [](double s, double t) {
    const double ph = kPi / 6 * s, th = kPi / 36 + (kPi - kPi / 18) * t;
    return Vec3{std::sin(th) * std::cos(ph), 0.7 * std::sin(th) * std::sin(ph), 0.5 * std::cos(th)};
  });
}

/// The saddle z = 0.4 (x² − y²) over the unit disk.
Mesh saddle() {
  return disk_surface(14, [](double rho, double phi) {
    const double x = rho * std::cos(phi), y = rho * std::sin(phi);
    return Vec3{x, y, 0.4 * (x * x - y * y)};
  });
}

void expect_isometric(const Mesh& m, const std::vector<Vec2>& uv, const char* what) {
  const UnfoldQuality q = measure_unfolding(m, uv);
  EXPECT_LE(q.max_stretch, 1e-6) << what;
  EXPECT_LE(q.max_boundary_error, 1e-6) << what;
  EXPECT_EQ(q.flipped, 0) << what;
  EXPECT_FALSE(q.overlap) << what;
}

TEST(Tutte, MapsASaddleOneToOneWithItsBoundaryOnACircleOfItsLength) {
  // A strongly curved saddle with sheared, uneven triangles.
  const Mesh m = grid_surface(24, 9, [](double s, double t) {
    const double x = 2 * s * s - 1, y = 2 * t - 1;
    return Vec3{x, y + 0.3 * x, 0.8 * (x * x - y * y)};
  });
  const std::vector<Vec2> uv = tutte_embedding(m);
  ASSERT_EQ(uv.size(), m.V.size());
  for (const Tri& t : m.F) {
    const double a = (uv[t[1]][0] - uv[t[0]][0]) * (uv[t[2]][1] - uv[t[0]][1]) -
                     (uv[t[1]][1] - uv[t[0]][1]) * (uv[t[2]][0] - uv[t[0]][0]);
    EXPECT_GT(a, 0);
  }
  // The border of the grid: on one circle whose circumference is the 3D border's length.
  double length = 0;
  const int nu = 24, nv = 9;
  auto id = [&](int i, int j) { return j * (nu + 1) + i; };
  std::vector<int> border;
  for (int i = 0; i < nu; ++i) border.push_back(id(i, 0));
  for (int j = 0; j < nv; ++j) border.push_back(id(nu, j));
  for (int i = nu; i > 0; --i) border.push_back(id(i, nv));
  for (int j = nv; j > 0; --j) border.push_back(id(0, j));
  for (std::size_t k = 0; k < border.size(); ++k)
    length += distance(m.V[border[k]], m.V[border[(k + 1) % border.size()]]);
  const double radius = length / (2 * kPi);
  for (int v : border) EXPECT_NEAR(std::hypot(uv[v][0], uv[v][1]), radius, 1e-12 * radius);
}

TEST(MeanValueLayout, PutsAFlatGridsFreeVerticesBackWhereTheyWere) {
  // Floater's weights reproduce a flat mesh: vertices freed and scattered come back exactly.
  const Mesh m = grid_surface(6, 5, [](double s, double t) {
    return Vec3{2 * s + 0.3 * t * t, t, 0};
  });
  std::vector<Vec2> uv;
  for (const Vec3& x : m.V) uv.push_back({x[0], x[1]});
  const std::vector<Vec2> truth = uv;
  std::vector<char> free(m.V.size(), 0);
  for (int v : {8, 9, 15, 16, 22}) free[v] = 1, uv[v] = {5.0 + v, -3.0};
  mean_value_layout(m, uv, free);
  for (std::size_t v = 0; v < uv.size(); ++v) {
    EXPECT_NEAR(uv[v][0], truth[v][0], 1e-12) << v;
    EXPECT_NEAR(uv[v][1], truth[v][1], 1e-12) << v;
  }
  EXPECT_THROW(mean_value_layout(m, uv, std::vector<char>(3, 1)), SolverError);
}

TEST(UntangleFlips, AVertexPushedAcrossItsNeighboursIsLaidBackAndTheBoundaryStays) {
  const Mesh m = grid_surface(8, 8, [](double s, double t) { return Vec3{s, t, 0}; });
  std::vector<Vec2> uv;
  for (const Vec3& x : m.V) uv.push_back({x[0], x[1]});
  // Vertex (3, 3) pushed two cells to the right: its fan turns over.
  const int pushed = 3 * 9 + 3;
  uv[pushed][0] += 0.25;
  std::vector<Vec2> before = uv;
  ASSERT_GT(measure_unfolding(m, uv).flipped, 0);
  const UntangleResult r = untangle_flips(m, uv);
  EXPECT_GT(r.flipped_before, 0);
  EXPECT_EQ(r.flipped_after, 0);
  EXPECT_GE(r.moved, 1);
  const UnfoldQuality q = measure_unfolding(m, uv);
  EXPECT_EQ(q.flipped, 0);
  EXPECT_LE(q.max_stretch, 1e-9);  // a flat grid: the freed vertices go back exactly
  for (int i = 0; i <= 8; ++i)
    for (int v : {i, 8 * 9 + i, i * 9, i * 9 + 8}) {  // the border did not move
      EXPECT_EQ(uv[v][0], before[v][0]);
      EXPECT_EQ(uv[v][1], before[v][1]);
    }
  // A map without flips is left as it is.
  const std::vector<Vec2> good = uv;
  EXPECT_EQ(untangle_flips(m, uv).moved, 0);
  EXPECT_EQ(uv, good);
}

TEST(UnfoldMethodNames, RoundTrip) {
  for (UnfoldMethod m : all_unfold_methods()) {
    const auto parsed = parse_unfold_method(to_string(m));
    ASSERT_TRUE(parsed.has_value());
    EXPECT_EQ(*parsed, m);
  }
  EXPECT_EQ(all_unfold_methods().size(), 5u);
  EXPECT_STREQ(to_string(UnfoldMethod::abf), "abf");
  EXPECT_FALSE(parse_unfold_method("ABF").has_value());
  EXPECT_FALSE(parse_unfold_method("").has_value());
}

TEST(UnfoldMeasure, StretchedTriangleByHand) {
  Mesh m;
  m.V = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.F = {{0, 1, 2}};
  // x stretched by 2, y squeezed to 1/2: σ = (2, ½).
  const UnfoldQuality q = measure_unfolding(m, {{0, 0}, {2, 0}, {0, 0.5}});
  EXPECT_NEAR(q.max_stretch, 1.0, 1e-14);  // max(2, 1/½) − 1
  EXPECT_NEAR(q.mean_stretch, 1.0, 1e-14);
  EXPECT_NEAR(q.mean_conformal, 3.0, 1e-14);  // σ1/σ2 − 1
  EXPECT_NEAR(q.mean_area, 0.0, 1e-14);       // σ1σ2 = 1
  EXPECT_NEAR(q.area_ratio, 1.0, 1e-14);
  const double r2 = std::sqrt(2.0), d = std::sqrt(4.25);
  EXPECT_NEAR(q.boundary_length_3d, 2 + r2, 1e-14);
  EXPECT_NEAR(q.boundary_length_2d, 2.5 + d, 1e-14);
  EXPECT_NEAR(q.boundary_error, (1 + (d - r2) + 0.5) / (2 + r2), 1e-14);
  EXPECT_NEAR(q.max_boundary_error, 1.0, 1e-14);  // the edge of length 1 became 2
  const double s = (2 + r2) / (2.5 + d);
  EXPECT_NEAR(q.D, std::abs(2 * s - 1) + std::abs(d * s - r2) + std::abs(0.5 * s - 1), 1e-14);
  EXPECT_NEAR(q.D_mean,
              (std::abs(2 * s - 1) + std::abs(d * s / r2 - 1) + std::abs(0.5 * s - 1)) / 3, 1e-14);
  EXPECT_EQ(q.flipped, 0);
  EXPECT_FALSE(q.overlap);
  EXPECT_TRUE(q.valid());
}

TEST(UnfoldMeasure, ShearedAndFlippedTriangles) {
  Mesh m;
  m.V = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.F = {{0, 1, 2}};
  // A shear [[1, 1], [0, 1]]: σ1 = golden ratio, σ2 = its inverse.
  const double golden = (1 + std::sqrt(5.0)) / 2;
  const UnfoldQuality sheared = measure_unfolding(m, {{0, 0}, {1, 0}, {1, 1}});
  EXPECT_NEAR(sheared.max_stretch, golden - 1, 1e-14);
  EXPECT_NEAR(sheared.mean_conformal, golden * golden - 1, 1e-13);
  EXPECT_NEAR(sheared.area_ratio, 1.0, 1e-14);
  // A mirror image is an isometry but flipped.
  const UnfoldQuality mirrored = measure_unfolding(m, {{0, 0}, {0, 1}, {1, 0}});
  EXPECT_NEAR(mirrored.max_stretch, 0.0, 1e-14);
  EXPECT_EQ(mirrored.flipped, 1);
  EXPECT_NEAR(mirrored.area_ratio, -1.0, 1e-14);
  EXPECT_FALSE(mirrored.valid());
}

/// A straight strip of `n` quads, 3D, and a 2D map of it along the spiral r = 1 + bθ.
std::pair<Mesh, std::vector<Vec2>> spiral_strip(double b, double turns, int n, double width) {
  Mesh m;
  std::vector<Vec2> uv;
  for (int i = 0; i <= n; ++i) {
    const double th = 2 * kPi * turns * i / n, r = 1 + b * th;
    for (int side = 0; side < 2; ++side) {
      const double rr = r + (side == 0 ? 0.5 : -0.5) * width;
      uv.push_back({rr * std::cos(th), rr * std::sin(th)});
      m.V.push_back({static_cast<double>(i) * 0.1, side * width, 0});
    }
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, c = 2 * i + 2;
    // Side 1 is on the left of the strip in 3D; on the counter-clockwise spiral that is inside.
    m.F.push_back({a, c, c + 1});
    m.F.push_back({a, c + 1, a + 1});
  }
  return {m, uv};
}

TEST(UnfoldMeasure, OverlapDetectorFlagsSpiralStrip) {
  // Turns 2πb = 0.31 apart, strip 0.4 wide: every turn covers part of the previous one.
  auto [m, uv] = spiral_strip(0.05, 3, 600, 0.4);
  const UnfoldQuality q = measure_unfolding(m, uv);
  EXPECT_EQ(q.flipped, 0);
  EXPECT_TRUE(q.overlap);
  // The turns' outlines run side by side; they cross where the strip starts and ends.
  EXPECT_GE(q.boundary_crossings, 2);
  EXPECT_FALSE(q.valid());
  // Turns 0.63 apart: clean.
  auto [m2, uv2] = spiral_strip(0.1, 3, 600, 0.4);
  const UnfoldQuality q2 = measure_unfolding(m2, uv2);
  EXPECT_EQ(q2.flipped, 0);
  EXPECT_FALSE(q2.overlap);
  EXPECT_EQ(q2.boundary_crossings, 0);
  EXPECT_TRUE(q2.valid());
}

TEST(UnfoldMeasure, PolygonCrossingsByHand) {
  EXPECT_EQ(count_polygon_crossings({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), 0);
  // A bow tie: its two long edges cross once.
  EXPECT_EQ(count_polygon_crossings({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), 1);
  // A spike that folds straight back along itself.
  EXPECT_EQ(count_polygon_crossings({{0, 0}, {2, 0}, {1, 0}, {1, 1}}), 2);
}

TEST(UnfoldDisk, RejectsPiecesThatAreNotDisks) {
  Mesh tetra;
  tetra.V = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.F = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  EXPECT_THROW(lscm(tetra), SolverError);
  // An open cylinder has two boundary loops.
  Mesh tube = grid_surface(12, 3, [](double s, double t) {
    return Vec3{std::cos(2 * kPi * s), std::sin(2 * kPi * s), t};
  });
  // Weld the seam s = 1 onto s = 0.
  for (Tri& f : tube.F)
    for (int& v : f)
      if (v % 13 == 12) v -= 12;
  Mesh welded;
  std::vector<int> remap(tube.V.size(), -1);
  for (std::size_t v = 0; v < tube.V.size(); ++v)
    if (v % 13 != 12) remap[v] = static_cast<int>(welded.V.size()), welded.V.push_back(tube.V[v]);
  for (Tri f : tube.F) welded.F.push_back({remap[f[0]], remap[f[1]], remap[f[2]]});
  EXPECT_THROW(bff(welded), SolverError);
  // The measure takes a piece with holes (a welded ring's), but not a closed one: a map of the
  // tube onto one point turns every triangle over.
  EXPECT_EQ(measure_unfolding(welded, std::vector<Vec2>(welded.V.size())).flipped,
            static_cast<int>(welded.F.size()));
  EXPECT_THROW(measure_unfolding(tetra, std::vector<Vec2>(tetra.V.size())), SolverError);
}

TEST(UnfoldDisk, ASliverWithoutAreaNeitherStopsTheFlatteningsNorCountsAsFlipped) {
  // A square whose bottom edge carries a collinear triangle (A, B, M with M on AB): its
  // cotangents are unbounded, so it gets no weight; it has no area to turn over. (Its angle
  // of π at M folds the surface there, so the map cannot be an isometry.)
  Mesh m;
  m.V = {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};  // A M B C D
  m.F = {{0, 1, 4}, {1, 2, 3}, {1, 3, 4}, {2, 1, 0}};
  ASSERT_TRUE(is_sliver_triangle(m.V[2], m.V[1], m.V[0]));
  for (const auto& [name, uv] : {std::pair{"lscm", lscm(m)}, std::pair{"bff", bff(m)}}) {
    const UnfoldQuality q = measure_unfolding(m, uv);
    EXPECT_EQ(q.flipped, 0) << name;
    EXPECT_TRUE(std::isfinite(q.max_stretch)) << name;
    EXPECT_GT(q.area_ratio, 0.5) << name;
  }
}

TEST(UnfoldPieces, APieceNoMethodCanMapIsNeverTakenForAGoodOne) {
  // A closed tetrahedron cannot be flattened (and has no boundary to cut from): its map is one
  // point, and its quality says every triangle is flat.
  PieceSet ps;
  Piece p;
  p.mesh.V = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  p.mesh.F = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  p.uv.assign(4, Vec2{0, 0});
  ps.pieces.push_back(p);
  const FlatSet flat = flatten_pieces(ps, {});
  ASSERT_EQ(flat.flat.size(), 1u);
  EXPECT_FALSE(flat.flat[0].quality.valid());
  EXPECT_EQ(flat.flat[0].quality.flipped, 4);
}

TEST(UnfoldPlane, EveryMethodIsAnIsometry) {
  const Mesh m = plane_piece();
  expect_isometric(m, lscm(m), "lscm");
  AbfReport r;
  expect_isometric(m, abf_plus_plus(m, {}, &r), "abf");
  EXPECT_TRUE(r.converged);
  expect_isometric(m, bff(m), "bff");
  expect_isometric(m, arap(m, lscm(m)), "arap");
}

TEST(UnfoldDevelopable, CylinderPatchUnrollsExactly) {
  const Mesh m = cylinder_patch();
  const std::vector<Vec2> uv = lscm(m);
  expect_isometric(m, uv, "lscm");
  expect_isometric(m, abf_plus_plus(m), "abf");
  expect_isometric(m, bff(m), "bff");
  expect_isometric(m, arap(m, uv), "arap");
  // The unrolled patch is a rectangle: perimeter 2 (arc + height) at true size.
  const UnfoldQuality q = measure_unfolding(m, uv);
  const double chord_arc = 36 * 2 * 1.5 * std::sin(1.5 * kPi / 36 / 2);
  EXPECT_NEAR(q.boundary_length_2d, 2 * (chord_arc + 2), 1e-9);
  EXPECT_NEAR(q.area_ratio, 1.0, 1e-9);
}

TEST(UnfoldDevelopable, ConePatchUnrollsExactly) {
  const Mesh m = cone_patch();
  const std::vector<Vec2> uv = bff(m);
  expect_isometric(m, uv, "bff");
  expect_isometric(m, lscm(m), "lscm");
  expect_isometric(m, abf_plus_plus(m), "abf");
  expect_isometric(m, arap(m, uv), "arap");
}

TEST(UnfoldDevelopable, ArapFromADistortedStartFindsTheIsometry) {
  // Start ARAP from a warped copy of the cylinder's grid coordinates (not an affine image of
  // the unrolled patch, which a single global step would straighten).
  const Mesh m = cylinder_patch();
  std::vector<Vec2> start;
  for (int j = 0; j <= 12; ++j)
    for (int i = 0; i <= 36; ++i) {
      const double s = i / 36.0, t = j / 12.0;
      start.push_back({s + 0.15 * t * t, t + 0.1 * std::sin(3 * s)});
    }
  ArapOptions o;
  o.max_iterations = 500;
  o.relative_tolerance = 1e-14;
  ArapReport r;
  const std::vector<Vec2> uv = arap(m, start, o, &r);
  EXPECT_GT(r.iterations, 1);
  EXPECT_LT(r.energy, 1e-12 * r.initial_energy);
  expect_isometric(m, uv, "arap from a grid");
}

void expect_exact_boundary(const Mesh& m, const char* what) {
  const UnfoldQuality q = measure_unfolding(m, bff(m));
  EXPECT_LE(q.max_boundary_error, 1e-6) << what;
  EXPECT_LE(q.boundary_error, 1e-9) << what;
  EXPECT_EQ(q.flipped, 0) << what;
  EXPECT_FALSE(q.overlap) << what;
  EXPECT_GT(q.mean_stretch, 1e-3) << what << ": a curved piece cannot flatten isometrically";
}

TEST(UnfoldBff, KeepsEveryBoundaryLengthOnCurvedPieces) {
  expect_exact_boundary(hemisphere_cap(), "hemisphere");
  expect_exact_boundary(ellipsoid_gore(), "gore");
  expect_exact_boundary(saddle(), "saddle");
}

TEST(UnfoldBff, InteriorIsNearlyConformal) {
  // The conformal distortion of BFF's map is small compared with its area change.
  const Mesh m = hemisphere_cap();
  const UnfoldQuality q = measure_unfolding(m, bff(m));
  EXPECT_LT(q.mean_conformal, 0.05);
  EXPECT_GT(q.mean_area, 0.2);  // a hemisphere onto a disk of the same rim: half the area
  EXPECT_NEAR(q.area_ratio, 0.5, 0.02);
}

TEST(UnfoldAbf, BeatsLscmOnBoundaryDistortionOfAGore) {
  const Mesh m = ellipsoid_gore();
  AbfReport r;
  const UnfoldQuality abf = measure_unfolding(m, abf_plus_plus(m, {}, &r));
  const UnfoldQuality ls = measure_unfolding(m, lscm(m));
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.residual, AbfOptions{}.tolerance);
  EXPECT_LE(r.factorizations, r.iterations);
  EXPECT_LE(r.iterations, 10);
  EXPECT_LT(abf.D, 0.8 * ls.D);
  EXPECT_LT(abf.D_mean, ls.D_mean);
  EXPECT_EQ(abf.flipped, 0);
  EXPECT_EQ(ls.flipped, 0);
  EXPECT_FALSE(abf.overlap);
  // Both are scaled to the 3D boundary length.
  EXPECT_NEAR(abf.boundary_length_2d, abf.boundary_length_3d, 1e-9 * abf.boundary_length_3d);
  EXPECT_NEAR(ls.boundary_length_2d, ls.boundary_length_3d, 1e-9 * ls.boundary_length_3d);
}

TEST(UnfoldAbf, NoFlipsOnCurvedPieces) {
  for (const Mesh& m : {hemisphere_cap(), saddle()}) {
    AbfReport r;
    const UnfoldQuality q = measure_unfolding(m, abf_plus_plus(m, {}, &r));
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(q.flipped, 0);
    EXPECT_FALSE(q.overlap);
  }
}

TEST(UnfoldArap, LowersStretchOfTheConformalStart) {
  for (const Mesh& m : {hemisphere_cap(), ellipsoid_gore(), saddle()}) {
    const std::vector<Vec2> start = lscm(m);
    ArapReport r;
    const UnfoldQuality a = measure_unfolding(m, arap(m, start, {}, &r));
    const UnfoldQuality l = measure_unfolding(m, start);
    EXPECT_LT(r.energy, r.initial_energy);
    EXPECT_LE(r.iterations, ArapOptions{}.max_iterations);
    EXPECT_LT(a.mean_stretch, l.mean_stretch);
    EXPECT_EQ(a.flipped, 0);
    EXPECT_FALSE(a.overlap);
  }
}

TEST(UnfoldChoose, RunsEveryMethodAndPicksByTheRule) {
  const Mesh m = ellipsoid_gore();
  const UnfoldChoice c = choose_unfolding(m);
  ASSERT_EQ(c.candidates.size(), 4u);
  const UnfoldMethod order[] = {UnfoldMethod::lscm, UnfoldMethod::abf, UnfoldMethod::bff,
                                UnfoldMethod::arap};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(c.candidates[i].method, order[i]);
    EXPECT_TRUE(c.candidates[i].ok) << c.candidates[i].error;
  }
  // On a curved piece only BFF keeps the boundary: it wins.
  EXPECT_EQ(c.method, UnfoldMethod::bff);
  EXPECT_TRUE(c.quality.valid());
  EXPECT_EQ(c.uv.size(), m.V.size());
  EXPECT_EQ(measure_unfolding(m, c.uv).boundary_error, c.quality.boundary_error);
  EXPECT_EQ(unfold(m, UnfoldMethod::best), c.uv);
}

TEST(UnfoldChoose, RuleOrder) {
  auto cand = [](UnfoldMethod m, int flips, double boundary, double stretch) {
    UnfoldCandidate c;
    c.method = m;
    c.ok = true;
    c.quality.flipped = flips;
    c.quality.boundary_error = boundary;
    c.quality.mean_stretch = stretch;
    return c;
  };
  // A flipped map loses even with the best boundary.
  EXPECT_EQ(
      pick_unfolding({cand(UnfoldMethod::lscm, 0, 0.2, 0.1), cand(UnfoldMethod::bff, 3, 0.0, 0.1)},
                     1e-4),
      0);
  // Smaller boundary error wins over smaller stretch...
  EXPECT_EQ(
      pick_unfolding(
          {cand(UnfoldMethod::arap, 0, 0.01, 0.01), cand(UnfoldMethod::bff, 0, 0.0, 0.1)}, 1e-4),
      1);
  // ...unless within the tie, where stretch decides.
  EXPECT_EQ(
      pick_unfolding(
          {cand(UnfoldMethod::arap, 0, 5e-5, 0.01), cand(UnfoldMethod::bff, 0, 0.0, 0.1)}, 1e-4),
      0);
  // All invalid: the same rule among them; failed runs never win.
  UnfoldCandidate failed = cand(UnfoldMethod::abf, 0, 0, 0);
  failed.ok = false;
  EXPECT_EQ(pick_unfolding({failed, cand(UnfoldMethod::lscm, 2, 0.3, 0.2),
                            cand(UnfoldMethod::bff, 1, 0.1, 0.5)},
                           1e-4),
            2);
  EXPECT_EQ(pick_unfolding({failed}, 1e-4), -1);
}

TEST(UnfoldChoose, DevelopablePieceTiesOnBoundaryAndEveryMethodIsExact) {
  const UnfoldChoice c = choose_unfolding(cone_patch());
  for (const UnfoldCandidate& k : c.candidates) {
    EXPECT_TRUE(k.ok);
    EXPECT_LE(k.quality.max_stretch, 1e-6) << to_string(k.method);
  }
  EXPECT_LE(c.quality.max_stretch, 1e-6);
}

}  // namespace
}  // namespace qc

// ---------------------------------------------------------------- pieces of a model, in the
// pipeline

namespace qc {
namespace {

TEST(UnfoldPieces, SplitPieceCutsADiskIntoTwoDisksWithBothSidesTagged) {
  // A 6 × 6 grid of the unit square, cut along the column x = 0.5 from bottom to top.
  Piece p;
  const int n = 6;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      p.mesh.V.push_back({double(i) / n, double(j) / n, 0}), p.uv.push_back({0, 0});
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      p.mesh.F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      p.mesh.F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  p.boundary = labelled_boundary(p.mesh.F, [](int, int) {
    PieceEdge e;
    e.kind = EdgeKind::border;
    return e;
  });
  ASSERT_EQ(p.boundary.size(), 1u);
  std::vector<int> path;
  for (int j = 0; j <= n; ++j) path.push_back(id(3, j));
  const std::vector<Piece> parts = split_piece(p, path, 7);
  ASSERT_EQ(parts.size(), 2u);
  std::array<double, 2> cut_length{0, 0};
  for (const Piece& q : parts) {
    EXPECT_EQ(euler_characteristic(q), 1);
    ASSERT_EQ(q.boundary.size(), 1u);
    EXPECT_EQ(q.cuts, std::vector<int>{7});
    EXPECT_EQ(q.mesh.F.size(), p.mesh.F.size() / 2);
    for (const PieceEdge& e : q.boundary[0])
      if (e.kind == EdgeKind::cut) cut_length[e.side] += distance(q.mesh.V[e.from], q.mesh.V[e.to]);
  }
  EXPECT_NEAR(cut_length[0], 1.0, 1e-12);  // each side of the cut once, full length
  EXPECT_NEAR(cut_length[1], 1.0, 1e-12);
}

/// A piece on `mesh` whose whole boundary is a border.
Piece border_piece(Mesh mesh) {
  Piece p;
  p.mesh = std::move(mesh);
  p.uv.assign(p.mesh.V.size(), Vec2{0, 0});
  p.boundary = labelled_boundary(p.mesh.F, [](int, int) {
    PieceEdge e;
    e.kind = EdgeKind::border;
    return e;
  });
  return p;
}

/// A FlatSet of one piece and its map, whose cut 0 (`rule`, `length` long) has both sides on it.
FlatSet one_piece_cut_open(Piece p, FlatPiece fp, const char* rule, double length) {
  FlatSet set;
  set.pieces.pieces.push_back(std::move(p));
  set.flat.push_back(std::move(fp));
  CutLine c;
  c.rule = rule;
  c.pieces = {0, 0};
  c.length = length;
  set.pieces.cuts.push_back(c);
  return set;
}

/// A flat ring of radii 1 and 2 cut open along the positive x axis: a disk whose boundary is
/// the outer circle, one side of the cut, the inner circle and the other side (cut 0, whose both
/// sides are this piece), in a FlatSet, laid flat as `turn` of a full turn (1: as it is).
FlatSet ring_cut_open(double turn) {
  const int nu = 24, nv = 3;
  Piece p;
  p.mesh = grid_surface(nu, nv, [](double s, double t) {
    return Vec3{(1 + t) * std::cos(2 * kPi * s), (1 + t) * std::sin(2 * kPi * s), 0};
  });
  p.uv.assign(p.mesh.V.size(), Vec2{0, 0});
  p.boundary = labelled_boundary(p.mesh.F, [&](int a, int b) {
    PieceEdge e;
    const int ia = a % (nu + 1), ib = b % (nu + 1);
    e.kind = ia == ib && (ia == 0 || ia == nu) ? EdgeKind::cut : EdgeKind::border;
    e.id = e.kind == EdgeKind::cut ? 0 : (a / (nu + 1) == 0 ? 1 : 2);
    e.side = ia == nu;
    return e;
  });
  p.cuts = {0};
  FlatPiece fp;
  for (std::size_t k = 0; k < p.mesh.V.size(); ++k) {
    const double a = 2 * kPi * turn * static_cast<double>(k % (nu + 1)) / nu,
                 r = 1 + static_cast<double>(k / (nu + 1)) / nv;
    fp.uv.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return one_piece_cut_open(std::move(p), std::move(fp), "disk", 1);
}

TEST(CloseFlatCuts, AFlatRingCutOpenIsWeldedBackWithItsHoleAndAnOpenedSlitStays) {
  FlatSet ring = ring_cut_open(1);
  const Piece before = ring.pieces.pieces[0];
  ASSERT_EQ(before.boundary.size(), 1u);
  ASSERT_EQ(euler_characteristic(before), 1);
  // Its outline runs along itself at the cut (an overlap, when rounding makes the two sides
  // touch), but once the cut is closed it is an outer circle and a hole: nothing to split.
  EXPECT_TRUE(simple_once_closed(before, ring.flat[0].uv));
  ASSERT_EQ(close_flat_cuts(ring), 1);
  const Piece& p = ring.pieces.pieces[0];
  EXPECT_TRUE(ring.pieces.cuts[0].closed);
  // One copy of each of the cut's 4 vertices is gone; triangles and geometry are the same.
  EXPECT_EQ(p.mesh.V.size(), before.mesh.V.size() - 4);
  EXPECT_EQ(ring.flat[0].uv.size(), p.mesh.V.size());
  EXPECT_EQ(p.mesh.F.size(), before.mesh.F.size());
  // An annulus: the outer circle first, then the hole, borders only; no cut left on it.
  EXPECT_EQ(euler_characteristic(p), 0);
  ASSERT_EQ(p.boundary.size(), 2u);
  EXPECT_TRUE(p.cuts.empty());
  std::array<double, 2> perimeter{0, 0};
  for (int l = 0; l < 2; ++l)
    for (const PieceEdge& e : p.boundary[l]) {
      EXPECT_EQ(e.kind, EdgeKind::border);
      EXPECT_EQ(e.id, l == 0 ? 2 : 1);
      perimeter[l] += length(ring.flat[0].uv[e.to] - ring.flat[0].uv[e.from]);
    }
  EXPECT_NEAR(perimeter[0], 2 * 24 * 2 * std::sin(kPi / 24), 1e-9);
  EXPECT_NEAR(perimeter[1], 2 * 24 * std::sin(kPi / 24), 1e-9);
  for (std::size_t v = 0; v < p.mesh.V.size(); ++v)
    EXPECT_LT(length(ring.flat[0].uv[v] - Vec2{p.mesh.V[v][0], p.mesh.V[v][1]}), 1e-9);
  EXPECT_FALSE(p.notes.empty());
  EXPECT_EQ(close_flat_cuts(ring), 0);  // nothing left to close

  // The same ring laid flat as 95 % of a turn: the slit opens on paper and must be glued.
  FlatSet opened = ring_cut_open(0.95);
  EXPECT_FALSE(simple_once_closed(opened.pieces.pieces[0], opened.flat[0].uv));
  EXPECT_EQ(close_flat_cuts(opened), 0);
  EXPECT_FALSE(opened.pieces.cuts[0].closed);
  EXPECT_EQ(opened.pieces.pieces[0].boundary.size(), 1u);
  EXPECT_EQ(opened.pieces.pieces[0].mesh.V.size(), before.mesh.V.size());
}

TEST(UnfoldPieces, ConeCapOpensWithOneDartAndThenUnrollsExactly) {
  // The cone of half-angle 30° around its apex, out to slant 2: 24 generators, 8 rings, every
  // quad between two generators planar, so the piece is developable except at the apex, where
  // it lacks 2π (1 − sin 30°) = π of angle. No flattening of the whole cap keeps its boundary
  // and its area; one cut from the boundary to the apex makes it exactly developable.
  const int n = 24, rings = 8;
  const double sa = std::sin(kPi / 6), ca = std::cos(kPi / 6);
  Mesh m;
  m.V.push_back({0, 0, 0});
  for (int k = 1; k <= rings; ++k)
    for (int i = 0; i < n; ++i) {
      const double r = 2.0 * k / rings, a = 2 * kPi * i / n;
      m.V.push_back({r * sa * std::cos(a), r * sa * std::sin(a), r * ca});
    }
  auto id = [&](int k, int i) { return k == 0 ? 0 : 1 + (k - 1) * n + (i % n); };
  for (int i = 0; i < n; ++i) m.F.push_back({0, id(1, i), id(1, i + 1)});
  for (int k = 1; k < rings; ++k)
    for (int i = 0; i < n; ++i) {
      m.F.push_back({id(k, i), id(k + 1, i), id(k + 1, i + 1)});
      m.F.push_back({id(k, i), id(k + 1, i + 1), id(k, i + 1)});
    }
  PieceSet ps;
  ps.pieces.push_back(border_piece(m));
  const FlatSet flat = flatten_pieces(ps);
  ASSERT_EQ(flat.pieces.pieces.size(), 1u);
  ASSERT_EQ(flat.pieces.cuts.size(), 1u);
  EXPECT_EQ(flat.pieces.cuts[0].rule, "dart");
  EXPECT_EQ(flat.pieces.cuts[0].pieces[0], 0);
  EXPECT_EQ(flat.pieces.cuts[0].pieces[1], 0);
  EXPECT_NEAR(flat.pieces.cuts[0].length, 2.0, 1e-9);  // apex to rim along a generator
  const FlatPiece& f = flat.flat[0];
  EXPECT_EQ(f.splits, 1);
  EXPECT_TRUE(f.quality.valid());
  EXPECT_LE(f.quality.max_stretch, 1e-6);
  EXPECT_LE(f.quality.boundary_error, 1e-9);
}

/// The cone of half-angle asin(sa) around its apex, out to slant 2, cut open along one
/// generator from the rim to the apex (cut 0, both sides on the piece: a dart) and laid flat as
/// its exact development, a sector of 2π sa; 24 generators, 8 rings.
FlatSet cone_cut_open(double sa) {
  const int n = 24, rings = 8;
  const double ca = std::sqrt(1 - sa * sa);
  Piece p;
  FlatPiece fp;
  p.mesh.V.push_back({0, 0, 0});
  fp.uv.push_back({0, 0});
  for (int k = 1; k <= rings; ++k)
    for (int i = 0; i <= n; ++i) {
      const double r = 2.0 * k / rings, a = 2 * kPi * i / n, phi = sa * a;
      p.mesh.V.push_back({r * sa * std::cos(a), r * sa * std::sin(a), r * ca});
      fp.uv.push_back({r * std::cos(phi), r * std::sin(phi)});
    }
  auto id = [&](int k, int i) { return k == 0 ? 0 : 1 + (k - 1) * (n + 1) + i; };
  for (int i = 0; i < n; ++i) p.mesh.F.push_back({0, id(1, i), id(1, i + 1)});
  for (int k = 1; k < rings; ++k)
    for (int i = 0; i < n; ++i) {
      p.mesh.F.push_back({id(k, i), id(k + 1, i), id(k + 1, i + 1)});
      p.mesh.F.push_back({id(k, i), id(k + 1, i + 1), id(k, i + 1)});
    }
  auto column = [&](int v) { return v == 0 ? -1 : (v - 1) % (n + 1); };
  auto ring = [&](int v) { return v == 0 ? 0 : 1 + (v - 1) / (n + 1); };
  p.uv.assign(p.mesh.V.size(), Vec2{0, 0});
  p.boundary = labelled_boundary(p.mesh.F, [&](int a, int b) {
    PieceEdge e;
    const bool rim = ring(a) == rings && ring(b) == rings;
    e.kind = rim ? EdgeKind::border : EdgeKind::cut;
    e.id = rim ? 1 : 0;
    e.side = std::max(column(a), column(b)) == n;
    return e;
  });
  p.cuts = {0};
  fp.quality = measure_unfolding(p.mesh, fp.uv);
  return one_piece_cut_open(std::move(p), std::move(fp), "dart", 2);
}

TEST(CloseNarrowSlits, ADartThatBarelyOpensIsWeldedAndThePieceFlattensWhole) {
  // A cone that lacks 0.2 % of a full turn: its dart opens 4 sin(0.002 π) ≈ 0.025 at the rim.
  FlatSet cone = cone_cut_open(0.998);
  const std::size_t vertices = cone.pieces.pieces[0].mesh.V.size();
  ASSERT_TRUE(cone.flat[0].quality.valid());
  const SlitOpening open = slit_opening(cone.pieces.pieces[0], cone.flat[0].uv, 0);
  ASSERT_TRUE(open.found);
  EXPECT_NEAR(open.width, 4 * std::sin(0.002 * kPi), 1e-9);
  EXPECT_NEAR(open.length, 2.0, 1e-9);

  FlattenOptions opt;
  opt.close_slit_width = 0.01;  // narrower than it opens: kept
  EXPECT_EQ(close_narrow_slits(cone, opt), 0);
  EXPECT_FALSE(cone.pieces.cuts[0].closed);
  EXPECT_EQ(cone.pieces.pieces[0].mesh.V.size(), vertices);

  opt.close_slit_width = 0.05;
  ASSERT_EQ(close_narrow_slits(cone, opt), 1);
  EXPECT_TRUE(cone.pieces.cuts[0].closed);
  const Piece& p = cone.pieces.pieces[0];
  const FlatPiece& f = cone.flat[0];
  EXPECT_EQ(p.mesh.V.size(), vertices - 8);  // one copy of each ring's seam vertex
  EXPECT_EQ(f.uv.size(), p.mesh.V.size());
  EXPECT_EQ(euler_characteristic(p), 1);
  ASSERT_EQ(p.boundary.size(), 1u);
  for (const PieceEdge& e : p.boundary[0]) EXPECT_EQ(e.kind, EdgeKind::border);
  EXPECT_TRUE(p.cuts.empty());
  // Mapped again whole: one-to-one, its rim's lengths kept, within the stretch budget.
  EXPECT_TRUE(f.quality.valid());
  EXPECT_LE(f.quality.boundary_error, opt.max_boundary_error);
  EXPECT_LE(f.quality.strain_p95, opt.max_strain_p95);
  EXPECT_LE(f.quality.strain_max, opt.max_strain_max);
  EXPECT_GT(f.quality.strain_max, 0);  // the 0.2 % of a turn is taken up by the paper
  ASSERT_FALSE(p.notes.empty());
  EXPECT_NE(p.notes.back().find("closed again"), std::string::npos);
  EXPECT_EQ(close_narrow_slits(cone, opt), 0);  // nothing left to close
}

TEST(CloseNarrowSlits, ASlitToAHoleIsWeldedAndTheRingMappedAsRigidlyAsPossible) {
  // A flat ring of radii 1 and 2 laid out as 99.8 % of a turn: its slit from the outer circle
  // to the hole opens 4 sin(0.002 π) ≈ 0.025 at the rim. Welded, the piece is a ring, which
  // BFF, ABF++ and LSCM do not map; relaxed from the welded map it is the flat ring again.
  FlatSet ring = ring_cut_open(0.998);
  for (Vec2& q : ring.flat[0].uv) q[1] = -q[1];  // its triangles counter-clockwise on paper
  const std::size_t vertices = ring.pieces.pieces[0].mesh.V.size();
  const SlitOpening open = slit_opening(ring.pieces.pieces[0], ring.flat[0].uv, 0);
  ASSERT_TRUE(open.found);
  EXPECT_NEAR(open.width, 4 * std::sin(0.002 * kPi), 1e-9);
  ring.flat[0].quality = measure_unfolding(ring.pieces.pieces[0].mesh, ring.flat[0].uv);
  ASSERT_TRUE(ring.flat[0].quality.valid());
  ASSERT_GT(ring.flat[0].quality.strain_max, 1e-3);  // the 0.2 % of a turn it lacks

  FlattenOptions opt;
  opt.close_slit_width = 0.05;
  ASSERT_EQ(close_narrow_slits(ring, opt), 1);
  EXPECT_TRUE(ring.pieces.cuts[0].closed);
  const Piece& p = ring.pieces.pieces[0];
  const FlatPiece& f = ring.flat[0];
  EXPECT_EQ(p.mesh.V.size(), vertices - 4);  // one copy of each of the slit's 4 vertices
  EXPECT_EQ(euler_characteristic(p), 0);
  ASSERT_EQ(p.boundary.size(), 2u);
  EXPECT_TRUE(p.cuts.empty());
  EXPECT_EQ(f.method, UnfoldMethod::arap);
  // One-to-one (the hole inside the outline, neither crossing), every length kept.
  EXPECT_TRUE(f.quality.valid());
  EXPECT_EQ(f.quality.boundary_crossings, 0);
  EXPECT_LT(f.quality.strain_max, 1e-6);
  EXPECT_LT(f.quality.boundary_error, 1e-6);
  EXPECT_NEAR(f.quality.boundary_length_3d, 3 * 24 * 2 * std::sin(kPi / 24), 1e-9);
  EXPECT_NEAR(f.quality.area_ratio, 1, 1e-6);
  EXPECT_EQ(close_narrow_slits(ring, opt), 0);  // nothing left to close
}

TEST(CloseNarrowSlits, ADartThePaperNeedsStaysOpenHoweverShort) {
  // A cone of half-angle 30° lacks half a turn: closed, its map would strain far beyond the
  // budget, so neither a width nor a length under which slits are closed closes it.
  FlatSet cone = cone_cut_open(0.5);
  const std::vector<Vec2> development = cone.flat[0].uv;
  FlattenOptions opt;
  opt.close_slit_width = 10;
  opt.close_slit_length = 10;
  EXPECT_EQ(close_narrow_slits(cone, opt), 0);
  EXPECT_FALSE(cone.pieces.cuts[0].closed);
  EXPECT_EQ(cone.pieces.pieces[0].boundary[0].size(), 24u + 2 * 8);
  EXPECT_EQ(cone.flat[0].uv, development);  // its development, untouched
}

TEST(PartNarrowSlits, ADartThatWouldNotCloseIsPartedOntoTwoPiecesFromItsTip) {
  // A cone of half-angle asin 0.9 lacks a tenth of a turn: its dart opens 4 sin(0.1 π) ≈ 1.24
  // at the rim. Welded shut, its map would strain far beyond the budget; narrower than
  // part_slit_width, it is parted instead: a cut from its tip, the apex, across to the rim
  // leaves its two sides on two pieces, each part of the cone and so flat without stretch.
  FlatSet cone = cone_cut_open(0.9);
  const double area = surface_area(cone.pieces.pieces[0].mesh);
  FlattenOptions opt;
  opt.close_slit_width = 2;
  EXPECT_EQ(part_narrow_slits(cone, opt), 0);  // no width set: nothing is parted
  EXPECT_EQ(close_narrow_slits(cone, opt), 0);
  opt.part_slit_width = 1.2;  // narrower than it opens: kept
  EXPECT_EQ(part_narrow_slits(cone, opt), 0);
  opt.part_slit_width = 2;
  ASSERT_EQ(part_narrow_slits(cone, opt), 1);
  ASSERT_EQ(cone.pieces.pieces.size(), 2u);
  ASSERT_EQ(cone.flat.size(), 2u);
  ASSERT_EQ(cone.pieces.cuts.size(), 2u);
  const CutLine &dart = cone.pieces.cuts[0], &parting = cone.pieces.cuts[1];
  EXPECT_FALSE(dart.closed);
  EXPECT_EQ(parting.rule, "split");
  EXPECT_NEAR(parting.length, 2.0, 1e-9);  // apex to rim along a ruling
  for (const CutLine* c : {&dart, &parting}) {
    EXPECT_GE(c->pieces[0], 0);
    EXPECT_GE(c->pieces[1], 0);
    EXPECT_NE(c->pieces[0], c->pieces[1]);
  }
  double sum = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const Piece& p = cone.pieces.pieces[i];
    const FlatPiece& f = cone.flat[i];
    const double a = surface_area(p.mesh);
    sum += a;
    EXPECT_GE(a, 0.3 * area) << i;  // the most even of the partings
    EXPECT_EQ(euler_characteristic(p), 1) << i;
    ASSERT_EQ(p.boundary.size(), 1u);
    std::set<int> sides_of_dart;
    for (const PieceEdge& e : p.boundary[0])
      if (e.kind == EdgeKind::cut && e.id == 0) sides_of_dart.insert(e.side);
    EXPECT_EQ(sides_of_dart.size(), 1u) << i;
    EXPECT_EQ(p.cuts, (std::vector<int>{0, 1})) << i;
    EXPECT_TRUE(f.quality.valid()) << i;
    EXPECT_LT(f.quality.strain_max, 1e-6) << i;
    EXPECT_LT(f.quality.boundary_error, 1e-6) << i;
    EXPECT_EQ(f.uv.size(), p.mesh.V.size()) << i;
    ASSERT_FALSE(p.notes.empty());
    EXPECT_NE(p.notes.back().find("parted from the other side of cut 0"), std::string::npos);
  }
  EXPECT_NEAR(sum, area, 1e-9 * area);         // nothing lost
  EXPECT_EQ(part_narrow_slits(cone, opt), 0);  // nothing left to part
}

/// The saddle z = h (x² − y²) over the unit disk, as one piece with a border boundary.
Piece saddle_piece(double h) {
  return border_piece(disk_surface(14, [h](double rho, double phi) {
    const double x = rho * std::cos(phi), y = rho * std::sin(phi);
    return Vec3{x, y, h * (x * x - y * y)};
  }));
}

TEST(UnfoldPieces, StrongSaddleIsCutUntilEveryPieceIsOneToOneAndKeepsItsLengths) {
  // z = 1.5 (x² − y²) over the unit disk: far more boundary than a flat disk of its area, so
  // any flattening keeping the boundary lengths must wave, and does overlap itself.
  PieceSet ps;
  ps.pieces.push_back(saddle_piece(1.5));
  const UnfoldChoice whole = choose_unfolding(ps.pieces[0].mesh);
  EXPECT_FALSE(whole.quality.valid() && whole.quality.boundary_error <= 1e-3 &&
               whole.quality.mean_stretch <= FlattenOptions{}.max_mean_stretch);
  const FlatSet flat = flatten_pieces(ps);
  EXPECT_GE(flat.pieces.cuts.size(), 1u);
  double area = 0;
  for (const FlatPiece& f : flat.flat) {
    EXPECT_TRUE(f.quality.valid());
    EXPECT_LE(f.quality.boundary_error, 1e-3);
    EXPECT_LE(f.quality.mean_stretch, FlattenOptions{}.max_mean_stretch);
  }
  for (const Piece& p : flat.pieces.pieces)
    for (const Tri& t : p.mesh.F)
      area += 0.5 * norm(cross(p.mesh.V[t[1]] - p.mesh.V[t[0]], p.mesh.V[t[2]] - p.mesh.V[t[0]]));
  double area0 = 0;
  for (const Tri& t : ps.pieces[0].mesh.F)
    area0 += 0.5 * norm(cross(ps.pieces[0].mesh.V[t[1]] - ps.pieces[0].mesh.V[t[0]],
                              ps.pieces[0].mesh.V[t[2]] - ps.pieces[0].mesh.V[t[0]]));
  EXPECT_NEAR(area, area0, 1e-9 * area0);  // cutting loses nothing
  // Both sides of every new cut are on some piece.
  for (const CutLine& c : flat.pieces.cuts) EXPECT_TRUE(c.pieces[0] >= 0 && c.pieces[1] >= 0);
}

TEST(UnfoldPieces, NoCutLeavesAPartSmallerThanTheSmallestPieceArea) {
  // The strong saddle again, its parts held to at least a tenth of its area: every cut crosses
  // the piece instead of cutting a corner off, and every part still keeps its lengths.
  PieceSet ps;
  ps.pieces.push_back(saddle_piece(1.5));
  const double whole = surface_area(ps.pieces[0].mesh);
  FlattenOptions fo;
  fo.min_piece_area = 0.1 * whole;
  const FlatSet flat = flatten_pieces(ps, fo);
  ASSERT_GE(flat.pieces.pieces.size(), 2u);
  double sum = 0;
  for (std::size_t i = 0; i < flat.pieces.pieces.size(); ++i) {
    const double a = surface_area(flat.pieces.pieces[i].mesh);
    sum += a;
    EXPECT_GE(a, fo.min_piece_area) << "piece " << i;
    EXPECT_TRUE(flat.flat[i].quality.valid()) << "piece " << i;
    EXPECT_LE(flat.flat[i].quality.boundary_error, 1e-3) << "piece " << i;
  }
  EXPECT_NEAR(sum, whole, 1e-9 * whole);
}

TEST(UnfoldPieces, ASaddleIsCutThroughItsMiddleNotDarted) {
  // z = 0.8 (x² − y²): negative curvature everywhere, so its boundary-fixed map must grow inside
  // (u > 0) and a dart would only overlap; the cut that opens it crosses the piece.
  PieceSet ps;
  ps.pieces.push_back(saddle_piece(0.8));
  const std::vector<double> u = bff_scale_factors(ps.pieces[0].mesh);
  EXPECT_GT(*std::max_element(u.begin(), u.end()), 0.0);
  const FlatSet flat = flatten_pieces(ps);
  ASSERT_GE(flat.pieces.cuts.size(), 1u);
  for (const CutLine& c : flat.pieces.cuts) EXPECT_NE(c.rule, "dart");
  for (const FlatPiece& f : flat.flat) {
    EXPECT_TRUE(f.quality.valid());
    EXPECT_LE(f.quality.boundary_error, 1e-3);
  }
}

/// A piece of `region` whose whole boundary is seam 0.
Piece seam_piece(Mesh m, int region) {
  Piece p = border_piece(std::move(m));
  p.region = region;
  for (auto& loop : p.boundary)
    for (PieceEdge& e : loop) e.kind = EdgeKind::seam, e.id = 0;
  return p;
}

TEST(UnfoldPieces, APieceUnderTheSmallestAreaIsWeldedOntoItsNeighbourAcrossTheSeam) {
  // A unit square (region 0) and a thin triangle beside its right edge (region 1), the seam
  // between them the same two points on both: the triangle is a fragment and goes into the
  // square's piece, which still flattens exactly; nothing is lost.
  Mesh square, sliver;
  square.V = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.F = {{0, 1, 2}, {0, 2, 3}};
  sliver.V = {{1, 0, 0}, {1.2, 0.5, 0}, {1, 1, 0}};
  sliver.F = {{0, 1, 2}};
  PieceSet ps;
  ps.pieces = {seam_piece(square, 0), seam_piece(sliver, 1)};
  FlattenOptions fo;
  fo.min_piece_area = 0.5;
  const FlatSet flat = flatten_pieces(ps, fo);
  ASSERT_EQ(flat.pieces.pieces.size(), 1u);
  const Piece& p = flat.pieces.pieces[0];
  EXPECT_EQ(p.region, 0);
  EXPECT_NEAR(surface_area(p.mesh), 1.1, 1e-12);
  ASSERT_EQ(p.boundary.size(), 1u);
  EXPECT_EQ(p.boundary[0].size(), 5u);  // the shared edge is inside now
  EXPECT_TRUE(flat.flat[0].quality.valid());
  EXPECT_LE(flat.flat[0].quality.max_stretch, 1e-9);
  // Without the floor both stay.
  EXPECT_EQ(flatten_pieces(ps).pieces.pieces.size(), 2u);
}

TEST(UnfoldPieces, AFragmentIsJoinedEvenWhereTheUnionStretchesMoreThanEitherPiece) {
  // A flat unit square (region 0) and, beside its right edge, a strip of three triangles
  // raised out of its plane (region 1). Each flattens without stretch; their union cannot (the
  // middle of the shared edge becomes an inner vertex with more than 2π around it). With no
  // stretch allowed, the strip is still joined to the square: too small to hold is worse.
  Mesh square, strip;
  square.V = {{0, 0, 0}, {1, 0, 0}, {1, 0.5, 0}, {1, 1, 0}, {0, 1, 0}};
  square.F = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  strip.V = {{1, 0, 0}, {1, 0.5, 0}, {1, 1, 0}, {1.2, 0.25, 0.2}, {1.2, 0.75, 0.2}};
  strip.F = {{0, 3, 1}, {1, 3, 4}, {1, 4, 2}};
  PieceSet ps;
  ps.pieces = {seam_piece(square, 0), seam_piece(strip, 1)};
  FlattenOptions fo;
  fo.min_piece_area = 0.5;
  fo.max_mean_stretch = 1e-9;
  const FlatSet flat = flatten_pieces(ps, fo);
  ASSERT_EQ(flat.pieces.pieces.size(), 1u);
  const Piece& p = flat.pieces.pieces[0];
  EXPECT_EQ(p.region, 0);
  EXPECT_NEAR(surface_area(p.mesh), surface_area(square) + surface_area(strip), 1e-12);
  EXPECT_TRUE(flat.flat[0].quality.valid());
  EXPECT_LE(flat.flat[0].quality.max_boundary_error, 1e-9);
  EXPECT_NE(std::find_if(p.notes.begin(), p.notes.end(),
                         [](const std::string& n) {
                           return n.find("took in a piece") != std::string::npos;
                         }),
            p.notes.end());
}

/// flatten_pieces of one piece (`mesh`, its whole outline a border) with a page box of
/// `width` × `height`.
FlatSet flatten_on_a_page(Mesh mesh, double width, double height) {
  PieceSet ps;
  ps.pieces.push_back(border_piece(std::move(mesh)));
  FlattenOptions fo;
  fo.max_width = width;
  fo.max_height = height;
  return flatten_pieces(ps, fo);
}

TEST(UnfoldPieces, PieceLargerThanThePageIsSplitUntilEveryPartFits) {
  // The flat 2 × 1 rectangle, with a page box of 0.9 × 0.8: at least three parts.
  const FlatSet flat = flatten_on_a_page(plane_piece(), 0.9, 0.8);
  EXPECT_GE(flat.pieces.pieces.size(), 3u);
  for (const FlatPiece& f : flat.flat) {
    RotatedBox box;
    EXPECT_TRUE(fitting_box(f.uv, 0.9, 0.8, box));
    EXPECT_TRUE(f.quality.valid());
    EXPECT_LE(f.quality.max_stretch, 1e-6);  // flat paper stays flat
  }
  for (const CutLine& c : flat.pieces.cuts) EXPECT_EQ(c.rule, "page");
}

/// A flat star: a disk of radius 0.3 (three rings of 24 points round its centre) with twelve
/// spikes out to radius 2, each one triangle wide, so that every spike vertex lies on the
/// outline and only the disk's inner rings are interior: the shape of a gore flower whose gores
/// are cut nearly to the pole, in a coarse triangulation. Of its outline's points only the
/// spikes' roots see an interior vertex; the outline starts at its lowest-numbered vertex,
/// numbered to lie 12 steps up a spike, so that no eighth of the outline begins at a root.
Mesh flat_star() {
  Mesh m;
  constexpr int kSegments = 24, kSteps = 30;
  auto at = [](double r, int j) {
    const double a = 2 * kPi * j / kSegments;
    return Vec3{r * std::cos(a), r * std::sin(a), 0};
  };
  m.V.push_back({0, 0, 0});
  for (int k = 1; k <= 3; ++k)
    for (int j = 0; j < kSegments; ++j) m.V.push_back(at(0.1 * k, j));
  auto ring = [](int k, int j) { return 1 + (k - 1) * kSegments + j % kSegments; };
  std::vector<Tri> spikes, disk;
  for (int spike = 0; spike < kSegments / 2; ++spike) {
    int left = ring(3, 2 * spike), right = ring(3, 2 * spike + 1);
    for (int i = 1; i <= kSteps; ++i) {
      const double r = 0.3 + 1.7 * i / kSteps;
      const int l = static_cast<int>(m.V.size());
      m.V.push_back(at(r, 2 * spike));
      m.V.push_back(at(r, 2 * spike + 1));
      spikes.push_back({left, l, l + 1});
      spikes.push_back({left, l + 1, right});
      left = l, right = l + 1;
    }
  }
  for (int j = 0; j < kSegments; ++j) disk.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int k = 1; k < 3; ++k)
    for (int j = 0; j < kSegments; ++j) {
      disk.push_back({ring(k, j), ring(k + 1, j), ring(k + 1, j + 1)});
      disk.push_back({ring(k, j), ring(k + 1, j + 1), ring(k, j + 1)});
    }
  m.F = disk;
  m.F.insert(m.F.end(), spikes.begin(), spikes.end());
  // Renumbered cyclically: spike 0's left point 12 steps up becomes vertex 0.
  const int first = 1 + 3 * kSegments + 2 * 11, nv = static_cast<int>(m.V.size());
  std::rotate(m.V.begin(), m.V.begin() + first, m.V.end());
  for (Tri& t : m.F)
    for (int& v : t) v = (v - first + nv) % nv;
  return m;
}

TEST(UnfoldPieces, AStarWhoseSpikesHaveNoInteriorVertexIsSplitAcrossItsCore) {
  // 4 across: larger than a page box of 4.4 × 2.6 in any turn; its halves across the disk fit.
  const FlatSet flat = flatten_on_a_page(flat_star(), 4.4, 2.6);
  ASSERT_GE(flat.pieces.pieces.size(), 2u);
  double area = 0;
  for (std::size_t i = 0; i < flat.flat.size(); ++i) {
    RotatedBox box;
    EXPECT_TRUE(fitting_box(flat.flat[i].uv, 4.4, 2.6, box)) << "part " << i;
    EXPECT_TRUE(flat.flat[i].quality.valid());
    EXPECT_LE(flat.flat[i].quality.max_stretch, 1e-6);
    area += surface_area(flat.pieces.pieces[i].mesh);
  }
  EXPECT_NEAR(area, surface_area(flat_star()), 1e-9);
  for (const CutLine& c : flat.pieces.cuts) EXPECT_EQ(c.rule, "page");
}

TEST(UnfoldPieces, BundledCsgModelsFlattenWithoutFlipsOverlapsOrLengthErrors) {
  for (const char* name : {"pawn.stl", "tower.stl", "bottle.stl", "rocket.stl"}) {
    const LoadedMesh lm = read_mesh(std::string(QC_EXAMPLES_DIR) + "/" + name);
    const MeshFacts facts = compute_mesh_facts(lm.mesh);
    const auto moments = face_moments(lm.mesh);
    const Segmentation seg = segment_quadrics(lm.mesh, facts, moments, SegmentOptions{});
    SeamNetwork net = compute_seams(lm.mesh, facts, moments, seg);
    const FlatSet flat = flatten_pieces(cut_pieces(lm.mesh, seg, net));
    ASSERT_EQ(flat.flat.size(), flat.pieces.pieces.size()) << name;
    for (const FlatPiece& f : flat.flat) {
      EXPECT_TRUE(f.quality.valid()) << name;
      EXPECT_LE(f.quality.boundary_error, 1e-3) << name;
      EXPECT_EQ(f.uv.size(), flat.pieces.pieces[&f - flat.flat.data()].mesh.V.size()) << name;
    }
    // Every cut is glued on both sides by some piece.
    for (const CutLine& c : flat.pieces.cuts) {
      EXPECT_GE(c.pieces[0], 0) << name;
      EXPECT_GE(c.pieces[1], 0) << name;
    }
  }
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

TEST(Measure, StrainIsTheLargestChangeOfLengthAtThe95thPercentileAndAtMost) {
  // A flat grid laid out 10 % wider: every triangle strains 0.1 (σ1 = 1.1, σ2 = 1).
  const Mesh m = grid_surface(8, 8, [](double s, double t) { return Vec3{s, t, 0}; });
  std::vector<Vec2> uv;
  for (const Vec3& v : m.V) uv.push_back({1.1 * v[0], v[1]});
  const UnfoldQuality q = measure_unfolding(m, uv);
  EXPECT_NEAR(q.strain_p95, 0.1, 1e-12);
  EXPECT_NEAR(q.strain_max, 0.1, 1e-12);
  // One corner triangle of 128 shrunk by half in x: the largest strain, not the 95th percentile.
  std::vector<Vec2> one(m.V.size());
  for (std::size_t i = 0; i < m.V.size(); ++i) one[i] = {m.V[i][0], m.V[i][1]};
  one[0] = {0.0625, 0};  // vertex (0, 0) moved halfway to (1/8, 0): its triangles strain
  const UnfoldQuality q1 = measure_unfolding(m, one);
  EXPECT_NEAR(q1.strain_p95, 0, 1e-12);
  EXPECT_GT(q1.strain_max, 0.3);
}

TEST(Measure, ARingsLoopsAreAllBoundaryAndAHoleOutsideItsOutlineIsAnOverlap) {
  // The flat ring of radii 1 and 2 as it lies: both circles count, neither crosses.
  const Mesh ring = grid_surface(24, 3, [](double s, double t) {
    return Vec3{(1 + t) * std::cos(2 * kPi * s), (1 + t) * std::sin(2 * kPi * s), 0};
  });
  // grid_surface's seam is open; weld it into the ring: column 24 is column 0.
  Mesh closed;
  std::vector<int> to(ring.V.size());
  for (std::size_t v = 0; v < ring.V.size(); ++v) {
    if (v % 25 == 24) continue;
    to[v] = static_cast<int>(closed.V.size());
    closed.V.push_back(ring.V[v]);
  }
  for (std::size_t v = 0; v < ring.V.size(); ++v)
    if (v % 25 == 24) to[v] = to[v - 24];
  for (const Tri& t : ring.F) closed.F.push_back({to[t[0]], to[t[1]], to[t[2]]});
  std::vector<Vec2> uv;  // seen from below: the triangles counter-clockwise
  for (const Vec3& v : closed.V) uv.push_back({v[0], -v[1]});
  const UnfoldQuality q = measure_unfolding(closed, uv);
  EXPECT_TRUE(q.valid());
  EXPECT_NEAR(q.boundary_length_3d, 3 * 24 * 2 * std::sin(kPi / 24), 1e-12);
  EXPECT_NEAR(q.boundary_error, 0, 1e-12);
  EXPECT_NEAR(q.strain_max, 0, 1e-12);
  // Pull one vertex of the hole out past the outer circle: its loops meet.
  for (std::size_t v = 0; v < closed.V.size(); ++v)
    if (std::abs(length(uv[v]) - 1) < 1e-9) {
      uv[v] = {2.5 * uv[v][0], 2.5 * uv[v][1]};
      break;
    }
  const UnfoldQuality bad = measure_unfolding(closed, uv);
  EXPECT_GT(bad.boundary_crossings, 0);
  EXPECT_FALSE(bad.valid());
}

TEST(ArapHoldBoundary, KeepsEveryBoundaryEdgeAndLowersTheInsidesStrain) {
  // A spherical cap (radius 1, 50°): BFF keeps its boundary lengths and extends the inside
  // harmonically; the relaxation with the outline held strains it less and keeps the outline.
  const Mesh cap = disk_surface(12, [](double rho, double phi) {
    const double a = rho * 50 * kPi / 180;
    return Vec3{std::sin(a) * std::cos(phi), std::sin(a) * std::sin(phi), std::cos(a)};
  });
  const std::vector<Vec2> exact = bff(cap);
  ArapOptions o;
  o.hold_boundary = true;
  const std::vector<Vec2> relaxed = arap(cap, exact, o);
  const UnfoldQuality before = measure_unfolding(cap, exact),
                      after = measure_unfolding(cap, relaxed);
  EXPECT_TRUE(after.valid());
  EXPECT_LT(after.strain_p95, before.strain_p95);
  EXPECT_NEAR(after.boundary_error, 0, 1e-12);              // every boundary edge as long as in 3D
  EXPECT_NEAR(after.area_ratio, before.area_ratio, 1e-12);  // the outline holds the area
}

/// A spherical cap of the unit sphere out to `degrees` from its pole, 12 rings.
Mesh sphere_cap(double degrees) {
  return disk_surface(12, [degrees](double rho, double phi) {
    const double a = rho * degrees * kPi / 180;
    return Vec3{std::sin(a) * std::cos(phi), std::sin(a) * std::sin(phi), std::cos(a)};
  });
}

/// The largest |angle defect| at an interior vertex of a disk.
double largest_interior_defect(const Mesh& m) {
  std::vector<double> sum(m.V.size(), 0);
  std::vector<int> boundary(m.V.size(), 0);
  std::map<std::pair<int, int>, int> edges;
  for (const Tri& t : m.F)
    for (int c = 0; c < 3; ++c) {
      const Vec3 a = m.V[t[(c + 1) % 3]] - m.V[t[c]], b = m.V[t[(c + 2) % 3]] - m.V[t[c]];
      sum[t[c]] += std::atan2(norm(cross(a, b)), dot(a, b));
      ++edges[{std::min(t[c], t[(c + 1) % 3]), std::max(t[c], t[(c + 1) % 3])}];
    }
  for (const auto& [e, n] : edges)
    if (n == 1) boundary[e.first] = boundary[e.second] = 1;
  double worst = 0;
  for (std::size_t v = 0; v < m.V.size(); ++v)
    if (!boundary[v]) worst = std::max(worst, std::abs(2 * kPi - sum[v]));
  return worst;
}

TEST(DevelopableSurface, ASphericalCapBendsFlatWithItsRimHeldAndThenUnfoldsWithoutStretch) {
  // A cap of 35°: every flattening that keeps its rim strains ~ |K| ρ²/4 ≈ 2.8 % inside. The
  // only developable surface through a plane circle without a cone point is the disk it
  // bounds: the cap bends down onto it, and its unfolding keeps every length.
  const Mesh cap = sphere_cap(35);
  DevelopableReport r;
  Mesh bent = cap;
  bent.V = developable_surface(cap, {}, &r);
  EXPECT_GT(r.initial_defect, 1e-3);
  EXPECT_LE(r.defect, DevelopableOptions{}.defect_tolerance);
  EXPECT_LE(largest_interior_defect(bent), 1e-5);
  const double rim_z = std::cos(35 * kPi / 180), sagitta = 1 - rim_z;
  for (std::size_t v = 0; v < cap.V.size(); ++v) {
    if (std::abs(cap.V[v][2] - rim_z) < 1e-12) {
      EXPECT_EQ(bent.V[v], cap.V[v]);  // the rim, bit for bit
    }
    EXPECT_NEAR(bent.V[v][2], rim_z, 0.1 * sagitta) << "vertex " << v;  // near the rim's plane
  }
  EXPECT_NEAR(r.max_displacement, sagitta, 0.1 * sagitta);  // the pole came down
  const UnfoldQuality before = measure_unfolding(cap, bff(cap));
  const UnfoldQuality after = measure_unfolding(bent, bff(bent));
  EXPECT_GT(before.strain_p95, 0.015);
  EXPECT_TRUE(after.valid());
  EXPECT_LE(after.strain_max, 1e-3);
  EXPECT_LE(after.max_boundary_error, 1e-12);
}

TEST(DevelopableSurface, RoundsPressingOnAConePointItsOutlineHoldsStopEarlyConvergingOnesDoNot) {
  // A cone 0.6 high over the unit disk, 1 141 interior vertices (more than free rounds take):
  // with its rim held it bends towards the disk until the angle bound refuses every step that
  // would gain, and the steps it lets through creep on a few per cent a round. Those rounds end
  // once two in a row show it; the defect left is the same to a few per cent, a dart's work.
  const Mesh cone = disk_surface(20, [](double rho, double phi) {
    return Vec3{rho * std::cos(phi), rho * std::sin(phi), 0.6 * (1 - rho)};
  });
  DevelopableOptions creep;
  creep.cone_rounds = 0;
  DevelopableReport all, stopped;
  developable_surface(cone, creep, &all);
  developable_surface(cone, {}, &stopped);
  EXPECT_FALSE(all.cone);
  EXPECT_TRUE(stopped.cone);
  EXPECT_LT(stopped.iterations, all.iterations);  // measured: 5 rounds against 8
  EXPECT_GT(stopped.defect, 0.01);                // a cone point remains either way
  EXPECT_LE(stopped.defect, 1.1 * all.defect);    // measured: 0.0342 against 0.0334
  // Caps that bend flat are not stopped, even where no free rounds would follow.
  for (double degrees : {35.0, 60.0}) {
    DevelopableOptions normals_only;
    normals_only.max_free_vertices = 0;
    DevelopableReport r;
    developable_surface(sphere_cap(degrees), normals_only, &r);
    EXPECT_FALSE(r.cone) << degrees;
    EXPECT_LE(r.defect, normals_only.defect_tolerance) << degrees;
  }
}

TEST(DevelopableSurface, GivesUpWhereItWouldMoveTooFarAndLeavesAFlatPieceAsItIs) {
  const Mesh cap = sphere_cap(35);
  DevelopableReport r;
  DevelopableOptions near;
  near.max_displacement = 0.01;  // the pole must come down 0.18
  developable_surface(cap, near, &r);
  EXPECT_TRUE(r.gave_up);
  EXPECT_GT(r.defect, near.defect_tolerance);
  // A flat piece is developable already.
  const Mesh disk = disk_surface(6, [](double rho, double phi) {
    return Vec3{rho * std::cos(phi), rho * std::sin(phi), 0};
  });
  EXPECT_EQ(developable_surface(disk, {}, &r), disk.V);
  EXPECT_EQ(r.iterations, 0);
}

TEST(UnfoldPieces, APieceOverTheStretchBudgetIsBentIntoADevelopableSurfaceWithinTheShapeError) {
  // A 25° cap strains over the 2 % budget at the 95th percentile on paper. Bent towards the
  // rim's disk just far enough to meet the budget (its pole may come down 0.1 of the 0.094 to
  // the disk), it stays one piece (no dart), its rim where it was, and it says how far it
  // moved; with PieceSurface::exact it is cut.
  PieceSet ps;
  ps.pieces.push_back(border_piece(sphere_cap(25)));
  EXPECT_GT(measure_unfolding(ps.pieces[0].mesh, bff(ps.pieces[0].mesh)).strain_p95, 0.02);
  FlattenOptions fo;
  fo.max_shape_error = 0.1;
  const FlatSet flat = flatten_pieces(ps, fo);
  ASSERT_EQ(flat.pieces.pieces.size(), 1u);
  EXPECT_TRUE(flat.pieces.cuts.empty());
  const FlatPiece& f = flat.flat[0];
  EXPECT_TRUE(f.quality.valid());
  EXPECT_LE(f.quality.strain_p95, fo.max_strain_p95);
  EXPECT_LE(f.quality.strain_max, fo.max_strain_max);
  EXPECT_LE(f.quality.max_boundary_error, 1e-9);
  const Piece& p = flat.pieces.pieces[0];
  EXPECT_GT(p.shape_error, 0.0);
  EXPECT_LT(p.shape_error, 0.9 * (1 - std::cos(25 * kPi / 180)));  // not the whole way down
  EXPECT_LE(p.shape_error, fo.max_shape_error);
  double moved = 0;
  for (std::size_t v = 0; v < p.mesh.V.size(); ++v)
    moved = std::max(moved, distance(p.mesh.V[v], ps.pieces[0].mesh.V[v]));
  EXPECT_NEAR(moved, p.shape_error, 1e-12);
  fo.surface = PieceSurface::exact;
  const FlatSet exact = flatten_pieces(ps, fo);
  EXPECT_FALSE(exact.pieces.cuts.empty());  // a dart instead
  EXPECT_EQ(exact.pieces.pieces[0].shape_error, 0.0);
  fo.max_shape_error = 1e-3;  // the budget needs more: not bent, cut
  fo.surface = PieceSurface::over_budget;
  EXPECT_EQ(flatten_pieces(ps, fo).pieces.pieces[0].shape_error, 0.0);
  EXPECT_EQ(parse_piece_surface("developable"), PieceSurface::developable);
  EXPECT_EQ(parse_piece_surface("flat"), std::nullopt);
}

TEST(UnfoldPieces, AStretchCutMayLeaveOnePartALittleWorseWhereThePartsStrainLessTogether) {
  // A hand-like piece straining 33.5 % at its 95th percentile: a cut that moves the stretch
  // about is made (each part within a twentieth over the piece); one that leaves a third of the
  // piece within the budget and the rest 12 % worse than the piece is made too (the parts'
  // area × p95 is 0.3 · 0.014 + 0.7 · 0.376 = 0.27 against 0.335); one that makes a part 30 %
  // worse, or that only shares the same stretch out over the same area, is not.
  const PartStrain piece{1.0, 0.335};
  EXPECT_TRUE(cut_relieves_stretch({{0.6, 0.34}, {0.4, 0.35}}, piece));
  EXPECT_TRUE(cut_relieves_stretch({{0.3, 0.014}, {0.7, 0.376}}, piece));
  EXPECT_FALSE(cut_relieves_stretch({{0.3, 0.014}, {0.7, 0.44}}, piece));  // a part 31 % worse
  EXPECT_FALSE(cut_relieves_stretch({{0.1, 0.02}, {0.9, 0.36}}, piece));   // 0.326: not 15 % less
  EXPECT_FALSE(cut_relieves_stretch({{1.0, 0.36}}, piece));  // a dart that makes it worse
  EXPECT_FALSE(cut_relieves_stretch({}, piece));
}

}  // namespace
}  // namespace qc
