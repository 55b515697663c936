// Object File Format: header OFF (also COFF, NOFF, CNOFF, STOFF, ... variants with per-vertex
// extras, and "OFF" followed by counts on the same line), counts "V F E", V vertex lines (extra
// values after x y z are colours or normals and are skipped), F face lines "n i0 ... i(n-1)"
// (followed by an optional colour). '#' starts a comment.
#include "io/read_off.h"

#include <cstdio>
#include <string>

#include "io/read_error.h"
#include "io/text_scan.h"

namespace qc::io_detail {

PolygonSoup read_off(const std::string& name, std::string_view text) {
  text = without_bom(text);
  PolygonSoup soup;
  LineReader lines(text);
  std::string_view line;

  // Header keyword, possibly followed by the counts on the same line.
  std::string_view rest;
  for (;;) {
    if (!lines.next(line)) fail(name, "empty file, expected an OFF header");
    rest = line;
    std::string_view tok = next_token(rest);
    if (tok.empty() || tok.front() == '#') continue;
    if (tok.size() < 3 || tok.substr(tok.size() - 3) != "OFF")
      fail_at(name, lines.line_number(),
              "expected an OFF header, found '" + std::string(tok) + "'");
    if (tok.find('4') != std::string_view::npos || tok.find("n") == 0)
      fail_at(name, lines.line_number(),
              "only 3D OFF files are supported ('" + std::string(tok) + "')");
    break;
  }
  // Counts: the rest of the header line or the next non-comment line.
  long long nv = -1, nf = -1, ne = 0;
  for (;;) {
    std::string_view t = next_token(rest);
    if (t.empty() || t.front() == '#') {
      if (nv >= 0 && nf >= 0) break;
      if (!lines.next(line)) fail(name, "file ends before the vertex and face counts");
      rest = line;
      continue;
    }
    long long v = 0;
    if (!parse_int(t, v) || v < 0)
      fail_at(name, lines.line_number(), "bad count '" + std::string(t) + "'");
    if (nv < 0)
      nv = v;
    else if (nf < 0)
      nf = v;
    else {
      ne = v;
      break;
    }
  }
  (void)ne;
  if (nv > 200'000'000 || nf > 400'000'000)
    fail_at(name, lines.line_number(),
            "implausible counts " + std::to_string(nv) + " " + std::to_string(nf));

  auto next_data_line = [&](const char* what, long long index) -> std::string_view {
    for (;;) {
      if (!lines.next(line))
        fail(name, std::string("file ends in the ") + what + " list (" + std::to_string(index) +
                       " read)");
      std::string_view r = line;
      skip_blanks(r);
      if (r.empty() || r.front() == '#') continue;
      return r;
    }
  };

  // Every vertex line holds three numbers and every face line at least four: counts that
  // would need far more data than the file has left are refused before anything is allocated
  // for them (small shortfalls are left to the line-by-line checks, which say where).
  {
    const double least = 5.0 * static_cast<double>(nv) + 7.0 * static_cast<double>(nf);
    const double left = static_cast<double>(text.size() - std::min(text.size(), lines.offset()));
    if (least > 4 * left + 4096) {
      char need[32];
      std::snprintf(need, sizeof need, "%.0f", least);
      fail_at(name, lines.line_number(),
              "counts " + std::to_string(nv) + " " + std::to_string(nf) + " need at least " + need +
                  " bytes, the file has " + std::to_string(static_cast<long long>(left)) +
                  " left (truncated file or bad header)");
    }
  }
  soup.points.reserve(static_cast<std::size_t>(nv));
  for (long long i = 0; i < nv; ++i) {
    std::string_view r = next_data_line("vertex", i);
    Vec3 p{};
    for (int k = 0; k < 3; ++k) {
      std::string_view tok = next_token(r);
      if (!parse_double(tok, p[k]))
        fail_at(name, lines.line_number(),
                tok.empty() ? "vertex has fewer than 3 coordinates"
                            : "bad vertex coordinate '" + std::string(tok) + "'");
    }
    if (!is_finite(p)) fail_at(name, lines.line_number(), "vertex coordinate is NaN or infinite");
    soup.points.push_back(p);
  }
  std::vector<int> poly;
  soup.polygon_start.reserve(static_cast<std::size_t>(nf) + 1);
  soup.corners.reserve(static_cast<std::size_t>(nf) * 3);
  for (long long i = 0; i < nf; ++i) {
    std::string_view r = next_data_line("face", i);
    long long n = 0;
    std::string_view tok = next_token(r);
    if (!parse_int(tok, n) || n < 1 || n > 1'000'000)
      fail_at(name, lines.line_number(), "bad face vertex count '" + std::string(tok) + "'");
    poly.clear();
    for (long long k = 0; k < n; ++k) {
      tok = next_token(r);
      long long idx = 0;
      if (!parse_int(tok, idx))
        fail_at(name, lines.line_number(),
                tok.empty() ? "face has fewer indices than its count " + std::to_string(n)
                            : "bad face index '" + std::string(tok) + "'");
      if (idx < 0 || idx >= nv)
        fail_at(name, lines.line_number(),
                "face index " + std::to_string(idx) + " out of range (" + std::to_string(nv) +
                    " vertices)");
      poly.push_back(static_cast<int>(idx));
    }
    soup.add_polygon(poly.data(), poly.size());
  }
  return soup;
}

}  // namespace qc::io_detail
