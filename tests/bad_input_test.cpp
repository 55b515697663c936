// A corpus of bad and hostile inputs, each run through the whole job (`quadcraft unfold`): the
// exit code and the message are asserted, and nothing may be written for a rejected input.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "fixtures.h"

namespace qc {
namespace {

struct BadCase {
  std::string name;  ///< file name: its extension picks the reader
  std::string bytes;
  int exit_code;        ///< 3 for rejected input, 0 for hostile input that must still work
  std::string message;  ///< a fragment of the one-line error (rejected cases)
};

std::string repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

std::string binary_stl(std::uint32_t claimed, const std::vector<std::array<float, 9>>& tris) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&claimed), 4);
  for (const auto& t : tris) {
    const float normal[3] = {0, 0, 0};
    s.append(reinterpret_cast<const char*>(normal), 12);
    s.append(reinterpret_cast<const char*>(t.data()), 36);
    s.append(2, '\0');
  }
  return s;
}

const std::string kTet = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";

std::vector<BadCase> corpus() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<BadCase> c = {
      // OBJ
      {"empty.obj", "", 3, "empty"},
      {"garbage.obj", std::string("\x7f\x45\x4c\x46\x02\x01\x01\x00\xff\xfe\x00\x01", 12), 3, ""},
      {"no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", 3, ""},
      {"index_out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n", 3, "99"},
      {"negative_index_too_far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -10 1 2\n", 3, ""},
      {"zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 3, ""},
      {"nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 3, ""},
      {"inf.obj", "v inf 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 3, ""},
      {"overflow.obj", "v 1e400 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 3, ""},
      {"words_for_indices.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf a b c\n", 3, ""},
      {"two_corner_face.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", 3, ""},
      {"zero_area.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\n", 3, ""},
      {"odd_syntax.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//////////////// 2/// 3/1/1/1/1/1\n", 3,
       ""},
      {"one_point_million_times.obj", repeat("v 0.5 0.5 0.5\n", 1000000) + "f 1 2 3\nf 4 5 6\n", 3,
       ""},
      // OFF
      {"huge_counts.off", "OFF\n1000000000 1000000000 0\n0 0 0\n", 3, ""},
      {"negative_counts.off", "OFF\n-3 -1 0\n", 3, ""},
      {"truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n", 3, ""},
      {"huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n", 3, ""},
      {"index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", 3, ""},
      {"nan.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 3, ""},
      {"no_header.off", "3 1 0\n0 0 0\n", 3, ""},
      // STL
      {"truncated_header.stl", std::string(40, 'x'), 3, ""},
      {"claims_a_billion.stl", binary_stl(1000000000u, {{0, 0, 0, 1, 0, 0, 0, 1, 0}}), 3, ""},
      {"nan.stl", binary_stl(1, {{nan, 0, 0, 1, 0, 0, 0, 1, 0}}), 3, ""},
      {"all_degenerate.stl",
       binary_stl(2, {{0, 0, 0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1, 1, 1, 1}}), 3, ""},
      {"ascii_truncated.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0",
       3, ""},
      {"ascii_garbage.stl", "solid x\nthis is not a facet\nendsolid x\n", 3, ""},
      // PLY
      {"huge_count.ply",
       "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float "
       "y\nproperty float z\nend_header\n0 0 0\n",
       3, ""},
      {"no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", 3, ""},
      {"bad_format.ply", "ply\nformat klingon 1.0\nend_header\n", 3, ""},
      {"truncated_binary.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float "
       "y\nproperty float z\nelement face 1\nproperty list uchar int "
       "vertex_indices\nend_header\n\x01\x02",
       3, ""},
      {"face_out_of_range.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
       "float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 "
       "0\n0 1 0\n3 0 1 5\n",
       3, ""},
      // Other
      {"unknown.xyz123", "hello", 3, ""},
      // Binary bytes in a token: the message escapes them and stays one line.
      {"binary_token.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \x01\x02\x00\n", 34), 3,
       "\\x01\\x02\\x00"},
      {"newline_in_name\nx.obj", "v 0 0 0\n", 3, ""},
      // Hostile but valid: the job must still make a kit.
      {"single_triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 0, ""},
      {"bom.obj", "\xEF\xBB\xBF" + kTet, 0, ""},
      {"bom.off",
       "\xEF\xBB\xBFOFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n",
       0, ""},
      {"bom.stl",
       "\xEF\xBB\xBFsolid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 "
       "1 0\nendloop\nendfacet\nendsolid t\n",
       0, ""},
      {"bom.ply",
       "\xEF\xBB\xBFply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
       "y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 "
       "0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       0, ""},
      {"face_comment.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 # the only face\n", 0, ""},
      {"duplicate_faces.obj", kTet + "f 1 3 2\nf 1 3 2\nf 2 3 4\n", 0, ""},
      {"non_manifold_fan.obj",
       "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\nf 1 2 3\nf 2 1 4\nf 1 2 5\nf 2 1 "
       "6\n",
       0, ""},
  };
  return c;
}

TEST(BadInputCorpus, EveryCaseExitsAsExpectedWithOneClearLineAndNoPartialOutput) {
  const std::vector<BadCase> cases = corpus();
  ASSERT_GE(cases.size(), 30u);
  for (const BadCase& bc : cases) {
    test::TempDir dir;
    const std::string file = dir.path(bc.name), out = dir.path("out");
    test::write_text(file, bc.bytes);
    const test::RunResult r =
        test::run_cli("unfold --quiet --time-limit 300 '" + file + "' -o " + out);
    EXPECT_EQ(r.exit_code, bc.exit_code) << bc.name << ": " << r.err;
    if (bc.exit_code != 0) {
      EXPECT_NE(r.err.find(printable(bc.name)), std::string::npos)
          << bc.name << ": the message names the file: " << r.err;
      EXPECT_NE(r.err.find(bc.message), std::string::npos) << bc.name << ": " << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bc.name << ": " << r.err;
      EXPECT_FALSE(std::filesystem::exists(out)) << bc.name << ": nothing may be written";
    } else {
      for (const char* f : {"report.json", "pieces.obj", "patterns.pdf"})
        EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << bc.name << ": " << f;
    }
  }
}

TEST(BadInputCorpus, InputsTheFuzzersFoundAreRefusedAtOnce) {
  // Found by scripts/fuzz: an OFF header counting 181 million vertices in a 40-byte file (it
  // ran out of memory), a PLY element with no properties counted 3.7·10¹⁷ times (it never
  // ended), PLY counts and a face index too large for a long long (undefined casts). All are
  // in tests/fuzz_corpus as seeds too.
  const std::string corpus = std::string(QC_EXAMPLES_DIR) + "/../tests/fuzz_corpus/";
  for (const char* name : {"off/huge-vertex-count.off", "ply/element-without-properties.ply",
                           "ply/huge-count-message.ply", "ply/index-beyond-long-long.ply"}) {
    test::TempDir dir;
    const std::string out = dir.path("out");
    const test::RunResult r =
        test::run_cli("unfold --quiet --time-limit 60 " + corpus + name + " -o " + out);
    EXPECT_EQ(r.exit_code, 3) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST(TimeLimit, AJobOverItsLimitStopsCleanlyAndWritesNothing) {
  test::TempDir dir;
  const std::string out = dir.path("out");
  const test::RunResult r = test::run_cli(std::string("unfold --quiet --time-limit 0.05 ") +
                                          QC_EXAMPLES_DIR + "/pawn.stl -o " + out);
  EXPECT_EQ(r.exit_code, 6) << r.err;
  EXPECT_NE(r.err.find("time limit of 0.05 s"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// ---------------------------------------------------------------- hostile sweep defects
// One test per defect of the hostile sweep (docs/robustness.md, "Hostile input").

std::string pawn() { return std::string(QC_EXAMPLES_DIR) + "/pawn.stl"; }

using test::slurp;

/// A grid of nx·ny·nz small disjoint closed tetrahedra, each a solid of its own.
Mesh tetrahedra_grid(int nx, int ny, int nz) {
  Mesh m;
  const double s = 0.3;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        const int b = static_cast<int>(m.V.size());
        const Vec3 o{double(i), double(j), double(k)};
        m.V.push_back(o), m.V.push_back(o + Vec3{s, 0, 0}), m.V.push_back(o + Vec3{0, s, 0}),
            m.V.push_back(o + Vec3{0, 0, s});
        m.F.push_back({b, b + 2, b + 1}), m.F.push_back({b, b + 1, b + 3}),
            m.F.push_back({b, b + 3, b + 2}), m.F.push_back({b + 1, b + 2, b + 3});
      }
  return m;
}

TEST(Hostile, D1_EveryNumericOptionRefusesNanAndInfinityNamingTheOption) {
  test::TempDir dir;
  const std::vector<std::string> options = {
      "--size",         "--margin",      "--tab-width",  "--gore-angle",   "--bridge",
      "--min-vspacing", "--edge-length", "--max-error",  "--seam-spacing", "--plane-tol",
      "--kappa",        "--time-limit",  "--iterations", "--proxies"};
  for (const std::string& o : options)
    for (const char* v : {"nan", o.size() % 2 ? "inf" : "1e999"}) {
      const test::RunResult r =
          test::run_cli("unfold --quiet " + pawn() + " " + o + " " + v + " -o " + dir.path("out"));
      EXPECT_EQ(r.exit_code, 2) << o << " " << v << ": " << r.err;
      EXPECT_NE(r.err.find(o), std::string::npos) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_FALSE(std::filesystem::exists(dir.path("out")));
    }
  const test::RunResult t = test::run_cli("--threads nan info " + pawn());
  EXPECT_EQ(t.exit_code, 2) << t.err;
  const test::RunResult f = test::run_cli("fit " + pawn() + " --delta-plane nan");
  EXPECT_EQ(f.exit_code, 2) << f.err;
}

TEST(Hostile, D2_AnEdgeLengthBeyondTheTriangleBudgetIsRefusedWithTheFigure) {
  test::TempDir dir;
  test::write_obj(dir.path("s.obj"), test::uv_sphere(1, 12, 24));
  const test::RunResult r = test::run_cli("unfold --quiet --edge-length 0.0001 " +
                                          dir.path("s.obj") + " -o " + dir.path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("triangles"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("least edge length"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path("out")));
  const test::RunResult c = test::run_cli("cut --quiet --edge-length 0.0001 " + dir.path("s.obj") +
                                          " -o " + dir.path("out"));
  EXPECT_EQ(c.exit_code, 2) << c.err;
}

TEST(Hostile, D3_DisjointClosedSolidsAreCutToDisksAndTheKitPassesTheStrictCheck) {
  test::TempDir dir;
  test::write_obj(dir.path("tets.obj"), tetrahedra_grid(4, 4, 4));
  const test::RunResult r =
      test::run_cli("unfold --quiet " + dir.path("tets.obj") + " -o " + dir.path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every piece keeps its area on paper: no collapsed piece.
  const nlohmann::json report = nlohmann::json::parse(slurp(dir.path("out/report.json")));
  for (const auto& p : report.at("pieces")) {
    EXPECT_EQ(p.at("flipped").get<int>(), 0);
    EXPECT_GT(p.at("area_ratio").get<double>(), 0.9);
  }
  const test::RunResult e =
      test::run_cli("evaluate --strict " + dir.path("out") + " --input " + dir.path("tets.obj"));
  EXPECT_EQ(e.exit_code, 0) << e.out << e.err;
  EXPECT_NE(e.out.find("flipped           0 triangles"), std::string::npos) << e.out;
}

TEST(Hostile, D4_AByteOrderMarkChangesNothing) {
  test::TempDir dir;
  const Mesh sphere = test::uv_sphere(1, 8, 16);
  test::write_obj(dir.path("plain.obj"), sphere);
  // One unused vertex last: a skipped first `v` line would shift every index and stay in range.
  const std::string obj =
      slurp(dir.path("plain.obj")).substr(std::string("# test mesh\n").size()) + "v 9 9 9\n";
  test::write_text(dir.path("bom.obj"), "\xEF\xBB\xBF" + obj);
  test::write_text(dir.path("plain2.obj"), obj);
  const test::RunResult a = test::run_cli("info --json " + dir.path("bom.obj"));
  const test::RunResult b = test::run_cli("info --json " + dir.path("plain2.obj"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja.at("faces"), jb.at("faces"));
  EXPECT_DOUBLE_EQ(ja.at("area").get<double>(), jb.at("area").get<double>());
  EXPECT_NEAR(ja.at("area").get<double>(), test::mesh_area(sphere), 1e-6);
}

TEST(Hostile, D5_PiecesLargerThanThePaperAreRefused) {
  test::TempDir dir;
  test::write_obj(dir.path("cube.obj"), test::unit_cube());
  const test::RunResult r = test::run_cli("unfold --quiet --paper 40x40 " + dir.path("cube.obj") +
                                          " -o " + dir.path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("do not fit the printable area"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path("out")));
}

TEST(Hostile, D6_AFailedRunLeavesTheFolderAsItWasAndNoTemporaryFile) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  test::write_obj(dir.path("cube.obj"), test::unit_cube());
  const std::string cube = dir.path("cube.obj") + " --edge-length 0.03";
  ASSERT_EQ(test::run_cli("unfold --quiet " + cube + " -o " + out).exit_code, 0);
  const std::string before = slurp(out + "/pieces.obj");
  // A run that fails late (its pieces do not fit the paper) and one out of time.
  EXPECT_EQ(test::run_cli("unfold --quiet --paper 40x40 " + cube + " -o " + out).exit_code, 2);
  EXPECT_EQ(test::run_cli("unfold --quiet --time-limit 0.05 " + pawn() + " -o " + out).exit_code,
            6);
  EXPECT_TRUE(slurp(out + "/pieces.obj") == before);
  for (const auto& e : std::filesystem::directory_iterator(dir.dir()))
    EXPECT_TRUE(e.path().filename() == "kit" || e.path().filename() == "cube.obj")
        << "left behind: " << e.path();
  for (const auto& e : std::filesystem::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(Hostile, D7_ConcurrentRunsIntoOneFolderLeaveOneWholeKit) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  // The same job at two sizes, twice over, at once: the folder holds one of them whole.
  std::string cmd = "(";
  for (int i = 0; i < 2; ++i)
    for (const char* size : {"100", "150"})
      cmd += std::string(QC_CLI_PATH) + " unfold --quiet --edge-length 0.03 --size " + size + " " +
             pawn() + " -o " + out + " & ";
  cmd += "wait) 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const nlohmann::json report = nlohmann::json::parse(slurp(out + "/report.json"));
  const double size = report.at("size_mm").get<double>();
  ASSERT_TRUE(size == 100 || size == 150) << size;
  test::TempDir ref;
  ASSERT_EQ(test::run_cli("unfold --quiet --edge-length 0.03 --size " +
                          std::string(size == 100 ? "100" : "150") + " " + pawn() + " -o " +
                          ref.path("kit"))
                .exit_code,
            0);
  for (const char* f : {"pieces.obj", "pieces3d.obj", "page-01.svg", "assembled.obj", "seams.json"})
    EXPECT_TRUE(slurp(out + "/" + f) == slurp(ref.path("kit/") + f)) << f;  // no diff of big files
  for (const auto& e : std::filesystem::directory_iterator(dir.dir()))
    EXPECT_EQ(e.path().filename().string(), "kit") << "left behind: " << e.path();
}

TEST(Hostile, D8_AnOutputThatWouldReplaceTheInputIsRefused) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  ASSERT_EQ(test::run_cli("unfold --quiet --edge-length 0.03 " + pawn() + " -o " + out).exit_code,
            0);
  const std::string before = slurp(out + "/pieces.obj");
  const test::RunResult r = test::run_cli("unfold --quiet " + out + "/pieces.obj -o " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("replace its input"), std::string::npos) << r.err;
  EXPECT_TRUE(slurp(out + "/pieces.obj") == before);
  // The output folder named as the input file itself.
  test::write_obj(dir.path("cube.obj"), test::unit_cube());
  const test::RunResult s =
      test::run_cli("unfold --quiet " + dir.path("cube.obj") + " -o " + dir.path("cube.obj"));
  EXPECT_EQ(s.exit_code, 2) << s.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir.path("cube.obj")));
}

TEST(Hostile, D9_EvaluateRefusesDamagedAndMismatchedKits) {
  test::TempDir dir;
  const std::string kit = dir.path("kit");
  ASSERT_EQ(test::run_cli("unfold --quiet --edge-length 0.03 " + pawn() + " -o " + kit).exit_code,
            0);
  const std::string obj = slurp(kit + "/pieces.obj"), report = slurp(kit + "/report.json");
  auto strict = [&] { return test::run_cli("evaluate --strict " + kit + " --input " + pawn()); };
  ASSERT_EQ(strict().exit_code, 0) << strict().err;
  // pieces.obj cut short, mid-line and at a line's end.
  test::write_text(kit + "/pieces.obj", obj.substr(0, obj.size() / 2));
  EXPECT_NE(strict().exit_code, 0);
  test::write_text(kit + "/pieces.obj", obj.substr(0, obj.rfind("\no ") + 1));
  EXPECT_NE(strict().exit_code, 0) << strict().out;
  test::write_text(kit + "/pieces.obj", obj);
  // A report whose scale is no positive number.
  nlohmann::json j = nlohmann::json::parse(report);
  j["scale_mm_per_unit"] = -1;
  test::write_text(kit + "/report.json", j.dump());
  EXPECT_EQ(strict().exit_code, 3) << strict().err;
  test::write_text(kit + "/report.json", report);
  // The kit of another mesh: refused, and the capped distance printed as such.
  test::write_obj(dir.path("cube.obj"), test::unit_cube());
  const test::RunResult other =
      test::run_cli("evaluate --strict " + kit + " --input " + dir.path("cube.obj"));
  EXPECT_EQ(other.exit_code, 5) << other.err;
  EXPECT_NE(other.err.find("made from a mesh of"), std::string::npos) << other.err;
  EXPECT_NE(other.out.find("> 0.2"), std::string::npos) << other.out;
}

TEST(Hostile, D10_D11_ASingleTriangleKeepsItsCornersAndItsBorderIsNoOpenEdge) {
  test::TempDir dir;
  for (const std::string& mesh :
       {std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
        std::string("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n")}) {
    test::write_text(dir.path("m.obj"), mesh);
    ASSERT_EQ(
        test::run_cli("unfold --quiet " + dir.path("m.obj") + " -o " + dir.path("out")).exit_code,
        0);
    const test::RunResult e =
        test::run_cli("evaluate --json " + dir.path("out") + " --input " + dir.path("m.obj"));
    ASSERT_EQ(e.exit_code, 0) << e.err;
    const auto j = nlohmann::json::parse(e.out);
    EXPECT_EQ(j.at("open_edges").get<int>(), 0) << mesh;
    EXPECT_GT(j.at("border_edges").get<int>(), 100) << mesh;
    // Corners kept: the pieces cover the input exactly (they were 0.5 mm short before).
    EXPECT_LT(j.at("hausdorff_relative").get<double>(), 1e-9) << mesh;
    // Both sides, and where each is attained (a point of the input's plane z = 0).
    for (const char* side : {"hausdorff_from_kit", "hausdorff_from_input"}) {
      EXPECT_LE(j.at(side).at("relative").get<double>(), j.at("hausdorff_relative").get<double>())
          << side;
      ASSERT_EQ(j.at(side).at("at").size(), 3u) << side;
      EXPECT_NEAR(j.at(side).at("at")[2].get<double>(), 0.0, 1e-9) << side;
    }
  }
}

TEST(Hostile, D12_MessagesSayWhatIsWrongInOneReadableLine) {
  test::TempDir dir;
  const std::string out = " -o " + dir.path("out");
  auto one_line = [](const test::RunResult& r) {
    return std::count(r.err.begin(), r.err.end(), '\n') == 1;
  };
  const test::RunResult it = test::run_cli("unfold --quiet " + pawn() + " --iterations 0" + out);
  EXPECT_EQ(it.exit_code, 2);
  EXPECT_LT(it.err.size(), 160u) << it.err;
  EXPECT_EQ(it.err.find("179769"), std::string::npos) << it.err;
  const test::RunResult paper = test::run_cli("unfold --quiet " + pawn() + " --paper 10x10" + out);
  EXPECT_EQ(paper.exit_code, 2);
  EXPECT_NE(paper.err.find("too small"), std::string::npos) << paper.err;
  const test::RunResult word = test::run_cli("frobnicate " + pawn());
  EXPECT_EQ(word.exit_code, 2);
  EXPECT_NE(word.err.find("unknown command 'frobnicate'"), std::string::npos) << word.err;
  EXPECT_TRUE(one_line(word)) << word.err;
  const test::RunResult empty = test::run_cli("unfold --quiet " + pawn() + " -o ''");
  EXPECT_EQ(empty.exit_code, 2) << empty.err;
  // Large scales print their figure, not 0.00.
  test::TempDir big;
  Mesh cube = test::unit_cube();
  for (Vec3& p : cube.V) p = 1e6 * p;
  test::write_obj(big.path("cube.obj"), cube);
  const test::RunResult u =
      test::run_cli("unfold --edge-length 0.03 " + big.path("cube.obj") + " -o " + big.path("out"));
  ASSERT_EQ(u.exit_code, 0) << u.err;
  EXPECT_EQ(u.err.find(" 0.00 mm per unit"), std::string::npos) << u.err;
  EXPECT_NE(u.err.find("0.00015 mm per unit"), std::string::npos) << u.err;
  // The strict check names what fails.
  const test::RunResult other =
      test::run_cli("evaluate --strict " + big.path("out") + " --input " + pawn());
  EXPECT_EQ(other.exit_code, 5);
  EXPECT_EQ(other.err.find("mismatch 0 %"), std::string::npos) << other.err;
  EXPECT_TRUE(one_line(other)) << other.err;
}

TEST(Hostile, D13_TheSameSphereInAnyUnitsGivesTheSamePiecesOnPaper) {
  test::TempDir dir;
  const Mesh sphere = test::uv_sphere(1, 10, 20);
  std::vector<std::string> pieces_ref;
  std::vector<Vec2> vt_ref;
  for (double scale : {1e-9, 1.0, 1e9, 3.0}) {
    Mesh m = sphere;
    for (Vec3& p : m.V) p = scale * p;
    test::write_obj(dir.path("s.obj"), m);
    ASSERT_EQ(test::run_cli("unfold --quiet --edge-length 0.03 " + dir.path("s.obj") + " -o " +
                            dir.path("out"))
                  .exit_code,
              0);
    // The pieces and their paper coordinates (mm): the same job, whatever the units.
    std::vector<std::string> pieces;
    std::vector<Vec2> vt;
    std::istringstream in(slurp(dir.path("out/pieces.obj")));
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("o ", 0) == 0) pieces.push_back(line);
      if (line.rfind("vt ", 0) == 0) {
        Vec2 t;
        std::istringstream(line.substr(3)) >> t[0] >> t[1];
        vt.push_back(t);
      }
    }
    ASSERT_FALSE(vt.empty());
    if (vt_ref.empty()) pieces_ref = pieces, vt_ref = vt;
    EXPECT_EQ(pieces, pieces_ref) << "scale " << scale;
    ASSERT_EQ(vt.size(), vt_ref.size()) << "scale " << scale;
    double worst = 0;
    for (std::size_t i = 0; i < vt.size(); ++i)
      worst =
          std::max({worst, std::abs(vt[i][0] - vt_ref[i][0]), std::abs(vt[i][1] - vt_ref[i][1])});
    EXPECT_LT(worst, 1e-9) << "scale " << scale << ": paper points differ by up to " << worst
                           << " mm";
  }
}

}  // namespace
}  // namespace qc
