// Mesh facts: adjacency, components, boundary loops, Euler characteristic and genus, sigma; the
// triangle grid; vertex clustering.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fixtures.h"
#include "mesh/cluster_vertices.h"
#include "mesh/mesh_distance.h"
#include "mesh/mesh_facts.h"
#include "mesh/simplify_mesh.h"
#include "mesh/torus_mesh.h"
#include "mesh/triangle_grid.h"

namespace qc {
namespace {

TEST(MeshFacts, SphereIsOneClosedGenusZeroComponent) {
  const Mesh s = test::uv_sphere(1.0, 10, 16);
  const MeshFacts f = compute_mesh_facts(s);
  ASSERT_EQ(f.components.size(), 1u);
  EXPECT_EQ(f.components[0].euler, 2);
  EXPECT_EQ(f.components[0].genus, 0);
  EXPECT_EQ(f.boundary_loops.size(), 0u);
  EXPECT_EQ(f.adjacency.bad_edges, 0);
  EXPECT_EQ(f.adjacency.singular_vertices, 0);
  for (const auto& a : f.adjacency.across)
    for (int g : a) EXPECT_GE(g, 0);
}

TEST(MeshFacts, TorusHasGenusOne) {
  const MeshFacts f = compute_mesh_facts(test::torus(2.0, 0.5, 24, 12));
  ASSERT_EQ(f.components.size(), 1u);
  EXPECT_EQ(f.components[0].euler, 0);
  EXPECT_EQ(f.components[0].genus, 1);
  EXPECT_EQ(f.genus_total(), 1);
}

TEST(TorusMesh, ABumpyTubeIsClosedOfGenusOneWithEveryVertexAtItsTubeRadius) {
  const double pi = std::numbers::pi;
  auto tube = [](double u, double v) { return 0.5 + 0.1 * std::sin(3 * u) * std::sin(2 * v); };
  const int rings = 40, segments = 16;
  const Mesh m = torus_mesh(2.0, tube, rings, segments);
  ASSERT_EQ(m.V.size(), static_cast<std::size_t>(rings * segments));
  ASSERT_EQ(m.F.size(), static_cast<std::size_t>(2 * rings * segments));
  const MeshFacts f = compute_mesh_facts(m);
  ASSERT_EQ(f.components.size(), 1u);
  EXPECT_EQ(f.components[0].genus, 1);
  EXPECT_EQ(f.boundary_loops.size(), 0u);
  EXPECT_EQ(f.adjacency.bad_edges, 0);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double u = 2 * pi * i / rings, v = 2 * pi * j / segments;
      const Vec3& p = m.V[i * segments + j];
      const Vec3 centre{2 * std::cos(u), 2 * std::sin(u), 0};
      EXPECT_NEAR(distance(p, centre), tube(u, v), 1e-12);
    }
  // Faces counter-clockwise seen from outside: the enclosed volume comes out positive.
  double volume = 0;
  for (const Tri& t : m.F) volume += dot(m.V[t[0]], cross(m.V[t[1]], m.V[t[2]])) / 6;
  EXPECT_GT(volume, 0);
}

TEST(MeshFacts, OpenCylinderHasTwoBoundaryLoopsOfRightLength) {
  const int segments = 32;
  const MeshFacts f = compute_mesh_facts(test::open_cylinder(1.0, 2.0, 4, segments));
  ASSERT_EQ(f.boundary_loops.size(), 2u);
  EXPECT_EQ(f.boundary_loops[0].size(), static_cast<std::size_t>(segments));
  EXPECT_EQ(f.boundary_loops[1].size(), static_cast<std::size_t>(segments));
  EXPECT_EQ(f.components[0].boundary_loops, 2);
  EXPECT_EQ(f.components[0].euler, 0);  // an annulus
  EXPECT_EQ(f.components[0].genus, 0);
}

TEST(MeshFacts, BoundaryLoopFollowsBorderEdgeDirection) {
  // One triangle: its border loop is its own corner order.
  Mesh m;
  m.V = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.F = {{0, 1, 2}};
  const MeshFacts f = compute_mesh_facts(m);
  ASSERT_EQ(f.boundary_loops.size(), 1u);
  EXPECT_EQ(f.boundary_loops[0], (std::vector<int>{0, 1, 2}));
  EXPECT_DOUBLE_EQ(f.area, 0.5);
  EXPECT_DOUBLE_EQ(f.face_normal[0][2], 1.0);
  EXPECT_EQ(f.sigma, 0.0);  // no interior edge
}

TEST(MeshFacts, ComponentsAreCountedSeparately) {
  Mesh a = test::uv_sphere(1.0, 6, 8);
  const Mesh b = test::torus(2.0, 0.5, 12, 8);
  const int off = static_cast<int>(a.V.size());
  for (const Vec3& p : b.V) a.V.push_back(p + Vec3{10, 0, 0});
  for (const Tri& t : b.F) a.F.push_back({t[0] + off, t[1] + off, t[2] + off});
  const MeshFacts f = compute_mesh_facts(a);
  ASSERT_EQ(f.components.size(), 2u);
  EXPECT_EQ(f.components[0].genus, 0);
  EXPECT_EQ(f.components[1].genus, 1);
  EXPECT_EQ(f.face_component.front(), 0);
  EXPECT_EQ(f.face_component.back(), 1);
}

TEST(MeshFacts, SigmaIsTheMeanCentroidMidpointCentroidDistance) {
  //  Two right triangles sharing the diagonal of the unit square:
  //  3---2
  //  | / |   D = |c0 m| + |m c1| with m = (0.5, 0.5), c0 = (2/3, 1/3), c1 = (1/3, 2/3)
  //  0---1
  Mesh m;
  m.V = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.F = {{0, 1, 2}, {0, 2, 3}};
  const MeshFacts f = compute_mesh_facts(m);
  EXPECT_NEAR(f.sigma, 2 * std::sqrt(2.0) / 6.0, 1e-15);
}

TEST(MeshFacts, PinchedVertexAndFinEdgeAreDetected) {
  // Two triangles sharing only vertex 0, and a third triangle on edge (1,2) of a pair.
  Mesh m;
  m.V = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  m.F = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_EQ(compute_mesh_facts(m).adjacency.singular_vertices, 1);
  Mesh fin;
  fin.V = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  fin.F = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  EXPECT_GT(compute_mesh_facts(fin).adjacency.bad_edges, 0);
}

TEST(TriangleGrid, NearestAgreesWithBruteForceNearAndFarWithAndWithoutARadius) {
  // A torus plus one long thin triangle (as CAD meshes have), queried from points on, near,
  // inside and far outside it, with cells smaller and larger than the triangles.
  Mesh m = test::torus(2.0, 0.5, 40, 16);
  const int base = static_cast<int>(m.V.size());
  m.V.push_back({-3, -3, 1}), m.V.push_back({3, 3, 1}), m.V.push_back({3, 3.05, 1.02});
  m.F.push_back({base, base + 1, base + 2});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4, 4);
  for (double cell : {0.05, 0.3, 2.0}) {
    const TriangleGrid grid(m, cell);
    for (int q = 0; q < 400; ++q) {
      const Vec3 p = q % 4 == 0 ? Vec3{3 * u(rng), 3 * u(rng), 3 * u(rng)}
                                : Vec3{u(rng), u(rng), 0.3 * u(rng)};
      double exact = 1e300;
      for (const Tri& t : m.F)
        exact = std::min(
            exact, distance(p, closest_point_on_triangle(p, m.V[t[0]], m.V[t[1]], m.V[t[2]])));
      for (double radius : {0.2, 1.0, 100.0}) {
        double d = 0;
        const int f = grid.nearest(p, radius, d);
        if (exact < radius) {
          ASSERT_GE(f, 0) << "cell " << cell << " radius " << radius;
          EXPECT_NEAR(d, exact, 1e-12);
          const Tri& t = m.F[f];
          EXPECT_NEAR(distance(p, closest_point_on_triangle(p, m.V[t[0]], m.V[t[1]], m.V[t[2]])),
                      exact, 1e-12);
        } else {
          EXPECT_EQ(f, -1);
          EXPECT_EQ(d, radius);
        }
      }
      // Told what is enough, it stops below that but never below the least distance; a point
      // farther than that gets its exact distance.
      for (double enough : {0.05, 0.5}) {
        double d = 0;
        grid.nearest(p, 100.0, d, enough);
        if (exact < enough) {
          EXPECT_LT(d, enough);
          EXPECT_GE(d, exact - 1e-12);
        } else {
          EXPECT_NEAR(d, exact, 1e-12);
        }
      }
    }
  }
}

TEST(TriangleGrid, ATriangleMeetsTheBoxesItCrossesNotThoseItsBoundingBoxOnlyCovers) {
  const Vec3 half{0.5, 0.5, 0.5};
  // A long diagonal sliver in the plane z = 0 from (0, 0) to (10, 10.2): it crosses the unit
  // box about (5, 5) but not the one about (8, 2), inside its bounding box.
  const Vec3 a{0, 0, 0}, b{10, 10, 0}, c{10, 10.2, 0};
  EXPECT_TRUE(triangle_meets_box(a, b, c, {5, 5, 0}, half));
  EXPECT_FALSE(triangle_meets_box(a, b, c, {8, 2, 0}, half));
  EXPECT_FALSE(triangle_meets_box(a, b, c, {5, 5, 0.6}, half));  // above its plane
  EXPECT_TRUE(triangle_meets_box(a, b, c, {5, 5, 0.5}, half));   // touching it
  // A tilted triangle through a box's corner region only: separated by an edge axis.
  EXPECT_FALSE(
      triangle_meets_box({1.2, 0, 0}, {0, 1.2, 0}, {0, 0, 1.2}, {0, 0, 0}, {0.3, 0.3, 0.3}));
  EXPECT_TRUE(
      triangle_meets_box({1.2, 0, 0}, {0, 1.2, 0}, {0, 0, 1.2}, {0.4, 0.4, 0.4}, {0.3, 0.3, 0.3}));
  // A triangle without area (a segment) is kept where its bounding box meets the box.
  EXPECT_TRUE(triangle_meets_box({-1, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 0.2, 0}, half));
}

TEST(MeshDistance, SliversAreSampledAlongTheirLengthAndFoundFromAnywhere) {
  // A disk as a CAD export makes it: a fan of 360 slivers from its centre, and the same fan
  // 0.25 above. Every sample, vertex or on a face, is 0.25 from the other disk; the grid finds
  // the nearest sliver from inside a cell that dozens of them only pass by.
  Mesh a;
  a.V.push_back({0, 0, 0});
  for (int k = 0; k < 360; ++k) {
    const double t = 2 * std::numbers::pi * k / 360;
    a.V.push_back({std::cos(t), std::sin(t), 0});
  }
  for (int k = 0; k < 360; ++k) a.F.push_back({0, 1 + k, 1 + (k + 1) % 360});
  Mesh b = a;
  for (Vec3& v : b.V) v[2] = 0.25;
  EXPECT_NEAR(sampled_hausdorff(a, b, 0.02, 1.0), 0.25, 1e-12);
  EXPECT_NEAR(sampled_mean_distance(a, b, 0.02, 1.0), 0.25, 1e-12);
  // Half the upper disk gone: the lower disk's far rim is farthest, at the distance from the
  // rim point (−1, 0, 0) to the upper half disk's edge along y = 0.
  Mesh half;
  half.V = b.V;
  for (int k = 0; k < 180; ++k) half.F.push_back(b.F[k]);
  const FarthestSample far = sampled_farthest(a, half, 0.05, 10.0);
  double exact = 0;
  for (const Vec3& p : a.V) {
    double d = 1e300;
    for (const Tri& t : half.F)
      d = std::min(
          d, distance(p, closest_point_on_triangle(p, half.V[t[0]], half.V[t[1]], half.V[t[2]])));
    exact = std::max(exact, d);
  }
  EXPECT_GE(far.distance, exact - 1e-12);
  EXPECT_LE(far.distance, std::hypot(1.0, 0.25) + 1e-12);
}

TEST(MeshDistance, TheFarthestSampleIsTheBruteForceOneWhateverTheSearchSkips) {
  // A torus's vertices against a coarser torus (spacing above every edge: the vertices are
  // the samples): the farthest vertex and its distance as an exhaustive search finds them,
  // though most searches stop at the first triangle nearer than the worst found so far.
  const Mesh from = test::torus(2.0, 0.5, 90, 36), to = test::torus(2.0, 0.5, 24, 10);
  double worst = -1;
  Vec3 at{0, 0, 0};
  for (const Vec3& p : from.V) {
    double exact = 1e300;
    for (const Tri& t : to.F)
      exact = std::min(
          exact, distance(p, closest_point_on_triangle(p, to.V[t[0]], to.V[t[1]], to.V[t[2]])));
    if (exact > worst) worst = exact, at = p;
  }
  const FarthestSample s = sampled_farthest(from, to, 10.0, 100.0);
  EXPECT_NEAR(s.distance, worst, 1e-12);
  EXPECT_EQ(s.point, at);
  EXPECT_GT(worst, 0.01);  // the coarse torus's facets lie inside the fine one
}

// ------------------------------------------------------------------ vertex clustering
TEST(ClusterVertices, ASphereComesDownToAboutTheTargetCleanAndOnItsSurface) {
  const Mesh fine = test::uv_sphere(1.0, 120, 240);  // 57 120 faces
  const ClusteredMesh c = cluster_vertices(fine, 6000);
  EXPECT_GT(c.mesh.F.size(), 0.85 * 6000);
  EXPECT_LT(c.mesh.F.size(), 1.15 * 6000);
  EXPECT_GT(c.cell, 0);
  const MeshFacts f = compute_mesh_facts(c.mesh);
  EXPECT_EQ(f.components.size(), 1u);
  EXPECT_EQ(f.adjacency.bad_edges, 0);
  // The cluster means lie just inside the sphere (a mean of points on it), within a cell.
  for (const Vec3& v : c.mesh.V) {
    EXPECT_LT(norm(v), 1.0 + 1e-12);
    EXPECT_GT(norm(v), 1.0 - c.cell);
  }
  // Nearly all the area is kept (holes only where a turned face was left out).
  EXPECT_NEAR(f.area, compute_mesh_facts(fine).area, 0.02 * f.area);
  // Every coarse face stands for input faces near it, and its normal is theirs: outward.
  ASSERT_EQ(c.face_of.size(), fine.F.size());
  ASSERT_EQ(c.normal.size(), c.mesh.F.size());
  const MeshFacts ff = compute_mesh_facts(fine);
  std::vector<int> sources(c.mesh.F.size(), 0);
  for (std::size_t t = 0; t < fine.F.size(); ++t) {
    const int cf = c.face_of[t];
    ASSERT_LT(cf, static_cast<int>(c.mesh.F.size()));
    if (cf < 0) continue;
    ++sources[cf];
    EXPECT_LT(distance(ff.face_centroid[t], f.face_centroid[cf]), 2 * c.cell);
  }
  for (std::size_t k = 0; k < c.mesh.F.size(); ++k) {
    EXPECT_GT(sources[k], 0) << "coarse face " << k;
    EXPECT_GT(dot(c.normal[k], (1.0 / norm(f.face_centroid[k])) * f.face_centroid[k]), 0.99);
  }
}

TEST(ClusterVertices, TwoSheetsInOneCellStayApartAndASmallMeshStaysAsItIs) {
  // Two parallel square grids 10⁻⁴ apart, far closer than a cell: each is its own component.
  Mesh m;
  const int n = 80;
  for (int sheet = 0; sheet < 2; ++sheet) {
    const int base = static_cast<int>(m.V.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.V.push_back({double(i) / n, double(j) / n, 1e-4 * sheet});
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = base + j * (n + 1) + i, b = a + 1, d = a + n + 1, e = d + 1;
        if (sheet == 0) {
          m.F.push_back({a, b, e});
          m.F.push_back({a, e, d});
        } else {  // the upper sheet faces down
          m.F.push_back({a, e, b});
          m.F.push_back({a, d, e});
        }
      }
  }
  const ClusteredMesh c = cluster_vertices(m, 2000);
  const MeshFacts f = compute_mesh_facts(c.mesh);
  EXPECT_EQ(f.components.size(), 2u);
  EXPECT_EQ(f.adjacency.bad_edges, 0);
  EXPECT_LT(c.mesh.F.size(), 2400u);
  const ClusteredMesh same = cluster_vertices(m, 30000);
  EXPECT_EQ(same.mesh.F.size(), m.F.size());
  EXPECT_EQ(same.cell, 0);
  for (std::size_t t = 0; t < m.F.size(); ++t) EXPECT_EQ(same.face_of[t], static_cast<int>(t));
}

/// The least shape quality (4√3·area / sum of squared edges) of m's faces.
double least_quality(const Mesh& m) {
  double q = 1;
  for (const Tri& t : m.F) {
    const Vec3 &a = m.V[t[0]], &b = m.V[t[1]], &c = m.V[t[2]];
    const double s = dot(b - a, b - a) + dot(c - b, c - b) + dot(a - c, a - c);
    q = std::min(q, 2 * std::sqrt(3.0) * norm(cross(b - a, c - a)) / s);
  }
  return q;
}

TEST(SimplifyMesh, ASphereSplitTwiceComesBackNearItsOwnFacesAtNoErrorAndStaysClean) {
  const Mesh base = test::uv_sphere(1.0, 24, 48);
  const Mesh fine = test::split_in_four(test::split_in_four(base));  // 16 times the faces
  SimplifyOptions o;
  o.target_faces = static_cast<int>(base.F.size());
  // No error to speak of: the quadrics' own rounding is about 10⁻⁸ of the radius.
  o.max_error = 1e-6;
  const SimplifiedMesh s = simplify_mesh(fine, {}, o);
  // Not all the way: a collapse that would make a face worse than the quality bound waits
  // for one that does not, and some such never come.
  EXPECT_LT(s.mesh.F.size(), 1.25 * base.F.size());
  EXPECT_GE(s.mesh.F.size(), base.F.size());
  EXPECT_LT(s.largest_error, 1e-6);
  EXPECT_EQ(s.collapses, static_cast<int>(fine.V.size() - s.mesh.V.size()));
  const MeshFacts f = compute_mesh_facts(s.mesh);
  EXPECT_EQ(f.components.size(), 1u);
  EXPECT_EQ(f.genus_total(), 0);
  EXPECT_TRUE(f.boundary_loops.empty());
  EXPECT_EQ(f.adjacency.bad_edges, 0);
  EXPECT_EQ(f.adjacency.singular_vertices, 0);
  // Only the planes' own points were taken out: the surface is the same.
  EXPECT_LT(sampled_hausdorff(s.mesh, fine, 0.01, 0.5), 1e-9);
  EXPECT_LT(sampled_hausdorff(fine, s.mesh, 0.01, 0.5), 1e-9);
  EXPECT_NEAR(compute_mesh_facts(s.mesh).area, compute_mesh_facts(fine).area, 1e-9);
  ASSERT_EQ(s.vertex_of.size(), s.mesh.V.size());
  ASSERT_EQ(s.face_of.size(), s.mesh.F.size());
  for (std::size_t v = 0; v < s.mesh.V.size(); ++v) EXPECT_EQ(s.mesh.V[v], fine.V[s.vertex_of[v]]);
  // Each face kept is an input face with some corners moved along its edges: its normal
  // is close to that face's.
  for (std::size_t k = 0; k < s.mesh.F.size(); ++k) {
    const Tri& t = s.mesh.F[k];
    const Tri& g = fine.F[s.face_of[k]];
    const Vec3 n = cross(s.mesh.V[t[1]] - s.mesh.V[t[0]], s.mesh.V[t[2]] - s.mesh.V[t[0]]);
    const Vec3 m = cross(fine.V[g[1]] - fine.V[g[0]], fine.V[g[2]] - fine.V[g[0]]);
    EXPECT_GT(dot(n, m), std::cos(30 * M_PI / 180) * norm(n) * norm(m)) << k;
  }
}

TEST(SimplifyMesh, ACurvedSurfaceKeepsWithinItsErrorBoundAndItsTopology) {
  const Mesh fine = test::torus(1.0, 0.4, 80, 160);  // 25 600 faces
  for (const double bound : {5e-4, 2e-3}) {
    SimplifyOptions o;
    o.target_faces = 500;
    o.max_error = bound;
    const SimplifiedMesh s = simplify_mesh(fine, {}, o);
    // The bound, not the target, stops it; a looser bound takes more out.
    EXPECT_GT(s.mesh.F.size(), 500u) << bound;
    EXPECT_LT(s.mesh.F.size(), fine.F.size() / 2) << bound;
    EXPECT_LE(s.largest_error, bound);
    const MeshFacts f = compute_mesh_facts(s.mesh);
    EXPECT_EQ(f.genus_total(), 1) << bound;
    EXPECT_EQ(f.components.size(), 1u) << bound;
    EXPECT_EQ(f.adjacency.bad_edges, 0) << bound;
    // Corners stay on the torus; the faces between them within a few times the bound (a root
    // mean square: the largest distance is about three times it).
    EXPECT_LT(sampled_hausdorff(fine, s.mesh, 0.01, 0.5), 4 * bound) << bound;
    EXPECT_GE(least_quality(s.mesh), std::min(0.2, least_quality(fine)) - 1e-12) << bound;
  }
  SimplifyOptions loose, tight;
  loose.target_faces = tight.target_faces = 500;
  loose.max_error = 2e-3;
  tight.max_error = 5e-4;
  EXPECT_LT(simplify_mesh(fine, {}, loose).mesh.F.size(),
            simplify_mesh(fine, {}, tight).mesh.F.size());
}

TEST(SimplifyMesh, InBlocksFirstItKeepsTheSameBoundsAndTopologyAndDependsOnNoThreadCount) {
  const Mesh fine = test::torus(1.0, 0.4, 80, 160);  // 25 600 faces
  SimplifyOptions whole;
  whole.target_faces = 5000;
  whole.max_error = 2e-3;
  SimplifyOptions blocks = whole;
  blocks.parallel_above = 1000;
  blocks.blocks = 3;
  const SimplifiedMesh a = simplify_mesh(fine, {}, whole);
  const SimplifiedMesh b = simplify_mesh(fine, {}, blocks);
  // The target, not the bound, stops both.
  EXPECT_LE(a.mesh.F.size(), 5000u);
  EXPECT_LE(b.mesh.F.size(), 5000u);
  EXPECT_GT(b.mesh.F.size(), 4900u);
  EXPECT_LE(b.largest_error, 2e-3);
  EXPECT_EQ(b.collapses, static_cast<int>(fine.V.size() - b.mesh.V.size()));
  const MeshFacts f = compute_mesh_facts(b.mesh);
  EXPECT_EQ(f.genus_total(), 1);
  EXPECT_EQ(f.components.size(), 1u);
  EXPECT_TRUE(f.boundary_loops.empty());
  EXPECT_EQ(f.adjacency.bad_edges, 0);
  EXPECT_EQ(f.adjacency.singular_vertices, 0);
  EXPECT_GE(least_quality(b.mesh), std::min(0.2, least_quality(fine)) - 1e-12);
  // As near the torus as the copy made whole (within a quarter more).
  const double ha = sampled_hausdorff(fine, a.mesh, 0.01, 0.5);
  const double hb = sampled_hausdorff(fine, b.mesh, 0.01, 0.5);
  EXPECT_LT(hb, 4 * 2e-3);
  EXPECT_LT(hb, 1.25 * ha + 1e-4);
  for (std::size_t v = 0; v < b.mesh.V.size(); ++v) EXPECT_EQ(b.mesh.V[v], fine.V[b.vertex_of[v]]);
  // The same copy on one thread as on all of them.
  SimplifiedMesh one;
  tbb::task_arena single(1);
  single.execute([&] { one = simplify_mesh(fine, {}, blocks); });
  EXPECT_EQ(one.mesh.F, b.mesh.F);
  EXPECT_EQ(one.vertex_of, b.vertex_of);
  EXPECT_EQ(one.face_of, b.face_of);
}

TEST(SimplifyMesh, BordersAndLockedVerticesStayAndNothingGoesIntoAVertexLockedTwice) {
  // A flat 60 × 60 grid: everything inside its border can go at no error.
  Mesh m;
  const int n = 60;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.V.push_back({double(i) / n, double(j) / n, 0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, d = a + n + 1, e = d + 1;
      m.F.push_back({a, b, e});
      m.F.push_back({a, e, d});
    }
  std::vector<char> locked(m.V.size(), 0);
  // A line of vertices kept across the middle, and a few that nothing may go into.
  for (int i = 5; i < 55; ++i) locked[30 * (n + 1) + i] = 1;
  for (int v : {10 * (n + 1) + 10, 45 * (n + 1) + 20, 20 * (n + 1) + 50}) locked[v] = 2;
  for (const long long parallel_above : {0LL, 1000LL}) {  // whole, and in blocks first
    SCOPED_TRACE(parallel_above);
    SimplifyOptions o;
    o.target_faces = 10;
    o.max_error = 1e-9;
    o.parallel_above = parallel_above;
    const SimplifiedMesh s = simplify_mesh(m, locked, o);
    EXPECT_LT(s.mesh.F.size(), m.F.size() / 4);
    std::vector<char> kept(m.V.size(), 0);
    for (int v : s.vertex_of) kept[v] = 1;
    for (std::size_t v = 0; v < m.V.size(); ++v) {
      const bool border = m.V[v][0] == 0 || m.V[v][0] == 1 || m.V[v][1] == 0 || m.V[v][1] == 1;
      if (border || locked[v]) {
        EXPECT_TRUE(kept[v]) << v;
      }
    }
    EXPECT_NEAR(compute_mesh_facts(s.mesh).area, 1.0, 1e-12);
    EXPECT_EQ(compute_mesh_facts(s.mesh).adjacency.bad_edges, 0);
    // A face at a vertex locked twice is an input face that had that vertex.
    for (std::size_t k = 0; k < s.mesh.F.size(); ++k)
      for (int c : s.mesh.F[k]) {
        const int v = s.vertex_of[c];
        if (locked[v] != 2) continue;
        const Tri& g = m.F[s.face_of[k]];
        EXPECT_TRUE(g[0] == v || g[1] == v || g[2] == v) << k;
      }
  }
  // Nothing over the bound is made: with no error allowed on a curved surface, nothing goes.
  SimplifyOptions none;
  none.target_faces = 10;
  none.max_error = 0;
  const Mesh sphere = test::uv_sphere(1.0, 12, 24);
  EXPECT_EQ(simplify_mesh(sphere, {}, none).collapses, 0);
}

}  // namespace
}  // namespace qc
