// STL, ASCII and binary. A binary file is 80 header bytes, a little-endian uint32 triangle count
// and 50 bytes per triangle; many binary files start with "solid" too, so the size decides.
// Every triangle brings its own three points: vertices are welded later, in repair.
#include "io/read_stl.h"

#include <cstdint>
#include <cstring>
#include <string>

#include "io/read_error.h"
#include "io/text_scan.h"

namespace qc::io_detail {
namespace {

float load_le_float(const char* p) {
  std::uint32_t u = 0;
  for (int i = 3; i >= 0; --i) u = (u << 8) | static_cast<unsigned char>(p[i]);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

std::uint32_t load_le_u32(const char* p) {
  std::uint32_t u = 0;
  for (int i = 3; i >= 0; --i) u = (u << 8) | static_cast<unsigned char>(p[i]);
  return u;
}

PolygonSoup read_binary_stl(const std::string& name, std::string_view bytes, std::uint64_t n) {
  PolygonSoup soup;
  soup.points.reserve(3 * n);
  soup.corners.reserve(3 * n);
  soup.polygon_start.reserve(n + 1);
  const char* p = bytes.data() + 84;
  for (std::uint64_t t = 0; t < n; ++t, p += 50) {
    int idx[3];
    for (int k = 0; k < 3; ++k) {
      const char* q = p + 12 + 12 * k;
      Vec3 v{load_le_float(q), load_le_float(q + 4), load_le_float(q + 8)};
      if (!is_finite(v))
        fail(name, "triangle " + std::to_string(t) + " has a NaN or infinite coordinate");
      idx[k] = static_cast<int>(soup.points.size());
      soup.points.push_back(v);
    }
    soup.add_polygon(idx, 3);
  }
  return soup;
}

PolygonSoup read_ascii_stl(const std::string& name, std::string_view text) {
  PolygonSoup soup;
  LineReader lines(text);
  std::string_view line;
  bool in_solid = false, in_loop = false, saw_solid = false;
  std::vector<int> poly;
  while (lines.next(line)) {
    std::string_view rest = line;
    std::string_view key = next_token(rest);
    if (key.empty()) continue;
    const int ln = lines.line_number();
    if (key == "solid") {
      if (in_solid) fail_at(name, ln, "'solid' inside a solid");
      in_solid = saw_solid = true;
    } else if (key == "endsolid") {
      if (!in_solid) fail_at(name, ln, "'endsolid' without 'solid'");
      in_solid = false;
    } else if (key == "facet" || key == "endfacet") {
      if (!in_solid) fail_at(name, ln, "'" + std::string(key) + "' outside a solid");
    } else if (key == "outer") {
      if (in_loop) fail_at(name, ln, "nested 'outer loop'");
      in_loop = true;
      poly.clear();
    } else if (key == "endloop") {
      if (!in_loop) fail_at(name, ln, "'endloop' without 'outer loop'");
      in_loop = false;
      if (poly.empty()) fail_at(name, ln, "facet with no vertices");
      soup.add_polygon(poly.data(), poly.size());
    } else if (key == "vertex") {
      if (!in_loop) fail_at(name, ln, "'vertex' outside 'outer loop'");
      Vec3 p{};
      for (int k = 0; k < 3; ++k) {
        std::string_view tok = next_token(rest);
        if (!parse_double(tok, p[k]))
          fail_at(name, ln,
                  tok.empty() ? "vertex has fewer than 3 coordinates"
                              : "bad vertex coordinate '" + std::string(tok) + "'");
      }
      if (!is_finite(p)) fail_at(name, ln, "vertex coordinate is NaN or infinite");
      poly.push_back(static_cast<int>(soup.points.size()));
      soup.points.push_back(p);
    } else {
      fail_at(name, ln, "unexpected '" + std::string(key) + "' in ASCII STL");
    }
  }
  if (!saw_solid) fail(name, "not an STL file (no 'solid')");
  if (in_loop) fail(name, "file ends inside a facet");
  return soup;
}

}  // namespace

PolygonSoup read_stl(const std::string& name, std::string_view bytes) {
  if (bytes.size() >= 84) {
    const std::uint64_t n = load_le_u32(bytes.data() + 80);
    if (84 + 50 * n == bytes.size()) return read_binary_stl(name, bytes, n);
  }
  const std::string_view text = without_bom(bytes);
  std::string_view head = text.substr(0, 512);
  std::string_view h = head;
  skip_blanks(h);
  const bool looks_ascii = h.substr(0, 5) == "solid" && head.find('\0') == std::string_view::npos;
  if (looks_ascii) return read_ascii_stl(name, text);
  if (bytes.size() < 84)
    fail(name, "too short for a binary STL (" + std::to_string(bytes.size()) + " bytes)");
  const std::uint64_t n = load_le_u32(bytes.data() + 80);
  fail(name, "binary STL header announces " + std::to_string(n) + " triangles (" +
                 std::to_string(84 + 50 * n) + " bytes) but the file has " +
                 std::to_string(bytes.size()) + " bytes");
}

}  // namespace qc::io_detail
