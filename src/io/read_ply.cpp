// Stanford PLY: an ASCII header ("ply", "format ascii|binary_little_endian|binary_big_endian 1.0",
// "element NAME COUNT", "property TYPE NAME", "property list CTYPE ITYPE NAME", "end_header")
// followed by the elements in order. Only vertex x, y, z and the face index list are kept; every
// other element and property is read past, but for the vertex colours (red green blue).
#include "io/read_ply.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>

#include "io/read_error.h"
#include "io/text_scan.h"

namespace qc::io_detail {
namespace {

enum class Scalar { i8, u8, i16, u16, i32, u32, f32, f64 };

bool scalar_from_name(std::string_view s, Scalar& out) {
  if (s == "char" || s == "int8")
    out = Scalar::i8;
  else if (s == "uchar" || s == "uint8")
    out = Scalar::u8;
  else if (s == "short" || s == "int16")
    out = Scalar::i16;
  else if (s == "ushort" || s == "uint16")
    out = Scalar::u16;
  else if (s == "int" || s == "int32")
    out = Scalar::i32;
  else if (s == "uint" || s == "uint32")
    out = Scalar::u32;
  else if (s == "float" || s == "float32")
    out = Scalar::f32;
  else if (s == "double" || s == "float64")
    out = Scalar::f64;
  else
    return false;
  return true;
}

std::size_t scalar_size(Scalar s) {
  switch (s) {
    case Scalar::i8:
    case Scalar::u8:
      return 1;
    case Scalar::i16:
    case Scalar::u16:
      return 2;
    case Scalar::i32:
    case Scalar::u32:
    case Scalar::f32:
      return 4;
    case Scalar::f64:
      return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  bool is_list = false;
  Scalar count_type = Scalar::u8;
  Scalar type = Scalar::f32;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> props;
};

enum class Encoding { ascii, little, big };

/// Reads binary scalars in the file's byte order, checking that the data does not run out.
class BinaryCursor {
 public:
  BinaryCursor(const std::string& name, std::string_view data, bool swap)
      : name_(name), data_(data), swap_(swap) {}
  double read(Scalar s) {
    const std::size_t n = scalar_size(s);
    if (pos_ + n > data_.size()) fail(name_, "binary data ends early (truncated file)");
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    if (swap_)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (s) {
      case Scalar::i8: {
        std::int8_t v;
        std::memcpy(&v, b, 1);
        return v;
      }
      case Scalar::u8:
        return b[0];
      case Scalar::i16: {
        std::int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Scalar::u16: {
        std::uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Scalar::i32: {
        std::int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::u32: {
        std::uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::f32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::f64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0;
  }
  void skip(std::size_t n) {
    if (pos_ + n > data_.size()) fail(name_, "binary data ends early (truncated file)");
    pos_ += n;
  }

 private:
  const std::string& name_;
  std::string_view data_;
  bool swap_;
  std::size_t pos_ = 0;
};

/// Reads ASCII values one token at a time, with line numbers for errors.
class AsciiCursor {
 public:
  AsciiCursor(const std::string& name, std::string_view data, int first_line)
      : name_(name), tokens_(data, first_line) {
    tokens_.set_comments(false);
  }
  double read(Scalar) {
    std::string_view t = tokens_.next();
    if (t.empty()) fail(name_, "file ends in the element data (truncated file)");
    double v = 0;
    if (!parse_double(t, v))
      fail_at(name_, tokens_.line_number(), "bad number '" + std::string(t) + "'");
    return v;
  }
  int line() const { return tokens_.line_number(); }

 private:
  const std::string& name_;
  TokenReader tokens_;
};

/// A colour channel in [0, 1]: integers over their type's range (uchar 0–255, ushort 0–65535),
/// floats as they are; clamped, and 1 when not finite.
float colour_channel(double v, Scalar type) {
  double x = v;
  if (type == Scalar::u8 || type == Scalar::i8)
    x = v / 255.0;
  else if (type == Scalar::u16 || type == Scalar::i16)
    x = v / 65535.0;
  else if (type != Scalar::f32 && type != Scalar::f64)
    x = v / 255.0;
  if (!std::isfinite(x)) return 1.0f;
  return static_cast<float>(std::min(1.0, std::max(0.0, x)));
}

template <class Cursor>
void read_body(const std::string& name, Cursor& cur, const std::vector<Element>& elements,
               PolygonSoup& soup, const std::function<int()>& line_of) {
  std::vector<int> poly;
  for (const Element& el : elements) {
    // An element without properties holds no data, however many it counts.
    if (el.props.empty() && el.name != "vertex" && el.name != "face") continue;
    const bool is_vertex = el.name == "vertex";
    const bool is_face = el.name == "face";
    int ix = -1, iy = -1, iz = -1, ilist = -1;
    std::array<int, 3> icolour{-1, -1, -1};
    for (std::size_t k = 0; k < el.props.size(); ++k) {
      const Property& p = el.props[k];
      if (is_vertex && !p.is_list) {
        if (p.name == "x") ix = static_cast<int>(k);
        if (p.name == "y") iy = static_cast<int>(k);
        if (p.name == "z") iz = static_cast<int>(k);
        for (int c = 0; c < 3; ++c) {
          static const char* const names[3][3] = {{"red", "r", "diffuse_red"},
                                                  {"green", "g", "diffuse_green"},
                                                  {"blue", "b", "diffuse_blue"}};
          for (const char* n : names[c])
            if (p.name == n) icolour[c] = static_cast<int>(k);
        }
      }
      if (is_face && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index"))
        ilist = static_cast<int>(k);
    }
    if (is_vertex && (ix < 0 || iy < 0 || iz < 0))
      fail(name, "vertex element lacks x, y or z properties");
    if (is_face && ilist < 0) fail(name, "face element lacks a vertex_indices list");
    const bool coloured = is_vertex && icolour[0] >= 0 && icolour[1] >= 0 && icolour[2] >= 0;
    if (is_vertex) soup.points.reserve(static_cast<std::size_t>(el.count));
    for (long long i = 0; i < el.count; ++i) {
      Vec3 p{};
      std::array<float, 3> colour{1, 1, 1};
      for (std::size_t k = 0; k < el.props.size(); ++k) {
        const Property& pr = el.props[k];
        if (!pr.is_list) {
          const double v = cur.read(pr.type);
          if (static_cast<int>(k) == ix)
            p[0] = v;
          else if (static_cast<int>(k) == iy)
            p[1] = v;
          else if (static_cast<int>(k) == iz)
            p[2] = v;
          for (int c = 0; c < 3; ++c)
            if (coloured && static_cast<int>(k) == icolour[c])
              colour[c] = colour_channel(v, pr.type);
          continue;
        }
        const double cnt = cur.read(pr.count_type);
        if (!(cnt >= 0 && cnt <= 1e6))
          fail_at(name, line_of(), "bad list length " + std::to_string(cnt));
        const long long n = static_cast<long long>(cnt);
        if (static_cast<int>(k) == ilist) {
          poly.clear();
          for (long long j = 0; j < n; ++j) {
            const double v = cur.read(pr.type);
            // Range first: casting a double beyond long long is undefined.
            const bool in_range =
                v >= 0 && v < static_cast<double>(soup.points.size()) && v == std::floor(v);
            const long long idx = in_range ? static_cast<long long>(v) : -1;
            if (!in_range)
              fail_at(name, line_of(),
                      "face " + std::to_string(i) + ": vertex index " + std::to_string(v) +
                          " out of range (" + std::to_string(soup.points.size()) + " vertices)");
            poly.push_back(static_cast<int>(idx));
          }
          soup.add_polygon(poly.data(), poly.size());
        } else {
          for (long long j = 0; j < n; ++j) cur.read(pr.type);
        }
      }
      if (is_vertex) {
        if (!is_finite(p))
          fail_at(name, line_of(), "vertex " + std::to_string(i) + " is NaN or infinite");
        soup.points.push_back(p);
        if (coloured) soup.point_colour.push_back(colour);
      }
    }
  }
}

}  // namespace

PolygonSoup read_ply(const std::string& name, std::string_view bytes) {
  bytes = without_bom(bytes);
  LineReader lines(bytes);
  std::string_view line;
  if (!lines.next(line) || line != "ply") fail_at(name, 1, "not a PLY file (no 'ply' magic)");
  Encoding enc = Encoding::ascii;
  bool have_format = false, ended = false;
  std::vector<Element> elements;
  while (lines.next(line)) {
    std::string_view rest = line;
    std::string_view key = next_token(rest);
    const int ln = lines.line_number();
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "end_header") {
      ended = true;
      break;
    }
    if (key == "format") {
      std::string_view f = next_token(rest);
      if (f == "ascii")
        enc = Encoding::ascii;
      else if (f == "binary_little_endian")
        enc = Encoding::little;
      else if (f == "binary_big_endian")
        enc = Encoding::big;
      else
        fail_at(name, ln, "unknown PLY format '" + std::string(f) + "'");
      have_format = true;
    } else if (key == "element") {
      Element el;
      el.name = std::string(next_token(rest));
      long long c = 0;
      if (el.name.empty() || !parse_int(next_token(rest), c) || c < 0)
        fail_at(name, ln, "bad element line");
      el.count = c;
      elements.push_back(std::move(el));
    } else if (key == "property") {
      if (elements.empty()) fail_at(name, ln, "property before any element");
      Property p;
      std::string_view t = next_token(rest);
      if (t == "list") {
        p.is_list = true;
        if (!scalar_from_name(next_token(rest), p.count_type) ||
            !scalar_from_name(next_token(rest), p.type))
          fail_at(name, ln, "bad list property type");
      } else if (!scalar_from_name(t, p.type)) {
        fail_at(name, ln, "unknown property type '" + std::string(t) + "'");
      }
      p.name = std::string(next_token(rest));
      if (p.name.empty()) fail_at(name, ln, "property without a name");
      elements.back().props.push_back(std::move(p));
    } else {
      fail_at(name, ln, "unexpected header line '" + std::string(line) + "'");
    }
  }
  if (!have_format) fail(name, "PLY header has no format line");
  if (!ended) fail(name, "PLY header has no end_header");
  std::string_view body = bytes.substr(lines.offset());
  // Every property of every element takes at least one byte (binary) or two characters (a
  // number and a separator), so counts the data cannot hold are rejected before anything is
  // allocated for them.
  {
    const double per_value = enc == Encoding::ascii ? 2.0 : 1.0;
    double least = 0;
    for (const Element& el : elements)
      least += static_cast<double>(el.count) * static_cast<double>(el.props.size()) * per_value;
    if (least > static_cast<double>(body.size()) + 1) {
      char need[32];
      std::snprintf(need, sizeof need, "%.0f", least);
      fail(name, std::string("the header's element counts need at least ") + need +
                     " bytes of data but the file holds " + std::to_string(body.size()) +
                     " (truncated file or bad header)");
    }
  }
  PolygonSoup soup;
  if (enc == Encoding::ascii) {
    AsciiCursor cur(name, body, lines.line_number() + 1);
    read_body(name, cur, elements, soup, [&] { return cur.line(); });
  } else {
    const bool swap = (enc == Encoding::big) != (std::endian::native == std::endian::big);
    BinaryCursor cur(name, body, swap);
    read_body(name, cur, elements, soup, [] { return 0; });  // no line numbers in binary data
  }
  return soup;
}

}  // namespace qc::io_detail
