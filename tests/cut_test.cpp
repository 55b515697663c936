// Pieces: every region cut by the thesis's rules into disks that lie on their quadrics and whose
// seam edges match their neighbours' exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

#include "cgal/triangulate_domain.h"
#include "core/deadline.h"
#include "core/errors.h"
#include "cut/cut_pieces.h"
#include "cut/discrete_chart.h"
#include "cut/piece_split.h"
#include "cut/remove_folds.h"
#include "cut/stretch_rules.h"
#include "fixtures.h"
#include "io/read_mesh.h"
#include "mesh/mesh_distance.h"
#include "mesh/mesh_facts.h"
#include "mesh/triangle_grid.h"
#include "quadric/chart.h"
#include "quadric/moments.h"
#include "quadric/project.h"
#include "seam_checks.h"
#include "seams/seam_curves.h"
#include "seams/seams.h"
#include "segment/segmentation.h"

namespace qc {
namespace {

constexpr double kPi = std::numbers::pi;

struct CutRun {
  Mesh mesh;  // normalised
  Normalization norm;
  Segmentation seg;
  SeamNetwork net;
  PieceSet pieces;
};

CutRun run_pipeline(Mesh mesh, const CutOptions& options = {}, int proxies = 0) {
  CutRun r;
  r.norm = normalize_mesh(mesh);
  r.mesh = std::move(mesh);
  const MeshFacts facts = compute_mesh_facts(r.mesh);
  const auto moments = face_moments(r.mesh);
  SegmentOptions so;
  so.proxies = proxies;
  r.seg = segment_quadrics(r.mesh, facts, moments, so);
  r.net = compute_seams(r.mesh, facts, moments, r.seg);
  r.pieces = cut_pieces(r.mesh, r.seg, r.net, options);
  return r;
}

CutRun run_file(const std::string& path, const CutOptions& options = {}) {
  LoadedMesh lm = read_mesh(path);
  CutRun r;
  r.norm = lm.normalization;
  r.mesh = lm.mesh;
  const MeshFacts facts = compute_mesh_facts(r.mesh);
  const auto moments = face_moments(r.mesh);
  r.seg = segment_quadrics(r.mesh, facts, moments, SegmentOptions{});
  r.net = compute_seams(r.mesh, facts, moments, r.seg);
  r.pieces = cut_pieces(r.mesh, r.seg, r.net, options);
  return r;
}

/// χ = V − E + F and the number of boundary loops, counted from the triangles alone.
void expect_disk(const Piece& p, const std::string& what) {
  std::set<std::pair<int, int>> directed;
  for (const Tri& t : p.mesh.F)
    for (int k = 0; k < 3; ++k) directed.insert({t[k], t[(k + 1) % 3]});
  std::map<int, int> next;
  long long boundary = 0;
  for (const auto& [a, b] : directed)
    if (!directed.count({b, a})) ++boundary, next[a] = b;
  const long long E = (3 * static_cast<long long>(p.mesh.F.size()) + boundary) / 2;
  const long long chi =
      static_cast<long long>(p.mesh.V.size()) - E + static_cast<long long>(p.mesh.F.size());
  EXPECT_EQ(chi, 1) << what;
  // One loop: following `next` from any boundary vertex visits every boundary edge.
  ASSERT_FALSE(next.empty()) << what;
  int v = next.begin()->first;
  long long steps = 0;
  do {
    v = next[v];
    ++steps;
  } while (v != next.begin()->first && steps <= boundary);
  EXPECT_EQ(steps, boundary) << what;
  EXPECT_EQ(p.boundary.size(), 1u) << what;
  EXPECT_TRUE(p.notes.empty()) << what;
}

/// Every vertex not on a seam lies on the piece's quadric; seam vertices are the seam's points.
void expect_on_quadrics(const CutRun& r, double tol, const std::string& what) {
  for (const Piece& p : r.pieces.pieces) {
    std::set<int> on_seam;
    for (const auto& loop : p.boundary)
      for (const PieceEdge& e : loop)
        if (e.kind != EdgeKind::cut) on_seam.insert(e.from), on_seam.insert(e.to);
    double worst = 0;
    for (std::size_t i = 0; i < p.mesh.V.size(); ++i) {
      const double d = distance(p.mesh.V[i], project_to_quadric(p.surface, p.mesh.V[i]));
      if (!on_seam.count(static_cast<int>(i))) worst = std::max(worst, d);
    }
    EXPECT_LE(worst, tol) << what << " piece of region " << p.region;
  }
}

/// Both sides of every seam between two regions have the very same vertex positions.
void expect_matching_seams(const CutRun& r, const std::string& what) {
  test::expect_matching_seams(r.pieces, r.net, what);
}

int count_rule(const PieceSet& ps, const std::string& rule) {
  int n = 0;
  for (const CutLine& c : ps.cuts) n += c.rule == rule;
  return n;
}

TEST(Cut, EllipsoidBecomesOnePieceWithTwelveJoinedGores) {
  Mesh m = test::uv_sphere(1.0, 60, 120);
  for (Vec3& v : m.V) v = {3 * v[0], 2 * v[1], 1.4 * v[2]};
  const CutRun r = run_pipeline(m);
  ASSERT_EQ(r.seg.regions.size(), 1u);
  ASSERT_EQ(r.pieces.pieces.size(), 1u);
  EXPECT_EQ(r.pieces.pieces[0].surface.type, QuadricType::ellipsoid);
  EXPECT_EQ(count_rule(r.pieces, "gore"), 12);
  EXPECT_EQ(r.pieces.cuts.size(), 12u);
  for (const CutLine& c : r.pieces.cuts) EXPECT_EQ(c.pieces, (std::array<int, 2>{0, 0}));
  expect_disk(r.pieces.pieces[0], "ellipsoid");
  expect_on_quadrics(r, 1e-9, "ellipsoid");
  // The gores are 30° apart and the bridge keeps 10 % of each meridian.
  std::set<double> us;
  for (const CutLine& c : r.pieces.cuts) us.insert(std::round(c.parameter * 180 / kPi));
  EXPECT_EQ(us, (std::set<double>{-180, -150, -120, -90, -60, -30, 0, 30, 60, 90, 120, 150}));
}

TEST(Cut, CylinderBandGetsExactlyOneCut) {
  const CutRun r = run_pipeline(test::open_cylinder(1.0, 3.0, 30, 96));
  ASSERT_EQ(r.seg.regions.size(), 1u);
  ASSERT_EQ(r.pieces.pieces.size(), 1u);
  EXPECT_EQ(r.pieces.pieces[0].surface.type, QuadricType::elliptic_cylinder);
  ASSERT_EQ(r.pieces.cuts.size(), 1u);
  EXPECT_EQ(r.pieces.cuts[0].rule, "band");
  EXPECT_EQ(r.pieces.cuts[0].pieces, (std::array<int, 2>{0, 0}));
  // The shortest ruling: the band's height.
  // (Its ends snap to the nearest seam points of the two border loops: a small kink.)
  EXPECT_NEAR(r.norm.length_to_input(r.pieces.cuts[0].length), 3.0, 0.01);
  expect_disk(r.pieces.pieces[0], "cylinder");
  expect_on_quadrics(r, 1e-9, "cylinder");
  // Both border loops are mesh border: every non-cut boundary edge says so.
  for (const PieceEdge& e : r.pieces.pieces[0].boundary[0]) EXPECT_NE(e.kind, EdgeKind::seam);
}

TEST(Cut, HyperboloidBandGetsNHLevelCuts) {
  // x² + y² − z²/c² = 1 for |z| ≤ 2, c = 1.5: an open band.
  const double c = 1.5;
  Mesh m;
  const int rings = 60, seg = 120;
  for (int i = 0; i <= rings; ++i) {
    const double z = -2 + 4.0 * i / rings, rho = std::sqrt(1 + z * z / (c * c));
    for (int j = 0; j < seg; ++j)
      m.V.push_back({rho * std::cos(2 * kPi * j / seg), rho * std::sin(2 * kPi * j / seg), z});
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < seg; ++j) {
      const int a = i * seg + j, b = i * seg + (j + 1) % seg, d = (i + 1) * seg + j,
                e = (i + 1) * seg + (j + 1) % seg;
      m.F.push_back({a, b, e});
      m.F.push_back({a, e, d});
    }
  // H: the meridian's length from z = −2 to 2, in normalised units.
  double H = 0;
  for (int i = 0; i < 4000; ++i) {
    auto rho = [&](double z) { return std::sqrt(1 + z * z / (c * c)); };
    const double z0 = -2 + 4.0 * i / 4000, z1 = -2 + 4.0 * (i + 1) / 4000;
    H += std::hypot(z1 - z0, rho(z1) - rho(z0));
  }
  Mesh probe = m;
  const double diag_scale = normalize_mesh(probe).scale;
  H *= diag_scale;
  CutOptions o;
  o.min_vspacing = H / 2.5;  // N_H = 2: the largest integer with δ_vs · N_H < H
  const CutRun r = run_pipeline(m, o);
  ASSERT_EQ(r.seg.regions.size(), 1u);
  EXPECT_EQ(r.net.surfaces[0].type, QuadricType::hyperboloid1);
  EXPECT_EQ(count_rule(r.pieces, "level"), 2);
  // Two level cuts make three rings, each opened by the band cut.
  ASSERT_EQ(r.pieces.pieces.size(), 3u);
  EXPECT_EQ(count_rule(r.pieces, "band"), 3);
  for (const Piece& p : r.pieces.pieces) expect_disk(p, "hyperboloid ring");
  expect_on_quadrics(r, 1e-9, "hyperboloid");
  // Three rings evenly spaced in v = asinh(z / c).
  for (const Piece& p : r.pieces.pieces) {
    double lo = 1e9, hi = -1e9;
    for (const Vec3& v : p.mesh.V)
      lo = std::min(lo, r.norm.to_input(v)[2]), hi = std::max(hi, r.norm.to_input(v)[2]);
    EXPECT_NEAR(std::asinh(hi / c) - std::asinh(lo / c), 2 * std::asinh(2 / c) / 3, 0.02);
  }
}

TEST(Cut, SmallerGoreAngleMakesMoreGores) {
  const CutRun r = run_pipeline(test::uv_sphere(1.0, 40, 80), [] {
    CutOptions o;
    o.gore_angle = 45;
    return o;
  }());
  ASSERT_EQ(r.pieces.pieces.size(), 1u);
  EXPECT_EQ(count_rule(r.pieces, "gore"), 8);
  expect_disk(r.pieces.pieces[0], "sphere");
}

TEST(Cut, BundledCsgModelsGiveDisksOnTheirQuadricsWithMatchingSeams) {
  for (const char* name : {"pawn.stl", "tower.stl", "bottle.stl", "rocket.stl"}) {
    const CutRun r = run_file(std::string(QC_EXAMPLES_DIR) + "/" + name);
    ASSERT_FALSE(r.pieces.pieces.empty()) << name;
    for (const Piece& p : r.pieces.pieces) expect_disk(p, name);
    expect_on_quadrics(r, 1e-9, name);
    expect_matching_seams(r, name);
    // Cut edges: both sides of every cut are found on the pieces, and have equal length.
    std::map<int, std::array<double, 2>> len;
    for (const Piece& p : r.pieces.pieces)
      for (const PieceEdge& e : p.boundary[0])
        if (e.kind == EdgeKind::cut)
          len[e.id][e.side] += distance(p.mesh.V[e.from], p.mesh.V[e.to]);
    EXPECT_EQ(len.size(), r.pieces.cuts.size()) << name;
    for (const auto& [id, l] : len) EXPECT_NEAR(l[0], l[1], 1e-12) << name << " cut " << id;
  }
}

TEST(Cut, SharedCsgModelsAreCoveredWithin1PercentOfTheDiagonal) {
  const std::filesystem::path dir = std::filesystem::path(QC_SHARED_MESHES_DIR) / "scad";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no shared mesh folder";
  for (const char* name : {"capsule.stl", "capsule_csg.stl", "ellipsoid.stl", "snowman.stl",
                           "tower.stl", "pawn.stl"}) {
    const CutRun r = run_file((dir / name).string());
    const Mesh all = merged_pieces(r.pieces.pieces);
    for (const Piece& p : r.pieces.pieces) expect_disk(p, name);
    expect_matching_seams(r, name);
    const double h = std::max(sampled_hausdorff(all, r.mesh, 0.004, 0.1),
                              sampled_hausdorff(r.mesh, all, 0.004, 0.1));
    EXPECT_LE(h, 0.01) << name;  // the mesh is normalised: diagonal 1
  }
}

TEST(Cut, APlatesRoundHolesStayHolesOfItsPlanePieces) {
  // tests/data/csg/bracket.scad: a 60 × 40 × 6 plate with two through holes of radius 3 at
  // (8, 8) and (8, 32), and a bore of radius 4 at (45, 20). A hole 3 % of the diagonal wide
  // lies all within the chart's component filter distance of the plate around it: the plate's
  // faces must not fill it, nor must the plate go to a discrete chart that folds over it.
  const CutRun r = run_file(std::string(QC_CSG_SET_DIR) + "/bracket.off");
  for (const std::string& n : r.pieces.notes)
    EXPECT_EQ(n.find("discrete chart"), std::string::npos) << n;
  int plane_pieces = 0;
  for (const Piece& p : r.pieces.pieces) {
    if (p.surface.type != QuadricType::plane) continue;
    ++plane_pieces;
    expect_disk(p, "plane piece of region " + std::to_string(p.region));
    Vec3 sum{0, 0, 0};
    std::vector<Vec3> normals;
    for (const Tri& t : p.mesh.F) {
      normals.push_back(cross(p.mesh.V[t[1]] - p.mesh.V[t[0]], p.mesh.V[t[2]] - p.mesh.V[t[0]]));
      sum = sum + normals.back();
    }
    int against = 0, in_hole = 0;
    for (const Vec3& n : normals) against += dot(n, sum) < 0;
    EXPECT_EQ(against, 0) << "region " << p.region << ": triangles folded over the others";
    for (const Tri& t : p.mesh.F) {
      const Vec3 c =
          r.norm.to_input((1.0 / 3) * (p.mesh.V[t[0]] + p.mesh.V[t[1]] + p.mesh.V[t[2]]));
      for (const auto& [x, y, radius] : {std::array<double, 3>{8, 8, 3}, {8, 32, 3}, {45, 20, 4}})
        in_hole += std::hypot(c[0] - x, c[1] - y) < radius - 0.1;
    }
    EXPECT_EQ(in_hole, 0) << "region " << p.region << ": triangles inside a hole";
  }
  EXPECT_GE(plane_pieces, 8);  // the plate's six faces, the boss's top, the rod's end
}

TEST(Cut, TorusIsCutIntoDisksOnItsQuadricsOrItsFacesThatCoverIt) {
  // About 50 000 faces: the outer half becomes an oblate ellipsoid band, whose chart past the
  // pole folds back onto the band; that fold must not be taken for part of the region.
  const CutRun r = run_pipeline(test::torus(1.0, 0.35, 274, 91));
  const Mesh all = merged_pieces(r.pieces.pieces);
  bool band = false;
  for (const Piece& p : r.pieces.pieces) {
    expect_disk(p, "torus");
    band |= p.surface.type == QuadricType::ellipsoid;
  }
  EXPECT_TRUE(band);
  // A region whose quadric strays more than the surface tolerance's band from the torus is cut
  // in a discrete chart of its faces instead; every other piece lies on its quadric.
  std::set<int> discrete;
  for (const std::string& n : r.pieces.notes) {
    EXPECT_EQ(n.find("projection"), std::string::npos) << n;
    EXPECT_EQ(n.find("no chart fits"), std::string::npos) << n;
    if (n.find("discrete chart of its own mesh faces") != std::string::npos)
      discrete.insert(std::stoi(n.substr(7)));
  }
  CutRun on_quadrics = r;
  std::erase_if(on_quadrics.pieces.pieces,
                [&](const Piece& p) { return discrete.count(p.region) > 0; });
  EXPECT_FALSE(on_quadrics.pieces.pieces.empty());
  expect_on_quadrics(on_quadrics, 1e-9, "torus");
  expect_matching_seams(r, "torus");
  // Every part of the torus has a piece near it, and no piece strays from it by more than the
  // seams may (SeamOptions::max_distance) plus the surface tolerance's band.
  EXPECT_LE(sampled_hausdorff(r.mesh, all, 0.004, 0.1), 0.01);
  EXPECT_LE(sampled_hausdorff(all, r.mesh, 0.004, 0.1), 0.0175);
}

/// The piece of a whole closed mesh, cut open along cone_cut_tree.
Piece opened(const Mesh& m) {
  Piece p;
  p.mesh = m;
  p.uv.assign(m.V.size(), Vec2{0, 0});
  const std::vector<int> walk = cone_cut_tree(m);
  std::vector<Piece> parts = split_piece(p, walk, 0);
  EXPECT_EQ(parts.size(), 1u);
  return parts.empty() ? Piece{} : parts[0];
}

TEST(Cut, ClosedFacetedSolidsOpenToDisksThroughAllTheirCorners) {
  Mesh tetra;
  tetra.V = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.F = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  const Piece t = opened(tetra);
  expect_disk(t, "tetrahedron");
  // Cut through all four corners: every vertex is on the outline, which unfolds without stretch.
  EXPECT_EQ(t.mesh.V.size(), 6u);  // a spanning tree of 3 edges: 2·3 boundary edges
  const Piece c = opened(test::unit_cube());
  expect_disk(c, "cube");
  EXPECT_EQ(c.mesh.V.size(), 14u);  // 7 tree edges through the 8 corners: 14 boundary vertices
  // A smooth closed mesh has no sharp cone: one slit of at least two edges.
  const Piece s = opened(test::uv_sphere(1, 12, 24));
  expect_disk(s, "sphere");
  EXPECT_GE(s.boundary[0].size(), 4u);
}

TEST(Cut, AClosedRegionBecomesADiskPieceThatUnfolds) {
  // Disjoint small tetrahedra, each a region of its own: every one is cut open (rule "disk").
  Mesh m;
  for (int i = 0; i < 3; ++i) {
    const int b = static_cast<int>(m.V.size());
    const Vec3 o{3.0 * i, 0, 0};
    m.V.push_back(o), m.V.push_back(o + Vec3{1, 0, 0}), m.V.push_back(o + Vec3{0, 1, 0}),
        m.V.push_back(o + Vec3{0, 0, 1});
    m.F.push_back({b, b + 2, b + 1}), m.F.push_back({b, b + 1, b + 3}),
        m.F.push_back({b, b + 3, b + 2}), m.F.push_back({b + 1, b + 2, b + 3});
  }
  const CutRun r = run_pipeline(m, {}, 3);  // three regions: one a solid
  ASSERT_EQ(r.seg.regions.size(), 3u);
  int disk_cuts = 0;
  for (const CutLine& c : r.pieces.cuts) disk_cuts += c.rule == "disk";
  EXPECT_GE(disk_cuts, 1);
  for (const Piece& p : r.pieces.pieces)
    expect_disk(p, "piece of region " + std::to_string(p.region));
}

TEST(Cut, TheTriangleBudgetRefusesAnEdgeLengthThatWouldMakeTooManyTriangles) {
  Mesh sphere = test::uv_sphere(1, 12, 24);
  normalize_mesh(sphere);
  const double at_1cm = estimated_piece_triangles(sphere, 0.01);
  EXPECT_GT(at_1cm, 5e4);  // about 10 A / h², A ≈ π/3 for a sphere of diagonal 1
  EXPECT_LT(at_1cm, 2e5);
  CutOptions o;
  EXPECT_NO_THROW(check_triangle_budget(sphere, o));
  o.edge_length = 1e-4;
  try {
    check_triangle_budget(sphere, o);
    ADD_FAILURE() << "no refusal";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("least edge length"), std::string::npos) << e.what();
  }
}

TEST(DiscreteChart, SeamPointsArePlacedAlongTheirChainInOrder) {
  // A chain of four unit edges along x; points beside it (0.1 off), two of them at one place.
  const std::vector<Vec3> chain{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  const std::vector<Vec3> points{
      {0, 0, 0}, {0.5, 0.1, 0}, {1.5, -0.1, 0}, {1.5, 0.1, 0}, {3.25, 0.1, 0}};
  const std::vector<ChainPosition> at = positions_on_chain(chain, points);
  ASSERT_EQ(at.size(), points.size());
  EXPECT_EQ(at[0].edge, 0);
  EXPECT_EQ(at[0].t, 0);
  EXPECT_EQ(at[1].edge, 0);
  EXPECT_NEAR(at[1].t, 0.5, 1e-12);
  EXPECT_EQ(at[2].edge, 1);
  EXPECT_NEAR(at[2].t, 0.5, 1e-12);
  EXPECT_GT(at[3].at(), at[2].at());  // the same place: spread, still in order
  EXPECT_NEAR(at[3].at(), 1.5, 1e-3);
  EXPECT_EQ(at[4].edge, 3);
  EXPECT_NEAR(at[4].t, 0.25, 1e-12);
}

/// A bumpy sheet (no quadric fits it well) in a few regions.
CutRun bumpy_sheet(int proxies) {
  Mesh m;
  const int n = 40;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = 2.0 * i / n - 1, y = 2.0 * j / n - 1;
      m.V.push_back({x, y, 0.25 * std::sin(3 * x) * std::cos(2.5 * y) + 0.15 * x * y});
    }
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return run_pipeline(std::move(m), {}, proxies);
}

TEST(DiscreteChart, EveryRegionOfABumpySheetGetsADiskThatGluesToItsNeighboursExactly) {
  CutRun r = bumpy_sheet(5);
  ASSERT_EQ(r.seg.regions.size(), 5u);
  PieceSet all;
  for (int g = 0; g < static_cast<int>(r.seg.regions.size()); ++g) {
    const PieceSet ps = discrete_chart_pieces(r.mesh, r.seg, r.net, g, CutOptions{});
    ASSERT_EQ(ps.pieces.size(), 1u)
        << "region " << g << ": " << (ps.notes.empty() ? "" : ps.notes.back());
    EXPECT_TRUE(glues_exactly(ps, r.net.graph, g)) << "region " << g;
    expect_disk(ps.pieces[0], "region " + std::to_string(g));
    double area = 0;
    for (const Tri& t : ps.pieces[0].mesh.F) {
      const Mesh& pm = ps.pieces[0].mesh;
      area += 0.5 * norm(cross(pm.V[t[1]] - pm.V[t[0]], pm.V[t[2]] - pm.V[t[0]]));
    }
    EXPECT_NEAR(area, r.seg.regions[g].area, 0.1 * r.seg.regions[g].area) << "region " << g;
    all.pieces.push_back(ps.pieces[0]);
  }
  // Both sides of every seam: the same points.
  r.pieces = all;
  expect_matching_seams(r, "bumpy sheet");
  // And the whole cut keeps no region on its own facets and glues every region.
  for (int g = 0; g < static_cast<int>(r.seg.regions.size()); ++g) {
    PieceSet mine;
    for (const Piece& p : r.pieces.pieces)
      if (p.region == g) mine.pieces.push_back(p);
    EXPECT_TRUE(glues_exactly(mine, r.net.graph, g));
  }
  const PieceSet cut = cut_pieces(r.mesh, r.seg, r.net, CutOptions{});
  for (const std::string& note : cut.notes)
    EXPECT_EQ(note.find("flat-faceted"), std::string::npos) << note;
}

TEST(DiscreteChart, ARegionWhoseChartsLayItOverItselfIsChartedInPartsThatGlue) {
  // The CGAL data set's mushroom (an open cap on a stem): one of its regions maps over itself
  // by LSCM and by ARAP from Tutte's embedding; Tutte's embedding alone squeezed it into a piece
  // that flattened stretched 3.4 times. Divided, each part charts by LSCM.
  const CutRun r = run_file(std::string(QC_EXAMPLES_DIR) + "/mushroom.off");
  int divided = 0;
  for (int g = 0; g < static_cast<int>(r.seg.regions.size()); ++g) {
    const PieceSet ps = discrete_chart_pieces(r.mesh, r.seg, r.net, g, CutOptions{});
    if (count_rule(ps, "chart") == 0) continue;
    ++divided;
    const std::string what = "region " + std::to_string(g);
    ASSERT_FALSE(ps.notes.empty()) << what;
    EXPECT_NE(ps.notes.back().find("in parts"), std::string::npos) << ps.notes.back();
    // Each division adds a piece; each dividing cut has a different piece on either side.
    EXPECT_EQ(static_cast<int>(ps.pieces.size()),
              1 + count_rule(ps, "chart") + count_rule(ps, "level"))
        << what;
    for (const CutLine& c : ps.cuts) {
      if (c.rule != "chart") continue;
      EXPECT_GE(c.pieces[0], 0) << what;
      EXPECT_GE(c.pieces[1], 0) << what;
      EXPECT_NE(c.pieces[0], c.pieces[1]) << what;
      EXPECT_GT(c.length, 0) << what;
    }
    EXPECT_TRUE(glues_exactly(ps, r.net.graph, g)) << what;
    double area = 0;
    for (const Piece& p : ps.pieces) {
      expect_disk(p, what);
      for (const Tri& t : p.mesh.F)
        area += 0.5 * norm(cross(p.mesh.V[t[1]] - p.mesh.V[t[0]], p.mesh.V[t[2]] - p.mesh.V[t[0]]));
    }
    EXPECT_NEAR(area, r.seg.regions[g].area, 0.1 * r.seg.regions[g].area) << what;
  }
  EXPECT_GE(divided, 1);
}

TEST(TriangulateDomain, RefinementStopsAtTheDeadline) {
  // A unit square with a boundary point every 0.01 (the mesher never splits the boundary).
  cgal::Domain d;
  const int n = 100;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / n;
      const Vec2 p = side == 0   ? Vec2{t, 0}
                     : side == 1 ? Vec2{1, t}
                     : side == 2 ? Vec2{1 - t, 1}
                                 : Vec2{0, 1 - t};
      d.points.push_back(p);
    }
  for (int i = 0; i < 4 * n; ++i) {
    d.segments.push_back({i, (i + 1) % (4 * n)});
    d.is_boundary.push_back(1);
  }
  cgal::RefineCriteria c;
  c.max_edge = 0.005;  // tens of thousands of refinement steps
  const auto lift = [](const Vec2& p) { return Vec3{p[0], p[1], 0}; };
  set_time_limit(1e-9);
  EXPECT_THROW(cgal::triangulate_domain(d, lift, c), TimeLimitError);
  set_time_limit(0);
  c.max_edge = 0.05;
  EXPECT_GT(cgal::triangulate_domain(d, lift, c).triangles.size(), 800u);
}

TEST(MeshDistance, SampledHausdorffOfTwoParallelSquares) {
  Mesh a, b;
  a.V = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  a.F = {{0, 1, 2}, {0, 2, 3}};
  b = a;
  for (Vec3& v : b.V) v[2] = 0.25;
  EXPECT_NEAR(sampled_hausdorff(a, b, 0.1, 1.0), 0.25, 1e-12);
  // A smaller square inside: from the big one the farthest point is a corner.
  Mesh c;
  c.V = {{0.25, 0.25, 0}, {0.75, 0.25, 0}, {0.75, 0.75, 0}, {0.25, 0.75, 0}};
  c.F = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_NEAR(sampled_hausdorff(a, c, 0.05, 1.0), std::sqrt(2 * 0.25 * 0.25), 1e-12);
  EXPECT_NEAR(sampled_hausdorff(c, a, 0.05, 1.0), 0.0, 1e-12);
  EXPECT_NEAR(sampled_hausdorff(a, b, 0.1, 0.1), 0.1, 1e-12);  // capped at the search radius
  // Where: the big square's first corner in vertex order, (0, 0, 0) (all four are as far).
  const FarthestSample at = sampled_farthest(a, c, 0.05, 1.0);
  EXPECT_NEAR(at.distance, std::sqrt(2 * 0.25 * 0.25), 1e-12);
  EXPECT_EQ(at.point, (Vec3{0, 0, 0}));
  // One corner pulled up: the farthest sample is that corner.
  Mesh d = a;
  d.V[2][2] = 0.5;
  const FarthestSample up = sampled_farthest(d, a, 0.05, 1.0);
  EXPECT_NEAR(up.distance, 0.5, 1e-12);
  EXPECT_EQ(up.point, d.V[2]);
}

}  // namespace
}  // namespace qc

namespace qc {

namespace {

/// A flat n × n grid of unit squares in z = 0, each split into two triangles, as one piece whose
/// boundary is one seam loop.
Piece flat_grid_piece(int n) {
  Piece p;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      p.mesh.V.push_back({double(i), double(j), 0}), p.uv.push_back({double(i), double(j)});
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      p.mesh.F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      p.mesh.F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  p.boundary = labelled_boundary(p.mesh.F, [](int, int) {
    PieceEdge e;
    e.kind = EdgeKind::seam;
    e.id = 0;
    return e;
  });
  return p;
}

int folded_edges(const Piece& p) {
  std::map<std::pair<int, int>, std::vector<Vec3>> normals;
  for (const Tri& t : p.mesh.F) {
    const Vec3 n = cross(p.mesh.V[t[1]] - p.mesh.V[t[0]], p.mesh.V[t[2]] - p.mesh.V[t[0]]);
    for (int k = 0; k < 3; ++k)
      normals[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}].push_back(n);
  }
  int folded = 0;
  for (const auto& [e, ns] : normals) folded += ns.size() == 2 && dot(ns[0], ns[1]) < 0;
  return folded;
}

}  // namespace

TEST(RemoveFolds, AVertexPulledAcrossItsNeighboursGoesBackAndTheBoundaryStays) {
  Piece p = flat_grid_piece(4);
  const Piece before = p;
  // Vertex (2, 2) pulled past (3, 2): its fan folds over its neighbours.
  const int v = 2 * 5 + 2;
  p.mesh.V[v] = {3.6, 2.3, 0.05};
  ASSERT_GT(folded_edges(p), 0);
  const FoldRepair r = remove_folds(p);
  EXPECT_GT(r.folded_before, 0);
  EXPECT_EQ(r.folded_after, 0);
  EXPECT_EQ(folded_edges(p), 0);
  for (const Tri& t : p.mesh.F)  // every triangle faces up again
    EXPECT_GT(cross(p.mesh.V[t[1]] - p.mesh.V[t[0]], p.mesh.V[t[2]] - p.mesh.V[t[0]])[2], 0);
  for (const auto& loop : before.boundary)
    for (const PieceEdge& e : loop) EXPECT_EQ(p.mesh.V[e.from], before.mesh.V[e.from]);
  EXPECT_EQ(p.mesh.V.size(), before.mesh.V.size());
  EXPECT_EQ(p.mesh.F.size(), before.mesh.F.size());
}

TEST(RemoveFolds, AThinTriangleAtTheBoundaryBecomesTwoFullerOnesByAFlip) {
  // Three boundary points nearly in line at y = 0 and one point above: the triangle on the three
  // is a needle; flipping its long edge gives two triangles that use the point above.
  Piece p;
  p.mesh.V = {{0, 0, 0}, {1, 0.02, 0}, {2, 0, 0}, {1, 1, 0}};
  p.mesh.F = {{0, 1, 2}, {0, 2, 3}};
  p.boundary = labelled_boundary(p.mesh.F, [](int, int) {
    PieceEdge e;
    e.kind = EdgeKind::seam;
    return e;
  });
  // Mirror the needle so that it faces the same way as its neighbour (counter-clockwise from +z).
  p.mesh.V[1] = {1, -0.02, 0};
  const FoldRepair r = remove_folds(p);
  EXPECT_EQ(r.delaunay_flips, 1);
  std::set<std::pair<int, int>> edges;
  for (const Tri& t : p.mesh.F)
    for (int k = 0; k < 3; ++k)
      edges.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
  EXPECT_TRUE(edges.count({1, 3}));
  EXPECT_FALSE(edges.count({0, 2}));
  for (const Tri& t : p.mesh.F)
    EXPECT_GT(cross(p.mesh.V[t[1]] - p.mesh.V[t[0]], p.mesh.V[t[2]] - p.mesh.V[t[0]])[2], 0);
}

TEST(RemoveFolds, ARealCreaseOfAPieceIsNotFlattenedByAFlip) {
  // Two triangles meeting at a right-angled ridge are no fold: nothing changes.
  Piece p;
  p.mesh.V = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, 0, -1}};
  p.mesh.F = {{0, 1, 2}, {1, 0, 3}};
  p.boundary = labelled_boundary(p.mesh.F, [](int, int) {
    PieceEdge e;
    e.kind = EdgeKind::seam;
    return e;
  });
  const Piece before = p;
  const FoldRepair r = remove_folds(p);
  EXPECT_EQ(r.folded_before, 0);
  EXPECT_EQ(r.delaunay_flips, 0);
  EXPECT_EQ(p.mesh.F, before.mesh.F);
}

}  // namespace qc

namespace qc {
namespace {

/// Points (u, v) over a grid of the chart's box.
std::vector<Vec2> uv_grid(double u0, double u1, double v0, double v1, int n = 40) {
  std::vector<Vec2> uv;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) uv.push_back({u0 + (u1 - u0) * i / n, v0 + (v1 - v0) * j / n});
  return uv;
}

CanonicalQuadric canonical(QuadricType t, std::vector<double> axes) {
  CanonicalQuadric q;
  q.type = t;
  q.axes = std::move(axes);
  q.rotation = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  return q;
}

TEST(StretchRules, ASpheresGoresAreAsManyAsTheStripBoundAsks) {
  // A whole sphere: the widest gore is at the equator, (2π / n) R wide, straining K w² / 8 =
  // (2π / n)² / 8 at any radius.
  for (double r : {0.1, 1.0, 30.0}) {
    const CanonicalQuadric q = canonical(QuadricType::ellipsoid, {r, r, r});
    const std::vector<Vec2> uv = uv_grid(-kPi, kPi, -kPi / 2, kPi / 2);
    const double strain = 0.016;
    const int n = gores_for_strain(q, uv, strain, 72);
    EXPECT_EQ(n, static_cast<int>(std::ceil(2 * kPi / std::sqrt(8 * strain)))) << r;
    EXPECT_LE(gore_strain(q, uv, n), strain);
    EXPECT_GT(gore_strain(q, uv, n - 1), strain);
    EXPECT_NEAR(gore_strain(q, uv, 12), std::pow(2 * kPi / 12, 2) / 8, 1e-6);
  }
}

TEST(StretchRules, ATriaxialEllipsoidsGoresTurnAboutItsLongAxisUnlessABandWouldStopBeingOne) {
  // 12 × 8 × 5 about its short axis: a gore is widest where the surface bends most (the ends
  // of the long axis). About the long axis it strains about a tenth as much.
  const CanonicalQuadric q = canonical(QuadricType::ellipsoid, {12, 8, 5});
  std::vector<Vec3> points;
  for (const Vec2& uv : uv_grid(-kPi, kPi, -1.5, 1.5, 30)) points.push_back(from_uv(q, uv));
  const CanonicalQuadric g = gore_frame(q, points);
  EXPECT_NEAR(g.axes[2], 12, 1e-12);
  std::vector<Vec2> own, turned;
  for (const Vec3& p : points) own.push_back(to_uv(q, p)), turned.push_back(to_uv(g, p));
  EXPECT_LT(gore_strain(g, turned, 12), 0.2 * gore_strain(q, own, 12));
  // The same surface: every point keeps its place.
  for (const Vec3& p : points) EXPECT_NEAR(distance(from_uv(g, to_uv(g, p)), p), 0, 1e-9);
  // A band about the short axis (two loops around it) keeps its frame.
  std::vector<std::vector<Vec3>> loops(2);
  for (int i = 0; i < 64; ++i) {
    loops[0].push_back(from_uv(q, {-kPi + 2 * kPi * i / 64, -0.3}));
    loops[1].push_back(from_uv(q, {kPi - 2 * kPi * i / 64, 0.3}));
  }
  EXPECT_NEAR(gore_frame(q, points, loops).axes[2], 5, 1e-12);
}

TEST(StretchRules, LevelCutsShareTheCurvatureEvenlyAndACapTakesItsShare) {
  // A unit sphere's band |v| ≤ 0.5: weighed height √K · 1 = 1, a band takes 2√(2 · 0.016):
  // three bands, cuts at v = ±1/6.
  const CanonicalQuadric q = canonical(QuadricType::ellipsoid, {1, 1, 1});
  const double strain = 0.016;
  const std::vector<double> band =
      levels_for_strain(q, uv_grid(-kPi, kPi, -0.5, 0.5), -0.5, 0.5, {}, strain, 48);
  ASSERT_EQ(band.size(), 2u);
  EXPECT_NEAR(band[0], -1.0 / 6, 0.01);
  EXPECT_NEAR(band[1], 1.0 / 6, 0.01);
  for (std::size_t k = 0; k + 1 < band.size(); ++k)
    EXPECT_LE(strip_strain(1, band[k + 1] - band[k]), strain);
  // From v = 0.2 up to the pole: a cap of geodesic radius x and bands of x √2, each at the
  // strain.
  const double top = kPi / 2;
  const std::vector<double> cap =
      levels_for_strain(q, uv_grid(-kPi, kPi, 0.2, top), 0.2, top, {top}, strain, 48);
  ASSERT_EQ(cap.size(), 4u);
  EXPECT_LE(cap_strain(1, top - cap.back()), strain * 1.02);
  EXPECT_NEAR(cap_strain(1, top - cap.back()), strip_strain(1, cap[1] - cap[0]), 0.02 * strain);
  for (std::size_t k = 0; k + 1 < cap.size(); ++k)
    EXPECT_LE(strip_strain(1, cap[k + 1] - cap[k]), strain * 1.02);
  // Flat enough: no cut. A cylinder has no curvature to share.
  EXPECT_TRUE(
      levels_for_strain(q, uv_grid(-kPi, kPi, -0.1, 0.1), -0.1, 0.1, {}, strain, 48).empty());
  const CanonicalQuadric c = canonical(QuadricType::elliptic_cylinder, {1, 1});
  EXPECT_TRUE(levels_for_strain(c, uv_grid(-kPi, kPi, -5, 5), -5, 5, {}, strain, 48).empty());
}

TEST(Cut, ASphereGetsTheGoresTheStretchBudgetAsksAndTheThesisRuleWhenGiven) {
  const Mesh sphere = test::uv_sphere(1.0, 60, 120);
  const CutRun budget = run_pipeline(sphere);
  ASSERT_EQ(budget.pieces.pieces.size(), 1u);
  // 2 % at the 95th percentile, estimated to 80 % of it: n ≥ 2π / √(8 · 0.016) = 17.6.
  EXPECT_EQ(count_rule(budget.pieces, "gore"), 18);
  expect_disk(budget.pieces.pieces[0], "sphere");
  CutOptions thesis;
  thesis.gore_angle = 30;
  EXPECT_EQ(count_rule(run_pipeline(sphere, thesis).pieces, "gore"), 12);
}

/// A unit sheet of n × n squares, two triangles each, in the z = 0 plane; the left half's inner
/// vertices jitter in x, y and z by up to `jitter` (a deterministic sequence), enough to turn
/// some of its triangles over, as a noisy scan's are; the right half is flat.
/// Labels: 0 left of x = 0.5, 1 right of it.
Mesh half_jittered_sheet(int n, double jitter, std::vector<int>& label) {
  Mesh m;
  unsigned state = 12345;
  auto next = [&] {
    state = state * 1103515245u + 12345u;
    return static_cast<double>((state >> 8) & 0xffff) / 65535.0 * 2 - 1;
  };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = static_cast<double>(i) / n, y = static_cast<double>(j) / n;
      const bool inner = i > 0 && j > 0 && j < n && 2 * i < n;
      if (!inner) {
        m.V.push_back({x, y, 0.0});
        continue;
      }
      const double dx = jitter * next(), dy = jitter * next(), dz = jitter * next();
      m.V.push_back({x + dx, y + dy, dz});
    }
  auto at = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.F.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.F.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      label.push_back(2 * i < n ? 0 : 1);
      label.push_back(2 * i < n ? 0 : 1);
    }
  return m;
}

TEST(Cut, ARegionOnItsOwnFacesHasTheRegionsRoundItCutAlongItsMeshChains) {
  // The left half of a sheet is a saw-toothed scan fitted, badly, by a plane tilted 40° off it:
  // no chart fits it (its own and the projection stray from it, the discrete chart's lifted
  // triangles fold on the teeth), so its own mesh faces are its piece, whose outline runs along
  // the mesh chain. The seam between the halves then runs along that chain too, and the flat
  // half is cut along it: both sides share every point.
  std::vector<int> label;
  Mesh m = half_jittered_sheet(48, 0.028, label);
  normalize_mesh(m);
  const MeshFacts facts = compute_mesh_facts(m);
  const double t = 40 * kPi / 180;
  PlaneFit tilted, flat;
  tilted.point = flat.point = {0, 0, 0};
  for (const Vec3& v : m.V) tilted.point = tilted.point + (1.0 / m.V.size()) * v;
  flat.point = tilted.point;
  tilted.normal = {std::sin(t), 0, std::cos(t)};
  tilted.axis_u = {std::cos(t), 0, -std::sin(t)};
  tilted.axis_v = {0, 1, 0};
  flat.normal = {0, 0, 1};
  flat.axis_u = {1, 0, 0};
  flat.axis_v = {0, 1, 0};
  SeamNetwork net;
  net.surfaces = {canonical_plane(tilted), canonical_plane(flat)};
  net.graph = build_seam_graph(m, facts, label, 2);
  compute_seam_curves(net.graph, m, net.surfaces, {}, SeamOptions{});
  Segmentation seg;
  seg.face_region = label;
  seg.regions.resize(2);
  for (int f = 0; f < static_cast<int>(label.size()); ++f) {
    Region& g = seg.regions[label[f]];
    g.faces.push_back(f);
    const Tri& t3 = m.F[f];
    g.area += 0.5 * norm(cross(m.V[t3[1]] - m.V[t3[0]], m.V[t3[2]] - m.V[t3[0]]));
  }
  int inner = -1;  // the seam between the halves
  for (std::size_t s = 0; s < net.graph.seams.size(); ++s)
    if (net.graph.seams[s].regions[1] >= 0) inner = static_cast<int>(s);
  ASSERT_GE(inner, 0);
  ASSERT_NE(net.graph.seams[inner].method, SeamMethod::chain);

  CutOptions options;
  options.edge_length = 0.03;  // pieces' triangles a little larger than the teeth
  const PieceSet ps = cut_pieces(m, seg, net, options);
  bool own_faces = false;
  std::string notes;
  for (const std::string& n : ps.notes) {
    own_faces |= n.rfind("region 0: no chart fits it", 0) == 0;
    notes += n + "\n";
  }
  EXPECT_TRUE(own_faces) << "the jittered half is not on its own faces: " << notes;
  test::expect_matching_seams(ps, net, "half-jittered sheet");
  const Seam& s = net.graph.seams[inner];
  EXPECT_EQ(s.method, SeamMethod::chain);
  // One point per chain vertex, the ends at the chain's ends, none farther than the smoothing's
  // reach (half a mean edge here) from its vertex.
  ASSERT_EQ(s.points.size(), s.chain.size());
  EXPECT_EQ(s.points.front(), m.V[s.chain.front()]);
  EXPECT_EQ(s.points.back(), m.V[s.chain.back()]);
  for (std::size_t i = 0; i < s.chain.size(); ++i)
    EXPECT_LE(distance(s.points[i], m.V[s.chain[i]]), 0.5 * mean_edge_length(m) + 1e-12) << i;
  bool flat_half = false;
  for (const Piece& p : ps.pieces) flat_half |= p.region == 1;
  EXPECT_TRUE(flat_half);
}

}  // namespace
}  // namespace qc
