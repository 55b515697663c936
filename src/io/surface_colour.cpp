#include "io/surface_colour.h"

#include <algorithm>
#include <cmath>

namespace qc {

std::optional<std::array<double, 3>> SurfaceColour::colour_at(const Mesh& mesh, int f,
                                                              const Vec3& b) const {
  if (f < 0 || static_cast<std::size_t>(f) >= mesh.F.size()) return std::nullopt;
  const std::size_t fi = static_cast<std::size_t>(f);
  if (fi < face_material.size() && face_material[fi] >= 0 &&
      static_cast<std::size_t>(face_material[fi]) < materials.size()) {
    const SurfaceMaterial& m = materials[face_material[fi]];
    std::array<double, 3> c = m.diffuse;
    if (!m.texture.empty() && fi < face_uv.size()) {
      const auto& t = face_uv[fi];
      const double u = b[0] * t[0][0] + b[1] * t[1][0] + b[2] * t[2][0];
      const double v = b[0] * t[0][1] + b[1] * t[1][1] + b[2] * t[2][1];
      if (std::isfinite(u) && std::isfinite(v)) {
        const std::array<double, 3> s = sample_bilinear(m.texture, u, v);
        for (int k = 0; k < 3; ++k) c[k] *= s[k];
      }
    }
    return c;
  }
  if (vertex.size() == mesh.V.size()) {
    const Tri& t = mesh.F[fi];
    std::array<double, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[k] = b[0] * vertex[t[0]][k] + b[1] * vertex[t[1]][k] + b[2] * vertex[t[2]][k];
    return c;
  }
  return std::nullopt;
}

}  // namespace qc
