#include "mesh/torus_mesh.h"

#include <cmath>
#include <numbers>

namespace qc {

Mesh torus_mesh(double centre_radius, const std::function<double(double, double)>& tube, int rings,
                int segments) {
  Mesh m;
  const double pi = std::numbers::pi, R = centre_radius;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double u = 2 * pi * i / rings, v = 2 * pi * j / segments;
      const double r = tube(u, v);
      m.V.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                     r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return (i % rings) * segments + (j % segments); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

}  // namespace qc
