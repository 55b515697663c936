#include "quadric/proxy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/errors.h"
#include "quadric/chart.h"
#include "quadric/distance.h"

namespace qc {

double first_order_error(const Quadric& q, const Moments& m) {
  std::array<double, 100> M, N;
  taubin_matrices(m, M, N);
  double f2 = 0, g2 = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      f2 += q.c[i] * M[i * 10 + j] * q.c[j];
      g2 += q.c[i] * N[i * 10 + j] * q.c[j];
    }
  return g2 > 0 ? std::max(f2, 0.0) / g2 : std::numeric_limits<double>::infinity();
}

Proxy fit_proxy(const std::vector<Moments>& moments, const std::vector<int>& faces,
                const std::vector<double>& weights, const ProxyOptions& options) {
  QC_CHECK(weights.empty() || weights.size() == faces.size(), "one weight per face");
  return fit_proxy(region_moments(moments, faces, weights), options);
}

Proxy fit_proxy(const Moments& m, const ProxyOptions& options) {
  Proxy out;
  if (!(m.area() > 0)) throw SolverError("fit_proxy: the region has no area");
  out.plane = fit_plane(m);
  const Quadric plane_q = plane_quadric(out.plane);
  out.plane_error = out.plane.mean_sq_distance;

  out.fit = fit_quadric(m);
  CanonicalQuadric cq;
  out.quadric_error = std::numeric_limits<double>::infinity();
  if (out.fit.valid) {
    ModelChoice choice = select_quadric_model(m, out.fit, options.model, options.classify);
    if (choice.valid) {
      cq = choice.surface;
      out.quadric_error = choice.error;
      out.candidates = std::move(choice.candidates);
      out.chosen_candidate = choice.chosen;
    }
  }
  const double dp2 = options.delta_plane * options.delta_plane;
  const double c = std::cos(options.plane_normal_angle * std::numbers::pi / 180);
  const bool faces_like_plane =
      options.plane_normal_angle >= 90 || normal_agreement(m, out.plane.normal) >= c * c;
  out.is_plane =
      out.plane_error <= out.quadric_error || (out.plane_error < dp2 && faces_like_plane);
  if (out.is_plane) {
    out.surface = canonical_plane(out.plane);
    out.quadric = plane_q;
    out.error = out.plane_error;
  } else {
    out.surface = cq;
    out.quadric = cq.to_quadric();
    out.error = out.quadric_error;
  }
  return out;
}

MeshFit fit_mesh(const Mesh& mesh, const ProxyOptions& options) {
  std::vector<int> faces(mesh.F.size());
  for (std::size_t i = 0; i < faces.size(); ++i) faces[i] = static_cast<int>(i);
  MeshFit out;
  out.proxy = fit_proxy(face_moments(mesh), faces, {}, options);
  out.error = region_error(mesh, out.proxy.quadric, faces);
  return out;
}

}  // namespace qc
