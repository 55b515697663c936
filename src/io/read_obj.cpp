// Wavefront OBJ: `v x y z [w]` or `v x y z r g b` (a colour per vertex), `vt u v [w]`,
// `f a b c ...` with a, a/t, a//n or a/t/n, negative indices relative to the end, `g`/`o`
// groups, `mtllib` files (MTL: `newmtl`, `Kd`, `map_Kd`) and `usemtl`. Everything else (vn, s,
// l, ...) is skipped.
#include "io/read_obj.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <unordered_map>

#include "core/errors.h"
#include "io/read_error.h"
#include "io/read_file.h"
#include "io/read_mesh.h"
#include "io/text_scan.h"

namespace qc::io_detail {
namespace {

namespace fs = std::filesystem;

/// The rest of a line without its leading and trailing blanks.
std::string trimmed(std::string_view rest) {
  skip_blanks(rest);
  std::string s(rest);
  while (!s.empty() && is_blank(s.back())) s.pop_back();
  return s;
}

/// Reads the MTL file `path`: each `newmtl` a material (its `Kd`, and its `map_Kd` texture read
/// from beside the MTL file), added to `soup.materials`, `index` and `defined` (a name already
/// used by `usemtl` fills that material in). What cannot be read is a warning.
void read_mtl(const std::string& obj_name, const std::string& path, PolygonSoup& soup,
              std::unordered_map<std::string, int>& index, std::set<std::string>& defined) {
  std::string text;
  try {
    text = read_file_bytes(path);
  } catch (const InputError& e) {
    soup.warnings.push_back(obj_name + ": material library cannot be read (" + e.what() +
                            "); its materials are left out");
    return;
  }
  LineReader lines(without_bom(text));
  std::string_view line;
  SurfaceMaterial* m = nullptr;
  while (lines.next(line)) {
    std::string_view rest = line;
    const std::string_view key = next_token(rest);
    if (key == "newmtl") {
      const std::string name = trimmed(rest);
      auto [it, fresh] = index.emplace(name, static_cast<int>(soup.materials.size()));
      if (fresh) soup.materials.push_back({name, {1, 1, 1}, {}, {}});
      m = &soup.materials[it->second];
      defined.insert(name);
    } else if (m && key == "Kd") {
      std::array<double, 3> kd{};
      bool ok = true;
      for (double& c : kd) ok = parse_double(next_token(rest), c) && std::isfinite(c) && ok;
      if (ok)
        for (int k = 0; k < 3; ++k) m->diffuse[k] = std::clamp(kd[k], 0.0, 1.0);
      else
        soup.warnings.push_back(path + ":" + std::to_string(lines.line_number()) +
                                ": bad Kd colour of material '" + m->name + "'");
    } else if (m && key == "map_Kd") {
      // Options (-s 1 1 1, -clamp on, ...) come first; the file name is the last token.
      std::string_view file;
      for (std::string_view t = next_token(rest); !t.empty(); t = next_token(rest)) file = t;
      if (file.empty()) continue;
      m->texture_name = std::string(file);
      const std::string tex = (fs::path(path).parent_path() / fs::path(std::string(file))).string();
      try {
        m->texture = read_image(tex);
      } catch (const InputError& e) {
        soup.warnings.push_back(std::string("texture of material '") + m->name +
                                "' cannot be read: " + e.what() + "; the kit is made without it");
      }
    }
  }
}

/// The texture coordinate index of an OBJ face corner "v/t[/n]" (−1 without one); false when it
/// is out of range.
bool corner_uv_index(std::string_view tok, std::size_t uv_count, int& out) {
  out = -1;
  const std::size_t s1 = tok.find('/');
  if (s1 == std::string_view::npos) return true;
  const std::size_t s2 = tok.find('/', s1 + 1);
  const std::string_view t =
      tok.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
  if (t.empty()) return true;
  long long i = 0;
  if (!parse_int(t, i)) return false;
  const long long n = static_cast<long long>(uv_count);
  const long long z = i > 0 ? i - 1 : n + i;
  if (i == 0 || z < 0 || z >= n) return false;
  out = static_cast<int>(z);
  return true;
}

/// What the reader carries from line to line.
struct ObjState {
  std::vector<int> poly, poly_uv;
  int current_group = -1, current_material = -1;
  std::unordered_map<std::string, int> group_index, material_index;
  bool any_group = false, any_material = false, any_uv_corner = false, any_colour = false,
       warned_uv = false;
  std::set<std::string> used_materials, defined_materials;
};

void read_vertex(const std::string& name, int ln, std::string_view rest, PolygonSoup& soup,
                 ObjState& st) {
  std::array<double, 7> x{};
  int n = 0;
  for (std::string_view tok = next_token(rest); !tok.empty() && tok.front() != '#' && n < 7;
       tok = next_token(rest)) {
    if (!parse_double(tok, x[n])) {
      if (n >= 3) break;  // what follows the coordinates is not a colour: left as it was
      fail_at(name, ln, "bad vertex coordinate '" + std::string(tok) + "'");
    }
    ++n;
  }
  if (n < 3) fail_at(name, ln, "vertex has fewer than 3 coordinates");
  const Vec3 p{x[0], x[1], x[2]};
  if (!is_finite(p)) fail_at(name, ln, "vertex coordinate is NaN or infinite");
  soup.points.push_back(p);
  std::array<float, 3> c{1, 1, 1};
  if (n >= 6) {
    // r g b in [0, 1], or in [0, 255] as some writers give them.
    const double top = std::max({x[3], x[4], x[5]});
    for (int k = 0; k < 3; ++k)
      c[k] = static_cast<float>(std::clamp(
          std::isfinite(x[3 + k]) ? (top > 1.0 ? x[3 + k] / 255.0 : x[3 + k]) : 1.0, 0.0, 1.0));
    st.any_colour = true;
  }
  soup.point_colour.push_back(c);
}

void read_face(const std::string& name, int ln, std::string_view rest, PolygonSoup& soup,
               ObjState& st) {
  st.poly.clear();
  st.poly_uv.clear();
  for (std::string_view tok = next_token(rest); !tok.empty(); tok = next_token(rest)) {
    if (tok.front() == '#') break;  // a trailing comment ends the face
    long long idx = 0;
    if (!parse_leading_int(tok, idx))
      fail_at(name, ln, "bad face index '" + std::string(tok) + "'");
    // A corner is v, v/vt, v//vn or v/vt/vn: at most two slashes, integers between them.
    {
      int slashes = 0;
      bool ok = true;
      std::size_t start = 0;
      for (std::size_t k = 0; k <= tok.size() && ok; ++k) {
        if (k < tok.size() && tok[k] != '/') continue;
        const std::string_view part = tok.substr(start, k - start);
        long long unused = 0;
        ok = (part.empty() && start > 0) || parse_int(part, unused);
        if (k < tok.size()) ++slashes;
        start = k + 1;
      }
      if (!ok || slashes > 2)
        fail_at(name, ln,
                "bad face corner '" + std::string(tok) + "' (expected v, v/vt, v//vn or v/vt/vn)");
    }
    const long long n = static_cast<long long>(soup.points.size());
    long long zero_based = idx > 0 ? idx - 1 : n + idx;
    if (idx == 0 || zero_based < 0 || zero_based >= n)
      fail_at(name, ln,
              "face index " + std::to_string(idx) + " out of range (" + std::to_string(n) +
                  " vertices defined so far)");
    st.poly.push_back(static_cast<int>(zero_based));
    int t = -1;
    if (!corner_uv_index(tok, soup.uvs.size(), t) && !st.warned_uv) {
      // The shape is still good: only its texture coordinates are left out there.
      soup.warnings.push_back(name + ":" + std::to_string(ln) + ": texture coordinate index of '" +
                              std::string(tok) + "' out of range (" +
                              std::to_string(soup.uvs.size()) +
                              " defined so far); such corners have no texture coordinates");
      st.warned_uv = true;
    }
    st.any_uv_corner |= t >= 0;
    st.poly_uv.push_back(t);
  }
  if (st.poly.empty()) fail_at(name, ln, "face with no vertices");
  soup.add_polygon(st.poly.data(), st.poly.size());
  soup.corner_uv.insert(soup.corner_uv.end(), st.poly_uv.begin(), st.poly_uv.end());
  soup.polygon_group.push_back(st.current_group);
  soup.polygon_material.push_back(st.current_material);
}

void use_material(std::string_view rest, PolygonSoup& soup, ObjState& st) {
  const std::string m = trimmed(rest);
  auto [it, fresh] = st.material_index.emplace(m, static_cast<int>(soup.materials.size()));
  if (fresh) soup.materials.push_back({m, {1, 1, 1}, {}, {}});
  st.used_materials.insert(m);
  st.current_material = it->second;
  st.any_material = true;
}

void start_group(std::string_view rest, PolygonSoup& soup, ObjState& st) {
  std::string gname = trimmed(rest);
  if (gname.empty()) gname = "default";
  auto [it, inserted] = st.group_index.emplace(gname, static_cast<int>(soup.group_names.size()));
  if (inserted) soup.group_names.push_back(gname);
  st.current_group = it->second;
  st.any_group = true;
}

/// Groups, materials, coordinates and colours that the file turned out not to use are dropped;
/// faces before the first group form a group of their own.
void finish(const std::string& name, PolygonSoup& soup, ObjState& st) {
  if (!st.any_group) {
    soup.polygon_group.clear();
  } else {
    bool has_ungrouped = false;
    for (int g : soup.polygon_group) has_ungrouped |= (g < 0);
    if (has_ungrouped) {
      const int id = static_cast<int>(soup.group_names.size());
      soup.group_names.push_back("default");
      for (int& g : soup.polygon_group)
        if (g < 0) g = id;
    }
  }
  if (!st.any_colour) soup.point_colour.clear();
  if (!st.any_uv_corner) soup.corner_uv.clear(), soup.uvs.clear();
  if (!st.any_material) soup.polygon_material.clear();
  for (const std::string& m : st.used_materials)
    if (!st.defined_materials.count(m))
      soup.warnings.push_back(
          name + ": material '" + m +
          "' is used but defined in no material library; its faces have no colour");
}

}  // namespace

PolygonSoup read_obj(const std::string& name, std::string_view text) {
  text = without_bom(text);
  PolygonSoup soup;
  LineReader lines(text);
  std::string_view line;
  ObjState st;
  while (lines.next(line)) {
    // A trailing backslash continues the line (rare, but part of the format).
    std::string joined;
    while (!line.empty() && line.back() == '\\') {
      joined.append(line.substr(0, line.size() - 1));
      joined.push_back(' ');
      if (!lines.next(line)) {
        line = {};
        break;
      }
    }
    if (!joined.empty()) {
      joined.append(line);
      line = joined;
    }
    std::string_view rest = line;
    std::string_view key = next_token(rest);
    if (key.empty() || key.front() == '#') continue;
    const int ln = lines.line_number();
    if (key == "v") {
      read_vertex(name, ln, rest, soup, st);
    } else if (key == "vt") {
      Vec2 t{0, 0};
      for (int k = 0; k < 2; ++k) {
        std::string_view tok = next_token(rest);
        if (tok.empty() && k == 1) break;  // `vt u` alone: v = 0
        if (!parse_double(tok, t[k]))
          fail_at(name, ln, "bad texture coordinate '" + std::string(tok) + "'");
      }
      soup.uvs.push_back(t);
    } else if (key == "f" || key == "fo") {
      read_face(name, ln, rest, soup, st);
    } else if (key == "g" || key == "o") {
      start_group(rest, soup, st);
    } else if (key == "usemtl") {
      use_material(rest, soup, st);
    } else if (key == "mtllib") {
      for (std::string_view f = next_token(rest); !f.empty(); f = next_token(rest))
        read_mtl(name, (fs::path(name).parent_path() / fs::path(std::string(f))).string(), soup,
                 st.material_index, st.defined_materials);
    }
  }
  finish(name, soup, st);
  return soup;
}
}  // namespace qc::io_detail
