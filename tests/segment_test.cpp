// Variational quadric segmentation: CSG models come out as their primitives, organic models as
// connected regions with falling error, fuzzy bands make neighbouring proxies meet.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "fixtures.h"
#include "io/read_mesh.h"
#include "mesh/mesh_facts.h"
#include "quadric/intersect.h"
#include "segment/flood_queue.h"
#include "segment/fuzzy.h"
#include "segment/segmentation.h"

namespace qc {
namespace {

struct Segmented {
  LoadedMesh mesh;
  MeshFacts facts;
  std::vector<Moments> moments;
  Segmentation seg;
};

Segmented segment_file(const std::string& path, SegmentOptions options = {}) {
  Segmented s;
  s.mesh = read_mesh(path);
  s.facts = compute_mesh_facts(s.mesh.mesh);
  s.moments = face_moments(s.mesh.mesh);
  s.seg = segment_quadrics(s.mesh.mesh, s.facts, s.moments, options);
  return s;
}

/// Types of the regions with at least 1 % of the area, sorted.
std::vector<std::string> big_types(const Segmented& s) {
  std::vector<std::string> t;
  for (const Region& r : s.seg.regions)
    if (r.area >= 0.01 * s.facts.area) t.push_back(to_string(r.proxy.surface.type));
  std::sort(t.begin(), t.end());
  return t;
}

/// The region of type t with the largest area (or null).
const Region* largest_of(const Segmented& s, QuadricType t) {
  const Region* best = nullptr;
  for (const Region& r : s.seg.regions)
    if (r.proxy.surface.type == t && (!best || r.area > best->area)) best = &r;
  return best;
}

/// Every region is one edge-connected set of faces, the regions cover the mesh, and the labels
/// agree with the face lists.
void expect_connected_partition(const Segmented& s) {
  const auto& adj = s.facts.adjacency.across;
  std::size_t covered = 0;
  for (std::size_t i = 0; i < s.seg.regions.size(); ++i) {
    const auto& faces = s.seg.regions[i].faces;
    ASSERT_FALSE(faces.empty()) << "region " << i;
    covered += faces.size();
    for (int f : faces) ASSERT_EQ(s.seg.face_region[f], static_cast<int>(i));
    std::vector<int> queue{faces[0]};
    std::map<int, char> seen{{faces[0], 1}};
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (int g : adj[queue[q]])
        if (g >= 0 && s.seg.face_region[g] == static_cast<int>(i) && !seen.count(g)) {
          seen[g] = 1;
          queue.push_back(g);
        }
    EXPECT_EQ(queue.size(), faces.size()) << "region " << i << " is not connected";
  }
  EXPECT_EQ(covered, s.mesh.mesh.F.size());
}

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(FloodQueue, PopsTheLeastErrorThenFaceThenRegionWhateverThePushOrder) {
  // Errors from a few values so that ties in error and face are common; −0 among them, which
  // must order as 0 (its bits alone would put it after every positive error).
  const std::array<double, 6> errors = {0.0, -0.0, 1e-300, 0.25, 0.25 + 1e-17, 3.5};
  std::mt19937 rng(7);
  std::vector<qc::FloodQueue::Item> items;
  for (int n = 0; n < 3000; ++n)
    items.push_back(
        {errors[rng() % errors.size()], static_cast<int>(rng() % 40), static_cast<int>(rng() % 5)});
  auto less = [](const qc::FloodQueue::Item& a, const qc::FloodQueue::Item& b) {
    return a.error != b.error ? a.error < b.error
           : a.face != b.face ? a.face < b.face
                              : a.region < b.region;
  };
  // Pushes and pops interleaved, checked against an ordered multiset of the same entries.
  qc::FloodQueue queue;
  std::multiset<qc::FloodQueue::Item, decltype(less)> reference(less);
  std::size_t next = 0;
  while (next < items.size() || !reference.empty()) {
    const bool push = next < items.size() && (reference.empty() || rng() % 3 != 0);
    if (push) {
      queue.push(items[next]);
      reference.insert(items[next++]);
    } else {
      const qc::FloodQueue::Item got = queue.pop();
      const qc::FloodQueue::Item want = *reference.begin();
      reference.erase(reference.begin());
      ASSERT_EQ(got.error, want.error);
      ASSERT_FALSE(std::signbit(got.error));
      ASSERT_EQ(got.face, want.face);
      ASSERT_EQ(got.region, want.region);
    }
    ASSERT_EQ(queue.size(), reference.size());
  }
  EXPECT_TRUE(queue.empty());
  queue.push({2.0, 1, 1});
  queue.clear();
  EXPECT_TRUE(queue.empty());
}

// ------------------------------------------------------------------ CSG models

TEST(Segment, RegionsBelowTheLeastAreaAreMergedIntoANeighbourNotDropped) {
  Mesh m = test::uv_sphere(1.0, 24, 48);
  normalize_mesh(m);
  const MeshFacts facts = compute_mesh_facts(m);
  const auto moments = face_moments(m);
  SegmentOptions o;
  o.proxies = 12;
  const Segmentation plain = segment_quadrics(m, facts, moments, o);
  double total = 0, smallest = 1e300;
  for (const Region& r : plain.regions) total += r.area, smallest = std::min(smallest, r.area);
  o.min_region_area = 0.15 * total;
  ASSERT_GT(o.min_region_area, smallest);  // some region of the plain run is below the floor
  const Segmentation merged = segment_quadrics(m, facts, moments, o);
  ASSERT_LT(merged.regions.size(), plain.regions.size());
  std::size_t faces = 0;
  double area = 0;
  for (std::size_t i = 0; i < merged.regions.size(); ++i) {
    EXPECT_GE(merged.regions[i].area, o.min_region_area) << "region " << i;
    faces += merged.regions[i].faces.size();
    area += merged.regions[i].area;
    for (int f : merged.regions[i].faces) EXPECT_EQ(merged.face_region[f], static_cast<int>(i));
  }
  EXPECT_EQ(faces, m.F.size());  // every face still in a region
  EXPECT_NEAR(area, total, 1e-9 * total);
}

TEST(Segment, CsgPawnComesOutAsItsEightSurfaces) {
  // Base disk, base band, the flat rings at z = 2 and 4, chamfer cone, body cone, collar, head.
  const Segmented s = segment_file(std::string(QC_EXAMPLES_DIR) + "/pawn.stl");
  EXPECT_EQ(big_types(s), sorted({"plane", "plane", "plane", "elliptic_cylinder", "elliptic_cone",
                                  "elliptic_cone", "ellipsoid", "ellipsoid"}));
  expect_connected_partition(s);
  const double scale = s.mesh.normalization.scale;
  // The head is the sphere of radius 5, the band the cylinder of radius 10.
  bool head = false;
  for (const Region& r : s.seg.regions)
    if (r.proxy.surface.type == QuadricType::ellipsoid) {
      const auto ax = r.proxy.surface.axes_in_units(scale);
      if (std::abs(ax[0] - 5) < 0.05 && std::abs(ax[1] - 5) < 0.05 && std::abs(ax[2] - 5) < 0.05)
        head = true;
    }
  EXPECT_TRUE(head);
  const Region* band = largest_of(s, QuadricType::elliptic_cylinder);
  ASSERT_NE(band, nullptr);
  EXPECT_NEAR(band->proxy.surface.axes_in_units(scale)[0], 10.0, 0.05);
}

TEST(Segment, CsgTowerComesOutAsFloorWallRingAndRoof) {
  const Segmented s = segment_file(std::string(QC_EXAMPLES_DIR) + "/tower.stl");
  EXPECT_EQ(big_types(s), sorted({"plane", "plane", "elliptic_cylinder", "elliptic_cone"}));
  const Region* roof = largest_of(s, QuadricType::elliptic_cone);
  ASSERT_NE(roof, nullptr);
  // Roof: radius 7.5 over height 10.
  EXPECT_NEAR(roof->proxy.surface.axes[0], 0.75, 0.01);
  expect_connected_partition(s);
}

TEST(Segment, SharedCsgModelsComeOutAsTheirPrimitives) {
  const std::filesystem::path dir = std::filesystem::path(QC_SHARED_MESHES_DIR) / "scad";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no shared mesh folder";
  const std::map<std::string, std::vector<std::string>> want = {
      {"capsule.stl", {"elliptic_cylinder", "ellipsoid", "ellipsoid"}},
      {"capsule_csg.stl", {"elliptic_cylinder", "ellipsoid", "ellipsoid"}},
      {"ellipsoid.stl", {"ellipsoid"}},
      {"snowman.stl", {"ellipsoid", "ellipsoid"}},
      {"tower.stl", {"elliptic_cone", "elliptic_cylinder", "plane", "plane"}},
      {"pawn.stl",
       {"ellipsoid", "ellipsoid", "elliptic_cone", "elliptic_cone", "elliptic_cylinder", "plane",
        "plane", "plane"}}};
  for (const auto& [file, types] : want) {
    const Segmented s = segment_file((dir / file).string());
    EXPECT_EQ(big_types(s), sorted(types)) << file;
  }
}

/// A solid of revolution about z made like a CSG export: the closed profile polygon (r, z),
/// every r > 0 (a ring), one facet row per profile edge, `segments` facets around.
Mesh revolved_ring(const std::vector<std::array<double, 2>>& profile, int segments) {
  Mesh m;
  for (const auto& [r, z] : profile)
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * std::numbers::pi * j / segments;
      m.V.push_back({r * std::cos(a), r * std::sin(a), z});
    }
  const int n = static_cast<int>(profile.size());
  auto id = [&](int i, int j) { return (i % n) * segments + (j % segments); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < segments; ++j) {
      m.F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      m.F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
    }
  return m;
}

TEST(Segment, AThinWashersRimsAreCylindersNotPlanesAcrossThem) {
  // A 2 mm washer of radii 20 and 75, 96 facets around: its rims are bands narrower than
  // δ_plane, which a plane across them fits within it; they face outwards and inwards.
  const Mesh washer = revolved_ring({{{20, 0}}, {{75, 0}}, {{75, 2}}, {{20, 2}}}, 96);
  test::TempDir out;
  test::write_off(out.path("washer.off"), washer);
  const test::RunResult r =
      test::run_cli("segment --quiet " + out.path("washer.off") + " -o " + out.dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json segments = nlohmann::json::parse(test::slurp(out.path("segments.json")));
  std::map<std::string, int> got;
  for (const auto& region : segments.at("regions")) ++got[region.at("type").get<std::string>()];
  EXPECT_EQ(got, (std::map<std::string, int>{{"plane", 2}, {"elliptic_cylinder", 2}}));
}

TEST(Segment, TheOpenScadSetComesOutWithTheTypeCountsEachModelStates) {
  // tests/data/csg: each .scad says "Expected: N type, …" (what a person sees in the model);
  // its .off is OpenSCAD's export (scripts/make-csg-set). Segmented by the command line with its
  // defaults, as a user would.
  const std::filesystem::path dir(QC_CSG_SET_DIR);
  int models = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".scad") continue;
    const std::string scad = test::slurp(entry.path().string());
    const std::size_t at = scad.find("Expected: ");
    ASSERT_NE(at, std::string::npos) << entry.path();
    std::map<std::string, int> want;
    std::istringstream list(scad.substr(at + 10, scad.find_first_of(".(", at) - at - 10));
    for (std::string item; std::getline(list, item, ',');) {
      std::istringstream words(item);
      int n = 0;
      std::string type;
      words >> n >> type;
      want[type] = n;
    }
    test::TempDir out;
    std::filesystem::path off = entry.path();
    off.replace_extension(".off");
    const test::RunResult r = test::run_cli("segment --quiet " + off.string() + " -o " + out.dir());
    ASSERT_EQ(r.exit_code, 0) << off << r.err;
    std::map<std::string, int> got;
    const nlohmann::json segments = nlohmann::json::parse(test::slurp(out.path("segments.json")));
    for (const auto& region : segments.at("regions")) {
      ++got[region.at("type").get<std::string>()];
      // It says why: the candidates weighed, exactly one of them chosen, of the region's type.
      int chosen = 0;
      for (const auto& c : region.at("candidates"))
        if (c.at("chosen").get<bool>()) {
          ++chosen;
          EXPECT_EQ(c.at("type"), region.at("type")) << off.filename();
        }
      EXPECT_EQ(chosen, 1) << off.filename();
    }
    EXPECT_EQ(got, want) << off.filename();
    ++models;
  }
  EXPECT_GE(models, 10);
}

// ------------------------------------------------------------------ fixed count, organic

TEST(Segment, OrganicMeshWithTwentyProxiesHasConnectedRegionsAndFallingError) {
  SegmentOptions o;
  o.proxies = 20;
  o.proxy.model.enabled = false;  // the loop's own fits throughout (no final retyping)
  const Segmented s = segment_file(std::string(QC_EXAMPLES_DIR) + "/spot.obj", o);
  EXPECT_EQ(s.seg.regions.size(), 20u);
  expect_connected_partition(s);
  // Over the iterations run with all twenty proxies, the error falls: the kept result is the
  // best of them and well below the first.
  ASSERT_EQ(s.seg.error_history.size(), s.seg.region_history.size());
  double first = -1, best = 1e300;
  for (std::size_t i = 0; i < s.seg.error_history.size(); ++i)
    if (s.seg.region_history[i] == 20) {
      if (first < 0) first = s.seg.error_history[i];
      best = std::min(best, s.seg.error_history[i]);
    }
  ASSERT_GT(first, 0);
  EXPECT_LE(s.seg.total_error, best * (1 + 1e-12));
  EXPECT_LT(s.seg.total_error, 0.8 * first);  // measured: 0.57 of the first
  EXPECT_LT(s.seg.total_error, 0.5 * s.seg.error_history.front());
}

/// The torus of scripts/bench (bench/make_torus.py: R = 1, r = 0.35; an n × m grid around the
/// axis and the tube, two triangles per cell; coordinates to 9 decimals, as it writes them).
Mesh torus(int n, int m) {
  Mesh t;
  const double R = 1, r = 0.35, two_pi = 2 * std::numbers::pi;
  auto nine = [](double x) { return std::round(x * 1e9) / 1e9; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = two_pi * i / n, v = two_pi * j / m;
      t.V.push_back({nine((R + r * std::cos(v)) * std::cos(u)),
                     nine((R + r * std::cos(v)) * std::sin(u)), nine(r * std::sin(v))});
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m,
                d = i * m + (j + 1) % m;
      t.F.push_back({a, b, c});
      t.F.push_back({a, c, d});
    }
  return t;
}

TEST(Segment, ATorusWhoseMergesUndoItsAdditionsStillEndsWithEveryRegionWithinTheBound) {
  // The bench's 75 040-face torus: the automatic loop went round 3, 4, 3, 4 regions (each merge
  // passed the test, the relaxation after it did not) and stopped at 3, two of them 1.08 and
  // 1.13 times over the RMS bound, whose pieces then followed the mesh. Proxies added to those
  // near misses, without merging, end with every region within the bound and only a few more.
  test::TempDir dir;
  test::write_off(dir.path("torus.off"), torus(335, 112));
  SegmentOptions o;
  o.min_region_area = 0.00215;  // 1 cm² of paper with the torus 150 mm across
  const Segmented s = segment_file(dir.path("torus.off"), o);
  ASSERT_EQ(s.mesh.mesh.F.size(), 75040u);
  expect_connected_partition(s);
  EXPECT_GE(s.seg.regions.size(), 4u);
  EXPECT_LE(s.seg.regions.size(), 6u);
  for (const Region& r : s.seg.regions) {
    EXPECT_LE(std::sqrt(r.error), o.max_error);
    EXPECT_LE(r.max_face_error, o.max_face_error_factor * o.max_error);
  }
}

/// A cube [−1, 1]³ with every edge and corner cut off by a chamfer `w` wide: 6 squares, 12
/// strips, 8 corner triangles (a CAD export that welded a hull of tiny cubes looks so).
Mesh chamfered_cube(double w) {
  Mesh m;
  // Vertex (corner c, axis a): coordinate a at the corner's sign, the others inset by w.
  auto vertex = [&](int c, int a) { return 3 * c + a; };
  for (int c = 0; c < 8; ++c)
    for (int a = 0; a < 3; ++a) {
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        const double sign = (c >> k & 1) ? 1.0 : -1.0;
        p[k] = k == a ? sign : sign * (1 - w);
      }
      m.V.push_back(p);
    }
  // Each polygon, ordered round its outward normal (the mean of its points: the cube is convex
  // and centred), as a fan of triangles.
  auto add_polygon = [&](std::vector<int> poly) {
    Vec3 n{0, 0, 0};
    for (int v : poly) n = n + m.V[v];
    n = (1.0 / norm(n)) * n;
    const Vec3 e1 = (1.0 / norm(cross(n, m.V[poly[0]] - n))) * cross(n, m.V[poly[0]] - n);
    const Vec3 e2 = cross(n, e1);
    std::sort(poly.begin(), poly.end(), [&](int a, int b) {
      return std::atan2(dot(m.V[a], e2), dot(m.V[a], e1)) <
             std::atan2(dot(m.V[b], e2), dot(m.V[b], e1));
    });
    for (std::size_t i = 1; i + 1 < poly.size(); ++i)
      m.F.push_back({poly[0], poly[i], poly[i + 1]});
  };
  for (int a = 0; a < 3; ++a)
    for (int sign = 0; sign < 2; ++sign) {
      std::vector<int> face;  // the square at coordinate a = ±1
      for (int c = 0; c < 8; ++c)
        if ((c >> a & 1) == sign) face.push_back(vertex(c, a));
      add_polygon(face);
    }
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      for (int sa = 0; sa < 2; ++sa)
        for (int sb = 0; sb < 2; ++sb) {
          std::vector<int> strip;  // between the faces a = ±1 and b = ±1
          for (int c = 0; c < 8; ++c)
            if ((c >> a & 1) == sa && (c >> b & 1) == sb)
              strip.push_back(vertex(c, a)), strip.push_back(vertex(c, b));
          add_polygon(strip);
        }
  for (int c = 0; c < 8; ++c) add_polygon({vertex(c, 0), vertex(c, 1), vertex(c, 2)});
  return m;
}

TEST(Segment, ACubeWithSliverChamfersComesOutAsItsSixFaces) {
  // The strips, 0.001 wide, are cut off from the faces by creases (45° each side): as the worst
  // fitted faces of the first proxy they were split off alone, one after another, each too
  // small to lower the error, and the loop stopped with one curved region over most faces.
  test::TempDir dir;
  const Mesh cube = chamfered_cube(0.001);
  ASSERT_EQ(cube.F.size(), 6 * 2 + 12 * 2 + 8u);
  test::write_off(dir.path("chamfered.off"), cube);
  const Segmented s = segment_file(dir.path("chamfered.off"));
  expect_connected_partition(s);
  int planes = 0;
  for (const Region& r : s.seg.regions) {
    EXPECT_LE(std::sqrt(r.error), SegmentOptions{}.max_error) << r.faces.size() << " faces";
    planes += r.proxy.is_plane && r.area >= 0.1 * s.facts.area;
  }
  EXPECT_EQ(planes, 6);
}

TEST(Segment, ResultDoesNotDependOnThreadScheduling) {
  SegmentOptions o;
  o.proxies = 8;
  const Segmented a = segment_file(std::string(QC_EXAMPLES_DIR) + "/spot.obj", o);
  const Segmented b = segment_file(std::string(QC_EXAMPLES_DIR) + "/spot.obj", o);
  EXPECT_EQ(a.seg.face_region, b.seg.face_region);
  EXPECT_EQ(a.seg.total_error, b.seg.total_error);
}

TEST(Segment, RegionsNeverCrossPartBoundaries) {
  const LoadedMesh m = read_mesh(std::string(QC_EXAMPLES_DIR) + "/spot.obj");
  const MeshFacts facts = compute_mesh_facts(m.mesh);
  SegmentOptions o;
  o.proxies = 6;
  o.face_part.resize(m.mesh.F.size());
  for (std::size_t f = 0; f < m.mesh.F.size(); ++f)
    o.face_part[f] = facts.face_centroid[f][0] > 0.05;
  const Segmentation seg = segment_quadrics(m.mesh, facts, face_moments(m.mesh), o);
  for (const Region& r : seg.regions)
    for (int f : r.faces) EXPECT_EQ(o.face_part[f], r.part);
  // Coarse to fine (a copy of about 2000 of the cow's 5856 faces) as well, automatic count.
  SegmentOptions c = o;
  c.proxies = 0;
  c.coarse_above = 4000;
  c.coarse_faces = 2000;
  const Segmentation c2f = segment_quadrics(m.mesh, facts, face_moments(m.mesh), c);
  EXPECT_GT(c2f.coarse_faces, 0);
  std::size_t covered = 0;
  for (const Region& r : c2f.regions) {
    covered += r.faces.size();
    for (int f : r.faces) EXPECT_EQ(o.face_part[f], r.part);
  }
  EXPECT_EQ(covered, m.mesh.F.size());
  o.face_part.pop_back();
  EXPECT_THROW(segment_quadrics(m.mesh, facts, face_moments(m.mesh), o), InputError);
}

// ------------------------------------------------------------------ fuzzy regions

/// A surface of revolution about z with radius profile rho(z), z in [z0, z1], closed by poles.
Mesh revolve(const std::function<double(double)>& rho, double z0, double z1, int nz, int nt) {
  Mesh m;
  const double pi = std::numbers::pi;
  m.V.push_back({0, 0, z0});
  for (int i = 1; i < nz; ++i) {
    const double z = z0 + (z1 - z0) * i / nz, r = rho(z);
    for (int j = 0; j < nt; ++j)
      m.V.push_back({r * std::cos(2 * pi * j / nt), r * std::sin(2 * pi * j / nt), z});
  }
  m.V.push_back({0, 0, z1});
  const int top = static_cast<int>(m.V.size()) - 1;
  auto id = [&](int i, int j) { return 1 + (i - 1) * nt + (j % nt); };
  for (int j = 0; j < nt; ++j) m.F.push_back({0, id(1, j + 1), id(1, j)});
  for (int i = 1; i + 1 < nz; ++i)
    for (int j = 0; j < nt; ++j) {
      m.F.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      m.F.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  for (int j = 0; j < nt; ++j) m.F.push_back({top, id(nz - 1, j), id(nz - 1, j + 1)});
  return m;
}

TEST(Fuzzy, NeighbouringEllipsoidFitsMeetOnlyWithTheFuzzyBand) {
  //  Two unit spheres centred 2.2 apart, joined by a smooth neck (a soft maximum of their
  //  profiles): the fits of the two halves are separate spheres, with a gap at the neck.
  //     ____        ____
  //    /    \______/    \   (profile)
  //    \____/      \____/   .
  const double d = 1.1, k = 0.6;
  auto lobe = [&](double z, double s) {
    const double u = z - s * d;
    return 1 - u * u;
  };
  auto rho = [&](double z) {
    const double p = lobe(z, 1), q = lobe(z, -1);
    return std::sqrt(std::max(0.5 * (p + q + std::sqrt((p - q) * (p - q) + k * k)), 0.0));
  };
  double zt = d + 1;
  while (rho(zt) <= 1e-9) zt -= 1e-4;
  Mesh m = revolve(rho, -zt, zt, 200, 96);
  normalize_mesh(m);
  const MeshFacts facts = compute_mesh_facts(m);
  const auto moments = face_moments(m);
  std::vector<int> top, bottom;
  for (std::size_t f = 0; f < m.F.size(); ++f)
    (facts.face_centroid[f][2] > 0 ? top : bottom).push_back(static_cast<int>(f));

  // How many of the vertices on the shared boundary (the ring z = 0) lead, by Gauss-Newton, to
  // a point on both proxies near them.
  auto meeting = [&](const Quadric& a, const Quadric& b) {
    int n = 0, ring = 0;
    for (const Vec3& v : m.V)
      if (std::abs(v[2]) < 1e-9) {
        ++ring;
        const IntersectionPoint x = intersect_quadrics(a, b, v);
        if (x.converged && distance(x.point, v) < 0.05) ++n;
      }
    EXPECT_EQ(ring, 96);
    return n;
  };
  const SegmentOptions options;  // κ = 3
  auto fuzzy_fit = [&](const std::vector<int>& region) {
    std::vector<int> band;
    std::vector<double> w;
    fuzzy_band(m, facts, region, options, band, w);
    EXPECT_FALSE(band.empty());
    std::vector<int> faces = region;
    std::vector<double> weights(region.size(), 1.0);
    faces.insert(faces.end(), band.begin(), band.end());
    weights.insert(weights.end(), w.begin(), w.end());
    return fit_proxy(moments, faces, weights);
  };
  const Proxy plain_top = fit_proxy(moments, top, {}),
              plain_bottom = fit_proxy(moments, bottom, {});
  EXPECT_EQ(plain_top.surface.type, QuadricType::ellipsoid);
  EXPECT_EQ(meeting(plain_top.quadric, plain_bottom.quadric), 0);
  const Proxy fuzzy_top = fuzzy_fit(top), fuzzy_bottom = fuzzy_fit(bottom);
  EXPECT_EQ(fuzzy_top.surface.type, QuadricType::ellipsoid);
  EXPECT_EQ(meeting(fuzzy_top.quadric, fuzzy_bottom.quadric), 96);
}

TEST(Fuzzy, BandWeighsAFixedShareAndStopsAtCreases) {
  //  A cube: the band of the top face's two triangles stops at the 90° edges.
  Mesh cube;
  cube.V = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  cube.F = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  const MeshFacts cf = compute_mesh_facts(cube);
  SegmentOptions o;
  std::vector<int> band;
  std::vector<double> w;
  fuzzy_band(cube, cf, {2, 3}, o, band, w);
  EXPECT_TRUE(band.empty());
  // On a smooth sphere the band is there and weighs fuzzy_mass of the region.
  Mesh s = revolve([](double z) { return std::sqrt(std::max(1 - z * z, 0.0)); }, -1, 1, 40, 48);
  const MeshFacts sf = compute_mesh_facts(s);
  std::vector<int> cap;
  double cap_area = 0;
  for (std::size_t f = 0; f < s.F.size(); ++f)
    if (sf.face_centroid[f][2] > 0.5)
      cap.push_back(static_cast<int>(f)), cap_area += sf.face_area[f];
  fuzzy_band(s, sf, cap, o, band, w);
  ASSERT_FALSE(band.empty());
  double band_mass = 0;
  for (std::size_t i = 0; i < band.size(); ++i) {
    band_mass += w[i] * sf.face_area[band[i]];
    EXPECT_LT(sf.face_centroid[band[i]][2], 0.5 + 1e-9);
  }
  EXPECT_NEAR(band_mass, o.fuzzy_mass * cap_area, 1e-12);
  // Weights fall with distance: the faces next to the cap weigh most.
  const double near = *std::max_element(w.begin(), w.end()),
               far = *std::min_element(w.begin(), w.end());
  EXPECT_NEAR(far / near, 0.25, 1e-12);  // 1.5·0.5³ over 1.5·0.5¹ for κ = 3
}

}  // namespace
}  // namespace qc

#include "cgal/sdf_parts.h"

namespace qc {
namespace {

TEST(Segment, ShapeDiameterPartsSplitSpotAndRegionsRespectThem) {
  const LoadedMesh m = read_mesh(std::string(QC_EXAMPLES_DIR) + "/spot.obj");
  const std::vector<int> parts = cgal::sdf_parts(m.mesh);
  ASSERT_EQ(parts.size(), m.mesh.F.size());
  const int count = 1 + *std::max_element(parts.begin(), parts.end());
  EXPECT_GE(count, 2);  // body, legs, head, ... differ in thickness
  EXPECT_GE(*std::min_element(parts.begin(), parts.end()), 0);
  SegmentOptions o;
  o.face_part = parts;
  const MeshFacts facts = compute_mesh_facts(m.mesh);
  const Segmentation seg = segment_quadrics(m.mesh, facts, face_moments(m.mesh), o);
  for (const Region& r : seg.regions)
    for (int f : r.faces) ASSERT_EQ(parts[f], r.part);
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

TEST(Segment, SharedArmadilloWithTwentyProxiesHasConnectedRegionsAndFallingError) {
  const std::filesystem::path file =
      std::filesystem::path(QC_SHARED_MESHES_DIR) / "cgal" / "armadillo.off";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no shared mesh folder";
  SegmentOptions o;
  o.proxies = 20;
  const Segmented s = segment_file(file.string(), o);
  EXPECT_EQ(s.seg.regions.size(), 20u);
  expect_connected_partition(s);
  double first = -1;
  for (std::size_t i = 0; i < s.seg.error_history.size(); ++i)
    if (s.seg.region_history[i] == 20 && first < 0) first = s.seg.error_history[i];
  ASSERT_GT(first, 0);
  EXPECT_LT(s.seg.total_error, first);
}

}  // namespace
}  // namespace qc

namespace qc {
namespace {

// Two CSG models that were not used to choose any default (written after the defaults were set).
TEST(Segment, CsgBottleComesOutAsItsFiveSurfaces) {
  const Segmented s = segment_file(std::string(QC_EXAMPLES_DIR) + "/bottle.stl");
  EXPECT_EQ(big_types(s),
            sorted({"plane", "plane", "elliptic_cylinder", "elliptic_cylinder", "elliptic_cone"}));
  const Region* shoulder = largest_of(s, QuadricType::elliptic_cone);
  ASSERT_NE(shoulder, nullptr);
  EXPECT_NEAR(shoulder->proxy.surface.axes[0], 4.0 / 6.0, 0.01);  // radius 6 → 2 over height 6
}

TEST(Segment, CsgRocketBodyAndNoseAreACylinderAndACone) {
  const Segmented s = segment_file(std::string(QC_EXAMPLES_DIR) + "/rocket.stl");
  const Region* body = largest_of(s, QuadricType::elliptic_cylinder);
  const Region* nose = largest_of(s, QuadricType::elliptic_cone);
  ASSERT_NE(body, nullptr);
  ASSERT_NE(nose, nullptr);
  EXPECT_NEAR(body->proxy.surface.axes_in_units(s.mesh.normalization.scale)[0], 4.0, 0.02);
  EXPECT_NEAR(nose->proxy.surface.axes[0], 0.4, 0.01);
  EXPECT_GT(body->area, 0.6 * s.facts.area);
  for (const std::string& t : big_types(s))
    EXPECT_TRUE(t == "plane" || t == "elliptic_cylinder" || t == "elliptic_cone") << t;
}

// ------------------------------------------------------------------ coarse to fine
TEST(Segment, CoarseToFineFindsTheSurfacesOfTheWholeMeshAndTheirFaces) {
  // The pawn segmented whole, and on a copy clustered to about half its faces, carried back and
  // refined: the same eight surfaces, each over nearly the same faces.
  const Segmented whole = segment_file(std::string(QC_EXAMPLES_DIR) + "/pawn.stl");
  SegmentOptions o;
  o.coarse_above = 5000;
  o.coarse_faces = 3500;
  const Segmented c2f = segment_file(std::string(QC_EXAMPLES_DIR) + "/pawn.stl", o);
  EXPECT_GT(c2f.seg.coarse_faces, 2900);
  EXPECT_LT(c2f.seg.coarse_faces, 4100);
  EXPECT_EQ(whole.seg.coarse_faces, 0);
  EXPECT_EQ(big_types(c2f), big_types(whole));
  expect_connected_partition(c2f);
  for (const Region& r : whole.seg.regions) {
    if (r.area < 0.01 * whole.facts.area) continue;
    std::map<int, double> overlap;  // coarse-to-fine region → area shared with r
    for (int f : r.faces) overlap[c2f.seg.face_region[f]] += whole.facts.face_area[f];
    const auto best = std::max_element(overlap.begin(), overlap.end(),
                                       [](auto& a, auto& b) { return a.second < b.second; });
    EXPECT_GT(best->second, 0.95 * r.area) << to_string(r.proxy.surface.type);
    EXPECT_EQ(c2f.seg.regions[best->first].proxy.surface.type, r.proxy.surface.type);
  }
}

}  // namespace
}  // namespace qc
