// Reading every format, each repair kind, and each kind of bad input.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/errors.h"
#include "export/atomic_file.h"
#include "fixtures.h"
#include "io/image.h"
#include "io/read_file.h"
#include "io/read_mesh.h"
#include "io/read_parts.h"
#include "mesh/mesh_facts.h"

namespace qc {
namespace {

using test::TempDir;

/// Reads `path` and checks it is the sphere fixture: same counts, area, closed, genus 0. The
/// reader's numbers are exact; read_mesh then keeps the normalised points on a grid of 2⁻³² of
/// the diagonal, which moves areas by about 10⁻¹⁰ relative: `area_tol` is at least that.
void expect_sphere(const std::string& path, const Mesh& sphere, double area_tol) {
  const LoadedMesh m = read_mesh(path);
  EXPECT_EQ(m.mesh.V.size(), sphere.V.size()) << path;
  EXPECT_EQ(m.mesh.F.size(), sphere.F.size()) << path;
  const MeshFacts facts = compute_mesh_facts(m.mesh);
  EXPECT_NEAR(m.normalization.area_to_input(facts.area), test::mesh_area(sphere), area_tol) << path;
  EXPECT_EQ(facts.components.size(), 1u);
  EXPECT_EQ(facts.boundary_loops.size(), 0u);
  EXPECT_EQ(facts.genus_total(), 0);
  EXPECT_EQ(m.repairs.reoriented_components, 0);
  EXPECT_EQ(m.repairs.flipped_faces, 0);
}

class FormatTest : public ::testing::Test {
 protected:
  TempDir dir;
  Mesh sphere = test::uv_sphere(2.0, 12, 24);
};

TEST_F(FormatTest, ObjAsciiReadsExactly) {
  test::write_obj(dir.path("s.obj"), sphere);
  expect_sphere(dir.path("s.obj"), sphere, 1e-7);
  EXPECT_EQ(read_mesh(dir.path("s.obj")).repairs.total(), 0);
}

TEST_F(FormatTest, OffAsciiReadsExactly) {
  test::write_off(dir.path("s.off"), sphere);
  expect_sphere(dir.path("s.off"), sphere, 1e-7);
}

TEST_F(FormatTest, StlAsciiIsWelded) {
  test::write_stl_ascii(dir.path("s.stl"), sphere);
  expect_sphere(dir.path("s.stl"), sphere, 1e-7);
  const LoadedMesh m = read_mesh(dir.path("s.stl"));
  EXPECT_EQ(m.input.points, static_cast<long long>(3 * sphere.F.size()));
  EXPECT_EQ(m.repairs.merged_vertices,
            static_cast<long long>(3 * sphere.F.size() - sphere.V.size()));
}

TEST_F(FormatTest, StlBinaryStartingWithSolidIsWelded) {
  test::write_stl_binary(dir.path("s.stl"), sphere);
  expect_sphere(dir.path("s.stl"), sphere, 1e-5);  // float precision
  EXPECT_EQ(read_mesh(dir.path("s.stl")).input.format, "stl");
}

TEST_F(FormatTest, PlyAsciiWithExtraProperties) {
  test::write_ply_ascii(dir.path("s.ply"), sphere);
  expect_sphere(dir.path("s.ply"), sphere, 1e-7);
}

TEST_F(FormatTest, PlyBinaryBothByteOrders) {
  test::write_ply_binary(dir.path("le.ply"), sphere, false);
  test::write_ply_binary(dir.path("be.ply"), sphere, true);
  expect_sphere(dir.path("le.ply"), sphere, 1e-5);
  expect_sphere(dir.path("be.ply"), sphere, 1e-5);
}

TEST_F(FormatTest, AssimpFormatsReadThroughAssimp) {
  // Let assimp itself write the sphere in its other formats, then read them back.
  test::write_obj(dir.path("src.obj"), sphere);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(dir.path("src.obj"), aiProcess_JoinIdenticalVertices);
  ASSERT_NE(scene, nullptr);
  Assimp::Exporter exporter;
  // (FBX is left out: assimp 5.2's FBX exporter writes files its own importer rejects.)
  const std::pair<const char*, const char*> formats[] = {
      {"glb2", "glb"}, {"gltf2", "gltf"}, {"collada", "dae"}, {"3ds", "3ds"}};
  for (const auto& [fmt, ext] : formats) {
    const std::string out = dir.path(std::string("s.") + ext);
    ASSERT_EQ(exporter.Export(scene, fmt, out), AI_SUCCESS)
        << fmt << ": " << exporter.GetErrorString();
    const LoadedMesh m = read_mesh(out);
    EXPECT_EQ(m.input.format, std::string("assimp:") + ext);
    EXPECT_EQ(m.mesh.F.size(), sphere.F.size()) << ext;
    const MeshFacts facts = compute_mesh_facts(m.mesh);
    EXPECT_NEAR(m.normalization.area_to_input(facts.area), test::mesh_area(sphere), 1e-4) << ext;
    EXPECT_EQ(facts.boundary_loops.size(), 0u) << ext;
    EXPECT_EQ(facts.genus_total(), 0) << ext;
  }
}

TEST_F(FormatTest, FormatIsSniffedWithoutExtension) {
  test::write_off(dir.path("noext"), sphere);
  EXPECT_EQ(read_mesh(dir.path("noext")).input.format, "off");
  test::write_ply_ascii(dir.path("noext2"), sphere);
  EXPECT_EQ(read_mesh(dir.path("noext2")).input.format, "ply");
}

TEST(ObjReader, QuadsConcavePolygonsNegativeIndicesAndGroups) {
  TempDir dir;
  //  An L-shaped hexagon (concave at (1,1)) and a quad, in two groups; the quad uses
  //  negative (relative) indices and v/vt/vn corners.
  //  5-----4
  //  |     |
  //  |  2--3      area 3 (L) + 1 (quad) = 4
  //  |  |
  //  0--1
  test::write_text(dir.path("l.obj"),
                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 1 0\nv 2 2 0\nv 0 2 0\n"
                   "g ell\nf 1 2 3 4 5 6\n"
                   "v 3 0 0\nv 4 0 0\nv 4 1 0\nv 3 1 0\n"
                   "vt 0 0\nvn 0 0 1\n"
                   "g square\nf -4/1/1 -3/1/1 -2/1/1 -1/1/1\n");
  const LoadedMesh m = read_mesh(dir.path("l.obj"));
  EXPECT_EQ(m.mesh.F.size(), 4u + 2u);
  EXPECT_EQ(m.repairs.polygons_triangulated, 2);
  EXPECT_EQ(m.repairs.nonsimple_polygons, 0);
  const MeshFacts facts = compute_mesh_facts(m.mesh);
  EXPECT_NEAR(m.normalization.area_to_input(facts.area), 4.0, 1e-8);  // points on a 2⁻³² grid
  for (const Vec3& n : facts.face_normal) EXPECT_NEAR(n[2], 1.0, 1e-12);  // none folded over
  ASSERT_EQ(m.group_names.size(), 2u);
  EXPECT_EQ(m.group_names[0], "ell");
  EXPECT_EQ(m.group_names[1], "square");
  int in_square = 0;
  for (int g : m.face_group) in_square += g == 1;
  EXPECT_EQ(in_square, 2);
}

// ---------------------------------------------------------------- repairs, one kind at a time

TEST(Repair, SelfIntersectingPolygonIsFannedAndCounted) {
  //  A "bow tie" quad whose edges 1-2 and 3-0 cross:
  //  3   2
  //  | X |
  //  1   0   (corners in order 0,1,2,3)
  TempDir dir;
  test::write_text(dir.path("bow.obj"), "v 1 0 0\nv 0 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const LoadedMesh m = read_mesh(dir.path("bow.obj"));
  EXPECT_EQ(m.repairs.polygons_triangulated, 1);
  EXPECT_EQ(m.repairs.nonsimple_polygons, 1);
  EXPECT_EQ(m.mesh.F.size(), 2u);
}

TEST(Repair, UnreferencedVerticesAreDropped) {
  TempDir dir;
  Mesh cube = test::unit_cube();
  cube.V.push_back({5, 5, 5});
  cube.V.push_back({6, 5, 5});
  test::write_obj(dir.path("c.obj"), cube);
  const LoadedMesh m = read_mesh(dir.path("c.obj"));
  EXPECT_EQ(m.repairs.unreferenced_vertices, 2);
  EXPECT_EQ(m.mesh.V.size(), 8u);
  EXPECT_EQ(m.input.points, 10);
}

TEST(Repair, DuplicateFacesInEitherOrientationAreRemoved) {
  TempDir dir;
  Mesh cube = test::unit_cube();
  cube.F.push_back(cube.F[3]);
  cube.F.push_back({cube.F[5][0], cube.F[5][2], cube.F[5][1]});
  test::write_off(dir.path("c.off"), cube);
  const LoadedMesh m = read_mesh(dir.path("c.off"));
  EXPECT_EQ(m.repairs.duplicate_faces, 2);
  EXPECT_EQ(m.mesh.F.size(), 12u);
  EXPECT_EQ(compute_mesh_facts(m.mesh).boundary_loops.size(), 0u);
}

TEST(Repair, FacesWithRepeatedVertexAreRemoved) {
  TempDir dir;
  Mesh cube = test::unit_cube();
  cube.F.push_back({0, 0, 1});
  cube.F.push_back({2, 6, 2});
  test::write_off(dir.path("c.off"), cube);
  const LoadedMesh m = read_mesh(dir.path("c.off"));
  EXPECT_EQ(m.repairs.degenerate_faces, 2);
  EXPECT_EQ(m.mesh.F.size(), 12u);
}

TEST(Repair, ZeroAreaFaceIsCollapsedAndSurfaceStaysClosed) {
  //  Face (a,b,c) of the cube is split at m, the midpoint of a-b, and the zero-area
  //  triangle (a,b,m) closes the gap against the neighbour (b,a,d):
  //        c                       the mesh stays closed and manifold,
  //       / \                      but (a,b,m) has zero area
  //      a-m-b
  //       \ /
  //        d
  TempDir dir;
  Mesh cube = test::unit_cube();
  const Tri t = cube.F[0];  // (0, 2, 1)
  const int a = t[0], b = t[1], c = t[2];
  const int mid = static_cast<int>(cube.V.size());
  cube.V.push_back(0.5 * (cube.V[a] + cube.V[b]));
  cube.F[0] = {a, mid, c};
  cube.F.push_back({mid, b, c});
  cube.F.push_back({a, b, mid});
  test::write_off(dir.path("c.off"), cube);
  const LoadedMesh m = read_mesh(dir.path("c.off"));
  EXPECT_GE(m.repairs.degenerate_faces, 1);
  const MeshFacts facts = compute_mesh_facts(m.mesh);
  EXPECT_EQ(facts.boundary_loops.size(), 0u);
  EXPECT_EQ(facts.adjacency.bad_edges, 0);
  for (double area : facts.face_area) EXPECT_GT(area, 0.0);
  // Normalised points lie on a 2⁻³² grid (read_mesh): areas are kept to about 10⁻⁹.
  EXPECT_NEAR(m.normalization.area_to_input(facts.area), 6.0, 1e-8);
}

TEST(Repair, NonManifoldEdgeIsSplit) {
  // Three triangles on one edge (0,1): a "fin".
  TempDir dir;
  test::write_text(dir.path("fin.obj"),
                   "v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\n"
                   "f 1 2 3\nf 2 1 4\nf 1 2 5\n");
  const LoadedMesh m = read_mesh(dir.path("fin.obj"));
  EXPECT_GE(m.repairs.non_manifold_splits, 1);
  const MeshFacts facts = compute_mesh_facts(m.mesh);
  EXPECT_EQ(facts.adjacency.bad_edges, 0);
  EXPECT_EQ(facts.adjacency.singular_vertices, 0);
  EXPECT_EQ(m.mesh.F.size(), 3u);
}

TEST(Repair, NonManifoldVertexIsSplit) {
  // Two tetrahedra touching at one vertex (a bow tie in 3D).
  TempDir dir;
  test::write_text(dir.path("bowtie.obj"),
                   "v 0 0 0\n"
                   "v 1 0 0\nv 0 1 0\nv 0 0 1\n"
                   "v -1 0 0\nv 0 -1 0\nv 0 0 -1\n"
                   "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
                   "f 1 5 6\nf 1 7 5\nf 1 6 7\nf 5 7 6\n");
  const LoadedMesh m = read_mesh(dir.path("bowtie.obj"));
  EXPECT_EQ(m.repairs.non_manifold_splits, 1);
  const MeshFacts facts = compute_mesh_facts(m.mesh);
  EXPECT_EQ(facts.adjacency.singular_vertices, 0);
  EXPECT_EQ(facts.components.size(), 2u);
  EXPECT_EQ(m.mesh.V.size(), 8u);
}

TEST(Repair, InconsistentFaceIsFlipped) {
  TempDir dir;
  Mesh s = test::uv_sphere(1.0, 8, 12);
  std::swap(s.F[40][1], s.F[40][2]);
  test::write_obj(dir.path("s.obj"), s);
  const LoadedMesh m = read_mesh(dir.path("s.obj"));
  EXPECT_GE(m.repairs.flipped_faces, 1);
  const MeshFacts facts = compute_mesh_facts(m.mesh);
  EXPECT_EQ(facts.adjacency.bad_edges, 0);
  EXPECT_EQ(facts.boundary_loops.size(), 0u);
  // And outward: the face normals point away from the centre.
  for (std::size_t f = 0; f < m.mesh.F.size(); ++f)
    EXPECT_GT(dot(facts.face_normal[f], facts.face_centroid[f] - Vec3{0, 0, 0}), 0.0);
}

TEST(Repair, InwardClosedComponentIsTurnedOutward) {
  TempDir dir;
  Mesh s = test::uv_sphere(1.0, 8, 12);
  for (Tri& t : s.F) std::swap(t[1], t[2]);
  test::write_obj(dir.path("s.obj"), s);
  const LoadedMesh m = read_mesh(dir.path("s.obj"));
  EXPECT_EQ(m.repairs.reoriented_components, 1);
  const MeshFacts facts = compute_mesh_facts(m.mesh);
  for (std::size_t f = 0; f < m.mesh.F.size(); ++f)
    EXPECT_GT(dot(facts.face_normal[f], facts.face_centroid[f]), 0.0);
}

TEST(Normalization, BboxDiagonalIsOneAndTransformRoundTrips) {
  TempDir dir;
  Mesh cube = test::unit_cube();
  for (Vec3& p : cube.V) p = 10.0 * p + Vec3{100, -50, 3};
  test::write_obj(dir.path("c.obj"), cube);
  const LoadedMesh m = read_mesh(dir.path("c.obj"));
  const MeshFacts facts = compute_mesh_facts(m.mesh);
  // Normalised points lie on a 2⁻³² grid (2.3·10⁻¹⁰ of the diagonal; read_mesh).
  const double grid = std::ldexp(1.0, -32);
  EXPECT_NEAR(distance(facts.bbox_min, facts.bbox_max), 1.0, 2 * grid);
  EXPECT_NEAR(m.normalization.center[0], 105.0, 1e-12);
  EXPECT_NEAR(m.normalization.length_to_input(1.0), 10.0 * std::sqrt(3.0), 1e-12);
  const Vec3 back = m.normalization.to_input(m.mesh.V[0]);
  EXPECT_NEAR(distance(back, cube.V[0]), 0.0, grid * 10.0 * std::sqrt(3.0));
  EXPECT_NEAR(m.normalization.area_to_input(facts.area), 600.0, 1e-6);
}

// ---------------------------------------------------------------- bad input

/// Expects read_mesh to throw InputError whose message names the file and contains `what`.
void expect_input_error(const std::string& path, const std::string& what) {
  try {
    read_mesh(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    EXPECT_EQ(e.exit_code(), ExitCode::bad_input);
  }
}

TEST(BadInput, MissingFile) { expect_input_error("/nonexistent/none.obj", "no such file"); }

TEST(BadInput, Directory) {
  TempDir dir;
  std::filesystem::create_directory(dir.path("d.obj"));
  expect_input_error(dir.path("d.obj"), "is a directory");
}

TEST(BadInput, FifoIsRefusedWithoutBlocking) {
  TempDir dir;
  ASSERT_EQ(::mkfifo(dir.path("p.obj").c_str(), 0600), 0);
  expect_input_error(dir.path("p.obj"), "not a regular file");
}

TEST(BadInput, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their mode";
  TempDir dir;
  test::write_obj(dir.path("u.obj"), test::unit_cube());
  ::chmod(dir.path("u.obj").c_str(), 0);
  expect_input_error(dir.path("u.obj"), "cannot open");
}

TEST(BadInput, UnknownFormat) {
  TempDir dir;
  test::write_text(dir.path("m.xyz123"), "hello world\n");
  expect_input_error(dir.path("m.xyz123"), "unknown mesh format");
}

TEST(BadInput, EmptyFile) {
  TempDir dir;
  test::write_text(dir.path("e.obj"), "");
  expect_input_error(dir.path("e.obj"), "empty file");
}

TEST(BadInput, NoFaces) {
  TempDir dir;
  test::write_text(dir.path("v.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  expect_input_error(dir.path("v.obj"), "no faces");
}

TEST(BadInput, ParseErrorsGiveLineNumbers) {
  TempDir dir;
  test::write_text(dir.path("a.obj"), "v 0 0 0\nv 1 0 0\nv 0 x 0\nf 1 2 3\n");
  expect_input_error(dir.path("a.obj"), ":3: bad vertex coordinate 'x'");
  test::write_text(dir.path("b.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1\n3 0 1 2\n");
  expect_input_error(dir.path("b.off"), ":5: vertex has fewer than 3 coordinates");
  test::write_text(dir.path("c.stl"),
                   "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nbogus\n");
  expect_input_error(dir.path("c.stl"), ":5: unexpected 'bogus'");
  test::write_text(dir.path("d.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                   "property float y\nproperty float z\nend_header\n0 0 zz\n");
  expect_input_error(dir.path("d.ply"), ":8: bad number 'zz'");
  test::write_text(dir.path("e.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty blob x\n");
  expect_input_error(dir.path("e.ply"), ":4: unknown property type 'blob'");
}

TEST(BadInput, NonFiniteCoordinates) {
  TempDir dir;
  test::write_text(dir.path("n.obj"), "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error(dir.path("n.obj"), ":2: vertex coordinate is NaN or infinite");
  test::write_text(dir.path("i.off"), "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n");
  expect_input_error(dir.path("i.off"), ":4: vertex coordinate is NaN or infinite");
  Mesh tri;
  tri.V = {{0, 0, 0}, {1, 0, 0}, {0, std::nan(""), 0}};
  tri.F = {{0, 1, 2}};
  test::write_stl_binary(dir.path("n.stl"), tri);
  expect_input_error(dir.path("n.stl"), "NaN or infinite");
}

TEST(BadInput, IndexOutOfRange) {
  TempDir dir;
  test::write_text(dir.path("o.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  expect_input_error(dir.path("o.obj"), ":4: face index 4 out of range");
  test::write_text(dir.path("z.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  expect_input_error(dir.path("z.obj"), ":4: face index 0 out of range");
  test::write_text(dir.path("o.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  expect_input_error(dir.path("o.off"), ":6: face index 3 out of range");
  Mesh tri;
  tri.V = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.F = {{0, 1, 7}};
  test::write_ply_binary(dir.path("o.ply"), tri, false);
  expect_input_error(dir.path("o.ply"), "out of range");
}

TEST(BadInput, TruncatedBinaryFiles) {
  TempDir dir;
  const Mesh s = test::uv_sphere(1, 6, 8);
  test::write_stl_binary(dir.path("t.stl"), s);
  std::filesystem::resize_file(dir.path("t.stl"), 84 + 50 * 10 + 7);
  expect_input_error(dir.path("t.stl"), "binary STL header announces");
  test::write_ply_binary(dir.path("t.ply"), s, false);
  std::filesystem::resize_file(dir.path("t.ply"),
                               std::filesystem::file_size(dir.path("t.ply")) - 5);
  expect_input_error(dir.path("t.ply"), "truncated");
}

TEST(BadInput, NothingLeftAfterRepair) {
  TempDir dir;
  test::write_text(dir.path("d.obj"), "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n");
  expect_input_error(dir.path("d.obj"), "no faces left after repair");
}

TEST(BadInput, AllPointsCoincide) {
  TempDir dir;
  test::write_text(dir.path("p.obj"), "v 1 1 1\nv 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\nf 2 3 4\n");
  expect_input_error(dir.path("p.obj"), "no faces left after repair");
}

TEST(BadInput, AssimpErrorNamesTheFile) {
  TempDir dir;
  test::write_text(dir.path("bad.gltf"), "{ this is not json");
  expect_input_error(dir.path("bad.gltf"), "bad.gltf");
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

TEST(Readers, EveryTextReaderStripsAByteOrderMark) {
  // The same tetrahedron in every text format, with a UTF-8 BOM in front and without.
  const std::string bom = "\xEF\xBB\xBF";
  const std::vector<std::pair<std::string, std::string>> files = {
      {"t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"},
      {"t.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"},
      {"t.ply",
       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty "
       "float z\n"
       "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 "
       "0 1\n"
       "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"},
      {"t.stl",
       "solid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 "
       "0\nendloop\nendfacet\n"
       "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 "
       "1\nendloop\nendfacet\n"
       "facet normal 0 0 0\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 "
       "1\nendloop\nendfacet\n"
       "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 "
       "0\nendloop\nendfacet\nendsolid t\n"},
  };
  TempDir dir;
  for (const auto& [name, text] : files) {
    test::write_text(dir.path(name), text);
    test::write_text(dir.path("bom-" + name), bom + text);
    const LoadedMesh a = read_mesh(dir.path(name)), b = read_mesh(dir.path("bom-" + name));
    EXPECT_EQ(b.mesh.V, a.mesh.V) << name;
    EXPECT_EQ(b.mesh.F, a.mesh.F) << name;
    EXPECT_EQ(b.mesh.F.size(), 4u) << name;
  }
  // The part labels file too.
  const LoadedMesh m = read_mesh(dir.path("t.obj"));
  EXPECT_EQ(parse_part_labels("parts.txt", bom + "0 0 1 1\n", m), (std::vector<int>{0, 0, 1, 1}));
}

TEST(ObjReader, ATrailingCommentEndsAFaceLine) {
  TempDir dir;
  test::write_text(dir.path("c.obj"),
                   "v 0 0 0 # origin\nv 1 0 0\nv 0 1 0\nf 1 2 3 # the only face\n");
  const LoadedMesh m = read_mesh(dir.path("c.obj"));
  EXPECT_EQ(m.mesh.F.size(), 1u);
}

TEST(AtomicFile, WritesWholeFileAndLeavesNoTemporary) {
  TempDir dir;
  write_file_atomic(dir.path("a.txt"), "hello\n");
  EXPECT_EQ(read_file_bytes(dir.path("a.txt")), "hello\n");
  write_file_atomic(dir.path("a.txt"), "replaced");
  EXPECT_EQ(read_file_bytes(dir.path("a.txt")), "replaced");
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.dir())) (void)e, ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(AtomicFile, FailureThrowsOutputErrorAndWritesNothing) {
  TempDir dir;
  EXPECT_THROW(write_file_atomic(dir.path("missing/a.txt"), "x"), OutputError);
  EXPECT_FALSE(std::filesystem::exists(dir.path("missing")));
  test::write_text(dir.path("file"), "x");
  EXPECT_THROW(make_output_dir(dir.path("file")), OutputError);
  make_output_dir(dir.path("out/deeper"));
  EXPECT_TRUE(std::filesystem::is_directory(dir.path("out/deeper")));
}

// ------------------------------------------------------------------ colour

/// A 2 × 2 RGBA image: red, green on the top row; blue, white below.
Image four_pixels() {
  Image img;
  img.width = img.height = 2;
  img.rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  return img;
}

TEST(Image, PngRoundTripAndBilinearSamplesBetweenPixelCentres) {
  const Image img = four_pixels();
  const Image back = decode_image("four.png", encode_png(img));
  EXPECT_EQ(back.width, 2);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgba, img.rgba);
  // Pixel centres at u, v = 0.25 and 0.75 (v up: the top row is v = 0.75).
  auto near = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    for (int k = 0; k < 3; ++k)
      if (std::abs(a[k] - b[k]) > 1e-12) return false;
    return true;
  };
  EXPECT_TRUE(near(sample_bilinear(img, 0.25, 0.75), {1, 0, 0}));
  EXPECT_TRUE(near(sample_bilinear(img, 0.75, 0.75), {0, 1, 0}));
  EXPECT_TRUE(near(sample_bilinear(img, 0.25, 0.25), {0, 0, 1}));
  EXPECT_TRUE(near(sample_bilinear(img, 0.5, 0.5), {0.5, 0.5, 0.5}));  // the mean of the four
  EXPECT_TRUE(near(sample_bilinear(img, 0.5, 0.75), {0.5, 0.5, 0}));   // halfway along the top row
  EXPECT_TRUE(near(sample_bilinear(img, 1.25, -0.25), {1, 0, 0}));     // coordinates repeat
}

TEST(Image, GrowOpaqueSpreadsTheNearestColourUpToItsStepsAndNoFurther) {
  // 9 × 3, transparent but for red at column 1 and blue at column 7 of the middle row.
  Image img;
  img.width = 9, img.height = 3;
  img.rgba.assign(4 * 27, 0);
  auto px = [&](int x, int y) { return &img.rgba[4 * (static_cast<std::size_t>(y) * 9 + x)]; };
  std::copy_n(std::array<std::uint8_t, 4>{255, 0, 0, 255}.data(), 4, px(1, 1));
  std::copy_n(std::array<std::uint8_t, 4>{0, 0, 255, 255}.data(), 4, px(7, 1));
  grow_opaque(img, 2);
  for (int y = 0; y < 3; ++y) {
    for (int x : {0, 1, 2, 3}) EXPECT_EQ(px(x, y)[0], 255) << x << "," << y;  // red's side
    for (int x : {5, 6, 7, 8}) EXPECT_EQ(px(x, y)[2], 255) << x << "," << y;  // blue's side
    EXPECT_EQ(px(4, y)[3], 0) << "three steps from either";
  }
  grow_opaque(img, 1);
  EXPECT_EQ(px(4, 1)[3], 255);
  EXPECT_EQ(px(4, 1)[0], 255) << "a tie goes to the earlier pixel in row order";
}

TEST(Image, AFileThatIsNoImageOrIsCutShortIsAnErrorNamingIt) {
  EXPECT_THROW(decode_image("notes.png", "hello, not an image"), InputError);
  try {
    decode_image("notes.png", "hello");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("notes.png"), std::string::npos) << e.what();
  }
  const std::string png = encode_png(four_pixels());
  EXPECT_THROW(decode_image("cut.png", png.substr(0, png.size() / 2)), InputError);
  EXPECT_THROW(decode_image("cut.jpg", std::string("\xFF\xD8\xFF\xE0", 4) + "truncated"),
               InputError);
  EXPECT_THROW(read_image("/nonexistent/texture.png"), InputError);
}

/// A 2 × 1 grid of squares in z = 0 (x from 0 to 2, y from 0 to 1) as OBJ text, with `vt` = (x/2,
/// y) at every corner and `extra` written before the faces.
std::string textured_strip(const std::string& extra) {
  std::string s = extra;
  for (int j = 0; j <= 1; ++j)
    for (int i = 0; i <= 2; ++i) s += "v " + std::to_string(i) + " " + std::to_string(j) + " 0\n";
  for (int j = 0; j <= 1; ++j)
    for (int i = 0; i <= 2; ++i)
      s += "vt " + std::to_string(0.5 * i) + " " + std::to_string(j) + "\n";
  s += "usemtl skin\n";
  s += "f 1/1 2/2 5/5 4/4\nf 2/2 3/3 6/6 5/5\n";
  return s;
}

TEST(Colour, AnObjWithAMaterialLibraryAndATextureColoursItsFaces) {
  TempDir dir;
  test::write_text(dir.path("tex.png"), encode_png(four_pixels()));
  test::write_text(dir.path("m.mtl"), "newmtl skin\nKd 1 0.5 1\nmap_Kd -s 1 1 1 tex.png\n");
  test::write_text(dir.path("strip.obj"), textured_strip("mtllib m.mtl\n"));
  const LoadedMesh m = read_mesh(dir.path("strip.obj"));
  const SurfaceColour& c = m.colour;
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();
  ASSERT_EQ(c.materials.size(), 1u);
  EXPECT_EQ(c.materials[0].name, "skin");
  EXPECT_EQ(c.materials[0].diffuse, (std::array<double, 3>{1, 0.5, 1}));
  EXPECT_EQ(c.materials[0].texture.width, 2);
  ASSERT_EQ(m.mesh.F.size(), 4u);
  ASSERT_EQ(c.face_uv.size(), 4u);
  ASSERT_EQ(c.face_material.size(), 4u);
  for (std::size_t f = 0; f < m.mesh.F.size(); ++f) {
    EXPECT_EQ(c.face_material[f], 0);
    // Every corner keeps the texture coordinates its point had in the file, whatever the
    // triangulation and the repair did to the faces.
    for (int j = 0; j < 3; ++j) {
      const Vec3 p = m.normalization.to_input(m.mesh.V[m.mesh.F[f][j]]);
      EXPECT_NEAR(c.face_uv[f][j][0], 0.5 * p[0], 1e-9);
      EXPECT_NEAR(c.face_uv[f][j][1], p[1], 1e-9);
    }
    // The colour in the middle of the face: the texture there times Kd.
    const Vec3 b{1.0 / 3, 1.0 / 3, 1.0 / 3};
    const auto col = c.colour_at(m.mesh, static_cast<int>(f), b);
    ASSERT_TRUE(col.has_value());
    Vec2 uv{0, 0};
    for (int j = 0; j < 3; ++j) uv = uv + (1.0 / 3) * c.face_uv[f][j];
    const std::array<double, 3> t = sample_bilinear(c.materials[0].texture, uv[0], uv[1]);
    EXPECT_NEAR((*col)[0], t[0], 1e-12);
    EXPECT_NEAR((*col)[1], 0.5 * t[1], 1e-12);
    EXPECT_NEAR((*col)[2], t[2], 1e-12);
  }
}

TEST(Colour, AMissingTextureOrLibraryIsAWarningNamingItAndTheMeshIsRead) {
  TempDir dir;
  test::write_text(dir.path("m.mtl"), "newmtl skin\nKd 0.2 0.4 0.6\nmap_Kd gone.png\n");
  test::write_text(dir.path("strip.obj"), textured_strip("mtllib m.mtl\nmtllib absent.mtl\n"));
  const LoadedMesh m = read_mesh(dir.path("strip.obj"));
  EXPECT_EQ(m.mesh.F.size(), 4u);
  const SurfaceColour& c = m.colour;
  ASSERT_EQ(c.warnings.size(), 2u);
  EXPECT_NE(c.warnings[0].find("gone.png"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[1].find("absent.mtl"), std::string::npos) << c.warnings[1];
  ASSERT_EQ(c.materials.size(), 1u);
  EXPECT_TRUE(c.materials[0].texture.empty());
  // Without its texture a face takes the material's diffuse colour.
  const auto col = c.colour_at(m.mesh, 0, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  ASSERT_TRUE(col.has_value());
  EXPECT_NEAR((*col)[2], 0.6, 1e-12);
  // Texture coordinate indices out of range leave those corners without coordinates, and the
  // shape is read all the same.
  test::write_text(dir.path("badvt.obj"),
                   "v 0 0 0\nv 1 0 0\nv 0 1 0 extra\nvt 0 0\nf 1/1 2/7 3/1\n");
  const LoadedMesh bad = read_mesh(dir.path("badvt.obj"));
  EXPECT_EQ(bad.mesh.F.size(), 1u);
  ASSERT_EQ(bad.colour.warnings.size(), 1u);
  EXPECT_NE(bad.colour.warnings[0].find("badvt.obj:5"), std::string::npos)
      << bad.colour.warnings[0];
  // A material used but defined nowhere is named too.
  test::write_text(dir.path("bare.obj"), textured_strip(""));
  const LoadedMesh b = read_mesh(dir.path("bare.obj"));
  ASSERT_EQ(b.colour.warnings.size(), 1u);
  EXPECT_NE(b.colour.warnings[0].find("'skin'"), std::string::npos) << b.colour.warnings[0];
}

TEST(Colour, AGltfExportOfATexturedObjKeepsItsTextureAndCoordinates) {
  TempDir dir;
  test::write_text(dir.path("tex.png"), encode_png(four_pixels()));
  test::write_text(dir.path("m.mtl"), "newmtl skin\nKd 1 1 1\nmap_Kd tex.png\n");
  test::write_text(dir.path("strip.obj"), textured_strip("mtllib m.mtl\n"));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(dir.path("strip.obj"), 0);
  ASSERT_NE(scene, nullptr);
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(scene, "gltf2", dir.path("strip.gltf")), AI_SUCCESS)
      << exporter.GetErrorString();
  const LoadedMesh m = read_mesh(dir.path("strip.gltf"));
  const SurfaceColour& c = m.colour;
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();
  ASSERT_FALSE(c.materials.empty());
  ASSERT_EQ(c.face_material.size(), m.mesh.F.size());
  ASSERT_EQ(c.face_uv.size(), m.mesh.F.size());
  const SurfaceMaterial& mat = c.materials[c.face_material[0]];
  EXPECT_EQ(mat.texture.width, 2) << mat.texture_name;
  for (std::size_t f = 0; f < m.mesh.F.size(); ++f)
    for (int j = 0; j < 3; ++j) {
      const Vec3 p = m.normalization.to_input(m.mesh.V[m.mesh.F[f][j]]);
      EXPECT_NEAR(c.face_uv[f][j][0], 0.5 * p[0], 1e-6);
      EXPECT_NEAR(c.face_uv[f][j][1], p[1], 1e-6);
    }
}

TEST(Colour, VertexColoursFromPlyAndObjFollowTheirPoints) {
  TempDir dir;
  // A tetrahedron; point k has colour (k/3, 1 − k/3, 0.5), as uchar in the PLY, floats in the OBJ.
  const std::array<Vec3, 4> pts{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float "
      "z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 4\n"
      "property list uchar int vertex_indices\nend_header\n";
  std::string obj;
  for (int k = 0; k < 4; ++k) {
    const int r = 85 * k, g = 255 - 85 * k;
    ply += std::to_string(pts[k][0]) + " " + std::to_string(pts[k][1]) + " " +
           std::to_string(pts[k][2]) + " " + std::to_string(r) + " " + std::to_string(g) + " 128\n";
    obj += "v " + std::to_string(pts[k][0]) + " " + std::to_string(pts[k][1]) + " " +
           std::to_string(pts[k][2]) + " " + std::to_string(r / 255.0) + " " +
           std::to_string(g / 255.0) + " " + std::to_string(128 / 255.0) + "\n";
  }
  const char* faces[4] = {"0 2 1", "0 1 3", "0 3 2", "1 2 3"};
  for (const char* f : faces) {
    ply += std::string("3 ") + f + "\n";
    int a, b, cc;
    std::sscanf(f, "%d %d %d", &a, &b, &cc);
    obj += "f " + std::to_string(a + 1) + " " + std::to_string(b + 1) + " " +
           std::to_string(cc + 1) + "\n";
  }
  test::write_text(dir.path("t.ply"), ply);
  test::write_text(dir.path("t.obj"), obj);
  for (const char* name : {"t.ply", "t.obj"}) {
    const LoadedMesh m = read_mesh(dir.path(name));
    ASSERT_EQ(m.colour.vertex.size(), m.mesh.V.size()) << name;
    EXPECT_TRUE(m.colour.face_material.empty());
    for (std::size_t v = 0; v < m.mesh.V.size(); ++v) {
      const Vec3 p = m.normalization.to_input(m.mesh.V[v]);
      int k = 0;
      for (int q = 1; q < 4; ++q)
        if (distance(pts[q], p) < distance(pts[k], p)) k = q;
      EXPECT_NEAR(m.colour.vertex[v][0], 85 * k / 255.0, 1e-4) << name;
      EXPECT_NEAR(m.colour.vertex[v][1], (255 - 85 * k) / 255.0, 1e-4) << name;
      EXPECT_NEAR(m.colour.vertex[v][2], 128 / 255.0, 1e-4) << name;
    }
    // Inside a face: the three corners' colours, interpolated.
    const Tri& t = m.mesh.F[0];
    const auto col = m.colour.colour_at(m.mesh, 0, {0.2, 0.3, 0.5});
    ASSERT_TRUE(col.has_value());
    EXPECT_NEAR((*col)[0],
                0.2 * m.colour.vertex[t[0]][0] + 0.3 * m.colour.vertex[t[1]][0] +
                    0.5 * m.colour.vertex[t[2]][0],
                1e-6);
  }
  // A mesh without colour has none.
  test::write_obj(dir.path("plain.obj"), test::uv_sphere(1, 4, 8));
  EXPECT_FALSE(read_mesh(dir.path("plain.obj")).colour.any());
}

}  // namespace
}  // namespace qc
