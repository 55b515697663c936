#include "evaluate/evaluate_kit.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "core/edge_key.h"
#include "core/errors.h"
#include "core/percentile.h"
#include "core/polygon2d.h"
#include "io/text_scan.h"
#include "mesh/mesh_distance.h"
#include "unfold/measure.h"

namespace qc {
namespace {

struct ObjPiece {
  std::vector<Vec3> v;   // input units
  std::vector<Vec2> vt;  // mm on the page
  std::vector<std::array<int, 3>> fv, ft;
};

/// A file's whole text. \throws InputError (the path, then `why`) if it cannot be opened
std::string read_text(const std::string& path, const char* why = "cannot open") {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": " + why);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Renumbers `faces` (indices into `all`) to the entries of `mine`, which gets the entries of
/// `all` they use in the order first used. `local` (one entry per element of `all`, −1) is
/// scratch, left as it was.
template <typename T>
void localise(std::vector<std::array<int, 3>>& faces, const std::vector<T>& all,
              std::vector<T>& mine, std::vector<int>& local) {
  std::vector<int> taken;
  for (auto& f : faces)
    for (int& i : f) {
      if (local[i] < 0) {
        local[i] = static_cast<int>(mine.size());
        mine.push_back(all[i]);
        taken.push_back(i);
      }
      i = local[i];
    }
  for (int i : taken) local[i] = -1;
}

std::vector<ObjPiece> read_pieces_obj(const std::string& path) {
  const std::string text = read_text(path, "cannot open (is this a quadcraft output folder?)");
  std::vector<ObjPiece> pieces;
  std::vector<Vec3> v;
  std::vector<Vec2> vt;
  io_detail::LineReader lines(text);
  std::string_view line;
  while (lines.next(line)) {
    auto bad = [&](const char* what) {
      return InputError(path + ":" + std::to_string(lines.line_number()) + ": " + what);
    };
    auto numbers = [&](double* out, int n) {
      for (int k = 0; k < n; ++k)
        if (!io_detail::parse_double(io_detail::next_token(line), out[k])) return false;
      return true;
    };
    const std::string_view tag = io_detail::next_token(line);
    if (tag == "o") {
      pieces.emplace_back();
    } else if (tag == "v") {
      Vec3 q;
      if (!numbers(q.data(), 3)) throw bad("a vertex needs three numbers");
      v.push_back(q);
    } else if (tag == "vt") {
      Vec2 t;
      if (!numbers(t.data(), 2)) throw bad("a texture vertex needs two numbers");
      vt.push_back(t);
    } else if (tag == "f") {
      if (pieces.empty()) throw bad("a face before the first object");
      std::array<int, 3> a{}, b{};
      for (int k = 0; k < 3; ++k) {
        const std::string_view w = io_detail::next_token(line);
        if (w.empty()) throw bad("a face needs three corners");
        const std::size_t slash = w.find('/');
        if (slash == std::string_view::npos) throw bad("a face corner needs v/vt");
        long long iv = 0, it = 0;
        if (!io_detail::parse_int(w.substr(0, slash), iv) ||
            !io_detail::parse_int(w.substr(slash + 1), it))
          throw bad("a face corner is not v/vt");
        if (iv < 1 || iv > static_cast<long long>(v.size()) || it < 1 ||
            it > static_cast<long long>(vt.size()))
          throw bad("a face refers to a vertex not defined before it");
        a[k] = static_cast<int>(iv - 1), b[k] = static_cast<int>(it - 1);
      }
      pieces.back().fv.push_back(a);
      pieces.back().ft.push_back(b);
    }
  }
  if (pieces.empty()) throw InputError(path + ": no pieces");
  // Each piece keeps the vertices it uses.
  std::vector<int> local_v(v.size(), -1), local_t(vt.size(), -1);
  for (ObjPiece& p : pieces) localise(p.fv, v, p.v, local_v), localise(p.ft, vt, p.vt, local_t);
  return pieces;
}

/// The path of page `page` (1-based) of a kit: DIR/page-NN.svg.
std::string page_svg(const std::string& dir, int page) {
  char name[32];
  std::snprintf(name, sizeof name, "page-%02d.svg", page);
  return (std::filesystem::path(dir) / name).string();
}

/// The points of an SVG path's `d` as quadcraft writes it (M, L and Z with absolute
/// coordinates).
std::vector<Vec2> path_points(std::string_view d) {
  std::vector<Vec2> points;
  double xy[2];
  int have = 0;
  // Numbers run up to a blank or a command letter; a letter or anything unreadable ends
  // the number it touches, as a stream would stop there.
  for (std::size_t i = 0; i < d.size();) {
    const char c = d[i];
    if (io_detail::is_blank(c) || c == '\n' || c == 'M' || c == 'L' || c == 'Z') {
      ++i;
      continue;
    }
    const char* first = d.data() + i;
    const auto r = std::from_chars(first + (c == '+'), d.data() + d.size(), xy[have]);
    if (r.ec != std::errc()) break;
    i = static_cast<std::size_t>(r.ptr - d.data());
    if (++have == 2) points.push_back({xy[0], xy[1]}), have = 0;
  }
  return points;
}

/// A closed path of a page's `cut` group, and the piece it belongs to (its id up to a '-':
/// "P7" and "P7-1" are the outer loop and a hole of one piece).
struct CutPath {
  std::string piece;
  std::vector<Vec2> points;
};

/// The closed paths of the `cut` group of a page SVG written by quadcraft.
std::vector<CutPath> read_cut_paths(const std::string& path) {
  const std::string s = read_text(path);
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
    std::vector<Vec2> poly = path_points(std::string_view(s).substr(d + 4, close - d - 4));
    if (poly.size() >= 3)
      paths.push_back({piece.empty() ? std::to_string(paths.size()) : piece, std::move(poly)});
    at = close;
  }
  return paths;
}

/// The tabs' fold lines of every page (the open paths of its `score` group, written by
/// quadcraft), looked up by their segments.
class FoldLines {
 public:
  FoldLines(const std::string& dir, int pages) {
    pages_.resize(std::max(pages, 0));
    for (int page = 0; page < pages; ++page) {
      const std::string svg = page_svg(dir, page + 1);
      if (!std::filesystem::exists(svg)) continue;
      const std::string s = read_text(svg);
      const std::size_t g = s.find("<g id=\"score\"");
      if (g == std::string::npos) continue;
      const std::size_t end = s.find("</g>", g);
      for (std::size_t at = g;;) {
        const std::size_t d = s.find(" d=\"", at);
        if (d == std::string::npos || d > end) break;
        const std::size_t close = s.find('"', d + 4);
        const std::vector<Vec2> line =
            path_points(std::string_view(s).substr(d + 4, close - d - 4));
        for (std::size_t k = 0; k + 1 < line.size(); ++k) {
          pages_[page][cell(line[k])].push_back({line[k], line[k + 1]});
          pages_[page][cell(line[k + 1])].push_back({line[k + 1], line[k]});
        }
        at = close;
      }
    }
  }

  /// Whether a fold line on the page runs along the segment ab (both ends within 0.01 mm).
  bool along(int page, const Vec2& a, const Vec2& b) const {
    if (page < 0 || page >= static_cast<int>(pages_.size())) return false;
    const auto c = cell(a);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = pages_[page].find({c.first + dx, c.second + dy});
        if (it == pages_[page].end()) continue;
        for (const auto& [p, q] : it->second)
          if (length(p - a) <= kTol && length(q - b) <= kTol) return true;
      }
    return false;
  }

 private:
  static constexpr double kTol = 0.01;
  static std::pair<long long, long long> cell(const Vec2& p) {
    return {std::llround(p[0] / (4 * kTol)), std::llround(p[1] / (4 * kTol))};
  }
  std::vector<std::map<std::pair<long long, long long>, std::vector<std::pair<Vec2, Vec2>>>> pages_;
};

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
  return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) &&
         ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

/// An outline crosses itself by more than eps (mm).
bool crosses_itself(const std::vector<Vec2>& p, double eps) {
  const std::size_t n = p.size();
  for (const auto& c : polygon_crossings(p))
    if (crosses_by(p[c[0]], p[(c[0] + 1) % n], p[c[1]], p[(c[1] + 1) % n], eps)) return true;
  return false;
}

nlohmann::json read_report(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (is this a quadcraft output folder?)");
  nlohmann::json report;
  try {
    report = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
  if (!report.is_object()) throw InputError(path + ": not a quadcraft report (no JSON object)");
  if (!report.contains("scale_mm_per_unit") || !report["scale_mm_per_unit"].is_number())
    throw InputError(path + ": no \"scale_mm_per_unit\" (written by quadcraft unfold)");
  const double mm = report["scale_mm_per_unit"].get<double>();
  if (!(mm > 0) || !std::isfinite(mm))
    throw InputError(path + ": \"scale_mm_per_unit\" is " + report["scale_mm_per_unit"].dump() +
                     ", not a positive number");
  return report;
}

/// The report and pieces.obj must describe the same pieces: as many, each with as many
/// triangles (when the report lists them). A file cut short, or the files of two kits mixed,
/// disagree here.
void check_pieces_against_report(const std::vector<ObjPiece>& pieces, const nlohmann::json& report,
                                 const std::string& obj_path, const std::string& report_path) {
  if (!report.contains("pieces") || !report["pieces"].is_array()) return;
  const nlohmann::json& listed = report["pieces"];
  if (listed.size() != pieces.size())
    throw InputError(obj_path + ": " + std::to_string(pieces.size()) + " pieces, but " +
                     report_path + " lists " + std::to_string(listed.size()) +
                     " (a file cut short, or files of two kits?)");
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const nlohmann::json& p = listed[i];
    if (!p.is_object() || !p.contains("triangles") || !p["triangles"].is_number_integer()) continue;
    const long long want = p["triangles"].get<long long>();
    if (want != static_cast<long long>(pieces[i].fv.size()))
      throw InputError(obj_path + ": piece " + std::to_string(i) + " has " +
                       std::to_string(pieces[i].fv.size()) + " triangles, but " + report_path +
                       " says " + std::to_string(want) +
                       " (a file cut short, or files of two kits?)");
  }
}

/// Whether the report says it was made from another mesh than `input`: its "input" facts (face
/// and vertex counts after repair, bounding box in input units) against the input's. Empty
/// when they agree or the report has none.
std::string input_mismatch(const nlohmann::json& report, const LoadedMesh& input) {
  if (!report.contains("input") || !report["input"].is_object()) return {};
  const nlohmann::json& in = report["input"];
  const long long faces = static_cast<long long>(input.mesh.F.size()),
                  vertices = static_cast<long long>(input.mesh.V.size());
  if (in.value("faces", faces) != faces || in.value("vertices", vertices) != vertices)
    return "the kit was made from a mesh of " + std::to_string(in.value("faces", 0LL)) +
           " faces and " + std::to_string(in.value("vertices", 0LL)) + " vertices, the input has " +
           std::to_string(faces) + " and " + std::to_string(vertices);
  if (in.contains("bbox") && in["bbox"].is_object()) {
    const double diag = input.normalization.length_to_input(1.0);
    Vec3 lo{}, hi{};
    for (int k = 0; k < 3; ++k) lo[k] = hi[k] = input.normalization.to_input(input.mesh.V[0])[k];
    for (const Vec3& v : input.mesh.V) {
      const Vec3 p = input.normalization.to_input(v);
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    }
    try {
      const auto rmin = in["bbox"].at("min").get<std::vector<double>>(),
                 rmax = in["bbox"].at("max").get<std::vector<double>>();
      for (int k = 0; k < 3 && rmin.size() == 3 && rmax.size() == 3; ++k)
        if (std::abs(rmin[k] - lo[k]) > 1e-6 * diag || std::abs(rmax[k] - hi[k]) > 1e-6 * diag)
          return "the kit was made from a mesh with another bounding box than the input's";
    } catch (const std::exception&) {
      return "report.json: \"input\" has a malformed bounding box";
    }
  }
  return {};
}

/// Two-sided sampled Hausdorff and mean distances between the pieces and the input.
void measure_distances(const std::vector<ObjPiece>& pieces, const LoadedMesh& input,
                       const EvaluateOptions& opt, KitEvaluation& e) {
  Mesh all;
  for (const ObjPiece& p : pieces) {
    const int base = static_cast<int>(all.V.size());
    for (const Vec3& q : p.v) all.V.push_back(input.normalization.to_normalized(q));
    for (const auto& f : p.fv) all.F.push_back({f[0] + base, f[1] + base, f[2] + base});
  }
  e.distances_measured = true;
  // A kit far larger than the input (another mesh's, or at another scale) is no kit of it: its
  // distance is beyond the cap, and sampling it would take forever.
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  for (std::size_t i = 0; i < all.V.size(); ++i)
    for (int k = 0; k < 3; ++k)
      lo[k] = i ? std::min(lo[k], all.V[i][k]) : all.V[i][k],
      hi[k] = i ? std::max(hi[k], all.V[i][k]) : all.V[i][k];
  if (!(distance(lo, hi) <= 10)) {
    e.hausdorff = e.mean_distance = opt.max_distance;
    e.hausdorff_capped = true;
    return;
  }
  // At most about 4·10⁶ samples on each side, whatever the meshes' areas.
  auto spacing_for = [&](const Mesh& m) {
    double area = 0;
    for (const Tri& t : m.F)
      area += 0.5 * norm(cross(m.V[t[1]] - m.V[t[0]], m.V[t[2]] - m.V[t[0]]));
    return std::max(opt.sample_spacing, std::sqrt(area / 2e6));
  };
  const double s_kit = spacing_for(all), s_input = spacing_for(input.mesh);
  const FarthestSample h1 = sampled_farthest(all, input.mesh, s_kit, opt.max_distance);
  const FarthestSample h2 = sampled_farthest(input.mesh, all, s_input, opt.max_distance);
  e.hausdorff_from_kit = h1.distance, e.hausdorff_from_input = h2.distance;
  e.farthest_kit_point = input.normalization.to_input(h1.point);
  e.farthest_input_point = input.normalization.to_input(h2.point);
  e.hausdorff = std::max(h1.distance, h2.distance);
  e.hausdorff_capped = e.hausdorff >= opt.max_distance;
  e.mean_distance = 0.5 * (sampled_mean_distance(all, input.mesh, s_kit, opt.max_distance) +
                           sampled_mean_distance(input.mesh, all, s_input, opt.max_distance));
}

/// Stretch |σ − 1| of every triangle's 3D → paper map at the print scale, and the triangles
/// turned over (against their piece's majority) or flat on paper.
void measure_stretch_and_flips(const std::vector<ObjPiece>& pieces, double mm,
                               const EvaluateOptions& opt, KitEvaluation& e) {
  std::vector<std::array<double, 2>> samples;  // (stretch, 3D area) per triangle
  double total_area = 0;
  for (const ObjPiece& p : pieces) {
    int positive = 0, negative = 0;
    std::vector<double> signed_areas;
    const std::size_t first = samples.size();
    for (std::size_t f = 0; f < p.fv.size(); ++f) {
      const Vec3 a = mm * p.v[p.fv[f][0]], b = mm * p.v[p.fv[f][1]], c = mm * p.v[p.fv[f][2]];
      const Vec2 &u0 = p.vt[p.ft[f][0]], &u1 = p.vt[p.ft[f][1]], &u2 = p.vt[p.ft[f][2]];
      const Vec3 e1 = b - a, e2 = c - a;
      const double l1 = norm(e1), area3 = 0.5 * norm(cross(e1, e2));
      const double sa =
          0.5 * ((u1[0] - u0[0]) * (u2[1] - u0[1]) - (u2[0] - u0[0]) * (u1[1] - u0[1]));
      // A triangle without area in 3D (a sliver of the input) has none on paper either: it
      // cannot be turned over.
      if (!(area3 > opt.min_triangle_mm2) || is_sliver_triangle(a, b, c)) continue;
      signed_areas.push_back(sa);
      (sa > 0 ? positive : negative) += 1;
      if (!(l1 > 0)) continue;
      const double x = dot(e1, e2) / l1, y = 2 * area3 / l1;
      const double p00 = u1[0] - u0[0], p01 = u2[0] - u0[0], p10 = u1[1] - u0[1],
                   p11 = u2[1] - u0[1];
      const double j00 = p00 / l1, j01 = (p01 - p00 * x / l1) / y, j10 = p10 / l1,
                   j11 = (p11 - p10 * x / l1) / y;
      const double s1 = 0.5 * (std::hypot(j00 + j11, j10 - j01) + std::hypot(j00 - j11, j10 + j01));
      const double s2 = s1 > 0 ? std::abs(j00 * j11 - j01 * j10) / s1 : 0;
      const double st = std::max(std::abs(s1 - 1), std::abs(s2 - 1));
      samples.push_back({st, area3});
      total_area += area3;
    }
    // Paper pieces keep one orientation; triangles against the majority (or flat) are flipped.
    const bool up = positive >= negative;
    for (double sa : signed_areas) e.flipped += up ? sa <= 0 : sa >= 0;
    std::vector<std::array<double, 2>> own(samples.begin() + static_cast<std::ptrdiff_t>(first),
                                           samples.end());
    e.piece_stretch.push_back(weighted_p95_and_max(own));
  }
  if (total_area > 0) {
    const std::array<double, 2> p95_max = weighted_p95_and_max(samples);  // sorts them by stretch
    double mean = 0;
    for (const auto& s : samples) mean += s[0] * s[1];
    e.stretch_mean = mean / total_area;
    e.stretch_p95 = p95_max[0], e.stretch_max = p95_max[1];
  }
}

/// The input mesh's own border (an open mesh): its edges, each listed in every grid cell it
/// passes through, so that any point near an edge finds it among the 27 cells around it.
class BorderIndex {
 public:
  BorderIndex(const Mesh& m, double tolerance)
      : tol_(tolerance), cell_(std::max(4 * tolerance, 1e-6)) {
    // The edges of one face only: every edge's key sorted, the keys that appear once.
    std::vector<std::uint64_t> keys;
    keys.reserve(3 * m.F.size());
    for (const Tri& t : m.F)
      for (int k = 0; k < 3; ++k) keys.push_back(packed_edge_key(t[k], t[(k + 1) % 3]));
    tbb::parallel_sort(keys.begin(), keys.end());
    for (std::size_t u = 0; u < keys.size(); ++u) {
      if ((u > 0 && keys[u - 1] == keys[u]) || (u + 1 < keys.size() && keys[u + 1] == keys[u]))
        continue;
      const Vec3 &a = m.V[keys[u] >> 32], &b = m.V[keys[u] & 0xffffffffu];
      const int id = static_cast<int>(segments_.size());
      segments_.push_back({a, b});
      // Samples at most half a cell apart: every point within tol of the edge is within
      // tol + cell/4 < cell of a sample, so in one of the 27 cells around its own.
      const int steps = std::max(1, static_cast<int>(std::ceil(2 * distance(a, b) / cell_)));
      for (int s = 0; s <= steps; ++s) {
        std::vector<int>& list = cells_[cell_of(a + (static_cast<double>(s) / steps) * (b - a))];
        if (list.empty() || list.back() != id) list.push_back(id);
      }
    }
  }
  bool empty() const { return segments_.empty(); }
  /// Whether p lies within the tolerance of a border edge.
  bool near(const Vec3& p) const {
    const auto c = cell_of(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells_.end()) continue;
          for (int id : it->second) {
            const Vec3 &a = segments_[id][0], d = segments_[id][1] - segments_[id][0];
            const double t = std::clamp(dot(p - a, d) / std::max(dot(d, d), 1e-300), 0.0, 1.0);
            if (distance(p, a + t * d) <= tol_) return true;
          }
        }
    return false;
  }

 private:
  std::array<long long, 3> cell_of(const Vec3& p) const {
    return {std::llround(p[0] / cell_), std::llround(p[1] / cell_), std::llround(p[2] / cell_)};
  }
  double tol_, cell_;
  std::vector<std::array<Vec3, 2>> segments_;
  std::map<std::array<long long, 3>, std::vector<int>> cells_;
};

/// Glued pairs (boundary edges of two pieces with the same 3D end points, their lengths on
/// paper against each other and against 3D), edges along the input's own border, and open
/// edges (neither).
void match_edges(const std::vector<ObjPiece>& pieces, const std::vector<int>& page_of,
                 const FoldLines& folds, const LoadedMesh& input, double mm,
                 const EvaluateOptions& opt, KitEvaluation& e) {
  struct Side {
    int piece;
    double paper, model;
    bool tab;  ///< a fold line runs along it
  };
  std::map<Key, std::vector<Side>> edges;
  for (int i = 0; i < static_cast<int>(pieces.size()); ++i) {
    const ObjPiece& p = pieces[i];
    // The piece's boundary edges: those of one face only, in the order of their keys.
    struct Use {
      EdgeKey key;
      int ta, tb;  ///< texture vertices at key.first and key.second
    };
    std::vector<Use> uses;
    uses.reserve(3 * p.fv.size());
    for (std::size_t f = 0; f < p.fv.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = p.fv[f][k], b = p.fv[f][(k + 1) % 3];
        const int ta = p.ft[f][k], tb = p.ft[f][(k + 1) % 3];
        uses.push_back(a < b ? Use{{a, b}, ta, tb} : Use{{b, a}, tb, ta});
      }
    std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) { return x.key < y.key; });
    for (std::size_t u = 0; u < uses.size(); ++u) {
      if ((u > 0 && uses[u - 1].key == uses[u].key) ||
          (u + 1 < uses.size() && uses[u + 1].key == uses[u].key))
        continue;
      const Vec3 &a = p.v[uses[u].key.first], &b = p.v[uses[u].key.second];
      const int ta = uses[u].ta, tb = uses[u].tb;
      const double paper = distance(p.vt[ta], p.vt[tb]);
      const bool tab = folds.along(page_of[i], p.vt[ta], p.vt[tb]) ||
                       folds.along(page_of[i], p.vt[tb], p.vt[ta]);
      edges[a < b ? Key{a, b} : Key{b, a}].push_back({i, paper, mm * distance(a, b), tab});
    }
  }
  const BorderIndex border(input.mesh, opt.border_tolerance);
  auto on_border = [&](const Vec3& a_in, const Vec3& b_in) {
    if (border.empty()) return false;
    const Vec3 a = input.normalization.to_normalized(a_in),
               b = input.normalization.to_normalized(b_in);
    return border.near(a) && border.near(b) && border.near(0.5 * (a + b));
  };
  std::map<std::pair<int, int>, GluedPair> pairs;
  for (const auto& [key, sides] : edges) {
    if (sides.size() != 2) {
      if (sides.size() == 1 && on_border(key.first, key.second)) {
        ++e.border_edges;
        continue;
      }
      e.open_edges += static_cast<int>(sides.size());
      for (const Side& s : sides) e.open_length_mm += s.model, e.boundary_length_mm += s.model;
      continue;
    }
    e.boundary_length_mm += sides[0].model + sides[1].model;
    const bool swap = sides[0].piece > sides[1].piece;
    const Side& s0 = sides[swap ? 1 : 0];
    const Side& s1 = sides[swap ? 0 : 1];
    GluedPair& g = pairs[{s0.piece, s1.piece}];
    g.pieces[0] = s0.piece, g.pieces[1] = s1.piece;
    ++g.edges;
    g.paper_mm[0] += s0.paper, g.paper_mm[1] += s1.paper;
    g.model_mm += s0.model;
    if (s0.tab || s1.tab) g.tabbed_mm += s0.model;
  }
  for (auto& [k, g] : pairs) {
    if (g.model_mm > 0) {
      const double base = std::max(g.model_mm, opt.min_seam_mm);
      g.mismatch = std::abs(g.paper_mm[0] - g.paper_mm[1]) / base;
      g.error_vs_3d =
          std::max(std::abs(g.paper_mm[0] - g.model_mm), std::abs(g.paper_mm[1] - g.model_mm)) /
          base;
    }
    e.max_mismatch = std::max(e.max_mismatch, g.mismatch);
    e.max_error_vs_3d = std::max(e.max_error_vs_3d, g.error_vs_3d);
    e.glued.push_back(g);
  }
  double glued_mm = 0, bare_mm = 0;
  for (const GluedPair& g : e.glued) {
    e.pairs_without_tab += g.tabbed_mm <= 0;
    glued_mm += g.model_mm;
    bare_mm += g.model_mm - g.tabbed_mm;
  }
  e.glue_without_tab_share = glued_mm > 0 ? bare_mm / glued_mm : 0.0;
}

/// Overlaps on each page: the cutting outlines (pieces with their tabs) of the SVG pages.
void count_overlaps(const std::string& dir, const EvaluateOptions& opt, KitEvaluation& e) {
  namespace fs = std::filesystem;
  std::vector<std::vector<CutPath>> page_outlines;
  for (int page = 1;; ++page) {
    const std::string svg = page_svg(dir, page);
    if (!fs::exists(svg)) break;
    page_outlines.push_back(read_cut_paths(svg));
  }
  e.svg_pages = static_cast<int>(page_outlines.size());
  for (const auto& outlines : page_outlines) {
    std::map<std::string, std::vector<std::vector<Vec2>>> regions;  // piece → its loops
    for (std::size_t a = 0; a < outlines.size(); ++a) {
      e.overlaps += crosses_itself(outlines[a].points, opt.crossing_tolerance_mm);
      regions[outlines[a].piece].push_back(outlines[a].points);
      for (std::size_t b = 0; b < a; ++b) {
        if (outlines[a].piece != outlines[b].piece) continue;
        // A hole of the piece lies inside its outer loop; it must not cross it.
        const auto& p = outlines[a].points;
        const auto& q = outlines[b].points;
        bool crossing = false;
        for (std::size_t i = 0; i < p.size() && !crossing; ++i)
          for (std::size_t j = 0; j < q.size() && !crossing; ++j)
            crossing = crosses_by(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()],
                                  opt.crossing_tolerance_mm);
        e.overlaps += crossing;
      }
    }
    // Two pieces overlap where their regions do (a piece inside another's hole does not).
    for (auto a = regions.begin(); a != regions.end(); ++a)
      for (auto b = regions.begin(); b != a; ++b)
        e.overlaps += regions_overlap(a->second, b->second);
  }
}

/// Every piece triangle's centroid, on its page and on the model.
std::vector<PrintedPoint> centroids(const std::vector<ObjPiece>& pieces,
                                    const std::vector<int>& page_of) {
  std::vector<PrintedPoint> out;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const ObjPiece& p = pieces[i];
    for (std::size_t f = 0; f < p.fv.size(); ++f) {
      PrintedPoint q;
      q.page = page_of[i];
      for (int k = 0; k < 3; ++k) {
        q.point = q.point + (1.0 / 3) * p.v[p.fv[f][k]];
        q.at_mm = q.at_mm + (1.0 / 3) * p.vt[p.ft[f][k]];
      }
      out.push_back(q);
    }
  }
  return out;
}

}  // namespace

/// The printed texts of a page SVG written by quadcraft (its `labels` group's <text> elements:
/// x, y and the text), each with the pieces whose cutting outline holds its point.
std::vector<std::pair<std::string, std::vector<int>>> texts_in_pieces(const std::string& path) {
  const std::vector<CutPath> outlines = read_cut_paths(path);
  const std::string s = read_text(path);
  std::vector<std::pair<std::string, std::vector<int>>> out;
  auto attribute = [&](std::size_t tag, std::size_t close, const char* name) {
    const std::string key = std::string(" ") + name + "=\"";
    const std::size_t at = s.find(key, tag);
    return at < close ? std::strtod(s.c_str() + at + key.size(), nullptr) : 0.0;
  };
  for (std::size_t at = 0;;) {
    const std::size_t tag = s.find("<text", at);
    if (tag == std::string::npos) break;
    const std::size_t close = s.find('>', tag), end = s.find("</text>", close);
    if (close == std::string::npos || end == std::string::npos) break;
    const Vec2 p{attribute(tag, close, "x"), attribute(tag, close, "y")};
    // Inside a piece: inside an odd number of its loops (its outline, not a hole).
    std::map<std::string, int> loops_round;
    for (const CutPath& c : outlines) loops_round[c.piece] += point_in_polygon(p, c.points);
    std::vector<int> pieces;
    for (const auto& [name, count] : loops_round)
      if (count % 2 == 1 && name.size() > 1 && name[0] == 'P')
        pieces.push_back(std::atoi(name.c_str() + 1));
    out.push_back({s.substr(close + 1, end - close - 1), std::move(pieces)});
    at = end;
  }
  return out;
}

/// seams_without_label and pairs_without_label: each glued seam of report.json against the
/// texts printed inside its two pieces (twice inside a piece glued to itself).
void count_unlabelled(const std::string& dir, const nlohmann::json& report, KitEvaluation& e) {
  std::map<std::pair<std::string, int>, int> printed;  // (text, piece) → times
  for (int page = 1;; ++page) {
    const std::string svg = page_svg(dir, page);
    if (!std::filesystem::exists(svg)) break;
    for (const auto& [text, pieces] : texts_in_pieces(svg))
      for (int piece : pieces) ++printed[{text, piece}];
  }
  if (!report.contains("seams") || !report["seams"].is_array()) return;
  std::map<std::pair<int, int>, bool> labelled;  // pair of pieces → some seam labelled
  for (const nlohmann::json& seam : report["seams"]) {
    if (!seam.is_object() || !seam.contains("pieces") || !seam["pieces"].is_array() ||
        seam["pieces"].size() != 2 || !seam["pieces"][0].is_number_integer() ||
        !seam["pieces"][1].is_number_integer() || !seam.contains("label") ||
        !seam["label"].is_string() || (seam.contains("closed") && seam["closed"] == true))
      continue;
    const int a = seam["pieces"][0].get<int>(), b = seam["pieces"][1].get<int>();
    if (a < 0 || b < 0) continue;
    const std::string label = seam["label"].get<std::string>();
    const auto times = [&](int piece) {
      const auto it = printed.find({label, piece});
      return it == printed.end() ? 0 : it->second;
    };
    const bool both = a == b ? times(a) >= 2 : times(a) >= 1 && times(b) >= 1;
    e.seams_without_label += !both;
    labelled[std::minmax(a, b)] |= both;
  }
  for (const auto& [pair, both] : labelled) e.pairs_without_label += !both;
}

namespace {

/// Runs the tasks at once (TBB); when some throw, rethrows the error of the first of them in
/// the list, so that the error does not depend on which finished first.
void in_parallel(const std::vector<std::function<void()>>& tasks) {
  std::vector<std::exception_ptr> errors(tasks.size());
  tbb::parallel_for(std::size_t(0), tasks.size(), [&](std::size_t i) {
    try {
      tasks[i]();
    } catch (...) {
      errors[i] = std::current_exception();
    }
  });
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
}

}  // namespace

KitEvaluation evaluate_kit(const std::string& dir, const LoadedMesh& input,
                           const EvaluateOptions& opt) {
  namespace fs = std::filesystem;
  const std::string report_path = (fs::path(dir) / "report.json").string();
  const std::string obj_path = (fs::path(dir) / "pieces.obj").string();
  const nlohmann::json report = read_report(report_path);
  KitEvaluation e;
  const double mm = report["scale_mm_per_unit"].get<double>();
  e.scale_mm_per_unit = mm;
  const std::vector<ObjPiece> pieces = read_pieces_obj(obj_path);
  check_pieces_against_report(pieces, report, obj_path, report_path);
  e.pieces = static_cast<int>(pieces.size());
  e.pages = report.value("pages", 0);
  if (const std::string m = input_mismatch(report, input); !m.empty()) e.problems.push_back(m);
  if (opt.distances) measure_distances(pieces, input, opt, e);
  std::vector<int> page_of(pieces.size(), -1);
  if (report.contains("pieces") && report["pieces"].is_array())
    for (std::size_t i = 0; i < pieces.size() && i < report["pieces"].size(); ++i)
      if (const auto& entry = report["pieces"][i];
          entry.is_object() && entry.contains("page") && entry["page"].is_number_integer())
        page_of[i] = entry["page"].get<int>() - 1;
  // Four measures of separate figures, side by side; an error is the first one's in this order.
  in_parallel({[&] { measure_stretch_and_flips(pieces, mm, opt, e); },
               [&] { match_edges(pieces, page_of, FoldLines(dir, e.pages), input, mm, opt, e); },
               [&] { count_overlaps(dir, opt, e); }, [&] { count_unlabelled(dir, report, e); }});
  e.open_share = e.boundary_length_mm > 0 ? e.open_length_mm / e.boundary_length_mm : 0.0;
  if (opt.colour && input.colour.any())
    e.colour = measure_printed_colour(dir, e.pages, centroids(pieces, page_of), input);
  if (e.svg_pages != e.pages)
    e.problems.push_back(report_path + " gives " + std::to_string(e.pages) +
                         " pages, the folder has " + std::to_string(e.svg_pages) +
                         " page SVG files");
  return e;
}

std::vector<std::string> strict_failures(const KitEvaluation& e, const StrictLimits& limits) {
  std::vector<std::string> out = e.problems;
  char buf[200];
  if (e.overlaps > 0) out.push_back(std::to_string(e.overlaps) + " overlaps on the pages");
  if (e.flipped > 0) out.push_back(std::to_string(e.flipped) + " flipped triangles");
  if (e.max_mismatch > limits.max_mismatch) {
    std::snprintf(buf, sizeof buf, "largest glued-edge mismatch %.3g %% > %.3g %%",
                  100 * e.max_mismatch, 100 * limits.max_mismatch);
    out.push_back(buf);
  }
  if (e.open_share > limits.max_open_share) {
    std::snprintf(buf, sizeof buf,
                  "%.3g %% of the piece boundary glues to nothing (open edges; at most %.3g %%)",
                  100 * e.open_share, 100 * limits.max_open_share);
    out.push_back(buf);
  }
  if (e.distances_measured && e.hausdorff > limits.max_hausdorff) {
    std::snprintf(buf, sizeof buf,
                  "the pieces are %s%.3g of the diagonal from the input (at most %.3g)",
                  e.hausdorff_capped ? "more than " : "", e.hausdorff, limits.max_hausdorff);
    out.push_back(buf);
  }
  return out;
}

bool kit_passes(const KitEvaluation& e, double max_mismatch) {
  StrictLimits limits;
  limits.max_mismatch = max_mismatch;
  return strict_failures(e, limits).empty();
}

std::string evaluation_text(const KitEvaluation& e) {
  char buf[2048];
  char hausdorff[64];
  std::snprintf(hausdorff, sizeof hausdorff, "%s%.4g", e.hausdorff_capped ? "> " : "", e.hausdorff);
  std::snprintf(
      buf, sizeof buf,
      "pieces            %d on %d pages\n"
      "hausdorff         %s of the diagonal (two-sided)\n"
      "mean distance     %.4g of the diagonal\n"
      "stretch |s-1|     mean %.4g, 95th percentile %.4g, max %.4g\n"
      "flipped           %d triangles\n"
      "overlaps          %d\n"
      "glued pairs       %zu, largest mismatch %.4g %%, largest error against 3D %.4g %%\n"
      "without a tab     %d glued pairs; %.3g %% of the glued length has a tab on neither side\n"
      "without a label   %d glued pairs (%d seams) not labelled on both sides\n"
      "open edges        %d (%.1f mm, %.3g %% of the piece boundary), and %d along the input's own "
      "border\n",
      e.pieces, e.pages, e.distances_measured ? hausdorff : "not measured", e.mean_distance,
      e.stretch_mean, e.stretch_p95, e.stretch_max, e.flipped, e.overlaps, e.glued.size(),
      100 * e.max_mismatch, 100 * e.max_error_vs_3d, e.pairs_without_tab,
      100 * e.glue_without_tab_share, e.pairs_without_label, e.seams_without_label, e.open_edges,
      e.open_length_mm, 100 * e.open_share, e.border_edges);
  std::string out = buf;
  if (e.distances_measured && !e.hausdorff_capped) {
    std::snprintf(
        buf, sizeof buf,
        "farthest          pieces from input %.4g at (%.6g, %.6g, %.6g), input from pieces %.4g at "
        "(%.6g, %.6g, %.6g)\n",
        e.hausdorff_from_kit, e.farthest_kit_point[0], e.farthest_kit_point[1],
        e.farthest_kit_point[2], e.hausdorff_from_input, e.farthest_input_point[0],
        e.farthest_input_point[1], e.farthest_input_point[2]);
    out += buf;
  }
  // The pieces that strain most (by their 95th percentile), as a person would look them up.
  std::vector<int> order(e.piece_stretch.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return e.piece_stretch[a][0] > e.piece_stretch[b][0]; });
  int over = 0;
  for (const auto& ps : e.piece_stretch) over += ps[0] > 0.02 || ps[1] > 0.05;
  std::snprintf(buf, sizeof buf, "stretch by piece  %d of %zu over 2 %% (p95) or 5 %% (max)", over,
                e.piece_stretch.size());
  out += buf;
  for (std::size_t k = 0; k < order.size() && k < 3; ++k) {
    std::snprintf(buf, sizeof buf, "%s piece %d %.3g / %.3g", k == 0 ? "; most:" : ",",
                  order[k] + 1, e.piece_stretch[order[k]][0], e.piece_stretch[order[k]][1]);
    out += buf;
  }
  out += "\n";
  if (e.colour.input_has_colour) {
    std::snprintf(buf, sizeof buf,
                  "printed colour    %d images; %.1f %% of %d piece points within 30/255 of the "
                  "model's colour, "
                  "median %.1f, 95th percentile %.1f; %d points not coloured\n",
                  e.colour.images, 100 * e.colour.within_30, e.colour.samples - e.colour.uncovered,
                  e.colour.median_error, e.colour.p95_error, e.colour.uncovered);
    out += buf;
  }
  for (const std::string& p : e.problems) out += "problem           " + p + "\n";
  return out;
}

std::string evaluation_json(const KitEvaluation& e) {
  nlohmann::ordered_json j;
  j["pieces"] = e.pieces;
  j["pages"] = e.pages;
  j["hausdorff_relative"] = e.hausdorff;
  j["hausdorff_capped"] = e.hausdorff_capped;
  if (e.distances_measured && !e.hausdorff_capped) {
    auto at = [](const Vec3& p) { return nlohmann::json::array({p[0], p[1], p[2]}); };
    j["hausdorff_from_kit"] = {{"relative", e.hausdorff_from_kit},
                               {"at", at(e.farthest_kit_point)}};
    j["hausdorff_from_input"] = {{"relative", e.hausdorff_from_input},
                                 {"at", at(e.farthest_input_point)}};
  }
  j["mean_distance_relative"] = e.mean_distance;
  j["stretch"] = {{"mean", e.stretch_mean}, {"p95", e.stretch_p95}, {"max", e.stretch_max}};
  nlohmann::ordered_json per_piece = nlohmann::ordered_json::array();
  for (const auto& ps : e.piece_stretch) per_piece.push_back({{"p95", ps[0]}, {"max", ps[1]}});
  j["piece_stretch"] = per_piece;
  j["flipped"] = e.flipped;
  j["overlaps"] = e.overlaps;
  j["open_edges"] = e.open_edges;
  j["open_length_mm"] = e.open_length_mm;
  j["boundary_length_mm"] = e.boundary_length_mm;
  j["open_share"] = e.open_share;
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
                 {"error_vs_3d", p.error_vs_3d},
                 {"tabbed_mm", p.tabbed_mm}});
  j["glued"] = g;
  j["pairs_without_tab"] = e.pairs_without_tab;
  j["glue_without_tab_share"] = e.glue_without_tab_share;
  j["pairs_without_label"] = e.pairs_without_label;
  j["seams_without_label"] = e.seams_without_label;
  j["colour"] = {{"input_has_colour", e.colour.input_has_colour},
                 {"images", e.colour.images},
                 {"samples", e.colour.samples},
                 {"uncovered", e.colour.uncovered},
                 {"within_30", e.colour.within_30},
                 {"median_error", e.colour.median_error},
                 {"p95_error", e.colour.p95_error}};
  j["problems"] = e.problems;
  j["strict_failures"] = strict_failures(e);
  j["passes"] = kit_passes(e);
  return j.dump(1) + "\n";
}

}  // namespace qc
