// A corpus of bad and hostile inputs, each run through the whole job (`quadcraft unfold`): the
// exit code and the message are asserted, and nothing may be written for a rejected input.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "fixtures.h"

namespace qc {
namespace {

struct BadCase {
  std::string name;      ///< file name: its extension picks the reader
  std::string bytes;
  int exit_code;         ///< 3 for rejected input, 0 for hostile input that must still work
  std::string message;   ///< a fragment of the one-line error (rejected cases)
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
      {"odd_syntax.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//////////////// 2/// 3/1/1/1/1/1\n", 3, ""},
      {"one_point_million_times.obj", repeat("v 0.5 0.5 0.5\n", 1000000) + "f 1 2 3\nf 4 5 6\n", 3, ""},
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
      {"all_degenerate.stl", binary_stl(2, {{0, 0, 0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1, 1, 1, 1}}), 3, ""},
      {"ascii_truncated.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0", 3, ""},
      {"ascii_garbage.stl", "solid x\nthis is not a facet\nendsolid x\n", 3, ""},
      // PLY
      {"huge_count.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n", 3, ""},
      {"no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", 3, ""},
      {"bad_format.ply", "ply\nformat klingon 1.0\nend_header\n", 3, ""},
      {"truncated_binary.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\x01\x02", 3, ""},
      {"face_out_of_range.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", 3, ""},
      // Other
      {"unknown.xyz123", "hello", 3, ""},
      // Hostile but valid: the job must still make a kit.
      {"single_triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 0, ""},
      {"duplicate_faces.obj", kTet + "f 1 3 2\nf 1 3 2\nf 2 3 4\n", 0, ""},
      {"non_manifold_fan.obj",
       "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\nf 1 2 3\nf 2 1 4\nf 1 2 5\nf 2 1 6\n", 0, ""},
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
    const test::RunResult r = test::run_cli("unfold --quiet --time-limit 300 " + file + " -o " + out);
    EXPECT_EQ(r.exit_code, bc.exit_code) << bc.name << ": " << r.err;
    if (bc.exit_code != 0) {
      EXPECT_NE(r.err.find(bc.name), std::string::npos) << bc.name << ": the message names the file: " << r.err;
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
  for (const char* name : {"off/huge-vertex-count.off", "ply/element-without-properties.ply", "ply/huge-count-message.ply",
                           "ply/index-beyond-long-long.ply"}) {
    test::TempDir dir;
    const std::string out = dir.path("out");
    const test::RunResult r = test::run_cli("unfold --quiet --time-limit 60 " + corpus + name + " -o " + out);
    EXPECT_EQ(r.exit_code, 3) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST(TimeLimit, AJobOverItsLimitStopsCleanlyAndWritesNothing) {
  test::TempDir dir;
  const std::string out = dir.path("out");
  const test::RunResult r = test::run_cli(std::string("unfold --quiet --time-limit 0.05 ") + QC_EXAMPLES_DIR +
                                          "/pawn.stl -o " + out);
  EXPECT_EQ(r.exit_code, 6) << r.err;
  EXPECT_NE(r.err.find("time limit of 0.05 s"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace qc
