#include "export/piece_raster.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "mesh/triangle_grid.h"

namespace qc {

SurfaceColourSampler::SurfaceColourSampler(const LoadedMesh& mesh) : mesh_(mesh) {
  if (!any() || mesh.mesh.F.empty()) return;
  const double edge = std::max(mean_edge_length(mesh.mesh), 1e-6);
  grid_ = std::make_unique<TriangleGrid>(mesh.mesh, 2 * edge);
  first_radius_ = 4 * edge;
}

SurfaceColourSampler::~SurfaceColourSampler() = default;

std::optional<std::array<double, 3>> SurfaceColourSampler::colour_near(const Vec3& p) const {
  if (!grid_) return std::nullopt;
  double dist = 0;
  int f = grid_->nearest(p, first_radius_, dist);
  if (f < 0) f = grid_->nearest(p, 1.0, dist);
  if (f < 0) return std::nullopt;
  const Mesh& m = mesh_.mesh;
  const Vec3 &a = m.V[m.F[f][0]], &b = m.V[m.F[f][1]], &c = m.V[m.F[f][2]];
  const Vec3 q = closest_point_on_triangle(p, a, b, c);
  // Barycentric coordinates of q (on the triangle, so all in [0, 1]).
  const Vec3 v0 = b - a, v1 = c - a, v2 = q - a;
  const double d00 = dot(v0, v0), d01 = dot(v0, v1), d11 = dot(v1, v1), d20 = dot(v2, v0),
               d21 = dot(v2, v1);
  const double den = d00 * d11 - d01 * d01;
  Vec3 bc{1.0 / 3, 1.0 / 3, 1.0 / 3};
  if (den > 0) {
    const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
    bc = {1 - v - w, v, w};
  }
  return mesh_.colour.colour_at(m, f, bc);
}

namespace {

constexpr int kMaxSide = 16384;

void put(Image& img, int i, int j, const std::array<double, 3>& c) {
  std::uint8_t* px = &img.rgba[4 * (static_cast<std::size_t>(j) * img.width + i)];
  for (int k = 0; k < 3; ++k)
    px[k] = static_cast<std::uint8_t>(std::lround(255 * std::clamp(c[k], 0.0, 1.0)));
  px[3] = 255;
}

}  // namespace

PieceRaster rasterise_piece(const Mesh& mesh, const std::vector<Vec2>& uv,
                            const SurfaceColourSampler& colour, const PieceRasterOptions& o) {
  PieceRaster r;
  if (!colour.any() || uv.empty() || uv.size() != mesh.V.size()) return r;
  r.pixel_mm = 25.4 / o.dpi;
  Vec2 lo = uv[0], hi = uv[0];
  for (const Vec2& p : uv)
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const double margin = o.bleed_mm + r.pixel_mm;
  r.origin = {lo[0] - margin, lo[1] - margin};
  const double wpx = std::ceil((hi[0] - lo[0] + 2 * margin) / r.pixel_mm),
               hpx = std::ceil((hi[1] - lo[1] + 2 * margin) / r.pixel_mm);
  if (!(wpx <= kMaxSide && hpx <= kMaxSide))
    throw InputError("a piece's colour image would be " +
                     std::to_string(static_cast<long long>(wpx)) + " × " +
                     std::to_string(static_cast<long long>(hpx)) + " pixels (at most " +
                     std::to_string(kMaxSide) + " on a side): lower --dpi");
  r.image.width = static_cast<int>(wpx);
  r.image.height = static_cast<int>(hpx);
  r.image.rgba.assign(4ull * r.image.width * r.image.height, 0);
  // Each triangle's pixels: those whose centres it holds (barycentric ≥ 0), coloured at the
  // piece's 3D point there.
  for (const Tri& t : mesh.F) {
    const Vec2 &a = uv[t[0]], &b = uv[t[1]], &c = uv[t[2]];
    const double den = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (!(std::abs(den) > 0)) continue;
    const int i0 = std::max(
        0, static_cast<int>(std::floor((std::min({a[0], b[0], c[0]}) - r.origin[0]) / r.pixel_mm)));
    const int i1 = std::min(
        r.image.width - 1,
        static_cast<int>(std::floor((std::max({a[0], b[0], c[0]}) - r.origin[0]) / r.pixel_mm)));
    const int j0 = std::max(
        0, static_cast<int>(std::floor((std::min({a[1], b[1], c[1]}) - r.origin[1]) / r.pixel_mm)));
    const int j1 = std::min(
        r.image.height - 1,
        static_cast<int>(std::floor((std::max({a[1], b[1], c[1]}) - r.origin[1]) / r.pixel_mm)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const Vec2 p{r.origin[0] + (i + 0.5) * r.pixel_mm, r.origin[1] + (j + 0.5) * r.pixel_mm};
        const double wb = ((p[0] - a[0]) * (c[1] - a[1]) - (p[1] - a[1]) * (c[0] - a[0])) / den;
        const double wc = ((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])) / den;
        const double wa = 1 - wb - wc;
        if (wa < 0 || wb < 0 || wc < 0 ||
            r.image.rgba[4 * (static_cast<std::size_t>(j) * r.image.width + i) + 3])
          continue;
        const Vec3 q = wa * mesh.V[t[0]] + wb * mesh.V[t[1]] + wc * mesh.V[t[2]];
        if (const auto col = colour.colour_near(q)) {
          put(r.image, i, j, *col);
          ++r.coloured;
        }
      }
  }
  grow_opaque(r.image, static_cast<int>(std::ceil(o.bleed_mm / r.pixel_mm)));
  return r;
}

std::vector<PieceRaster> colour_pieces(const LoadedMesh& mesh, const PieceSet& pieces,
                                       const Layout& layout, const PieceRasterOptions& options) {
  const SurfaceColourSampler sampler(mesh);
  if (!sampler.any()) return {};
  std::vector<PieceRaster> out(layout.pieces.size());
  tbb::parallel_for(std::size_t(0), out.size(), [&](std::size_t i) {
    if (i < pieces.pieces.size())
      out[i] = rasterise_piece(pieces.pieces[i].mesh, layout.pieces[i].uv, sampler, options);
  });
  return out;
}

}  // namespace qc
