// Seam curves: shared by both sides, on both surfaces, near the mesh; junctions at corners.
#include "seams/seams.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/polyline.h"
#include "fixtures.h"
#include "io/read_mesh.h"
#include "mesh/mesh_facts.h"
#include "mesh/triangle_grid.h"
#include "quadric/chart.h"
#include "quadric/moments.h"
#include "quadric/project.h"
#include "seams/seam_curves.h"
#include "segment/segmentation.h"

namespace qc {
namespace {

const Mat3 kIdentity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

CanonicalQuadric sphere(const Vec3& c, double r) {
  CanonicalQuadric q;
  q.type = QuadricType::ellipsoid;
  q.axes = {r, r, r};
  q.rotation = kIdentity;
  q.center = c;
  return q;
}

CanonicalQuadric plane(const Vec3& point, const Vec3& normal) {
  PlaneFit p;
  p.point = point;
  p.normal = (1.0 / norm(normal)) * normal;
  p.axis_u = norm(cross(p.normal, {0, 0, 1})) > 1e-6 ? cross(p.normal, {0, 0, 1}) : Vec3{1, 0, 0};
  p.axis_u = (1.0 / norm(p.axis_u)) * p.axis_u;
  p.axis_v = cross(p.normal, p.axis_u);
  return canonical_plane(p);
}

/// Seams of a labelled mesh with given proxies. These meshes are a few units across (not
/// normalised), so a sample may move up to 0.1 (a face or two) to reach the intersection.
SeamGraph seams_of(const Mesh& m, const std::vector<int>& label,
                   const std::vector<CanonicalQuadric>& s, double border_reach = 0.01) {
  const MeshFacts facts = compute_mesh_facts(m);
  SeamGraph g = build_seam_graph(m, facts, label, static_cast<int>(s.size()));
  SeamOptions o;
  o.max_move = 0.1;  // these meshes are not normalised: radius 1
  o.max_distance = 0.1;
  o.border_reach = border_reach;
  compute_seam_curves(g, m, s, {}, o);
  return g;
}

/// Every region's loops are closed chains: each seam ends where the next starts.
void expect_closed_loops(const SeamGraph& g) {
  for (const RegionBoundary& rb : g.regions)
    for (const auto& loop : rb.loops) {
      std::vector<std::pair<int, int>> ends;
      for (const SeamRef& r : loop) {
        const Seam& s = g.seams[r.seam];
        if (s.closed) {
          EXPECT_EQ(loop.size(), 1u) << "a closed seam is a loop by itself";
          continue;
        }
        ends.push_back(r.reversed ? std::make_pair(s.junctions[1], s.junctions[0])
                                  : std::make_pair(s.junctions[0], s.junctions[1]));
      }
      for (std::size_t i = 0; i < ends.size(); ++i)
        EXPECT_EQ(ends[i].second, ends[(i + 1) % ends.size()].first);
    }
}

TEST(Seams, TwoSpheresMeetInACircleSharedByBoth) {
  // A sphere mesh split at its equator; the two proxies are spheres through the unit circle
  // z = 0 with centres ±0.3 on z.
  Mesh m = test::uv_sphere(1.0, 24, 48);
  const MeshFacts facts = compute_mesh_facts(m);
  std::vector<int> label(m.F.size());
  for (std::size_t f = 0; f < m.F.size(); ++f) label[f] = facts.face_centroid[f][2] > 0 ? 0 : 1;
  const double r = std::sqrt(1 + 0.09);
  const SeamGraph g = seams_of(m, label, {sphere({0, 0, 0.3}, r), sphere({0, 0, -0.3}, r)});
  ASSERT_EQ(g.seams.size(), 1u);
  const Seam& s = g.seams[0];
  EXPECT_TRUE(s.closed);
  EXPECT_EQ(s.regions, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(s.method, SeamMethod::projection);
  for (const Vec3& p : s.points) {
    EXPECT_NEAR(p[2], 0.0, 1e-10);
    EXPECT_NEAR(std::hypot(p[0], p[1]), 1.0, 1e-10);
  }
  EXPECT_LT(s.max_residual, 1e-10);
  EXPECT_NEAR(s.length, 2 * std::numbers::pi, 2e-3);  // a 1257-gon at spacing 0.005
  // Both regions walk the same seam, in opposite directions.
  ASSERT_EQ(g.regions[0].loops.size(), 1u);
  ASSERT_EQ(g.regions[1].loops.size(), 1u);
  EXPECT_NE(g.regions[0].loops[0][0].reversed, g.regions[1].loops[0][0].reversed);
  expect_closed_loops(g);
}

TEST(Seams, CylinderMeetsTiltedPlaneInAnEllipseAndOpenEndsAreBorderSeams) {
  // An open cylinder x² + y² = 1, 0 ≤ z ≤ 2, split by the plane z = 1 + 0.3x; the lower part's
  // proxy is the cylinder, the upper part's the plane.
  Mesh m = test::open_cylinder(1.0, 2.0, 40, 64);
  const MeshFacts facts = compute_mesh_facts(m);
  std::vector<int> label(m.F.size());
  for (std::size_t f = 0; f < m.F.size(); ++f) {
    const Vec3& c = facts.face_centroid[f];
    label[f] = c[2] > 1 + 0.3 * c[0] ? 1 : 0;
  }
  CanonicalQuadric cyl;
  cyl.type = QuadricType::elliptic_cylinder;
  cyl.axes = {1, 1};
  cyl.rotation = kIdentity;
  cyl.center = {0, 0, 1};
  const SeamGraph g = seams_of(m, label, {cyl, plane({0, 0, 1}, {-0.3, 0, 1})});
  int shared = 0, border = 0;
  for (const Seam& s : g.seams) {
    EXPECT_TRUE(s.closed);
    if (s.regions[1] >= 0) {
      ++shared;
      EXPECT_EQ(s.method, SeamMethod::projection);
      for (const Vec3& p : s.points) {
        EXPECT_NEAR(std::hypot(p[0], p[1]), 1.0, 1e-10);  // on the cylinder
        EXPECT_NEAR(p[2], 1 + 0.3 * p[0], 1e-10);         // and on the plane: an ellipse
      }
      EXPECT_LT(s.max_deviation, 0.05);
    } else {
      ++border;
      for (const Vec3& p : s.points) {
        // The border rings at z = 0 (lower region: on its cylinder, 0.0012 from the 64-gon) and
        // z = 2 (upper region: its plane is up to 1.3 away, so the ring stays on the mesh).
        if (s.regions[0] == 0) {
          EXPECT_NEAR(std::hypot(p[0], p[1]), 1.0, 1e-10);
        } else {
          EXPECT_NEAR(p[2], 2.0, 1e-12);
          EXPECT_LE(std::hypot(p[0], p[1]), 1.0 + 1e-12);
          EXPECT_GE(std::hypot(p[0], p[1]), std::cos(std::numbers::pi / 64) - 1e-12);
        }
      }
    }
  }
  EXPECT_EQ(shared, 1);
  EXPECT_EQ(border, 2);
  EXPECT_TRUE(g.junctions.empty());
  expect_closed_loops(g);
}

TEST(Seams, ThreePlanesOfACubeCornerMeetAtAJunction) {
  //  The unit cube, one region (and one plane proxy) per side: 8 corners where three regions
  //  meet, 12 straight seams, each region bounded by one loop of four seams.
  const Mesh m = test::unit_cube();
  std::vector<int> label(m.F.size());
  for (std::size_t f = 0; f < m.F.size(); ++f) label[f] = static_cast<int>(f / 2);
  const Vec3 normals[6] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  const Vec3 points[6] = {{0, 0, 0}, {0, 0, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}};
  std::vector<CanonicalQuadric> planes;
  for (int i = 0; i < 6; ++i) planes.push_back(plane(points[i], normals[i]));
  const SeamGraph g = seams_of(m, label, planes);
  ASSERT_EQ(g.junctions.size(), 8u);
  for (const Junction& j : g.junctions) {
    EXPECT_EQ(j.regions.size(), 3u);
    EXPECT_TRUE(j.solved);
    EXPECT_LT(distance(j.point, m.V[j.mesh_vertex]), 1e-12);  // exactly the cube corner
  }
  ASSERT_EQ(g.seams.size(), 12u);
  for (const Seam& s : g.seams) {
    EXPECT_FALSE(s.closed);
    EXPECT_EQ(s.method, SeamMethod::exact);
    EXPECT_NEAR(s.length, 1.0, 1e-12);
    EXPECT_LT(s.max_residual, 1e-12);
    EXPECT_LT(s.max_deviation, 1e-12);
  }
  for (const RegionBoundary& rb : g.regions) {
    ASSERT_EQ(rb.loops.size(), 1u);
    EXPECT_EQ(rb.loops[0].size(), 4u);
  }
  expect_closed_loops(g);
}

TEST(Seams, CapsuleSeamsAreTwoCirclesFromTheFullPipeline) {
  // Cylinder r = 5, length 20, two hemispheres: segmented, then seamed. The cylinder and the
  // spheres are tangent along the circles: the hemispheres are refitted through the circles on
  // the cylinder, so both surfaces contain the seam exactly.
  const double pi = std::numbers::pi;
  Mesh m;
  const int nt = 64, nz = 80;
  auto profile = [&](int i, double& rho, double& z) {
    const double t = -pi / 2 + pi * i / nz;  // the arc from the bottom pole to the top pole
    const double zc = t < 0 ? -10 : 10;      // lower half: bottom hemisphere; upper: top
    rho = 5 * std::cos(t);
    z = zc + 5 * std::sin(t);
  };
  m.V.push_back({0, 0, -15});
  std::vector<double> zs;
  for (int i = 1; i < nz; ++i) {
    double rho, z;
    profile(i, rho, z);
    if (i == nz / 2) {  // the equator ring duplicates into the cylinder's two end rings
      for (double zz : {-10.0, -5.0, 0.0, 5.0, 10.0}) {
        zs.push_back(zz);
        for (int j = 0; j < nt; ++j)
          m.V.push_back({5 * std::cos(2 * pi * j / nt), 5 * std::sin(2 * pi * j / nt), zz});
      }
      continue;
    }
    zs.push_back(z);
    for (int j = 0; j < nt; ++j)
      m.V.push_back({rho * std::cos(2 * pi * j / nt), rho * std::sin(2 * pi * j / nt), z});
  }
  m.V.push_back({0, 0, 15});
  const int rings = static_cast<int>(zs.size()), top = static_cast<int>(m.V.size()) - 1;
  auto id = [&](int i, int j) { return 1 + i * nt + (j % nt); };
  for (int j = 0; j < nt; ++j) m.F.push_back({0, id(0, j + 1), id(0, j)});
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < nt; ++j) {
      m.F.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      m.F.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  for (int j = 0; j < nt; ++j) m.F.push_back({top, id(rings - 1, j), id(rings - 1, j + 1)});
  const Normalization n = normalize_mesh(m);
  const MeshFacts facts = compute_mesh_facts(m);
  const auto moments = face_moments(m);
  const Segmentation seg = segment_quadrics(m, facts, moments, SegmentOptions{});
  ASSERT_EQ(seg.regions.size(), 3u);
  const SeamNetwork net = compute_seams(m, facts, moments, seg);
  const SeamGraph& g = net.graph;
  ASSERT_EQ(g.seams.size(), 2u);
  for (const Seam& s : g.seams) {
    EXPECT_TRUE(s.closed);
    EXPECT_TRUE(s.tangent);
    EXPECT_NE(s.method, SeamMethod::fallback);
    EXPECT_LT(s.max_residual, 1e-9);
    for (const Vec3& q : s.points) {
      const Vec3 p = n.to_input(q);
      EXPECT_NEAR(std::abs(p[2]), 10.0, 0.05);
      EXPECT_NEAR(std::hypot(p[0], p[1]), 5.0, 0.05);
    }
  }
  expect_closed_loops(g);
}

TEST(Seams, OrganicRegionsAreBoundedByClosedChainsOfSeams) {
  const LoadedMesh lm = read_mesh(std::string(QC_EXAMPLES_DIR) + "/spot.obj");
  const MeshFacts facts = compute_mesh_facts(lm.mesh);
  SegmentOptions o;
  o.proxies = 20;
  const auto moments = face_moments(lm.mesh);
  const Segmentation seg = segment_quadrics(lm.mesh, facts, moments, o);
  const SeamGraph g = compute_seams(lm.mesh, facts, moments, seg).graph;
  for (const RegionBoundary& rb : g.regions) EXPECT_GE(rb.loops.size(), 1u);
  expect_closed_loops(g);
  // Every seam's curve starts and ends at its junctions' points: both pieces share them.
  for (const Seam& s : g.seams) {
    if (s.closed) continue;
    EXPECT_EQ(s.points.front(), g.junctions[s.junctions[0]].point);
    EXPECT_EQ(s.points.back(), g.junctions[s.junctions[1]].point);
  }
}

}  // namespace
}  // namespace qc

#include <filesystem>

namespace qc {
namespace {

/// The whole pipeline up to seams, in the normalised frame (bounding-box diagonal 1).
SeamGraph pipeline_seams(const std::string& path, int proxies) {
  const LoadedMesh lm = read_mesh(path);
  const MeshFacts facts = compute_mesh_facts(lm.mesh);
  SegmentOptions o;
  o.proxies = proxies;
  const auto moments = face_moments(lm.mesh);
  const Segmentation seg = segment_quadrics(lm.mesh, facts, moments, o);
  return compute_seams(lm.mesh, facts, moments, seg).graph;
}

TEST(Seams, SharedCsgModelsHaveExactSeamsNearTheMesh) {
  const std::filesystem::path dir = std::filesystem::path(QC_SHARED_MESHES_DIR) / "scad";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no shared mesh folder";
  for (const char* file : {"capsule.stl", "capsule_csg.stl", "ellipsoid.stl", "snowman.stl",
                           "tower.stl", "pawn.stl"}) {
    const SeamGraph g = pipeline_seams((dir / file).string(), 0);
    for (const Seam& s : g.seams) {
      EXPECT_NE(s.method, SeamMethod::fallback) << file;
      EXPECT_LE(s.max_residual, 1e-6) << file;  // of the diagonal
      EXPECT_LE(s.max_deviation, 0.01) << file;
    }
    for (const Junction& j : g.junctions) EXPECT_TRUE(j.solved) << file;
    expect_closed_loops(g);
  }
}

TEST(Seams, SharedArmadilloRegionsAreBoundedByClosedChainsOfSeams) {
  const std::filesystem::path file =
      std::filesystem::path(QC_SHARED_MESHES_DIR) / "cgal" / "armadillo.off";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no shared mesh folder";
  const SeamGraph g = pipeline_seams(file.string(), 20);
  for (const RegionBoundary& rb : g.regions) EXPECT_GE(rb.loops.size(), 1u);
  expect_closed_loops(g);
}

}  // namespace
}  // namespace qc

namespace qc {

TEST(SeamCurves, AnIntersectionFartherFromTheMeshThanMaxDistanceFallsBackOntoTheMesh) {
  // An open cylinder split at z = 1, the upper part's proxy the plane z = 1.05: their
  // intersection runs 0.05 above the chain. Within max_distance it is the seam; beyond it the
  // seam stays on the mesh.
  Mesh m = test::open_cylinder(1.0, 2.0, 40, 64);
  const MeshFacts facts = compute_mesh_facts(m);
  std::vector<int> label(m.F.size());
  for (std::size_t f = 0; f < m.F.size(); ++f) label[f] = facts.face_centroid[f][2] > 1 ? 1 : 0;
  CanonicalQuadric cyl;
  cyl.type = QuadricType::elliptic_cylinder;
  cyl.axes = {1, 1};
  cyl.rotation = kIdentity;
  cyl.center = {0, 0, 1};
  const std::vector<CanonicalQuadric> surfaces{cyl, plane({0, 0, 1.05}, {0, 0, 1})};
  for (const double max_distance : {0.1, 0.03}) {
    SeamGraph g = build_seam_graph(m, facts, label, 2);
    SeamOptions o;
    o.max_move = 0.1;  // not normalised: radius 1
    o.max_distance = max_distance;
    compute_seam_curves(g, m, surfaces, {}, o);
    int shared = 0;
    for (const Seam& s : g.seams) {
      if (s.regions[1] < 0) continue;
      ++shared;
      const bool far = max_distance < 0.05;
      EXPECT_EQ(s.method, far ? SeamMethod::fallback : SeamMethod::projection) << max_distance;
      for (const Vec3& p : s.points) EXPECT_NEAR(p[2], far ? 1.0 : 1.05, 1e-6) << max_distance;
    }
    EXPECT_EQ(shared, 1);
  }
}

TEST(SeamCurves, PointsThatTurnBackAreDroppedAndTheEndsStay) {
  // Along x with two samples out of order (a hairpin) and one repeated point.
  std::vector<Vec3> pts{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1.5, 0.01, 0},
                        {3, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  const int dropped = drop_reversals(pts, true);
  EXPECT_GE(dropped, 2);
  ASSERT_GE(pts.size(), 3u);
  EXPECT_EQ(pts.front(), (Vec3{0, 0, 0}));
  EXPECT_EQ(pts.back(), (Vec3{4, 0, 0}));
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const Vec3 u = pts[i] - pts[i - 1], w = pts[i + 1] - pts[i];
    EXPECT_GT(dot(u, w), 0) << "turn at " << i;
  }
  // A smooth closed curve (a circle of 24 samples) loses nothing.
  std::vector<Vec3> circle;
  for (int k = 0; k < 24; ++k)
    circle.push_back({std::cos(k * std::numbers::pi / 12), std::sin(k * std::numbers::pi / 12), 0});
  EXPECT_EQ(drop_reversals(circle, false), 0);
  EXPECT_EQ(circle.size(), 24u);
}

TEST(SeamCurves, SeamsRoundARegionOnItsOwnFacesGoOntoItsChainMadeSmoothWithoutTurningAFace) {
  // A flat 20 × 20 sheet split by the staircase of mesh edges nearest x + y = 1.
  const int n = 20;
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.V.push_back({static_cast<double>(i) / n, static_cast<double>(j) / n, 0});
  std::vector<int> label;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      m.F.push_back({a, a + 1, a + n + 2});
      m.F.push_back({a, a + n + 2, a + n + 1});
      label.push_back(i + j + 1 < n ? 0 : 1);
      label.push_back(i + j + 1 < n ? 0 : 1);
    }
  const std::vector<CanonicalQuadric> s{plane({0, 0, 0}, {0, 0, 1}), plane({0, 0, 0}, {0, 0, 1})};
  SeamGraph g = seams_of(m, label, s);
  int inner = -1;
  for (std::size_t k = 0; k < g.seams.size(); ++k)
    if (g.seams[k].regions[1] >= 0) inner = static_cast<int>(k);
  ASSERT_GE(inner, 0);
  std::vector<Vec3> chain;
  for (int v : g.seams[inner].chain) chain.push_back(m.V[v]);
  const double chain_length = polyline_length(chain, false);

  const TriangleGrid grid(m, 0.1);
  const std::vector<int> changed = seams_along_mesh_chains(g, m, grid, label, s, {0});
  EXPECT_EQ(changed, (std::vector<int>{0, 1}));
  const Seam& seam = g.seams[inner];
  EXPECT_EQ(seam.method, SeamMethod::chain);
  ASSERT_EQ(seam.points.size(), chain.size());
  EXPECT_EQ(seam.points.front(), chain.front());
  EXPECT_EQ(seam.points.back(), chain.back());
  const double reach = 0.5 * (1.0 / n);  // half the shortest edge (1/n; the diagonals √2/n)
  for (std::size_t i = 0; i < chain.size(); ++i) {
    EXPECT_NEAR(seam.points[i][2], 0, 1e-12) << i;  // on the sheet
    EXPECT_LE(distance(seam.points[i], chain[i]), reach) << i;
  }
  // The staircase (length 2) is smoothed towards the diagonal (√2).
  EXPECT_LT(seam.length, 0.85 * chain_length);
  EXPECT_NEAR(seam.length, polyline_length(seam.points, false), 1e-12);
  // Region 0's faces, their chain vertices at the seam's points, all still face up.
  std::vector<Vec3> moved = m.V;
  for (std::size_t i = 0; i < chain.size(); ++i) moved[seam.chain[i]] = seam.points[i];
  for (std::size_t f = 0; f < m.F.size(); ++f) {
    if (label[f] != 0) continue;
    const Tri& t = m.F[f];
    EXPECT_GT(cross(moved[t[1]] - moved[t[0]], moved[t[2]] - moved[t[0]])[2], 0) << f;
  }
}

TEST(SeamCurves, ATangentRefitThatComesOutAPairOfPlanesIsNotKept) {
  // A flat half (x < 0) beside a low roof (x > 0: up at slope 0.02, down again past x = 0.5)
  // proxied by a wide cylinder that touches the flat half's plane along their seam. Refitted
  // through the seam, the roof's quadric is the pair of its two planes, which has no (u, v)
  // chart to cut it in: the region keeps its proxy.
  const int n = 20;
  Mesh m;
  auto z = [](double x) { return x <= 0 ? 0.0 : 0.02 * std::min(x, 1.0 - x); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= 2 * n; ++i) {
      const double x = -1.0 + static_cast<double>(i) / n;  // −1 … 1
      m.V.push_back({x, static_cast<double>(j) / n, z(x)});
    }
  std::vector<int> label;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 2 * n; ++i) {
      const int a = j * (2 * n + 1) + i;
      m.F.push_back({a, a + 1, a + 2 * n + 2});
      m.F.push_back({a, a + 2 * n + 2, a + 2 * n + 1});
      label.push_back(i < n ? 0 : 1);
      label.push_back(i < n ? 0 : 1);
    }
  const MeshFacts facts = compute_mesh_facts(m);
  const std::vector<Moments> fm = face_moments(m);
  std::vector<std::vector<int>> faces(2);
  for (int f = 0; f < static_cast<int>(label.size()); ++f) faces[label[f]].push_back(f);
  const std::vector<Moments> rm{region_moments(fm, faces[0]), region_moments(fm, faces[1])};
  // The roof's proxy: a cylinder along y touching z = 0 along x = 0 (radius 25, z ≈ x² / 50).
  CanonicalQuadric cylinder;
  cylinder.type = QuadricType::elliptic_cylinder;
  cylinder.axes = {25, 25};
  cylinder.rotation = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}};  // canonical z along y
  cylinder.center = {0, 0.5, 25};
  std::vector<CanonicalQuadric> surfaces{plane({0, 0, 0}, {0, 0, 1}), cylinder};
  SeamGraph g = build_seam_graph(m, facts, label, 2);
  SeamOptions o;
  o.max_move = 0.1;
  o.max_distance = 0.1;
  refit_tangent_surfaces(g, m, rm, surfaces, {}, o);
  EXPECT_TRUE(has_chart(surfaces[1].type)) << to_string(surfaces[1].type);
  EXPECT_EQ(surfaces[1].type, QuadricType::elliptic_cylinder);
  EXPECT_FALSE(g.regions[1].surface_refit);
  EXPECT_EQ(surfaces[0].type, QuadricType::plane);
}

}  // namespace qc
