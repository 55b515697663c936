// Wavefront OBJ: `v x y z [w]`, `f a b c ...` with a, a/t, a//n or a/t/n, negative indices
// relative to the end, `g`/`o` groups. Everything else (vt, vn, usemtl, s, l, ...) is skipped.
#include <string>
#include <unordered_map>

#include "core/errors.h"
#include "io/readers.h"
#include "io/text_scan.h"

namespace qc::io_detail {

PolygonSoup read_obj(const std::string& name, std::string_view text) {
  text = without_bom(text);
  PolygonSoup soup;
  LineReader lines(text);
  std::string_view line;
  std::vector<int> poly;
  int current_group = -1;
  std::unordered_map<std::string, int> group_index;
  bool any_group = false;

  while (lines.next(line)) {
    // A trailing backslash continues the line (rare, but part of the format).
    std::string joined;
    while (!line.empty() && line.back() == '\\') {
      joined.append(line.substr(0, line.size() - 1));
      joined.push_back(' ');
      if (!lines.next(line)) { line = {}; break; }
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
      Vec3 p{};
      for (int k = 0; k < 3; ++k) {
        std::string_view tok = next_token(rest);
        if (!parse_double(tok, p[k]))
          fail_at(name, ln, tok.empty() ? "vertex has fewer than 3 coordinates"
                                        : "bad vertex coordinate '" + std::string(tok) + "'");
      }
      if (!is_finite(p)) fail_at(name, ln, "vertex coordinate is NaN or infinite");
      soup.points.push_back(p);
    } else if (key == "f" || key == "fo") {
      poly.clear();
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
          if (!ok || slashes > 2) fail_at(name, ln, "bad face corner '" + std::string(tok) + "' (expected v, v/vt, v//vn or v/vt/vn)");
        }
        const long long n = static_cast<long long>(soup.points.size());
        long long zero_based = idx > 0 ? idx - 1 : n + idx;
        if (idx == 0 || zero_based < 0 || zero_based >= n)
          fail_at(name, ln, "face index " + std::to_string(idx) + " out of range (" +
                                std::to_string(n) + " vertices defined so far)");
        poly.push_back(static_cast<int>(zero_based));
      }
      if (poly.empty()) fail_at(name, ln, "face with no vertices");
      soup.add_polygon(poly.data(), poly.size());
      soup.polygon_group.push_back(current_group);
    } else if (key == "g" || key == "o") {
      std::string gname(rest);
      while (!gname.empty() && is_blank(gname.back())) gname.pop_back();
      std::size_t first = 0;
      while (first < gname.size() && is_blank(gname[first])) ++first;
      gname = gname.substr(first);
      if (gname.empty()) gname = "default";
      auto [it, inserted] = group_index.emplace(gname, static_cast<int>(soup.group_names.size()));
      if (inserted) soup.group_names.push_back(gname);
      current_group = it->second;
      any_group = true;
    }
  }
  if (!any_group) {
    soup.polygon_group.clear();
  } else {
    // Faces before the first group statement form an unnamed group of their own.
    bool has_ungrouped = false;
    for (int g : soup.polygon_group) has_ungrouped |= (g < 0);
    if (has_ungrouped) {
      const int id = static_cast<int>(soup.group_names.size());
      soup.group_names.push_back("default");
      for (int& g : soup.polygon_group)
        if (g < 0) g = id;
    }
  }
  return soup;
}

void fail_at(const std::string& name, int line, const std::string& problem) {
  if (line <= 0) fail(name, problem);
  throw InputError(name + ":" + std::to_string(line) + ": " + printable(problem));
}

void fail(const std::string& name, const std::string& problem) {
  throw InputError(name + ": " + printable(problem));
}

}  // namespace qc::io_detail
