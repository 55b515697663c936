// Mesh facts: adjacency, components, boundary loops, Euler characteristic and genus, sigma.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fixtures.h"
#include "mesh/mesh_facts.h"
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
    }
  }
}

}  // namespace
}  // namespace qc
