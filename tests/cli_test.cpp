// The quadcraft program as a user meets it: exit codes, one-line errors, JSON output.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/base64.h"
#include "fixtures.h"
#include "io/image.h"
#include "io/read_mesh.h"
#include "quadric/quadric.h"

namespace qc {
namespace {

using test::run_cli;
using test::RunResult;

int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(Cli, InfoJsonHasTheContractKeysInInputUnits) {
  test::TempDir dir;
  Mesh cube = test::unit_cube();
  for (Vec3& p : cube.V) p = 20.0 * p;  // a 20 mm cube
  test::write_stl_ascii(dir.path("cube.stl"), cube);
  const RunResult r = run_cli("info --json " + dir.path("cube.stl"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("vertices"), 8);
  EXPECT_EQ(j.at("faces"), 12);
  EXPECT_EQ(j.at("components"), 1);
  EXPECT_EQ(j.at("boundary_loops"), 0);
  EXPECT_EQ(j.at("genus"), 0);
  // Points are kept on a grid of 2⁻³² of the diagonal (read_mesh): 8·10⁻⁹ here.
  EXPECT_NEAR(j.at("area").get<double>(), 6 * 400.0, 1e-5);
  EXPECT_NEAR(j.at("bbox").at("max")[0].get<double>(), 20.0, 1e-8);
  EXPECT_NEAR(j.at("bbox").at("min")[2].get<double>(), 0.0, 1e-8);
  EXPECT_GT(j.at("sigma").get<double>(), 0.0);
  EXPECT_EQ(j.at("repairs").at("merged_vertices"), 36 - 8);
  EXPECT_EQ(j.at("input").at("points"), 36);
  EXPECT_EQ(j.at("input").at("polygons"), 12);
}

TEST(Cli, InfoTextPrintsTheCounts) {
  test::TempDir dir;
  test::write_obj(dir.path("t.obj"), test::torus(2, 0.5, 12, 8));
  const RunResult r = run_cli("info " + dir.path("t.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("genus           1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("faces           192"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("repairs         none"), std::string::npos) << r.out;
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_cli("").exit_code, 2);
  EXPECT_EQ(run_cli("info").exit_code, 2);
  EXPECT_EQ(run_cli("info --no-such-flag x.obj").exit_code, 2);
  EXPECT_EQ(run_cli("frobnicate x.obj").exit_code, 2);
  EXPECT_EQ(run_cli("--help").exit_code, 0);
}

TEST(Cli, BadInputExitsWithThreeAndOneLineNamingTheFile) {
  test::TempDir dir;
  test::write_text(dir.path("bad.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  test::write_text(dir.path("empty.off"), "");
  for (const std::string& f :
       {dir.path("bad.obj"), dir.path("empty.off"), dir.path("missing.stl"), dir.dir()}) {
    const RunResult r = run_cli("info --json " + f);
    EXPECT_EQ(r.exit_code, 3) << f;
    EXPECT_EQ(line_count(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << "nothing on stdout on error: " << r.out;
  }
}

TEST(Cli, BundledExampleReads) {
  const RunResult r = run_cli(std::string("info --json ") + QC_EXAMPLES_DIR + "/spot.obj");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("faces"), 5856);
  EXPECT_EQ(j.at("components"), 1);
  EXPECT_EQ(j.at("genus"), 0);
  EXPECT_EQ(j.at("boundary_loops"), 0);
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

/// Point and polygon counts as a file states them: OFF header, binary STL triangle count,
/// OBJ `v` and `f` lines. Returns false for formats it does not know.
bool counts_in_file(const std::filesystem::path& p, long long& points, long long& polygons) {
  std::ifstream in(p, std::ios::binary);
  const std::string ext = p.extension().string();
  if (ext == ".off") {
    std::string magic;
    in >> magic >> points >> polygons;
    return true;
  }
  if (ext == ".stl") {
    char header[84] = {};
    in.read(header, 84);
    std::uint32_t n = 0;
    std::memcpy(&n, header + 80, 4);
    if (84 + 50ull * n == std::filesystem::file_size(p)) {
      polygons = n;
    } else {  // ASCII: one "endloop" per facet
      in.clear();
      in.seekg(0);
      polygons = 0;
      std::string word;
      while (in >> word) polygons += word == "endloop";
    }
    points = 3 * polygons;
    return true;
  }
  if (ext == ".obj") {
    points = polygons = 0;
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("v ", 0) == 0) ++points;
      if (line.rfind("f ", 0) == 0) ++polygons;
    }
    return true;
  }
  return false;
}

// Every mesh of the shared test set (when it is present beside the clone) reads, its counts
// match what the file says, and the repaired mesh's Euler characteristic adds up.
TEST(SharedMeshes, InfoReadsEveryMeshWithCountsMatchingTheFile) {
  const std::filesystem::path root = QC_SHARED_MESHES_DIR;
  if (!std::filesystem::is_directory(root)) GTEST_SKIP() << "no shared mesh folder";
  int checked = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    long long points = 0, polygons = 0;
    if (!e.is_regular_file() || !counts_in_file(e.path(), points, polygons)) continue;
    const RunResult r = run_cli("info --json " + e.path().string());
    ASSERT_EQ(r.exit_code, 0) << e.path() << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("input").at("points").get<long long>(), points) << e.path();
    EXPECT_EQ(j.at("input").at("polygons").get<long long>(), polygons) << e.path();
    long long euler = 0;
    for (const auto& c : j.at("component_details")) euler += c.at("euler").get<long long>();
    long long edges = 0;
    for (const auto& c : j.at("component_details")) edges += c.at("edges").get<long long>();
    EXPECT_EQ(j.at("vertices").get<long long>() - edges + j.at("faces").get<long long>(), euler);
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

std::vector<double> sorted_axes(const nlohmann::json& j) {
  std::vector<double> a = j.at("axes").get<std::vector<double>>();
  std::sort(a.begin(), a.end());
  return a;
}

TEST(CliFit, BundledEllipsoidAndCylinderGiveTheirTypeAndAxes) {
  // ellipsoid.off has its 162 vertices on x²/0.2² + y²/0.3² + z²/0.5² = 1; its 320 flat faces
  // lie inside that surface, so the best fit to the faceted surface is ~1 % smaller.
  RunResult r = run_cli(std::string("fit --json ") + QC_EXAMPLES_DIR + "/ellipsoid.off");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("type"), "ellipsoid");
  const std::vector<double> want{0.2, 0.3, 0.5};
  auto got = sorted_axes(j);
  ASSERT_EQ(got.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 0.015 * want[i]);
  EXPECT_EQ(j.at("plane_vs_quadric").at("chosen"), "quadric");
  for (const char* key : {"center", "axis_directions", "fit_rms", "coefficients"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.at("coefficients").size(), 10u);

  // cylinder.off: radius 1 about the x axis, from x = 0 to 3.
  r = run_cli(std::string("fit --json ") + QC_EXAMPLES_DIR + "/cylinder.off");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("type"), "elliptic_cylinder");
  for (double a : sorted_axes(j)) EXPECT_NEAR(a, 1.0, 0.005);
  const auto z = j.at("axis_directions")[2].get<std::vector<double>>();
  EXPECT_NEAR(std::abs(z[0]), 1.0, 1e-6);  // the ruling is the x axis
}

TEST(CliFit, SphereInInputUnitsWithItsCoefficients) {
  test::TempDir dir;
  Mesh s = test::uv_sphere(25.0, 48, 96);
  for (Vec3& p : s.V) p = p + Vec3{100, 200, -50};
  test::write_obj(dir.path("ball.obj"), s);
  const RunResult r = run_cli("fit --json " + dir.path("ball.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("type"), "ellipsoid");
  for (double a : sorted_axes(j)) EXPECT_NEAR(a, 25.0, 0.01 * 25.0);
  const auto c = j.at("center").get<std::vector<double>>();
  EXPECT_NEAR(c[0], 100, 1e-6);
  EXPECT_NEAR(c[1], 200, 1e-6);
  EXPECT_NEAR(c[2], -50, 1e-6);
  // The coefficients evaluate to ~0 on the sphere's vertices, in input coordinates.
  Quadric q;
  const auto cc = j.at("coefficients").get<std::vector<double>>();
  for (int i = 0; i < 10; ++i) q.c[i] = cc[i];
  for (std::size_t i = 0; i < s.V.size(); i += 97)
    EXPECT_LT(std::abs(q.value(s.V[i])) / norm(q.gradient(s.V[i])), 0.01 * 25.0);
  EXPECT_LT(j.at("fit_rms").get<double>(), 0.01 * 25.0);
}

TEST(CliFit, PlaneIsChosenForAFlatMeshAndBadOptionsAreUsageErrors) {
  test::TempDir dir;
  test::write_text(dir.path("sq.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const RunResult r = run_cli("fit --json " + dir.path("sq.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("type"), "plane");
  EXPECT_EQ(j.at("plane_vs_quadric").at("chosen"), "plane");
  EXPECT_EQ(run_cli("fit --delta-plane -1 " + dir.path("sq.obj")).exit_code, 2);
  EXPECT_EQ(run_cli("fit --delta-plane abc " + dir.path("sq.obj")).exit_code, 2);
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

TEST(CliSegment, WritesSegmentsJsonAndColouredPly) {
  test::TempDir dir;
  const std::string out = dir.path("out");
  const RunResult r = run_cli(std::string("segment ") + QC_EXAMPLES_DIR + "/tower.stl -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("segment: iteration 1"), std::string::npos) << "progress on stderr";
  std::ifstream in(out + "/segments.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("faces"), 382);
  EXPECT_GE(j.at("iterations").get<int>(), 1);
  EXPECT_GE(j.at("total_error").get<double>(), 0.0);
  const auto& regions = j.at("regions");
  ASSERT_EQ(regions.size(), 4u);
  double fraction = 0;
  int faces = 0;
  for (const auto& reg : regions) {
    for (const char* key :
         {"id", "type", "faces", "area", "area_fraction", "fit_rms", "axes", "coefficients"})
      EXPECT_TRUE(reg.contains(key)) << key;
    fraction += reg.at("area_fraction").get<double>();
    faces += reg.at("faces").get<int>();
  }
  EXPECT_NEAR(fraction, 1.0, 1e-12);
  EXPECT_EQ(faces, 382);
  // The wall is a cylinder of radius 6 in input units.
  bool wall = false;
  for (const auto& reg : regions)
    if (reg.at("type") == "elliptic_cylinder")
      wall = std::abs(reg.at("axes")[0].get<double>() - 6.0) < 0.02;
  EXPECT_TRUE(wall);
  // segmentation.ply reads back as the same mesh.
  const LoadedMesh ply = read_mesh(out + "/segmentation.ply");
  EXPECT_EQ(ply.mesh.F.size(), 382u);
  EXPECT_EQ(ply.input.format, "ply");
}

TEST(CliSegment, CoarseAboveSegmentsACopyAndSaysSo) {
  // The pawn (6796 faces) coarse to fine on a copy of about 3500: segments.json names the
  // copy's size, the regions cover every face of the mesh itself, and the refinement's phase
  // shows in the progress; without the option the key is absent.
  test::TempDir dir;
  const std::string mesh = std::string(QC_EXAMPLES_DIR) + "/pawn.stl";
  const RunResult r = run_cli("segment " + mesh + " -o " + dir.path("c2f") +
                              " --coarse-above 5000 --coarse-faces 3500");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(refine)"), std::string::npos) << r.err;
  std::ifstream in(dir.path("c2f") + "/segments.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_GT(j.at("coarse_faces").get<int>(), 2900);
  EXPECT_LT(j.at("coarse_faces").get<int>(), 4100);
  int faces = 0;
  for (const auto& reg : j.at("regions")) faces += reg.at("faces").get<int>();
  EXPECT_EQ(faces, 6796);
  ASSERT_EQ(run_cli("segment --quiet " + mesh + " -o " + dir.path("whole")).exit_code, 0);
  std::ifstream whole(dir.path("whole") + "/segments.json");
  EXPECT_FALSE(nlohmann::json::parse(whole).contains("coarse_faces"));
  EXPECT_EQ(run_cli("segment " + mesh + " -o " + dir.path("bad") + " --coarse-faces 10").exit_code,
            run_cli("segment " + mesh + " -o " + dir.path("bad") + " --iterations 0").exit_code);
}

TEST(CliSegment, QuietPartsAndBadPartsFile) {
  test::TempDir dir;
  const std::string out = dir.path("out");
  // One part per face group of an OBJ: two cubes side by side in groups a and b.
  std::string obj;
  for (int c = 0; c < 2; ++c)
    for (int v = 0; v < 8; ++v)
      obj += "v " + std::to_string((v & 1) + 2 * c) + " " + std::to_string((v >> 1) & 1) + " " +
             std::to_string((v >> 2) & 1) + "\n";
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int c = 0; c < 2; ++c) {
    obj += std::string("g ") + (c ? "b" : "a") + "\n";
    for (const auto& q : quads) {
      obj += "f";
      for (int k = 0; k < 4; ++k) obj += " " + std::to_string(q[k] + 1 + 8 * c);
      obj += "\n";
    }
  }
  test::write_text(dir.path("cubes.obj"), obj);
  RunResult r = run_cli("segment --quiet --parts groups " + dir.path("cubes.obj") + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  std::ifstream in(out + "/segments.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("regions").size(), 12u);  // six planes per cube
  // A parts file with the wrong count is bad input, and writes nothing.
  test::write_text(dir.path("parts.txt"), "0 1 0\n");
  const std::string out2 = dir.path("out2");
  r = run_cli("segment --quiet --parts " + dir.path("parts.txt") + " " + dir.path("cubes.obj") +
              " -o " + out2);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("parts.txt"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out2));
  // A label per face of the file (12 quads) is accepted.
  test::write_text(dir.path("parts.txt"), "0 0 0 0 0 0\n1 1 1 1 1 1\n");
  r = run_cli("segment --quiet --parts " + dir.path("parts.txt") + " " + dir.path("cubes.obj") +
              " -o " + out2);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(run_cli("segment --proxies -3 " + dir.path("cubes.obj")).exit_code, 2);
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

TEST(CliSeams, WritesSeamsJsonAndObjForTheTower) {
  test::TempDir dir;
  const std::string out = dir.path("out");
  const RunResult r =
      run_cli(std::string("seams --quiet ") + QC_EXAMPLES_DIR + "/tower.stl -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out + "/seams.json");
  const auto j = nlohmann::json::parse(in);
  const double diag = std::sqrt(15.0 * 15.0 + 15.0 * 15.0 + 30.0 * 30.0);
  ASSERT_EQ(j.at("seams").size(), 3u);  // floor-wall, wall-ring, ring-roof
  for (const auto& s : j.at("seams")) {
    for (const char* key :
         {"id", "regions", "closed", "length", "max_residual", "max_deviation", "method"})
      EXPECT_TRUE(s.contains(key)) << key;
    EXPECT_EQ(s.at("method"), "projection");
    EXPECT_TRUE(s.at("closed").get<bool>());
    EXPECT_LE(s.at("max_residual").get<double>(), 1e-6 * diag);
    EXPECT_LE(s.at("max_deviation").get<double>(), 0.01 * diag);
  }
  EXPECT_TRUE(j.at("junctions").empty());
  ASSERT_EQ(j.at("regions").size(), 4u);
  for (const auto& reg : j.at("regions")) EXPECT_GE(reg.at("loops").size(), 1u);
  // seams.obj: one object per seam with its polyline.
  std::ifstream obj(out + "/seams.obj");
  std::string line;
  int objects = 0, polylines = 0;
  while (std::getline(obj, line)) {
    objects += line.rfind("o seam-", 0) == 0;
    polylines += line.rfind("l ", 0) == 0;
  }
  EXPECT_EQ(objects, 3);
  EXPECT_EQ(polylines, 3);
  EXPECT_TRUE(std::filesystem::exists(out + "/segments.json"));
  EXPECT_EQ(run_cli(std::string("seams --seams bogus ") + QC_EXAMPLES_DIR + "/tower.stl").exit_code,
            2);
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

/// Counts `o piece-` objects, `v`, `vt` and `f` lines of an OBJ.
std::array<int, 4> obj_counts(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::array<int, 4> n{0, 0, 0, 0};
  while (std::getline(in, line)) {
    n[0] += line.rfind("o piece-", 0) == 0;
    n[1] += line.rfind("v ", 0) == 0;
    n[2] += line.rfind("vt ", 0) == 0;
    n[3] += line.rfind("f ", 0) == 0;
  }
  return n;
}

TEST(CliCut, WritesPieces3dObjAndTheirReport) {
  test::TempDir dir;
  const std::string out = dir.path("out");
  const RunResult r =
      run_cli(std::string("cut --quiet ") + QC_EXAMPLES_DIR + "/tower.stl -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out + "/report.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("pieces").size(), 4u);  // floor, wall (one band cut), cone roof, ring
  std::size_t triangles = 0;
  for (const auto& p : j.at("pieces")) {
    for (const char* key : {"id", "region", "type", "triangles", "cuts"})
      EXPECT_TRUE(p.contains(key)) << key;
    triangles += p.at("triangles").get<std::size_t>();
  }
  EXPECT_LE(j.at("coverage").at("hausdorff_relative").get<double>(), 0.01);
  const auto n = obj_counts(out + "/pieces3d.obj");
  EXPECT_EQ(n[0], 4);
  EXPECT_EQ(n[1], n[2]);  // one vt per v
  EXPECT_EQ(static_cast<std::size_t>(n[3]), triangles);
  for (const char* f : {"segments.json", "seams.json", "seams.obj"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  EXPECT_EQ(run_cli(std::string("cut --gore-angle 0 ") + QC_EXAMPLES_DIR + "/tower.stl -o " + out)
                .exit_code,
            2);
}

TEST(CliUnfold, WritesTrueSizePiecesAndTheReportContract) {
  test::TempDir dir;
  const std::string out = dir.path("out");
  const RunResult r =
      run_cli(std::string("unfold --quiet --size 120 ") + QC_EXAMPLES_DIR + "/tower.stl -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out + "/report.json");
  const auto j = nlohmann::json::parse(in);
  // tower.stl is 15 × 15 × 30 (input units): 120 mm over 30 units.
  EXPECT_NEAR(j.at("scale_mm_per_unit").get<double>(), 4.0, 1e-9);
  for (const char* stage : {"load_and_segment", "seams", "cut", "unfold", "total"})
    EXPECT_TRUE(j.at("timings_s").contains(stage)) << stage;
  for (const auto& p : j.at("pieces")) {
    for (const char* key : {"id", "region", "type", "method", "stretch_max", "stretch_mean",
                            "boundary_error", "D", "splits"})
      EXPECT_TRUE(p.contains(key)) << key;
    EXPECT_FALSE(p.at("flipped").get<int>());
    EXPECT_FALSE(p.at("overlap").get<bool>());
    EXPECT_LE(p.at("boundary_error").get<double>(), 1e-3);
  }
  // pieces.obj: the flat wall (a developable band) has the wall's true size in mm: its area is
  // 2π · 7.5 · 28 units² minus nothing (the wall is 28 high between floor and ring) — checked
  // loosely through the total flat area against the 3D area at 4 mm per unit.
  std::ifstream obj(out + "/pieces.obj");
  std::vector<Vec3> v;
  std::vector<Vec2> vt;
  double area3d = 0, area2d = 0;
  std::string line;
  while (std::getline(obj, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Vec3 p;
      ls >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    } else if (tag == "vt") {
      Vec2 t;
      ls >> t[0] >> t[1];
      vt.push_back(t);
    } else if (tag == "f") {
      std::array<int, 3> idx;
      for (int& i : idx) {
        std::string w;
        ls >> w;
        i = std::stoi(w.substr(0, w.find('/'))) - 1;
      }
      area3d += 0.5 * norm(cross(v[idx[1]] - v[idx[0]], v[idx[2]] - v[idx[0]]));
      area2d += 0.5 * std::abs((vt[idx[1]][0] - vt[idx[0]][0]) * (vt[idx[2]][1] - vt[idx[0]][1]) -
                               (vt[idx[2]][0] - vt[idx[0]][0]) * (vt[idx[1]][1] - vt[idx[0]][1]));
    }
  }
  ASSERT_GT(area3d, 0);
  EXPECT_NEAR(area2d / (area3d * 16.0), 1.0,
              0.02);  // mm² = 16 × units²; the cone stretches a little
  EXPECT_EQ(
      run_cli(std::string("unfold --unfold bogus ") + QC_EXAMPLES_DIR + "/tower.stl").exit_code, 2);
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CliKit, OneCommandWritesTheKitAndTwoRunsAreIdentical) {
  test::TempDir dir;
  const std::string a = dir.path("a"), b = dir.path("b");
  const std::string args =
      std::string("unfold --quiet --size 100 --paper A5x ") + QC_EXAMPLES_DIR + "/tower.stl -o ";
  EXPECT_EQ(run_cli(args + a).exit_code, 2);  // an unknown paper is a usage error
  const std::string good =
      std::string("unfold --quiet --size 100 --paper A4 --landscape --legend ") + QC_EXAMPLES_DIR +
      "/tower.stl -o ";
  const RunResult r = run_cli(good + a);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(run_cli(good + b).exit_code, 0);
  std::ifstream in(a + "/report.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_GE(j.at("pages").get<int>(), 1);
  EXPECT_EQ(j.at("paper").at("width_mm").get<double>(), 297);
  EXPECT_EQ(j.at("paper").at("height_mm").get<double>(), 210);
  EXPECT_EQ(j.at("paper").at("margin_mm").get<double>(), 10);
  for (const auto& p : j.at("pieces")) EXPECT_GE(p.at("page").get<int>(), 1);
  ASSERT_FALSE(j.at("seams").empty());
  for (const auto& s : j.at("seams"))
    for (const char* key : {"id", "label", "pieces"}) EXPECT_TRUE(s.contains(key)) << key;
  for (const char* f : {"patterns.pdf", "page-01.svg", "preview.png", "assembled.obj",
                        "assembled.mtl", "pieces.obj"})
    EXPECT_TRUE(std::filesystem::exists(a + "/" + f)) << f;
  EXPECT_EQ(file_bytes(a + "/patterns.pdf").substr(0, 5), "%PDF-");
  EXPECT_EQ(file_bytes(a + "/preview.png").substr(1, 3), "PNG");
  // Deterministic: the same command gives the same pieces and pages.
  EXPECT_EQ(file_bytes(a + "/pieces.obj"), file_bytes(b + "/pieces.obj"));
  for (int page = 1; page <= j.at("pages").get<int>(); ++page) {
    char name[32];
    std::snprintf(name, sizeof name, "/page-%02d.svg", page);
    EXPECT_EQ(file_bytes(a + name), file_bytes(b + name)) << name;
  }
  // The PDF and SVG are valid for the tools a user prints or cuts with, where they are installed.
  if (std::system("command -v qpdf >/dev/null 2>&1") == 0) {
    EXPECT_EQ(std::system(("qpdf --check " + a + "/patterns.pdf >/dev/null 2>&1").c_str()), 0);
  }
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") == 0) {
    EXPECT_EQ(std::system(("rsvg-convert -o " + a + "/page.png " + a + "/page-01.svg").c_str()), 0);
  }
}

TEST(CliKit, SameFilesWhateverTheThreadCount) {
  test::TempDir dir;
  const std::string one = dir.path("one"), two = dir.path("two");
  const std::string args = std::string(" unfold --quiet ") + QC_EXAMPLES_DIR + "/pawn.stl -o ";
  ASSERT_EQ(run_cli("--threads 1" + args + one).exit_code, 0);
  ASSERT_EQ(run_cli("--threads 2" + args + two).exit_code, 0);
  for (const char* f : {"pieces.obj", "pieces3d.obj", "seams.json", "segments.json",
                        "assembled.obj", "page-01.svg"})
    EXPECT_EQ(file_bytes(one + "/" + f), file_bytes(two + "/" + f)) << f;
  std::ifstream a(one + "/report.json"), b(two + "/report.json");
  auto ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
  ja.erase("timings_s");
  jb.erase("timings_s");
  EXPECT_EQ(ja, jb);
}

TEST(CliOutput, UnwritableOutputFolderExitsWithFourAndLeavesNoFile) {
  test::TempDir dir;
  test::write_text(dir.path("blocker"), "a file where the output folder should be");
  const RunResult r = run_cli(std::string("segment --quiet ") + QC_EXAMPLES_DIR + "/tower.stl -o " +
                              dir.path("blocker"));
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.err.find("blocker"), std::string::npos) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  const RunResult s = run_cli(std::string("segment --quiet ") + QC_EXAMPLES_DIR + "/tower.stl -o " +
                              dir.path("blocker/sub"));
  EXPECT_EQ(s.exit_code, 4);
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

struct KitStretch {
  int pieces = 0;
  double worst_p95 = 0, worst_max = 0;  // over the pieces, from report.json
};

KitStretch unfold_kit(const std::string& mesh, const std::string& options = "") {
  test::TempDir out;
  const RunResult r = run_cli("unfold --quiet " + options + " " + mesh + " -o " + out.dir());
  EXPECT_EQ(r.exit_code, 0) << mesh << r.err;
  KitStretch k;
  if (r.exit_code != 0) return k;
  const nlohmann::json report = nlohmann::json::parse(test::slurp(out.path("report.json")));
  for (const auto& p : report.at("pieces")) {
    ++k.pieces;
    k.worst_p95 = std::max(k.worst_p95, p.at("stretch_p95").get<double>());
    k.worst_max = std::max(k.worst_max, p.at("stretch_max").get<double>());
  }
  return k;
}

TEST(Cli, ModelsLikeTheThesissKeepItsPieceCountsAndTheStretchBudget) {
  // The thesis's results: "small people" in 21 patterns, the chess model in 15. Its chess
  // model's like (a hyperboloid neck, a ball crown), a queen and a standing figure meet the
  // default budget (2 % at the 95th percentile, 5 % at most) on every piece.
  const std::string thesis = QC_THESIS_SET_DIR, csg = QC_CSG_SET_DIR;
  const KitStretch chess = unfold_kit(thesis + "/chess_piece.off");
  EXPECT_LE(chess.pieces, 15);
  EXPECT_LE(chess.worst_p95, 0.02);
  EXPECT_LE(chess.worst_max, 0.05);
  EXPECT_LE(unfold_kit(thesis + "/small_person.off").pieces, 21);
  for (const char* name : {"/figure.off", "/queen.off"}) {
    const KitStretch k = unfold_kit(csg + name);
    EXPECT_LE(k.pieces, 21) << name;
    EXPECT_LE(k.worst_p95, 0.02) << name;
    EXPECT_LE(k.worst_max, 0.05) << name;
  }
}

TEST(Cli, TheQueensShortCutPartsGetOneTabAlongTheirRunAndEveryGluedPairHasATab) {
  // The queen's crown: runs of cut parts a few millimetres long between gores, each too short
  // for a tab of its own; one tab along the run glues them all.
  test::TempDir out;
  const RunResult r =
      run_cli("unfold --quiet " + std::string(QC_CSG_SET_DIR) + "/queen.off -o " + out.dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(test::slurp(out.path("report.json")));
  int glued = 0, bare = 0;
  for (const auto& s : report.at("seams")) {
    if (s.at("closed").get<bool>() || s.at("pieces")[0].get<int>() < 0 ||
        s.at("pieces")[1].get<int>() < 0)
      continue;
    ++glued;
    bare += s.at("tabs")[0].get<int>() + s.at("tabs")[1].get<int>() == 0;
  }
  EXPECT_GT(glued, 40);
  EXPECT_EQ(bare, 0);
  EXPECT_EQ(report.at("seams_without_tab").get<int>(), bare);
  EXPECT_EQ(report.at("pairs_without_tab").get<int>(), 0);
}

TEST(Cli, MaxStretchSetsTheBudgetAndRefusesALargestBelowItsPercentile) {
  const std::string sphere = std::string(QC_CSG_SET_DIR) + "/dome.off";
  const KitStretch tight = unfold_kit(sphere, "--max-stretch 0.8,2");
  EXPECT_LE(tight.worst_p95, 0.008);
  EXPECT_LE(tight.worst_max, 0.02);
  test::TempDir out;
  const RunResult r = run_cli("unfold --quiet --max-stretch 3,1 " + sphere + " -o " + out.dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--max-stretch"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

TEST(Cli, AClosedEllipsoidsGoresMeetAtItsFarPoleWithinTheBudget) {
  // A closed triaxial ellipsoid: its gores' tips meet at the far pole, where a chart whose scale
  // vanishes there made needles that strained 35 %; the conformal chart keeps them in budget.
  test::TempDir dir;
  Mesh m = test::uv_sphere(1.0, 60, 120);
  for (Vec3& v : m.V) v = {12 * v[0], 8 * v[1], 5 * v[2]};
  test::write_off(dir.path("ellipsoid.off"), m);
  const KitStretch k = unfold_kit(dir.path("ellipsoid.off"));
  EXPECT_GE(k.pieces, 1);
  EXPECT_LE(k.worst_p95, 0.02);
  EXPECT_LE(k.worst_max, 0.05);
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

/// The kit's figures as `evaluate --json` gives them, and report.json's developable pieces.
struct KitFigures {
  int pieces = 0, developable = 0;
  double p95 = 0, hausdorff = 0, worst_shape_error_mm = 0, diagonal_mm = 0;
};

KitFigures unfold_and_evaluate(const std::string& mesh, const std::string& options) {
  test::TempDir out;
  const RunResult r = run_cli("unfold --quiet " + options + " " + mesh + " -o " + out.dir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  KitFigures k;
  if (r.exit_code != 0) return k;
  const RunResult e = run_cli("evaluate --json " + out.dir() + " --input " + mesh);
  EXPECT_EQ(e.exit_code, 0) << e.err;
  const nlohmann::json ev = nlohmann::json::parse(e.out);
  k.p95 = ev.at("stretch").at("p95").get<double>();
  k.hausdorff = ev.at("hausdorff_relative").get<double>();
  const nlohmann::json report = nlohmann::json::parse(test::slurp(out.path("report.json")));
  for (const auto& p : report.at("pieces")) {
    ++k.pieces;
    k.developable += p.at("developable").get<bool>();
    k.worst_shape_error_mm = std::max(k.worst_shape_error_mm, p.at("shape_error_mm").get<double>());
  }
  k.diagonal_mm = report.at("scale_mm_per_unit").get<double>() *
                  (report.at("coverage").at("hausdorff").get<double>() /
                   report.at("coverage").at("hausdorff_relative").get<double>());
  return k;
}

TEST(Cli, AnOrganicShapesPiecesBendIntoDevelopableSurfacesInsteadOfStretching) {
  // A lumpy ellipsoid, like a scan: its pieces lie on quadrics only roughly, and a
  // boundary-exact map of many strains beyond the budget. Bent into developable surfaces
  // through their outlines, the kit strains within 3 % at the 95th percentile in fewer pieces
  // than cutting alone makes, each piece within the shape error it reports.
  test::TempDir dir;
  Mesh m = test::uv_sphere(1.0, 36, 72);
  for (Vec3& v : m.V) {
    const double t = std::acos(std::clamp(v[2], -1.0, 1.0)), p = std::atan2(v[1], v[0]);
    const double r = 1 + 0.18 * std::sin(3 * t) * std::cos(2 * p) +
                     0.1 * std::cos(5 * p) * std::sin(t) * std::sin(t);
    v = {r * v[0], 0.8 * r * v[1], 1.3 * r * v[2]};
  }
  test::write_off(dir.path("lumps.off"), m);
  const KitFigures bent = unfold_and_evaluate(dir.path("lumps.off"), "");
  const KitFigures exact = unfold_and_evaluate(dir.path("lumps.off"), "--surface exact");
  EXPECT_GT(bent.developable, 0);
  EXPECT_EQ(exact.developable, 0);
  EXPECT_EQ(exact.worst_shape_error_mm, 0.0);
  EXPECT_LE(bent.p95, 0.03);
  EXPECT_LT(bent.p95, exact.p95);
  EXPECT_LE(bent.pieces, exact.pieces);
  EXPECT_GT(bent.worst_shape_error_mm, 0.0);
  EXPECT_LE(bent.worst_shape_error_mm, 0.01 * bent.diagonal_mm * (1 + 1e-9));
  EXPECT_LE(bent.hausdorff, exact.hausdorff + 0.01);
  test::TempDir out;
  const RunResult r =
      run_cli("unfold --quiet --surface curved " + dir.path("lumps.off") + " -o " + out.dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--surface"), std::string::npos) << r.err;
}

// ------------------------------------------------------------------ colour on the pieces

using test::run_cli;
using test::RunResult;
using test::TempDir;

/// The colour of the textured test sphere at longitude fraction u ∈ [0, 1) and latitude
/// fraction v ∈ [0, 1] (south to north pole): smooth, periodic in u, the same all round each pole.
std::array<double, 3> sphere_paint(double u, double v) {
  const double pi = 3.14159265358979323846;
  return {0.5 + 0.4 * std::sin(2 * pi * u) * std::sin(pi * v), 0.15 + 0.7 * v,
          0.5 + 0.3 * std::cos(2 * pi * u) * std::sin(pi * v)};
}

/// (u, v) of a point of the sphere about the origin (sphere_paint's coordinates).
std::array<double, 2> sphere_uv(double x, double y, double z) {
  const double pi = 3.14159265358979323846;
  double u = std::atan2(y, x) / (2 * pi);
  if (u < 0) u += 1;
  return {u, std::acos(std::clamp(-z / std::sqrt(x * x + y * y + z * z), -1.0, 1.0)) / pi};
}

/// Writes a UV sphere of radius 1 (rings × segments) as OBJ with `vt` per corner (the seam
/// at u = 1 its own coordinates) and a 512 × 256 texture of sphere_paint; or, when `ply`, as a
/// PLY whose vertices carry sphere_paint as colours.
void write_painted_sphere(const TempDir& dir, bool ply) {
  const double pi = 3.14159265358979323846;
  const int rings = 16, segments = 32;
  std::vector<std::array<double, 3>> v;
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const double th = pi * j / rings, ph = 2 * pi * i / segments;
      v.push_back({std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), -std::cos(th)});
      if (j == 0 || j == rings) break;  // one vertex per pole
    }
  auto id = [&](int j, int i) {
    return j == 0       ? 0
           : j == rings ? 1 + (rings - 1) * segments
                        : 1 + (j - 1) * segments + i % segments;
  };
  std::vector<std::array<int, 3>> f;
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      if (j > 0) f.push_back({id(j, i), id(j, i + 1), id(j + 1, i + 1)});
      if (j + 1 < rings) f.push_back({id(j, i), id(j + 1, i + 1), id(j + 1, i)});
      if (j == 0) f.back() = {id(0, 0), id(1, i + 1), id(1, i)};
      if (j + 1 == rings) f.back() = {id(j, i), id(j, i + 1), id(rings, 0)};
    }
  if (ply) {
    std::string s = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(v.size()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar "
                    "red\nproperty uchar green\n"
                    "property uchar blue\nelement face " +
                    std::to_string(f.size()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
    char buf[200];
    for (const auto& p : v) {
      const auto uv = sphere_uv(p[0], p[1], p[2]);
      const auto c = sphere_paint(uv[0], uv[1]);
      std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g %d %d %d\n", p[0], p[1], p[2],
                    int(std::lround(255 * c[0])), int(std::lround(255 * c[1])),
                    int(std::lround(255 * c[2])));
      s += buf;
    }
    for (const auto& t : f)
      s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
           "\n";
    test::write_text(dir.path("sphere.ply"), s);
    return;
  }
  qc::Image tex;
  tex.width = 512, tex.height = 256;
  for (int y = 0; y < tex.height; ++y)
    for (int x = 0; x < tex.width; ++x) {
      const auto c = sphere_paint((x + 0.5) / tex.width, 1 - (y + 0.5) / tex.height);
      for (double ch : c) tex.rgba.push_back(static_cast<std::uint8_t>(std::lround(255 * ch)));
      tex.rgba.push_back(255);
    }
  test::write_text(dir.path("paint.png"), qc::encode_png(tex));
  test::write_text(dir.path("sphere.mtl"), "newmtl paint\nKd 1 1 1\nmap_Kd paint.png\n");
  std::string s = "mtllib sphere.mtl\n";
  char buf[200];
  for (const auto& p : v) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    s += buf;
  }
  // Each corner's vt: its (u, v), with u = 1 where a face wraps past the seam.
  std::string faces;
  int nvt = 0;
  for (const auto& t : f) {
    std::array<std::array<double, 2>, 3> uv;
    for (int k = 0; k < 3; ++k) uv[k] = sphere_uv(v[t[k]][0], v[t[k]][1], v[t[k]][2]);
    double umax = 0;
    for (int k = 0; k < 3; ++k)
      if (uv[k][1] > 1e-9 && uv[k][1] < 1 - 1e-9) umax = std::max(umax, uv[k][0]);
    for (int k = 0; k < 3; ++k) {
      if (uv[k][1] <= 1e-9 || uv[k][1] >= 1 - 1e-9) uv[k][0] = umax;  // a pole takes its face's u
      if (umax > 0.75 && uv[k][0] < 0.25) uv[k][0] += 1;
      std::snprintf(buf, sizeof buf, "vt %.17g %.17g\n", uv[k][0], uv[k][1]);
      s += buf;
    }
    faces += "f " + std::to_string(t[0] + 1) + "/" + std::to_string(nvt + 1) + " " +
             std::to_string(t[1] + 1) + "/" + std::to_string(nvt + 2) + " " +
             std::to_string(t[2] + 1) + "/" + std::to_string(nvt + 3) + "\n";
    nvt += 3;
  }
  test::write_text(dir.path("sphere.obj"), s + "usemtl paint\n" + faces);
}

/// Colour errors (largest channel difference, 0–255) summed up: the share within 30, the median.
struct ColourErrors {
  double within_30 = 0, median = 0;
};
ColourErrors colour_errors(std::vector<double> errors) {
  std::sort(errors.begin(), errors.end());
  ColourErrors c;
  if (errors.empty()) return c;
  c.within_30 =
      static_cast<double>(std::upper_bound(errors.begin(), errors.end(), 30.0) - errors.begin()) /
      errors.size();
  c.median = errors[errors.size() / 2];
  return c;
}

/// The kit of the painted sphere, its pages printed from patterns.pdf at 4 px/mm (pdftoppm), and
/// at every piece triangle's centroid the printed colour against the sphere's paint at that
/// point: the share of samples within 30/255 on every channel, and the median error.
void expect_printed_paint(bool ply) {
  if (std::system("command -v pdftoppm >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "pdftoppm (poppler-utils) is not installed";
  TempDir dir;
  write_painted_sphere(dir, ply);
  const std::string in = dir.path(ply ? "sphere.ply" : "sphere.obj"), kit = dir.path("kit");
  const RunResult r = run_cli("unfold " + in + " -o " + kit + " --size 120 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(
      std::system(("pdftoppm -r 101.6 -png " + kit + "/patterns.pdf " + dir.path("print")).c_str()),
      0);
  const nlohmann::json report = nlohmann::json::parse(test::slurp(kit + "/report.json"));
  EXPECT_EQ(report["colour"]["pieces_coloured"].get<int>(),
            static_cast<int>(report["pieces"].size()));
  std::vector<qc::Image> pages;
  for (int p = 1; p <= report["pages"].get<int>(); ++p) {
    char name[64];
    std::snprintf(name, sizeof name, "print-%d.png", p);
    pages.push_back(qc::read_image(dir.path(name)));
  }
  // pieces.obj: per piece its v (3D, input units) and vt (page mm), f v/vt.
  std::vector<double> errors;
  std::ifstream obj(kit + "/pieces.obj");
  std::string line;
  int piece = -1;
  std::vector<std::array<double, 3>> V;
  std::vector<std::array<double, 2>> T;
  while (std::getline(obj, line)) {
    if (line.rfind("o ", 0) == 0) ++piece;
    double a, b, c;
    if (std::sscanf(line.c_str(), "v %lf %lf %lf", &a, &b, &c) == 3)
      V.push_back({a, b, c});
    else if (std::sscanf(line.c_str(), "vt %lf %lf", &a, &b) == 2)
      T.push_back({a, b});
    long i0, i1, i2;
    if (std::sscanf(line.c_str(), "f %ld/%*d %ld/%*d %ld/%*d", &i0, &i1, &i2) == 3) {
      std::array<double, 3> p{0, 0, 0};
      std::array<double, 2> q{0, 0};
      for (long k : {i0, i1, i2})
        for (int d = 0; d < 3; ++d)
          p[d] += V[k - 1][d] / 3, q[d % 2] += d < 2 ? T[k - 1][d] / 3 : 0;
      const qc::Image& img = pages[report["pieces"][piece]["page"].get<int>() - 1];
      const int x = static_cast<int>(q[0] * 4), y = static_cast<int>(q[1] * 4);
      if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      const auto uv = sphere_uv(p[0], p[1], p[2]);
      const auto want = sphere_paint(uv[0], uv[1]);
      double e = 0;
      for (int d = 0; d < 3; ++d)
        e = std::max(e, std::abs(img.rgba[4 * (static_cast<std::size_t>(y) * img.width + x) + d] -
                                 255 * want[d]));
      errors.push_back(e);
    }
  }
  ASSERT_GT(errors.size(), 500u);
  const ColourErrors c = colour_errors(errors);
  EXPECT_GE(c.within_30, 0.85) << "samples within 30/255";
  EXPECT_LE(c.median, 15.0) << "median error";
  std::printf("printed paint: %zu samples, %.1f %% within 30/255, median %.1f/255\n", errors.size(),
              100 * c.within_30, c.median);
}

TEST(CliColour, ATexturedSpheresPrintedPiecesShowItsPaintWhereItIs) { expect_printed_paint(false); }

TEST(CliColour, APlyWithVertexColoursPrintsThemWhereTheyAre) { expect_printed_paint(true); }

TEST(CliColour, TextureOffPrintsOutlinesOnlyAndAnUncolouredMeshAsBefore) {
  TempDir dir;
  write_painted_sphere(dir, false);
  ASSERT_EQ(
      run_cli("unfold " + dir.path("sphere.obj") + " -o " + dir.path("on") + " --size 80 --quiet")
          .exit_code,
      0);
  ASSERT_EQ(run_cli("unfold " + dir.path("sphere.obj") + " -o " + dir.path("off") +
                    " --size 80 --quiet --texture off")
                .exit_code,
            0);
  const std::string on = test::slurp(dir.path("on/page-01.svg")),
                    off = test::slurp(dir.path("off/page-01.svg"));
  EXPECT_NE(on.find("<g id=\"colour\">"), std::string::npos);
  EXPECT_NE(on.find("data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(off.find("<image"), std::string::npos);
  // Colour adds the images and the labels' halo; the lines are the same.
  EXPECT_EQ(test::slurp(dir.path("on/pieces.obj")), test::slurp(dir.path("off/pieces.obj")));
  const std::size_t cut_on = on.find("<g id=\"cut\""), cut_off = off.find("<g id=\"cut\"");
  EXPECT_EQ(on.substr(cut_on, on.find("<g id=\"labels\"") - cut_on),
            off.substr(cut_off, off.find("<g id=\"labels\"") - cut_off));
  // evaluate reads the colour back from the pages: right where printed, none where off, and
  // wrong once an image is painted over.
  auto evaluate = [&](const std::string& kit) {
    const RunResult r =
        run_cli("evaluate " + dir.path(kit) + " --input " + dir.path("sphere.obj") + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["colour"];
  };
  const nlohmann::json c_on = evaluate("on"), c_off = evaluate("off");
  EXPECT_TRUE(c_on["input_has_colour"].get<bool>());
  EXPECT_GT(c_on["images"].get<int>(), 0);
  EXPECT_GT(c_on["samples"].get<int>(), 1000);
  EXPECT_EQ(c_on["uncovered"].get<int>(), 0);
  EXPECT_GE(c_on["within_30"].get<double>(), 0.98);
  EXPECT_EQ(c_off["images"].get<int>(), 0);
  EXPECT_EQ(c_off["uncovered"].get<int>(), c_off["samples"].get<int>());
  std::string painted = on;
  qc::Image grey;
  grey.width = grey.height = 4;
  grey.rgba.assign(64, 128);
  for (std::size_t i = 3; i < grey.rgba.size(); i += 4) grey.rgba[i] = 255;
  const std::string grey_href = "data:image/png;base64," + qc::base64_encode(qc::encode_png(grey));
  for (std::size_t at = painted.find("data:image/png;base64,"); at != std::string::npos;
       at = painted.find("data:image/png;base64,", at + grey_href.size())) {
    const std::size_t end = painted.find('"', at);
    painted.replace(at, end - at, grey_href);
  }
  test::write_text(dir.path("on/page-01.svg"), painted);
  EXPECT_LT(evaluate("on")["within_30"].get<double>(), 0.5);
}

TEST(CliColour, TheAssembledModelWearsThePrintedColourAsATexture) {
  TempDir dir;
  write_painted_sphere(dir, false);
  const std::string kit = dir.path("kit");
  const RunResult r =
      run_cli("unfold " + dir.path("sphere.obj") + " -o " + kit + " --size 120 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // assembled.obj read back as any textured OBJ: its material's map_Kd is the kit's texture,
  // and the colour at each face's centre is the sphere's paint at that point.
  const std::string mtl = test::slurp(kit + "/assembled.mtl");
  EXPECT_NE(mtl.find("map_Kd assembled-texture.png"), std::string::npos);
  const qc::LoadedMesh back = qc::read_mesh(kit + "/assembled.obj");
  ASSERT_TRUE(back.colour.warnings.empty()) << back.colour.warnings.front();
  ASSERT_FALSE(back.colour.face_uv.empty());
  std::vector<double> errors;
  for (int f = 0; f < static_cast<int>(back.mesh.F.size()); ++f) {
    const auto c = back.colour.colour_at(back.mesh, f, {1.0 / 3, 1.0 / 3, 1.0 / 3});
    if (!c) continue;
    const auto& t = back.mesh.F[f];
    const qc::Vec3 p = back.normalization.to_input(
        (1.0 / 3) * (back.mesh.V[t[0]] + back.mesh.V[t[1]] + back.mesh.V[t[2]]));
    const auto uv = sphere_uv(p[0], p[1], p[2]);
    const auto want = sphere_paint(uv[0], uv[1]);
    double e = 0;
    for (int d = 0; d < 3; ++d) e = std::max(e, 255 * std::abs((*c)[d] - want[d]));
    errors.push_back(e);
  }
  ASSERT_GT(errors.size(), 0.9 * back.mesh.F.size());
  const ColourErrors c = colour_errors(errors);
  EXPECT_GE(c.within_30, 0.9) << "faces within 30/255";
  EXPECT_LE(c.median, 10.0) << "median error";
  std::printf("assembled texture: %zu faces, %.1f %% within 30/255, median %.1f/255\n",
              errors.size(), 100 * c.within_30, c.median);
  // The picture of it is painted too: not one of the pieces' flat colours of an untextured kit.
  ASSERT_EQ(run_cli("unfold " + dir.path("sphere.obj") + " -o " + dir.path("off") +
                    " --size 120 --quiet --texture off")
                .exit_code,
            0);
  EXPECT_FALSE(std::filesystem::exists(dir.path("off/assembled-texture.png")));
  EXPECT_EQ(test::slurp(dir.path("off/assembled.mtl")).find("map_Kd"), std::string::npos);
  const qc::Image on = qc::read_image(kit + "/assembled.png"),
                  off = qc::read_image(dir.path("off/assembled.png"));
  ASSERT_EQ(on.width, off.width);
  std::size_t differ = 0;
  for (std::size_t i = 0; i + 3 < on.rgba.size(); i += 4)
    differ += std::abs(on.rgba[i] - off.rgba[i]) + std::abs(on.rgba[i + 1] - off.rgba[i + 1]) > 40;
  EXPECT_GT(differ, on.rgba.size() / 4 / 10) << "pixels of the picture that the paint changed";
}

}  // namespace
}  // namespace qc
