#include "quadric/proxy.h"

#include <limits>

#include "core/errors.h"
#include "quadric/chart.h"
#include "quadric/distance.h"

namespace qc {

Proxy fit_proxy(const Mesh& mesh, const std::vector<Moments>& moments,
                const std::vector<int>& faces, const std::vector<double>& weights,
                const ProxyOptions& options) {
  QC_CHECK(weights.empty() || weights.size() == faces.size(), "one weight per face");
  Proxy out;
  const Moments m = region_moments(moments, faces, weights);
  if (!(m.area() > 0)) throw SolverError("fit_proxy: the region has no area");
  out.plane = fit_plane(m);
  const Quadric plane_q = plane_quadric(out.plane);
  out.plane_error = region_error(mesh, plane_q, faces, weights);

  out.fit = fit_quadric(m);
  CanonicalQuadric cq;
  out.quadric_error = std::numeric_limits<double>::infinity();
  if (out.fit.valid) {
    cq = classify_quadric(out.fit.quadric, m, options.classify);
    if (has_chart(cq.type) && cq.type != QuadricType::plane)
      out.quadric_error = region_error(mesh, cq.to_quadric(), faces, weights);
  }
  const double dp2 = options.delta_plane * options.delta_plane;
  out.is_plane = out.plane_error <= out.quadric_error || out.plane_error < dp2;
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

}  // namespace qc
