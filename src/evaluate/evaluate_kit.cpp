#include "evaluate/evaluate_kit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/polygon2d.h"
#include "mesh/mesh_distance.h"
#include "unfold/measure.h"

namespace qc {
namespace {

struct ObjPiece {
  std::vector<Vec3> v;   // input units
  std::vector<Vec2> vt;  // mm on the page
  std::vector<std::array<int, 3>> fv, ft;
};

std::vector<ObjPiece> read_pieces_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (is this a quadcraft output folder?)");
  std::vector<ObjPiece> pieces;
  std::vector<Vec3> v;
  std::vector<Vec2> vt;
  std::string line;
  long long lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    auto bad = [&](const char* what) {
      return InputError(path + ":" + std::to_string(lineno) + ": " + what);
    };
    if (tag == "o") {
      pieces.emplace_back();
    } else if (tag == "v") {
      Vec3 p;
      if (!(ls >> p[0] >> p[1] >> p[2])) throw bad("a vertex needs three numbers");
      v.push_back(p);
    } else if (tag == "vt") {
      Vec2 t;
      if (!(ls >> t[0] >> t[1])) throw bad("a texture vertex needs two numbers");
      vt.push_back(t);
    } else if (tag == "f") {
      if (pieces.empty()) throw bad("a face before the first object");
      std::array<int, 3> a{}, b{};
      for (int k = 0; k < 3; ++k) {
        std::string w;
        if (!(ls >> w)) throw bad("a face needs three corners");
        const std::size_t slash = w.find('/');
        if (slash == std::string::npos) throw bad("a face corner needs v/vt");
        try {
          a[k] = std::stoi(w.substr(0, slash)) - 1;
          b[k] = std::stoi(w.substr(slash + 1)) - 1;
        } catch (const std::exception&) {
          throw bad("a face corner is not v/vt");
        }
        if (a[k] < 0 || a[k] >= static_cast<int>(v.size()) || b[k] < 0 || b[k] >= static_cast<int>(vt.size()))
          throw bad("a face refers to a vertex not defined before it");
      }
      pieces.back().fv.push_back(a);
      pieces.back().ft.push_back(b);
    }
  }
  // Localise: each piece keeps the vertices it uses.
  for (ObjPiece& p : pieces) {
    std::map<int, int> lv, lt;
    for (auto& f : p.fv)
      for (int& i : f) {
        auto [it, fresh] = lv.try_emplace(i, static_cast<int>(p.v.size()));
        if (fresh) p.v.push_back(v[i]);
        i = it->second;
      }
    for (auto& f : p.ft)
      for (int& i : f) {
        auto [it, fresh] = lt.try_emplace(i, static_cast<int>(p.vt.size()));
        if (fresh) p.vt.push_back(vt[i]);
        i = it->second;
      }
  }
  if (pieces.empty()) throw InputError(path + ": no pieces");
  return pieces;
}

/// A closed path of a page's `cut` group, and the piece it belongs to (its id up to a '-':
/// "P7" and "P7-1" are the outer loop and a hole of one piece).
struct CutPath {
  std::string piece;
  std::vector<Vec2> points;
};

/// The closed paths of the `cut` group of a page SVG written by quadcraft.
std::vector<CutPath> read_cut_paths(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const std::size_t g = s.find("<g id=\"cut\"");
  if (g == std::string::npos) throw InputError(path + ": no <g id=\"cut\"> group");
  const std::size_t end = s.find("</g>", g);
  std::vector<CutPath> paths;
  std::size_t at = g;
  while (true) {
    const std::size_t d = s.find(" d=\"", at);
    if (d == std::string::npos || d > end) break;
    std::string piece;
    {
      const std::size_t tag = s.rfind("<path", d);
      const std::size_t id = s.find("id=\"", tag);
      if (tag != std::string::npos && id != std::string::npos && id < d) {
        piece = s.substr(id + 4, s.find('"', id + 4) - id - 4);
        piece = piece.substr(0, piece.find('-'));
      }
    }
    const std::size_t close = s.find('"', d + 4);
    std::string body = s.substr(d + 4, close - d - 4);
    for (char& c : body)
      if (c == 'M' || c == 'L' || c == 'Z') c = ' ';
    std::istringstream ps(body);
    std::vector<Vec2> poly;
    double x, y;
    while (ps >> x >> y) poly.push_back({x, y});
    if (poly.size() >= 3) paths.push_back({piece.empty() ? std::to_string(paths.size()) : piece, std::move(poly)});
    at = close;
  }
  return paths;
}

using Key = std::pair<Vec3, Vec3>;

/// Whether segments ab and cd cross each other by more than eps: each one's end points lie
/// more than eps on either side of the other's line. Touching, and crossings smaller than
/// the files' rounding, do not count.
bool crosses_by(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, double eps) {
  auto side = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    const double l = std::hypot(q[0] - p[0], q[1] - p[1]);
    return l > 0 ? ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])) / l : 0.0;
  };
  const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

/// An outline crosses itself by more than eps (mm).
bool crosses_itself(const std::vector<Vec2>& p, double eps) {
  const std::size_t n = p.size();
  for (const auto& c : polygon_crossings(p))
    if (crosses_by(p[c[0]], p[(c[0] + 1) % n], p[c[1]], p[(c[1] + 1) % n], eps)) return true;
  return false;
}

}  // namespace

KitEvaluation evaluate_kit(const std::string& dir, const LoadedMesh& input, const EvaluateOptions& opt) {
  namespace fs = std::filesystem;
  const std::string report_path = (fs::path(dir) / "report.json").string();
  nlohmann::json report;
  {
    std::ifstream in(report_path);
    if (!in) throw InputError(report_path + ": cannot open (is this a quadcraft output folder?)");
    try {
      report = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw InputError(report_path + ": not JSON: " + e.what());
    }
  }
  KitEvaluation e;
  if (!report.contains("scale_mm_per_unit") || !report["scale_mm_per_unit"].is_number())
    throw InputError(report_path + ": no \"scale_mm_per_unit\" (written by quadcraft unfold)");
  const double mm = report["scale_mm_per_unit"].get<double>();
  e.scale_mm_per_unit = mm;
  const std::vector<ObjPiece> pieces = read_pieces_obj((fs::path(dir) / "pieces.obj").string());
  e.pieces = static_cast<int>(pieces.size());
  e.pages = report.value("pages", 0);

  // Distances, in the input's normalised frame.
  Mesh all;
  for (const ObjPiece& p : pieces) {
    const int base = static_cast<int>(all.V.size());
    for (const Vec3& q : p.v) all.V.push_back(input.normalization.to_normalized(q));
    for (const auto& f : p.fv) all.F.push_back({f[0] + base, f[1] + base, f[2] + base});
  }
  const double h1 = sampled_hausdorff(all, input.mesh, opt.sample_spacing, opt.max_distance);
  const double h2 = sampled_hausdorff(input.mesh, all, opt.sample_spacing, opt.max_distance);
  e.hausdorff = std::max(h1, h2);
  e.mean_distance = 0.5 * (sampled_mean_distance(all, input.mesh, opt.sample_spacing, opt.max_distance) +
                           sampled_mean_distance(input.mesh, all, opt.sample_spacing, opt.max_distance));

  // Stretch and flips: per triangle, the 3D → paper map at the print scale.
  struct Sample {
    double stretch, area;
  };
  std::vector<Sample> samples;
  double total_area = 0;
  for (const ObjPiece& p : pieces) {
    int positive = 0, negative = 0;
    std::vector<double> signed_areas;
    for (std::size_t f = 0; f < p.fv.size(); ++f) {
      const Vec3 a = mm * p.v[p.fv[f][0]], b = mm * p.v[p.fv[f][1]], c = mm * p.v[p.fv[f][2]];
      const Vec2 &u0 = p.vt[p.ft[f][0]], &u1 = p.vt[p.ft[f][1]], &u2 = p.vt[p.ft[f][2]];
      const Vec3 e1 = b - a, e2 = c - a;
      const double l1 = norm(e1), area3 = 0.5 * norm(cross(e1, e2));
      const double sa = 0.5 * ((u1[0] - u0[0]) * (u2[1] - u0[1]) - (u2[0] - u0[0]) * (u1[1] - u0[1]));
      // A triangle without area in 3D (a sliver of the input) has none on paper either: it
      // cannot be turned over.
      if (!(area3 > opt.min_triangle_mm2)) continue;
      signed_areas.push_back(sa);
      (sa > 0 ? positive : negative) += 1;
      if (!(l1 > 0)) continue;
      const double x = dot(e1, e2) / l1, y = 2 * area3 / l1;
      const double p00 = u1[0] - u0[0], p01 = u2[0] - u0[0], p10 = u1[1] - u0[1], p11 = u2[1] - u0[1];
      const double j00 = p00 / l1, j01 = (p01 - p00 * x / l1) / y, j10 = p10 / l1, j11 = (p11 - p10 * x / l1) / y;
      const double s1 = 0.5 * (std::hypot(j00 + j11, j10 - j01) + std::hypot(j00 - j11, j10 + j01));
      const double s2 = s1 > 0 ? std::abs(j00 * j11 - j01 * j10) / s1 : 0;
      const double st = std::max(std::abs(s1 - 1), std::abs(s2 - 1));
      samples.push_back({st, area3});
      total_area += area3;
    }
    // Paper pieces keep one orientation; triangles against the majority (or flat) are flipped.
    const bool up = positive >= negative;
    for (double sa : signed_areas) e.flipped += up ? sa <= 0 : sa >= 0;
  }
  if (total_area > 0) {
    std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.stretch < b.stretch; });
    double acc = 0, mean = 0;
    bool p95 = false;
    for (const Sample& s : samples) {
      mean += s.stretch * s.area;
      acc += s.area;
      if (!p95 && acc >= 0.95 * total_area) e.stretch_p95 = s.stretch, p95 = true;
    }
    e.stretch_mean = mean / total_area;
    e.stretch_max = samples.back().stretch;
  }

  // Glued edges: boundary edges of two pieces with the same 3D end points.
  struct Side {
    int piece;
    double paper, model;
  };
  std::map<Key, std::vector<Side>> edges;
  for (int i = 0; i < e.pieces; ++i) {
    const ObjPiece& p = pieces[i];
    std::map<std::pair<int, int>, int> count;
    std::map<std::pair<int, int>, std::pair<int, int>> tex;
    for (std::size_t f = 0; f < p.fv.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = p.fv[f][k], b = p.fv[f][(k + 1) % 3];
        const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
        ++count[key];
        tex[key] = a < b ? std::make_pair(p.ft[f][k], p.ft[f][(k + 1) % 3]) : std::make_pair(p.ft[f][(k + 1) % 3], p.ft[f][k]);
      }
    for (const auto& [key, c] : count) {
      if (c != 1) continue;
      const Vec3 &a = p.v[key.first], &b = p.v[key.second];
      const auto [ta, tb] = tex[key];
      const double paper = std::hypot(p.vt[tb][0] - p.vt[ta][0], p.vt[tb][1] - p.vt[ta][1]);
      edges[a < b ? Key{a, b} : Key{b, a}].push_back({i, paper, mm * distance(a, b)});
    }
  }
  // The input's own border (an open mesh) is no open seam: its edges, hashed by cell.
  std::map<std::array<long long, 3>, std::vector<std::array<Vec3, 2>>> border;
  const double cell = 0.01;
  auto cell_of = [&](const Vec3& p) {
    return std::array<long long, 3>{std::llround(p[0] / cell), std::llround(p[1] / cell), std::llround(p[2] / cell)};
  };
  {
    std::map<std::pair<int, int>, int> count;
    for (const Tri& t : input.mesh.F)
      for (int k = 0; k < 3; ++k) ++count[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
    for (const auto& [k, c] : count)
      if (c == 1) {
        const Vec3 &a = input.mesh.V[k.first], &b = input.mesh.V[k.second];
        border[cell_of(0.5 * (a + b))].push_back({a, b});
      }
  }
  auto on_border = [&](const Vec3& a_in, const Vec3& b_in) {
    if (border.empty()) return false;
    const Vec3 a = input.normalization.to_normalized(a_in), b = input.normalization.to_normalized(b_in);
    const Vec3 m = 0.5 * (a + b);
    const auto c = cell_of(m);
    const double tol = 0.002 + 0.5 * distance(a, b);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = border.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == border.end()) continue;
          for (const auto& seg : it->second) {
            const Vec3 d = seg[1] - seg[0];
            const double t = std::clamp(dot(m - seg[0], d) / std::max(dot(d, d), 1e-300), 0.0, 1.0);
            if (distance(m, seg[0] + t * d) <= tol) return true;
          }
        }
    return false;
  };
  std::map<std::pair<int, int>, GluedPair> pairs;
  for (const auto& [key, sides] : edges) {
    if (sides.size() != 2) {
      if (sides.size() == 1 && on_border(key.first, key.second)) {
        ++e.border_edges;
        continue;
      }
      e.open_edges += static_cast<int>(sides.size());
      for (const Side& s : sides) e.open_length_mm += s.model;
      continue;
    }
    const bool swap = sides[0].piece > sides[1].piece;
    const Side& s0 = sides[swap ? 1 : 0];
    const Side& s1 = sides[swap ? 0 : 1];
    GluedPair& g = pairs[{s0.piece, s1.piece}];
    g.pieces[0] = s0.piece, g.pieces[1] = s1.piece;
    ++g.edges;
    g.paper_mm[0] += s0.paper, g.paper_mm[1] += s1.paper;
    g.model_mm += s0.model;
  }
  for (auto& [k, g] : pairs) {
    if (g.model_mm > 0) {
      const double base = std::max(g.model_mm, opt.min_seam_mm);
      g.mismatch = std::abs(g.paper_mm[0] - g.paper_mm[1]) / base;
      g.error_vs_3d = std::max(std::abs(g.paper_mm[0] - g.model_mm), std::abs(g.paper_mm[1] - g.model_mm)) / base;
    }
    e.max_mismatch = std::max(e.max_mismatch, g.mismatch);
    e.max_error_vs_3d = std::max(e.max_error_vs_3d, g.error_vs_3d);
    e.glued.push_back(g);
  }

  // Overlaps on each page: the cutting outlines (pieces with their tabs) of the SVGs; without
  // SVGs, the pieces' own outlines from pieces.obj.
  std::vector<std::vector<CutPath>> page_outlines;
  for (int page = 1;; ++page) {
    char name[32];
    std::snprintf(name, sizeof name, "page-%02d.svg", page);
    const fs::path svg = fs::path(dir) / name;
    if (!fs::exists(svg)) break;
    page_outlines.push_back(read_cut_paths(svg.string()));
  }
  for (const auto& outlines : page_outlines) {
    for (std::size_t a = 0; a < outlines.size(); ++a) {
      e.overlaps += crosses_itself(outlines[a].points, opt.crossing_tolerance_mm);
      for (std::size_t b = 0; b < a; ++b) {
        if (outlines[a].piece != outlines[b].piece) {
          e.overlaps += polygons_overlap(outlines[a].points, outlines[b].points);
        } else {
          // A hole of the piece lies inside its outer loop; it must not cross it.
          const bool crossing = [&] {
            const auto& p = outlines[a].points;
            const auto& q = outlines[b].points;
            for (std::size_t i = 0; i < p.size(); ++i)
              for (std::size_t j = 0; j < q.size(); ++j)
                if (crosses_by(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()], opt.crossing_tolerance_mm))
                  return true;
            return false;
          }();
          e.overlaps += crossing;
        }
      }
    }
  }
  return e;
}

bool kit_passes(const KitEvaluation& e, double max_mismatch) {
  return e.overlaps == 0 && e.flipped == 0 && e.max_mismatch <= max_mismatch;
}

std::string evaluation_text(const KitEvaluation& e) {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "pieces            %d on %d pages\n"
                "hausdorff         %.4g of the diagonal (two-sided)\n"
                "mean distance     %.4g of the diagonal\n"
                "stretch |s-1|     mean %.4g, 95th percentile %.4g, max %.4g\n"
                "flipped           %d triangles\n"
                "overlaps          %d\n"
                "glued pairs       %zu, largest mismatch %.4g %%, largest error against 3D %.4g %%\n"
                "open edges        %d (%.1f mm), and %d along the input's own border\n",
                e.pieces, e.pages, e.hausdorff, e.mean_distance, e.stretch_mean, e.stretch_p95, e.stretch_max,
                e.flipped, e.overlaps, e.glued.size(), 100 * e.max_mismatch, 100 * e.max_error_vs_3d, e.open_edges,
                e.open_length_mm, e.border_edges);
  return buf;
}

std::string evaluation_json(const KitEvaluation& e) {
  nlohmann::ordered_json j;
  j["pieces"] = e.pieces;
  j["pages"] = e.pages;
  j["hausdorff_relative"] = e.hausdorff;
  j["mean_distance_relative"] = e.mean_distance;
  j["stretch"] = {{"mean", e.stretch_mean}, {"p95", e.stretch_p95}, {"max", e.stretch_max}};
  j["flipped"] = e.flipped;
  j["overlaps"] = e.overlaps;
  j["open_edges"] = e.open_edges;
  j["open_length_mm"] = e.open_length_mm;
  j["border_edges"] = e.border_edges;
  j["max_mismatch"] = e.max_mismatch;
  j["max_error_vs_3d"] = e.max_error_vs_3d;
  nlohmann::ordered_json g = nlohmann::ordered_json::array();
  for (const GluedPair& p : e.glued)
    g.push_back({{"pieces", {p.pieces[0], p.pieces[1]}},
                 {"edges", p.edges},
                 {"paper_mm", {p.paper_mm[0], p.paper_mm[1]}},
                 {"model_mm", p.model_mm},
                 {"mismatch", p.mismatch},
                 {"error_vs_3d", p.error_vs_3d}});
  j["glued"] = g;
  j["passes"] = kit_passes(e);
  return j.dump(1) + "\n";
}

}  // namespace qc
