#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fixtures.h"
#include "io/read_mesh.h"
#include "kit/make_kit.h"
#include "kit/working_mesh.h"
#include "seam_checks.h"

namespace qc {
namespace {

LoadedMesh cylinder() { return read_mesh(std::string(QC_EXAMPLES_DIR) + "/cylinder.off"); }

TEST(MakeKit, RunsEveryStageInOrderAndWritesTheWholeKit) {
  const LoadedMesh mesh = cylinder();
  KitOptions o;
  o.size_mm = 100;
  std::vector<std::string> stages;
  std::vector<int> indices;
  o.progress = [&](const KitProgress& p) {
    stages.push_back(p.stage);
    indices.push_back(p.index);
    EXPECT_EQ(p.count, 6);
  };
  Kit kit = make_kit(mesh, o);
  EXPECT_EQ(stages, (std::vector<std::string>{"segment", "seams", "cut", "unfold", "layout"}));
  EXPECT_EQ(indices, (std::vector<int>{1, 2, 3, 4, 5}));
  ASSERT_FALSE(kit.flat.pieces.pieces.empty());
  EXPECT_EQ(kit.layout.pieces.size(), kit.flat.pieces.pieces.size());
  EXPECT_GE(kit.layout.pages, 1);
  // The largest extent prints as size_mm: the cylinder's bounding box at this scale.
  const Vec3 ext = kit.facts.bbox_max - kit.facts.bbox_min;
  EXPECT_NEAR(kit.mm_per_normalised * std::max({ext[0], ext[1], ext[2]}), 100, 1e-9);
  EXPECT_EQ(kit.report["pieces"].size(), kit.flat.pieces.pieces.size());
  // The coverage is measured beside the layout, as add_coverage measures it.
  ASSERT_TRUE(kit.coverage.has_value());
  nlohmann::ordered_json alone;
  EXPECT_EQ(add_coverage(alone, mesh, kit.flat.pieces), kit.coverage->relative);
  EXPECT_EQ(kit.report["coverage"], alone["coverage"]);
  EXPECT_GT(kit.coverage->relative, 0);

  test::TempDir dir;
  const std::string out = dir.path("kit");
  const KitWritten w = write_kit(out, mesh, "cylinder.off", kit, o, 1.0);
  EXPECT_EQ(stages.back(), "write");
  EXPECT_TRUE(w.failed_check.empty()) << w.failed_check;
  EXPECT_GE(w.total_s, 1.0);
  for (const char* f : {"pieces.obj", "page-01.svg", "patterns.pdf", "assembled.obj", "viewer.html",
                        "report.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
    EXPECT_NE(std::find(w.files.begin(), w.files.end(), f), w.files.end()) << f;
  }
  const nlohmann::json report = nlohmann::json::parse(test::slurp(out + "/report.json"));
  EXPECT_TRUE(report.contains("coverage"));
  EXPECT_LT(report["coverage"]["hausdorff_relative"].get<double>(), 0.05);
  EXPECT_EQ(report["coverage"]["hausdorff_relative"].get<double>(), kit.coverage->relative);
  EXPECT_EQ(w.coverage, kit.coverage->relative);
  for (const char* t :
       {"load_and_segment", "seams", "cut", "unfold", "layout", "coverage", "write", "total"})
    EXPECT_TRUE(report["timings_s"].contains(t)) << t;
}

/// Both sides of every seam between two regions have the very same points, and no region was
/// left on its own mesh faces (whose outline no neighbour follows).
void expect_every_seam_glues(const Kit& kit, const std::string& what) {
  for (const std::string& n : kit.pieces.notes)
    EXPECT_EQ(n.find("its own mesh faces are its piece"), std::string::npos) << what << ": " << n;
  test::expect_matching_seams(kit.pieces, kit.seams, what);
}

Kit cut_kit(const LoadedMesh& mesh) {
  KitOptions o;
  o.last_stage = KitStage::cut;
  return make_kit(mesh, o);
}

TEST(MakeKit, ARegionWhoseSeamsRunAcrossItsFacesIsStillCutAlongThemSoThatEveryEdgeGlues) {
  // 40 teeth make 162 facets, more than the automatic mode's 100 proxies, and the narrow facets
  // are under a square centimetre at 150 mm: some regions take in facets of two planes, and
  // their tilted fits meet a root facet's plane inside its faces. That facet's seams enclose
  // less than half its area. Its piece is cut along them all the same: printed on its own
  // faces, its outline would follow mesh chains no neighbour follows.
  test::TempDir dir;
  test::write_off(dir.path("gear.off"), test::gear_prism(40, 0.5));
  const Kit kit = cut_kit(read_mesh(dir.path("gear.off")));
  ASSERT_EQ(static_cast<int>(kit.segmentation.regions.size()), KitOptions{}.segment.max_proxies);
  int kept = 0;
  for (const std::string& n : kit.pieces.notes)
    kept += n.find("kept, so that every edge glues") != std::string::npos;
  EXPECT_GE(kept, 1);
  expect_every_seam_glues(kit, "gear");
}

TEST(MakeKit, ARingNarrowerThanTheScissorsGapJoinsANeighbourAcrossItsCreases) {
  // tests/data/faceted/lowpoly_tower: the 12-facet sphere's lowest ring meets the 10-facet
  // cylinder's top in a flat ring 1 mm wide on paper, bounded by creases all round. Left a
  // region, its seams (the sphere's and the cylinder's fits cut with its plane) crossed each
  // other, no chart fitted it, and its own faces glued to nothing (4.5 % of the outline).
  const Kit kit = cut_kit(read_mesh(std::string(QC_CSG_SET_DIR) + "/../faceted/lowpoly_tower.off"));
  expect_every_seam_glues(kit, "lowpoly tower");
  const double mm2 = kit.mm_per_normalised * kit.mm_per_normalised;
  for (const Region& r : kit.segmentation.regions)
    if (r.proxy.is_plane) {
      EXPECT_GE(r.area * mm2, 100) << "a plane region under 1 cm²";
    }
}

TEST(MakeKit, ATwelveFacetStemIsOneSurfaceWhoseFacetsAllMeetAlike) {
  // tests/data/faceted/lamp: the stem's 12 facets meet at 30°, the crease bound, and the 6-digit
  // coordinates put half of the edges 0.0001° over it. Those counted as creases left one
  // triangle of a facet a region of its own, whose seams with the stem's cylinder ran where no
  // chart could follow them (13 % of the kit's outline glued to nothing).
  const Kit kit = cut_kit(read_mesh(std::string(QC_CSG_SET_DIR) + "/../faceted/lamp.off"));
  expect_every_seam_glues(kit, "lamp");
  for (const Region& r : kit.segmentation.regions)
    EXPECT_GE(r.faces.size(), 2u) << "a one-triangle region: face " << r.faces.front();
}

TEST(MakeKit, ACancelledJobStopsBeforeItsNextStageAndWritesNothing) {
  const LoadedMesh mesh = cylinder();
  KitOptions o;
  std::vector<std::string> stages;
  o.progress = [&](const KitProgress& p) { stages.push_back(p.stage); };
  o.cancelled = [&] { return !stages.empty() && stages.back() == "cut"; };
  EXPECT_THROW(make_kit(mesh, o), CancelledError);
  EXPECT_EQ(stages, (std::vector<std::string>{"segment", "seams", "cut"}));

  // Cancelled once made: write_kit writes no folder.
  o.cancelled = nullptr;
  Kit kit = make_kit(mesh, o);
  o.cancelled = [] { return true; };
  test::TempDir dir;
  EXPECT_THROW(write_kit(dir.path("kit"), mesh, "cylinder.off", kit, o), CancelledError);
  EXPECT_FALSE(std::filesystem::exists(dir.path("kit")));
}

TEST(MakeKit, AMeshOverTheSimplificationBoundIsMadeFromASimplifiedCopyMeasuredAgainstTheInput) {
  test::TempDir dir;
  const std::string path = dir.path("sphere.off");
  // 15 360 faces, each of the sphere's 960 split in sixteen in its plane.
  test::write_off(path, test::split_in_four(test::split_in_four(test::uv_sphere(1.0, 16, 32))));
  const LoadedMesh mesh = read_mesh(path);
  ASSERT_EQ(mesh.mesh.F.size(), 15360u);
  KitOptions o;
  o.size_mm = 100;
  o.simplify_above = 10000;
  o.simplify_faces = 2000;
  Kit kit = make_kit(mesh, o);
  ASSERT_TRUE(kit.working.has_value());
  const std::size_t faces = kit.working->loaded.mesh.F.size();
  EXPECT_LE(faces, 2000u);
  EXPECT_GE(faces, 1990u);  // the planes' points go at no error: it stops at the target
  int segmented = 0;
  for (const Region& r : kit.segmentation.regions) segmented += static_cast<int>(r.faces.size());
  EXPECT_EQ(segmented, static_cast<int>(faces));
  const KitWritten w = write_kit(dir.path("kit"), mesh, path, kit, o, 0.0);
  EXPECT_TRUE(w.failed_check.empty()) << w.failed_check;
  const nlohmann::json report = nlohmann::json::parse(test::slurp(dir.path("kit/report.json")));
  // "input" is the mesh read (what evaluate compares), "simplified" what the stages used.
  EXPECT_EQ(report["input"]["faces"].get<int>(), 15360);
  EXPECT_EQ(report["simplified"]["faces"].get<std::size_t>(), faces);
  EXPECT_EQ(report["simplified"]["input_faces"].get<int>(), 15360);
  EXPECT_LT(report["simplified"]["largest_error_mm"].get<double>(), 1e-4);
  EXPECT_LT(report["coverage"]["hausdorff_relative"].get<double>(), 0.05);
  // Not above the bound, or with the bound at 0: the mesh itself.
  o.simplify_above = 0;
  o.last_stage = KitStage::segment;
  EXPECT_FALSE(make_kit(mesh, o).working.has_value());
  o.simplify_above = 20000;
  EXPECT_FALSE(make_kit(mesh, o).working.has_value());
}

TEST(WorkingMesh, CornersKeepTheirTextureCoordinatesAndGroupBoundariesStay) {
  // A flat 40 × 40 grid in two groups (y below or above 0.5) whose texture is split at x = 0.5:
  // the right half's coordinates are its points shifted by 1 in u.
  LoadedMesh in;
  const int n = 40;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) in.mesh.V.push_back({double(i) / n, double(j) / n, 0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, d = a + n + 1, e = d + 1;
      for (const Tri& t : {Tri{a, b, e}, Tri{a, e, d}}) {
        in.mesh.F.push_back(t);
        const double shift = i >= n / 2 ? 1.0 : 0.0;
        std::array<Vec2, 3> uv;
        for (int k = 0; k < 3; ++k) uv[k] = {in.mesh.V[t[k]][0] + shift, in.mesh.V[t[k]][1]};
        in.colour.face_uv.push_back(uv);
        in.face_group.push_back(j >= n / 2);
      }
    }
  in.group_names = {"lower", "upper"};
  SimplifyOptions o;
  o.target_faces = 50;
  o.max_error = 1e-9;
  const WorkingMesh w = simplified_loaded_mesh(in, {}, o);
  const Mesh& m = w.loaded.mesh;
  EXPECT_LT(m.F.size(), in.mesh.F.size() / 4);
  ASSERT_EQ(w.loaded.colour.face_uv.size(), m.F.size());
  ASSERT_EQ(w.loaded.face_group.size(), m.F.size());
  EXPECT_EQ(w.loaded.group_names, in.group_names);
  for (std::size_t f = 0; f < m.F.size(); ++f) {
    const Tri& g = in.mesh.F[w.face_of[f]];
    const bool right = in.mesh.V[g[0]][0] + in.mesh.V[g[1]][0] + in.mesh.V[g[2]][0] > 1.5;
    Vec3 centre{0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = m.V[m.F[f][k]];
      centre = centre + (1.0 / 3) * p;
      EXPECT_DOUBLE_EQ(w.loaded.colour.face_uv[f][k][0], p[0] + (right ? 1.0 : 0.0)) << f;
      EXPECT_DOUBLE_EQ(w.loaded.colour.face_uv[f][k][1], p[1]) << f;
    }
    // Each face stays on its side of the seam and in its group.
    EXPECT_EQ(centre[0] > 0.5, right) << f;
    EXPECT_EQ(w.loaded.face_group[f], centre[1] > 0.5 ? 1 : 0) << f;
  }
}

}  // namespace
}  // namespace qc
