// Tests of src/evaluate: a hand-built cube kit with known answers, and broken copies of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "evaluate/evaluate_kit.h"
#include "fixtures.h"
#include "io/read_mesh.h"

namespace qc {
namespace {

/// The unit cube's six faces as quads, counter-clockwise seen from outside.
const std::array<std::array<Vec3, 4>, 6>& cube_faces() {
  static const std::array<std::array<Vec3, 4>, 6> f{{
      {{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}},  // z = 0
      {{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}},  // z = 1
      {{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}},  // y = 0
      {{{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}}},  // y = 1
      {{{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}},  // x = 0
      {{{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}},  // x = 1
  }};
  return f;
}

/// Writes a kit of the unit cube: six square pieces at 10 mm per unit on one A4 page, each
/// at its own place, counter-clockwise on paper as seen from outside. `stretch` scales piece 0
/// on paper; `overlap` puts piece 1 on top of piece 0; pieces listed in `tabbed` get a tab's
/// fold line along each of their edges (the page's `score` group).
void write_cube_kit(const std::string& dir, double stretch, bool overlap,
                    const std::vector<int>& tabbed = {}) {
  std::string obj = "# cube kit\n", svg;
  svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"210mm\" height=\"297mm\" viewBox=\"0 0 "
      "210 297\">\n"
      "<g id=\"cut\" fill=\"none\" stroke=\"#ff0000\">\n";
  const std::array<Vec2, 4> square{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}};
  char buf[200];
  std::string score;
  for (int i = 0; i < 6; ++i) {
    obj += "o piece-" + std::to_string(i) + "\n";
    const Vec2 at{20.0 + 30 * (overlap && i == 1 ? 0 : i), 20};
    const double s = i == 0 ? stretch : 1.0;
    std::string d;
    for (int k = 0; k < 4; ++k) {
      const Vec3& p = cube_faces()[i][k];
      std::snprintf(buf, sizeof buf, "v %g %g %g\n", p[0], p[1], p[2]);
      obj += buf;
      // Page y points down: mirror y so the square stays counter-clockwise as seen.
      const double x = at[0] + s * square[k][0], y = at[1] + 10 - s * square[k][1];
      std::snprintf(buf, sizeof buf, "vt %g %g\n", x, y);
      obj += buf;
      std::snprintf(buf, sizeof buf, "%s%g %g", k ? " L" : "M", x, y);
      d += buf;
    }
    const int b = 4 * i + 1;
    std::snprintf(buf, sizeof buf, "f %d/%d %d/%d %d/%d\nf %d/%d %d/%d %d/%d\n", b, b, b + 1, b + 1,
                  b + 2, b + 2, b, b, b + 2, b + 2, b + 3, b + 3);
    obj += buf;
    svg += "<path d=\"" + d + " Z\"/>\n";
    if (std::find(tabbed.begin(), tabbed.end(), i) != tabbed.end())
      score += "<path d=\"" + d + " L" + d.substr(1, d.find(' ', d.find(' ') + 1) - 1) + "\"/>\n";
  }
  svg += "</g>\n<g id=\"score\" fill=\"none\" stroke=\"#0000ff\">\n" + score + "</g>\n</svg>\n";
  test::write_text(dir + "/pieces.obj", obj);
  test::write_text(dir + "/page-01.svg", svg);
  std::string report = "{\"scale_mm_per_unit\": 10, \"pages\": 1, \"pieces\": [";
  for (int i = 0; i < 6; ++i)
    report += std::string(i ? ", " : "") + "{\"id\": " + std::to_string(i) + ", \"page\": 1}";
  test::write_text(dir + "/report.json", report + "]}\n");
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

LoadedMesh cube_input(const test::TempDir& dir) {
  std::string off = "OFF\n8 6 0\n";
  for (int i = 0; i < 8; ++i)
    off += std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " +
           std::to_string(i >> 2) + "\n";
  // The same faces by corner index (x + 2y + 4z).
  for (const auto& f : cube_faces()) {
    off += "4";
    for (const Vec3& p : f) off += " " + std::to_string(int(p[0]) + 2 * int(p[1]) + 4 * int(p[2]));
    off += "\n";
  }
  test::write_text(dir.path("cube.off"), off);
  return read_mesh(dir.path("cube.off"));
}

TEST(Evaluate, ExactCubeKitHasNoDistanceNoStretchAndTwelveMatchingEdges) {
  test::TempDir dir;
  write_cube_kit(dir.dir(), 1.0, false);
  const KitEvaluation e = evaluate_kit(dir.dir(), cube_input(dir));
  EXPECT_EQ(e.pieces, 6);
  EXPECT_EQ(e.pages, 1);
  // The input's points are kept on a grid of 2⁻³² of the diagonal (read_mesh).
  EXPECT_NEAR(e.hausdorff, 0, 1e-9);
  EXPECT_NEAR(e.mean_distance, 0, 1e-9);
  EXPECT_NEAR(e.stretch_max, 0, 1e-12);
  EXPECT_EQ(e.flipped, 0);
  EXPECT_EQ(e.overlaps, 0);
  EXPECT_EQ(e.open_edges, 0);
  ASSERT_EQ(e.glued.size(), 12u);  // the cube's 12 edges, each between two faces
  for (const GluedPair& g : e.glued) {
    EXPECT_EQ(g.edges, 1);
    EXPECT_NEAR(g.model_mm, 10, 1e-12);
    EXPECT_NEAR(g.paper_mm[0], 10, 1e-12);
    EXPECT_NEAR(g.paper_mm[1], 10, 1e-12);
  }
  EXPECT_NEAR(e.max_mismatch, 0, 1e-12);
  EXPECT_TRUE(kit_passes(e));
}

TEST(Evaluate, StretchedPieceShowsItsStretchAndMismatchedEdges) {
  test::TempDir dir;
  write_cube_kit(dir.dir(), 1.1, false);
  const KitEvaluation e = evaluate_kit(dir.dir(), cube_input(dir));
  // Piece 0 is 10 % too large: |σ − 1| = 0.1 on a sixth of the area.
  EXPECT_NEAR(e.stretch_max, 0.1, 1e-9);
  EXPECT_NEAR(e.stretch_mean, 0.1 / 6, 1e-9);
  EXPECT_NEAR(e.stretch_p95, 0.1, 1e-9);
  // Its four edges are 11 mm on paper against 10 mm on their partners and in 3D.
  int off = 0;
  for (const GluedPair& g : e.glued)
    if (g.pieces[0] == 0) {
      ++off;
      EXPECT_NEAR(g.mismatch, 0.1, 1e-9);
      EXPECT_NEAR(g.error_vs_3d, 0.1, 1e-9);
    } else {
      EXPECT_NEAR(g.mismatch, 0, 1e-12);
    }
  EXPECT_EQ(off, 4);
  EXPECT_EQ(e.overlaps, 0);
  EXPECT_FALSE(kit_passes(e));
}

TEST(Evaluate, OverlappingPiecesAreFlagged) {
  test::TempDir dir;
  write_cube_kit(dir.dir(), 1.0, true);
  const KitEvaluation e = evaluate_kit(dir.dir(), cube_input(dir));
  EXPECT_EQ(e.overlaps, 1);
  EXPECT_NEAR(e.max_mismatch, 0, 1e-12);
  EXPECT_FALSE(kit_passes(e));
}

TEST(Evaluate, GluedPairsWithoutATabAreCountedFromTheFoldLines) {
  test::TempDir dir;
  // Fold lines all round the top and bottom faces: their 8 edges have a tab, the 4 upright
  // edges between the side faces none.
  write_cube_kit(dir.dir(), 1.0, false, {0, 1});
  const KitEvaluation e = evaluate_kit(dir.dir(), cube_input(dir));
  ASSERT_EQ(e.glued.size(), 12u);
  EXPECT_EQ(e.pairs_without_tab, 4);
  EXPECT_NEAR(e.glue_without_tab_share, 4.0 / 12, 1e-12);
  for (const GluedPair& g : e.glued) EXPECT_NEAR(g.tabbed_mm, g.pieces[0] <= 1 ? 10 : 0, 1e-12);
  // Without any fold line no pair has a tab.
  test::TempDir bare;
  write_cube_kit(bare.dir(), 1.0, false);
  EXPECT_EQ(evaluate_kit(bare.dir(), cube_input(bare)).pairs_without_tab, 12);
}

TEST(Evaluate, SeamsWithoutTheirLabelInsideBothPiecesAreCounted) {
  // The cube kit with its pieces named P0 … P5 and these seams in report.json: S1 printed in
  // P0 and P1 (labelled), S2 only in P0, S3 in P1 and once off every piece, S4 twice in P3 (a
  // seam of P3 with itself: labelled), C5 closed (not counted).
  test::TempDir dir;
  write_cube_kit(dir.dir(), 1.0, false);
  std::string svg = file_text(dir.path("page-01.svg"));
  std::size_t at = 0;
  for (int i = 0; i < 6; ++i) {
    at = svg.find("<path d=", at);
    svg.insert(at + 5, " id=\"P" + std::to_string(i) + "\"");
    at += 10;
  }
  auto text = [](const std::string& t, double x, double y) {
    return "<text x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) + "\">" + t +
           "</text>\n";
  };
  const auto centre_x = [](int piece) { return 25.0 + 30 * piece; };
  const std::string labels = "<g id=\"labels\">\n" + text("S1", centre_x(0), 23) +
                             text("S1", centre_x(1), 23) + text("S2", centre_x(0), 27) +
                             text("S3", centre_x(1), 27) + text("S3", 5, 5) +
                             text("S4", centre_x(3), 23) + text("S4", centre_x(3), 27) + "</g>\n";
  svg.insert(svg.rfind("</svg>"), labels);
  test::write_text(dir.path("page-01.svg"), svg);
  std::string report = file_text(dir.path("report.json"));
  report.insert(report.rfind('}'),
                ", \"seams\": [{\"label\": \"S1\", \"pieces\": [0, 1]}, "
                "{\"label\": \"S2\", \"pieces\": [0, 2]}, {\"label\": \"S3\", \"pieces\": [1, 2]}, "
                "{\"label\": \"S4\", \"pieces\": [3, 3]}, "
                "{\"label\": \"C5\", \"pieces\": [4, 5], \"closed\": true}]");
  test::write_text(dir.path("report.json"), report);
  const KitEvaluation e = evaluate_kit(dir.dir(), cube_input(dir));
  EXPECT_EQ(e.seams_without_label, 2);
  EXPECT_EQ(e.pairs_without_label, 2);  // (0, 2) and (1, 2)
}

TEST(Evaluate, MissingKitFilesNameTheFile) {
  test::TempDir dir;
  const LoadedMesh input = cube_input(dir);
  try {
    evaluate_kit(dir.path("nothing-here"), input);
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("report.json"), std::string::npos) << err.what();
  }
}

TEST(Evaluate, ABrokenPiecesObjNamesTheFileTheLineAndTheProblem) {
  test::TempDir dir;
  const LoadedMesh input = cube_input(dir);
  write_cube_kit(dir.dir(), 1.0, false);
  const std::string obj = file_text(dir.path("pieces.obj"));
  // The first face line of the kit, and the line before it (the last vt of piece 0).
  const std::size_t face = obj.find("\nf ") + 1;
  const int face_line = 1 + static_cast<int>(std::count(obj.begin(), obj.begin() + face, '\n'));
  const std::string after = obj.substr(obj.find('\n', face));
  struct Case {
    std::string face, problem;
  };
  for (const Case& c : {Case{"f 1/1 2/2 99/3", "a face refers to a vertex not defined before it"},
                        Case{"f 1 2 3", "a face corner needs v/vt"},
                        Case{"f 1/1 2/x 3/3", "a face corner is not v/vt"},
                        Case{"f 1/1 2/2", "a face needs three corners"},
                        Case{"v 1 2", "a vertex needs three numbers"}}) {
    test::write_text(dir.path("pieces.obj"), obj.substr(0, face) + c.face + after);
    try {
      evaluate_kit(dir.dir(), input);
      ADD_FAILURE() << c.face << ": no error";
    } catch (const InputError& err) {
      const std::string want = "pieces.obj:" + std::to_string(face_line) + ": " + c.problem;
      EXPECT_NE(std::string(err.what()).find(want), std::string::npos) << err.what();
    }
  }
  // Lines ending in CR LF read as the same kit.
  std::string crlf;
  for (char ch : obj) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  test::write_text(dir.path("pieces.obj"), crlf);
  const KitEvaluation e = evaluate_kit(dir.dir(), input);
  EXPECT_EQ(e.glued.size(), 12u);
  EXPECT_EQ(e.open_edges, 0);
}

}  // namespace
}  // namespace qc
