#include "quadric/curvature.h"

namespace qc {

double gaussian_curvature(const Quadric& f, const Vec3& p) {
  const Vec3 g = f.gradient(p);
  const Mat3 H = f.hessian();
  // adj(H): the transposed cofactor matrix (H is symmetric, so it is the cofactor matrix).
  auto cof = [&](int i, int j) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
    return H[i1][j1] * H[i2][j2] - H[i1][j2] * H[i2][j1];
  };
  double num = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) num += g[i] * cof(i, j) * g[j];
  const double g2 = dot(g, g);
  if (!(g2 > 0)) return 0;
  return num / (g2 * g2);
}

}  // namespace qc
