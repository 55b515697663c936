#include "export/assembled_model.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>

#include "core/errors.h"
#include "core/number_text.h"

namespace qc {
namespace {

bool has_raster(const std::vector<PieceRaster>& colour, std::size_t i) {
  return i < colour.size() && !colour[i].image.empty();
}

/// The raster's colour at point p (its uv coordinates, mm): the pixel holding p, when opaque.
bool raster_colour(const PieceRaster& r, const Vec2& p, std::array<double, 3>& out) {
  const double x = (p[0] - r.origin[0]) / r.pixel_mm, y = (p[1] - r.origin[1]) / r.pixel_mm;
  if (!(x >= 0 && y >= 0 && x < r.image.width && y < r.image.height)) return false;
  const std::uint8_t* px =
      &r.image
           .rgba[4 * (static_cast<std::size_t>(y) * r.image.width + static_cast<std::size_t>(x))];
  if (!px[3]) return false;
  for (int k = 0; k < 3; ++k) out[k] = px[k] / 255.0;
  return true;
}

/// The picture's camera: orthographic, from the front right and above, with a light over the
/// viewer's shoulder. Set up for z up, then turned so that `up_axis` is up (y up: the front is
/// +z, as in glTF; x up: the front is +y).
struct Camera {
  Vec3 view, right, up, light;
  explicit Camera(int up_axis) {
    const Vec3 v{1.0, -1.4, 0.9};
    view = (1 / norm(v)) * v;
    const Vec3 r = cross(Vec3{0, 0, 1}, view);
    right = (1 / norm(r)) * r;
    up = cross(view, right);
    const Vec3 l = view + 0.5 * up + 0.3 * right;
    light = (1 / norm(l)) * l;
    // A z-up vector (a, b, c) is (a, c, -b) with y up and (c, a, b) with x up.
    auto turn = [up_axis](const Vec3& w) {
      return up_axis == 1 ? Vec3{w[0], w[2], -w[1]} : up_axis == 0 ? Vec3{w[2], w[0], w[1]} : w;
    };
    view = turn(view), right = turn(right), up = turn(up), light = turn(light);
  }
};

/// A depth buffer of n × n samples: depth along the view (nearer is larger) and colour. Left
/// unset: the rows are cleared by the band that draws them (clear_rows).
struct DepthBuffer {
  int n = 0;
  std::unique_ptr<float[]> depth;
  std::unique_ptr<std::array<float, 3>[]> colour;
  explicit DepthBuffer(int size)
      : n(size),
        depth(new float[static_cast<std::size_t>(size) * size]),
        colour(new std::array<float, 3>[static_cast<std::size_t>(size) * size]) {}
  /// Rows [y0, y1) to the background: nothing drawn, white.
  void clear_rows(int y0, int y1) {
    const std::size_t a = static_cast<std::size_t>(y0) * n, b = static_cast<std::size_t>(y1) * n;
    std::fill(depth.get() + a, depth.get() + b, -std::numeric_limits<float>::infinity());
    std::fill(colour.get() + a, colour.get() + b, std::array<float, 3>{1.f, 1.f, 1.f});
  }
};

/// One triangle of a piece as the camera sees it: its corners on the buffer (samples), their
/// depths, its light and the rows and columns of samples its box covers.
struct ScreenTriangle {
  std::array<Vec2, 3> p;
  std::array<double, 3> z;
  double area = 0;  ///< twice the signed area on the buffer, samples²
  double light = 0;
  int piece = 0, face = 0;
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
};

/// The triangles of piece `piece` that cover a sample centre's box, in face order (edge-on and
/// degenerate ones cover none and are left out).
void project_piece(const Camera& cam, double scale, const Vec2& offset, int n, const Mesh& m,
                   int piece, std::vector<ScreenTriangle>& out) {
  for (std::size_t f = 0; f < m.F.size(); ++f) {
    const Tri& t = m.F[f];
    ScreenTriangle s;
    for (int k = 0; k < 3; ++k) {
      const Vec3& q = m.V[t[k]];
      s.p[k] = {offset[0] + scale * dot(q, cam.right), offset[1] - scale * dot(q, cam.up)};
      s.z[k] = dot(q, cam.view);
    }
    const auto& p = s.p;
    s.area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
    if (!(std::abs(s.area) > 1e-12)) continue;  // edge-on or degenerate: covers no sample centre
    const Vec3 nrm = cross(m.V[t[1]] - m.V[t[0]], m.V[t[2]] - m.V[t[0]]);
    const double len = norm(nrm);
    s.light = 0.3 + 0.7 * (len > 0 ? std::abs(dot(nrm, cam.light)) / len : 0);
    s.x0 = std::max(0, static_cast<int>(std::floor(std::min({p[0][0], p[1][0], p[2][0]}))));
    s.x1 = std::min(n - 1, static_cast<int>(std::ceil(std::max({p[0][0], p[1][0], p[2][0]}))));
    s.y0 = std::max(0, static_cast<int>(std::floor(std::min({p[0][1], p[1][1], p[2][1]}))));
    s.y1 = std::min(n - 1, static_cast<int>(std::ceil(std::max({p[0][1], p[1][1], p[2][1]}))));
    if (s.x1 < s.x0 || s.y1 < s.y0) continue;
    s.piece = piece;
    s.face = static_cast<int>(f);
    out.push_back(s);
  }
}

/// Draws one triangle into rows [row0, row1) of the buffer: each sample centre inside it and
/// nearer than what is there takes the piece's colour (its raster's at the sample's page point,
/// else its own), times the light.
void draw_triangle(DepthBuffer& buf, const ScreenTriangle& s, int row0, int row1,
                   const std::array<double, 3>& own, const PieceRaster* raster,
                   const std::vector<Vec2>* uv, const Tri& t) {
  const auto& p = s.p;
  const double area = s.area;
  const int n = buf.n;
  for (int y = std::max(s.y0, row0); y <= std::min(s.y1, row1 - 1); ++y)
    for (int x = s.x0; x <= s.x1; ++x) {
      // Barycentric weights of the sample centre; inside when all three have area's sign.
      const double sx = x + 0.5, sy = y + 0.5;
      const double w0 = ((p[1][0] - sx) * (p[2][1] - sy) - (p[2][0] - sx) * (p[1][1] - sy)) / area;
      const double w1 = ((p[2][0] - sx) * (p[0][1] - sy) - (p[0][0] - sx) * (p[2][1] - sy)) / area;
      const double w2 = 1 - w0 - w1;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      const float d = static_cast<float>(w0 * s.z[0] + w1 * s.z[1] + w2 * s.z[2]);
      const std::size_t at = static_cast<std::size_t>(y) * n + x;
      if (d <= buf.depth[at]) continue;
      buf.depth[at] = d;
      std::array<double, 3> c = own;
      if (raster) {
        const Vec2 q = w0 * (*uv)[t[0]] + w1 * (*uv)[t[1]] + w2 * (*uv)[t[2]];
        raster_colour(*raster, q, c);
      }
      for (int k = 0; k < 3; ++k) buf.colour[at][k] = static_cast<float>(s.light * c[k]);
    }
}

/// Writes one piece's raster into its page's cell of the texture: each texture pixel the mean
/// of the raster's opaque pixels whose centres fall in it. The sums are kept over the piece's
/// own box only, so that memory follows the piece, not the texture.
void put_piece_raster(KitTexture& t, int page, const PieceRaster& r) {
  const int col = page % t.columns, row = page / t.columns;
  auto cell = [&](double mm) { return static_cast<int>(std::floor(mm * t.px_per_mm)); };
  const int x0 = std::max(0, cell(r.origin[0])), y0 = std::max(0, cell(r.origin[1]));
  const int x1 = std::min(t.page_px[0] - 1, cell(r.origin[0] + r.image.width * r.pixel_mm));
  const int y1 = std::min(t.page_px[1] - 1, cell(r.origin[1] + r.image.height * r.pixel_mm));
  if (x1 < x0 || y1 < y0) return;
  const int w = x1 - x0 + 1;
  std::vector<std::array<std::uint32_t, 4>> sum(static_cast<std::size_t>(w) * (y1 - y0 + 1),
                                                {0, 0, 0, 0});
  for (int j = 0; j < r.image.height; ++j)
    for (int k = 0; k < r.image.width; ++k) {
      const std::uint8_t* px = &r.image.rgba[4 * (static_cast<std::size_t>(j) * r.image.width + k)];
      if (!px[3]) continue;
      const int x = cell(r.origin[0] + (k + 0.5) * r.pixel_mm),
                y = cell(r.origin[1] + (j + 0.5) * r.pixel_mm);
      if (x < x0 || y < y0 || x > x1 || y > y1) continue;
      auto& s = sum[static_cast<std::size_t>(y - y0) * w + (x - x0)];
      for (int c = 0; c < 3; ++c) s[c] += px[c];
      s[3] += 1;
    }
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const auto& s = sum[static_cast<std::size_t>(y - y0) * w + (x - x0)];
      if (!s[3]) continue;
      std::uint8_t* out =
          &t.image.rgba[4 * (static_cast<std::size_t>(row * t.page_px[1] + y) * t.image.width +
                             (col * t.page_px[0] + x))];
      for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>((s[c] + s[3] / 2) / s[3]);
      out[3] = 255;
    }
}

}  // namespace

std::array<double, 3> assembled_colour(std::size_t i) {
  const double hue = std::fmod(0.618033988749895 * static_cast<double>(i), 1.0) * 6;
  const double s = 0.45, v = 0.95, c = v * s;
  const double x = c * (1 - std::abs(std::fmod(hue, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  const double mn = v - c;
  return {r + mn, g + mn, b + mn};
}

Vec2 KitTexture::coordinate(int page, const Vec2& p) const {
  const int col = page % columns, row = page / columns;
  const double x = col * page_px[0] + p[0] * px_per_mm, y = row * page_px[1] + p[1] * px_per_mm;
  return {x / image.width, 1 - y / image.height};
}

KitTexture kit_texture(const Layout& layout, const std::vector<PieceRaster>& colour,
                       const KitTextureOptions& o) {
  KitTexture t;
  bool any = false;
  for (std::size_t i = 0; i < layout.pieces.size(); ++i) any = any || has_raster(colour, i);
  if (!any || layout.pages <= 0) return t;
  t.page_mm = {layout.paper.width_mm, layout.paper.height_mm};
  t.columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(layout.pages))));
  const int rows = (layout.pages + t.columns - 1) / t.columns;
  t.px_per_mm = std::min(o.dpi / 25.4,
                         o.max_side_px / std::max(t.columns * t.page_mm[0], rows * t.page_mm[1]));
  t.page_px = {std::max(1, static_cast<int>(std::floor(t.page_mm[0] * t.px_per_mm))),
               std::max(1, static_cast<int>(std::floor(t.page_mm[1] * t.px_per_mm)))};
  t.image.width = t.columns * t.page_px[0];
  t.image.height = rows * t.page_px[1];
  const std::size_t pixels = static_cast<std::size_t>(t.image.width) * t.image.height;
  t.image.rgba.assign(4 * pixels, 0);
  for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
    const int page = layout.pieces[i].page;
    if (has_raster(colour, i) && page >= 0 && page < layout.pages)
      put_piece_raster(t, page, colour[i]);
  }
  // A bilinear lookup reaches one pixel past a piece's edge: grow the colour two pixels, then
  // the rest is white paper.
  grow_opaque(t.image, 2);
  for (std::size_t i = 0; i < pixels; ++i)
    if (!t.image.rgba[4 * i + 3]) std::fill_n(&t.image.rgba[4 * i], 4, std::uint8_t{255});
  return t;
}

std::string assembled_obj(const LoadedMesh& m, const PieceSet& ps, const std::string& mtl_name,
                          const Layout* layout, const KitTexture* texture) {
  const bool textured = layout && texture && !texture->image.empty();
  std::string out = std::string("# quadcraft: the pieces assembled, input units, ") +
                    (textured ? "with the colour printed on them" : "one colour each") +
                    "\nmtllib " + mtl_name + "\n";
  std::size_t base = 1, vt_base = 1;
  for (std::size_t i = 0; i < ps.pieces.size(); ++i) {
    const Piece& p = ps.pieces[i];
    out += "o piece-" + std::to_string(i) + "\nusemtl piece-" + std::to_string(i) + "\n";
    for (const Vec3& v : p.mesh.V) {
      const Vec3 q = m.normalization.to_input(v);
      out += 'v';
      for (int k = 0; k < 3; ++k) out += ' ', append_general(out, q[k], 9);
      out += '\n';
    }
    const bool with_vt = textured && i < layout->pieces.size() &&
                         layout->pieces[i].uv.size() == p.mesh.V.size() &&
                         layout->pieces[i].page >= 0;
    if (with_vt)
      for (const Vec2& uv : layout->pieces[i].uv) {
        const Vec2 c = texture->coordinate(layout->pieces[i].page, uv);
        out += "vt";
        for (int k = 0; k < 2; ++k) out += ' ', append_fixed(out, c[k], 7);
        out += '\n';
      }
    for (const Tri& t : p.mesh.F) {
      out += 'f';
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        append_decimal(out, base + t[k]);
        if (with_vt) out += '/', append_decimal(out, vt_base + t[k]);
      }
      out += '\n';
    }
    base += p.mesh.V.size();
    if (with_vt) vt_base += p.mesh.V.size();
  }
  return out;
}

std::string assembled_mtl(std::size_t pieces, const std::string& texture_file,
                          const std::vector<char>& textured) {
  std::string out =
      texture_file.empty()
          ? "# quadcraft: one colour per piece\n"
          : "# quadcraft: the colour printed on the pieces, one colour for the others\n";
  char buf[200];
  for (std::size_t i = 0; i < pieces; ++i) {
    if (!texture_file.empty() && i < textured.size() && textured[i]) {
      std::snprintf(buf, sizeof buf, "newmtl piece-%zu\nKd 1 1 1\nKa 0 0 0\nKs 0 0 0\nmap_Kd %s\n",
                    i, texture_file.c_str());
    } else {
      const auto c = assembled_colour(i);
      std::snprintf(buf, sizeof buf, "newmtl piece-%zu\nKd %.4f %.4f %.4f\nKa 0 0 0\nKs 0 0 0\n", i,
                    c[0], c[1], c[2]);
    }
    out += buf;
  }
  return out;
}

std::string assembled_png(const PieceSet& ps, const AssembledPictureOptions& o,
                          const Layout* layout, const std::vector<PieceRaster>& colour) {
  // Hidden surfaces by a depth buffer at twice the resolution, averaged down (smooth edges, and
  // exact where pieces interpenetrate).
  const int size_px = o.size_px;
  QC_CHECK(size_px > 0 && size_px <= 8192, "assembled.png: size out of range");
  QC_CHECK(o.up_axis >= 0 && o.up_axis <= 2, "assembled.png: up axis out of range");
  const Camera cam(o.up_axis);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Piece& p : ps.pieces)
    for (const Vec3& q : p.mesh.V) {
      const double x = dot(q, cam.right), y = -dot(q, cam.up);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  constexpr int kSuper = 2;
  DepthBuffer buf(size_px * kSuper);
  const double span = std::max({x1 - x0, y1 - y0, 1e-12});
  const double scale = 0.9 * buf.n / span;
  const Vec2 offset{0.5 * buf.n - scale * 0.5 * (x0 + x1), 0.5 * buf.n - scale * 0.5 * (y0 + y1)};
  // The triangles on the buffer, pieces in order and each piece's faces in order; then bands
  // of rows drawn side by side, each every triangle that reaches it in that order: every sample
  // sees the triangles in the same order as one pass would show them, so the picture is the
  // same whatever the bands.
  std::vector<std::vector<ScreenTriangle>> per_piece(ps.pieces.size());
  tbb::parallel_for(std::size_t(0), ps.pieces.size(), [&](std::size_t i) {
    project_piece(cam, scale, offset, buf.n, ps.pieces[i].mesh, static_cast<int>(i), per_piece[i]);
  });
  std::vector<ScreenTriangle> triangles;
  for (auto& list : per_piece) triangles.insert(triangles.end(), list.begin(), list.end());
  per_piece.clear();
  std::vector<char> painted(ps.pieces.size(), 0);
  std::vector<std::array<double, 3>> own(ps.pieces.size());
  for (std::size_t i = 0; i < ps.pieces.size(); ++i) {
    painted[i] = layout && has_raster(colour, i) && i < layout->pieces.size() &&
                 layout->pieces[i].uv.size() == ps.pieces[i].mesh.V.size();
    own[i] = assembled_colour(i);
  }
  Image picture;
  picture.width = picture.height = size_px;
  picture.rgba.assign(4ull * size_px * size_px, 255);
  constexpr int kBandRows = 32;  // rows of the picture per band
  tbb::parallel_for(0, (size_px + kBandRows - 1) / kBandRows, [&](int band) {
    const int out0 = band * kBandRows, out1 = std::min(size_px, out0 + kBandRows);
    const int row0 = out0 * kSuper, row1 = out1 * kSuper;
    buf.clear_rows(row0, row1);
    for (const ScreenTriangle& s : triangles) {
      if (s.y1 < row0 || s.y0 >= row1) continue;
      const std::size_t i = static_cast<std::size_t>(s.piece);
      draw_triangle(buf, s, row0, row1, own[i], painted[i] ? &colour[i] : nullptr,
                    painted[i] ? &layout->pieces[i].uv : nullptr, ps.pieces[i].mesh.F[s.face]);
    }
    // Averaged down: kSuper × kSuper samples a pixel.
    for (int y = out0; y < out1; ++y)
      for (int x = 0; x < size_px; ++x) {
        std::array<double, 3> sum{0, 0, 0};
        for (int dy = 0; dy < kSuper; ++dy)
          for (int dx = 0; dx < kSuper; ++dx) {
            const auto& c =
                buf.colour[static_cast<std::size_t>(y * kSuper + dy) * buf.n + (x * kSuper + dx)];
            for (int k = 0; k < 3; ++k) sum[k] += c[k];
          }
        std::uint8_t* px = &picture.rgba[4 * (static_cast<std::size_t>(y) * size_px + x)];
        for (int k = 0; k < 3; ++k)
          px[k] = static_cast<std::uint8_t>(
              std::lround(255 * std::clamp(sum[k] / (kSuper * kSuper), 0.0, 1.0)));
      }
  });
  try {
    return encode_png(picture);
  } catch (const InputError& e) {
    throw OutputError(std::string("assembled.png: ") + e.what());
  }
}

}  // namespace qc
