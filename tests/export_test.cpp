// The output folder as one unit (src/export/kit_folder): a kit replaces the one before it whole,
// a failed or interrupted write leaves the folder as it was, and no run replaces its own input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/base64.h"
#include "core/errors.h"
#include "export/assembled_model.h"
#include "export/kit_folder.h"
#include "export/piece_raster.h"
#include "fixtures.h"

namespace qc {
namespace {
namespace fs = std::filesystem;

using test::slurp;

std::set<std::string> names_in(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

std::vector<OutputFile> kit(const std::string& mark, int pages) {
  std::vector<OutputFile> files = {{"report.json", "{\"mark\": \"" + mark + "\"}\n"},
                                   {"pieces.obj", "# " + mark + "\n"}};
  for (int p = 1; p <= pages; ++p)
    files.push_back({"page-0" + std::to_string(p) + ".svg", "<svg>" + mark + "</svg>"});
  return files;
}

TEST(KitFolder, KitFileNames) {
  for (const char* n : {"report.json", "pieces.obj", "page-01.svg", "page-123.svg", "patterns.pdf",
                        "pieces.obj.tmp.42"})
    EXPECT_TRUE(is_kit_file_name(n)) << n;
  for (const char* n : {"mesh.obj", "page-.svg", "page-0a.svg", "notes.txt", "report.json~"})
    EXPECT_FALSE(is_kit_file_name(n)) << n;
}

TEST(KitFolder, ANewKitReplacesTheOldOneWholeWithItsParentsMade) {
  test::TempDir dir;
  const std::string out = dir.path("a/b/kit");
  write_kit_folder(out, kit("one", 3));
  EXPECT_EQ(names_in(out), (std::set<std::string>{"report.json", "pieces.obj", "page-01.svg",
                                                  "page-02.svg", "page-03.svg"}));
  write_kit_folder(out, kit("two", 1));
  // The shorter kit's folder has no page of the longer one.
  EXPECT_EQ(names_in(out), (std::set<std::string>{"report.json", "pieces.obj", "page-01.svg"}));
  EXPECT_EQ(slurp(out + "/pieces.obj"), "# two\n");
  EXPECT_EQ(names_in(dir.path("a/b")), std::set<std::string>{"kit"});  // no temporary folder left
}

TEST(KitFolder, TheUsersOwnFilesStayAndOldPagesGo) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  write_kit_folder(out, kit("one", 3));
  test::write_text(out + "/my notes.txt", "mine");
  write_kit_folder(out, kit("two", 2));
  EXPECT_EQ(names_in(out), (std::set<std::string>{"my notes.txt", "report.json", "pieces.obj",
                                                  "page-01.svg", "page-02.svg"}));
  EXPECT_EQ(slurp(out + "/my notes.txt"), "mine");
  EXPECT_EQ(slurp(out + "/page-02.svg"), "<svg>two</svg>");
}

TEST(KitFolder, AFailedWriteLeavesTheFolderAsItWas) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  write_kit_folder(out, kit("one", 2));
  // A file that cannot be written (its folder does not exist), and a check that refuses.
  std::vector<OutputFile> bad = kit("two", 1);
  bad.push_back({"no/such/folder.txt", "x"});
  EXPECT_THROW(write_kit_folder(out, bad), OutputError);
  EXPECT_THROW(
      write_kit_folder(out, kit("three", 1), [](const std::string&) { throw KitCheckError("no"); }),
      KitCheckError);
  EXPECT_EQ(names_in(out),
            (std::set<std::string>{"report.json", "pieces.obj", "page-01.svg", "page-02.svg"}));
  EXPECT_EQ(slurp(out + "/pieces.obj"), "# one\n");
  EXPECT_EQ(names_in(dir.dir()), std::set<std::string>{"kit"});
  // A failed write into a new folder leaves none of the parents it made behind, and a folder
  // behind a file cannot be made.
  EXPECT_THROW(write_kit_folder(dir.path("new/deeper/kit"), bad), OutputError);
  test::write_text(dir.path("file"), "a file");
  EXPECT_THROW(write_kit_folder(dir.path("file/sub/kit"), kit("four", 1)), OutputError);
  EXPECT_EQ(names_in(dir.dir()), (std::set<std::string>{"kit", "file"}));
}

TEST(KitFolder, ATerminatedWriteLeavesNoTemporaryFolder) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  write_kit_folder(out, kit("one", 1));
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    install_output_cleanup_handlers();
    // SIGTERM arrives once every file is in the temporary folder, before the kit moves.
    write_kit_folder(out, kit("two", 2), [](const std::string&) { ::kill(::getpid(), SIGTERM); });
    ::_exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_EQ(names_in(dir.dir()), std::set<std::string>{"kit"});
  EXPECT_EQ(slurp(out + "/pieces.obj"), "# one\n");
}

TEST(KitFolder, TemporaryFoldersOfKilledRunsAreRemoved) {
  test::TempDir dir;
  // The temporary folder a run killed outright left behind: its process is gone.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  const std::string stale = dir.path(".kit.qc-tmp-" + std::to_string(child) + "-0");
  fs::create_directory(stale);
  test::write_text(stale + "/pieces.obj", "# half\n");
  // One of a live process (this one) stays: it may still be writing.
  const std::string live = dir.path(".kit.qc-tmp-" + std::to_string(::getpid()) + "-99");
  fs::create_directory(live);
  write_kit_folder(dir.path("kit"), kit("one", 1));
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
}

TEST(KitFolder, NoRunReplacesItsOwnInput) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  write_kit_folder(out, kit("one", 1));
  EXPECT_THROW(check_output_spares_input(out, out + "/pieces.obj"), UsageError);
  EXPECT_THROW(check_output_spares_input(dir.path("kit/"), out + "/pieces.obj"), UsageError);
  test::write_text(dir.path("mesh.obj"), "v 0 0 0\n");
  EXPECT_THROW(check_output_spares_input(dir.path("mesh.obj"), dir.path("mesh.obj")), UsageError);
  // A mesh of another name beside the kit is safe: the kit moves in file by file around it.
  test::write_text(out + "/cow.obj", "v 0 0 0\n");
  EXPECT_NO_THROW(check_output_spares_input(out, out + "/cow.obj"));
  write_kit_folder(out, kit("two", 1));
  EXPECT_EQ(slurp(out + "/cow.obj"), "v 0 0 0\n");
}

/// The square [0, 1]² in z = 0 as an n × n grid of quads, two triangles each.
Mesh unit_square(int n) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.V.push_back({static_cast<double>(i) / n, static_cast<double>(j) / n, 0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      m.F.push_back({a, a + 1, a + n + 2});
      m.F.push_back({a, a + n + 2, a + n + 1});
    }
  return m;
}

TEST(Base64, RoundTripsEveryLengthAndRefusesWhatIsNotBase64) {
  EXPECT_EQ(base64_encode("Man"), "TWFu");
  EXPECT_EQ(base64_encode("Ma"), "TWE=");
  EXPECT_EQ(base64_encode("M"), "TQ==");
  std::string bytes;
  for (int n = 0; n < 40; ++n) {
    const auto back = base64_decode(base64_encode(bytes));
    ASSERT_TRUE(back.has_value()) << n;
    EXPECT_EQ(*back, bytes) << n;
    bytes += static_cast<char>((n * 97 + 13) & 0xFF);
  }
  EXPECT_EQ(base64_decode("TW\nFu").value_or("?"), "Man");
  EXPECT_FALSE(base64_decode("TW*u").has_value());
  EXPECT_FALSE(base64_decode("TQ==TQ").has_value());
  EXPECT_FALSE(base64_decode("T").has_value());
}

TEST(KitTexture, PagesSitInAGridAndEachPiecesColourIsAtItsTextureCoordinate) {
  // Three pages of 100 × 50 mm, on each one piece whose raster is a solid 10 × 10 mm square
  // (0.5 mm pixels) at (20, 10) mm: red, green, blue. At 1 px/mm the texture is 2 × 2 pages.
  Layout layout;
  layout.paper.width_mm = 100, layout.paper.height_mm = 50;
  layout.pages = 3;
  std::vector<PieceRaster> colour;
  const std::array<std::array<std::uint8_t, 3>, 3> rgb{{{255, 0, 0}, {0, 255, 0}, {0, 0, 255}}};
  for (int k = 0; k < 3; ++k) {
    PlacedPiece p;
    p.page = k;
    layout.pieces.push_back(p);
    PieceRaster r;
    r.origin = {20, 10};
    r.pixel_mm = 0.5;
    r.image.width = r.image.height = 20;
    for (int i = 0; i < 400; ++i)
      r.image.rgba.insert(r.image.rgba.end(), {rgb[k][0], rgb[k][1], rgb[k][2], 255});
    colour.push_back(r);
  }
  KitTextureOptions o;
  o.dpi = 25.4;
  const KitTexture t = kit_texture(layout, colour, o);
  ASSERT_EQ(t.columns, 2);
  ASSERT_EQ(t.image.width, 200);
  ASSERT_EQ(t.image.height, 100);
  auto pixel_at = [&](int page, Vec2 p) {
    const Vec2 c = t.coordinate(page, p);
    EXPECT_GE(c[0], 0);
    EXPECT_LE(c[1], 1);
    const int x = static_cast<int>(c[0] * t.image.width),
              y = static_cast<int>((1 - c[1]) * t.image.height);
    const std::uint8_t* px = &t.image.rgba[4 * (static_cast<std::size_t>(y) * t.image.width + x)];
    return std::array<int, 4>{px[0], px[1], px[2], px[3]};
  };
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(pixel_at(k, {25.2, 15.2}), (std::array<int, 4>{rgb[k][0], rgb[k][1], rgb[k][2], 255}))
        << "page " << k;
    // Grown two pixels past the piece for bilinear lookups; white paper beyond.
    EXPECT_EQ(pixel_at(k, {18.5, 15.2}), (std::array<int, 4>{rgb[k][0], rgb[k][1], rgb[k][2], 255}))
        << "page " << k;
    EXPECT_EQ(pixel_at(k, {16.5, 15.2}), (std::array<int, 4>{255, 255, 255, 255})) << "page " << k;
    EXPECT_EQ(pixel_at(k, {70.5, 40.5}), (std::array<int, 4>{255, 255, 255, 255})) << "page " << k;
  }
  // The fourth cell of the grid holds no page: white.
  EXPECT_EQ(t.image.rgba[4 * (static_cast<std::size_t>(75) * 200 + 150)], 255);
  // No colour, no texture; a texture too large for max_side_px is made at a lower resolution.
  EXPECT_TRUE(kit_texture(layout, {}).image.empty());
  o.dpi = 300;
  o.max_side_px = 100;
  const KitTexture small = kit_texture(layout, colour, o);
  EXPECT_EQ(std::max(small.image.width, small.image.height), 100);
  EXPECT_NEAR(small.px_per_mm, 0.5, 1e-12);
}

TEST(PieceRaster,
     EveryPixelOfAPieceTakesTheModelsTextureAtItsPointAndTheBleedRunsOnPastTheOutline) {
  // The model: the unit square, textured by a smooth 64 × 64 ramp (red = u, green = v, blue
  // half), its texture coordinates (u, v) = (x, y). The piece: the same square cut otherwise
  // (a 3 × 3 grid), laid on paper 50 mm wide, turned by 90°.
  LoadedMesh model;
  model.mesh = unit_square(8);
  SurfaceMaterial mat;
  mat.name = "ramp";
  mat.texture.width = mat.texture.height = 64;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i)
      for (const int c : {static_cast<int>(std::lround(255.0 * (i + 0.5) / 64)),
                          static_cast<int>(std::lround(255.0 * (63 - j + 0.5) / 64)), 128, 255})
        mat.texture.rgba.push_back(static_cast<std::uint8_t>(c));
  model.colour.materials.push_back(mat);
  model.colour.face_material.assign(model.mesh.F.size(), 0);
  for (const Tri& t : model.mesh.F)
    model.colour.face_uv.push_back({Vec2{model.mesh.V[t[0]][0], model.mesh.V[t[0]][1]},
                                    Vec2{model.mesh.V[t[1]][0], model.mesh.V[t[1]][1]},
                                    Vec2{model.mesh.V[t[2]][0], model.mesh.V[t[2]][1]}});
  const SurfaceColourSampler sampler(model);
  ASSERT_TRUE(sampler.any());
  const Mesh piece = unit_square(3);
  std::vector<Vec2> uv;
  for (const Vec3& v : piece.V) uv.push_back({10 + 50 * v[1], 20 - 50 * v[0]});  // turned, moved
  PieceRasterOptions o;
  o.dpi = 127.0;  // 0.2 mm pixels
  o.bleed_mm = 1;
  const PieceRaster r = rasterise_piece(piece, uv, sampler, o);
  ASSERT_FALSE(r.image.empty());
  EXPECT_NEAR(r.pixel_mm, 0.2, 1e-12);
  EXPECT_GT(r.coloured, 0.95 * (50 / 0.2) * (50 / 0.2));
  int inside = 0, bled = 0, clear = 0, far_off = 0;
  double worst = 0;
  for (int j = 0; j < r.image.height; ++j)
    for (int i = 0; i < r.image.width; ++i) {
      const Vec2 p{r.origin[0] + (i + 0.5) * r.pixel_mm, r.origin[1] + (j + 0.5) * r.pixel_mm};
      // Back to the model: x = (20 − p_y) / 50, y = (p_x − 10) / 50.
      const double x = (20 - p[1]) / 50, y = (p[0] - 10) / 50;
      const std::uint8_t* px = &r.image.rgba[4 * (static_cast<std::size_t>(j) * r.image.width + i)];
      const double out =
          std::max({-x, x - 1, -y, y - 1}) * 50;  // mm outside the outline (< 0 inside)
      if (out < -0.5) {  // half a texel (0.39 mm) in: the texture repeats, its edges blend across
        ++inside;
        ASSERT_EQ(px[3], 255);
        worst = std::max(
            {worst, std::abs(px[0] - 255 * x), std::abs(px[1] - 255 * y), std::abs(px[2] - 128.0)});
      } else if (out > 0.2 && out < 0.8) {
        bled += px[3] == 255;
        ++clear;
      } else if (out > 2) {
        far_off += px[3] != 0;
      }
    }
  EXPECT_GT(inside, 50000);
  EXPECT_LT(worst, 3.0);   // the ramp at that point, within its quantisation
  EXPECT_EQ(bled, clear);  // the bleed covers the first 0.8 mm outside
  EXPECT_EQ(far_off, 0);   // and stops by 2 mm
  // An input without colour gives no image.
  LoadedMesh plain;
  plain.mesh = unit_square(2);
  EXPECT_TRUE(rasterise_piece(piece, uv, SurfaceColourSampler(plain), o).image.empty());
}

}  // namespace
}  // namespace qc
