#include "quadric/select.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "quadric/chart.h"
#include "quadric/proxy.h"

namespace qc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A type a paper piece can follow (one smooth sheet with a chart, not a plane: the plane is
/// fitted and preferred apart, thesis §3.2.2).
bool usable(QuadricType t) { return has_chart(t) && t != QuadricType::plane; }

int family_rank(QuadricFamily f, QuadricType t) {
  switch (f) {
    case QuadricFamily::sphere:
      return 1;
    case QuadricFamily::circular_cylinder:
      return 2;
    case QuadricFamily::revolution:
      return t == QuadricType::elliptic_cylinder ? 2 : 3;
    case QuadricFamily::elliptic_cylinder:
      return 4;
  }
  return 5;
}

Vec3 unit(const Vec3& v) {
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : Vec3{0, 0, 1};
}

/// Two unit vectors perpendicular to d and to each other.
void perpendiculars(const Vec3& d, Vec3& p, Vec3& q) {
  const Vec3 a = std::abs(d[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  p = unit(cross(d, a));
  q = cross(d, p);
}

struct Scored {
  ModelCandidate c;
  double error = kInf;
};

/// The types a simpler family may name a region with: the primitives of CSG models (spheres and
/// spheroids, cylinders, cones, paraboloids). A family fit that comes out as another type (a
/// hyperbolic cylinder, a two-sheet hyperboloid: the rounding of some crease) explains nothing
/// the general fit does not.
bool primitive(QuadricType t) {
  return t == QuadricType::ellipsoid || t == QuadricType::elliptic_cylinder ||
         t == QuadricType::elliptic_cone || t == QuadricType::elliptic_paraboloid;
}

Scored score(const Moments& m, QuadricFamily family, const Vec3& axis,
             const ClassifyOptions& classify) {
  Scored s;
  const QuadricFit fit = fit_quadric_family(m, family, axis);
  if (!fit.valid) return s;
  const CanonicalQuadric cq = classify_quadric(fit.quadric, m, classify);
  if (!usable(cq.type) || !primitive(cq.type)) return s;
  s.error = first_order_error(cq.to_quadric(), m);
  s.c.type = cq.type;
  s.c.family = to_string(family);
  s.c.rank = family_rank(family, cq.type);
  s.c.rms = std::sqrt(s.error);
  s.c.surface = cq;
  return s;
}

/// The family's best axis: the best of the starting directions, then a pattern search on the
/// sphere of directions (steps of 0.2 rad halved down to 1e-3).
Scored best_about_an_axis(const Moments& m, QuadricFamily family, const std::vector<Vec3>& starts,
                          const ClassifyOptions& classify) {
  Scored best;
  Vec3 axis{0, 0, 1};
  for (const Vec3& d : starts) {
    Scored s = score(m, family, d, classify);
    if (s.error < best.error) best = std::move(s), axis = d;
  }
  if (!std::isfinite(best.error)) return best;
  for (double step = 0.2; step > 1e-3;) {
    Vec3 p, q;
    perpendiculars(axis, p, q);
    bool moved = false;
    for (const Vec3& dir : {p, -1.0 * p, q, -1.0 * q}) {
      const Vec3 d = unit(axis + step * dir);
      Scored s = score(m, family, d, classify);
      if (s.error < best.error * (1 - 1e-9)) {
        best = std::move(s), axis = d, moved = true;
        break;
      }
    }
    if (!moved) step *= 0.5;
  }
  return best;
}

}  // namespace

ModelChoice select_quadric_model(const Moments& m, const QuadricFit& general,
                                 const ModelOptions& options, const ClassifyOptions& classify) {
  ModelChoice out;
  if (!general.valid || !(m.area() > 0)) return out;
  std::vector<Scored> all;
  {
    Scored g;
    const CanonicalQuadric cq = classify_quadric(general.quadric, m, classify);
    if (usable(cq.type)) {
      g.error = first_order_error(cq.to_quadric(), m);
      g.c = {cq.type, "general", 5, std::sqrt(g.error), cq};
      all.push_back(std::move(g));
    }
  }
  // A general fit without a chart (a pair of planes, a line: the region spans a crease) is not
  // made good by a simpler family that rounds the crease; the plane stands for it (fit_proxy).
  if (all.empty()) return out;
  if (options.enabled) {
    // Starting axes: the general fit's canonical axes and the region's principal axes.
    std::vector<Vec3> starts;
    for (int k = 0; k < 3; ++k) starts.push_back(column(all[0].c.surface.rotation, k));
    const PlaneFit pca = fit_plane(m);
    for (const Vec3& d : {pca.axis_u, pca.axis_v, pca.normal}) starts.push_back(d);
    Scored sphere = score(m, QuadricFamily::sphere, {0, 0, 1}, classify);
    if (std::isfinite(sphere.error)) all.push_back(std::move(sphere));
    for (QuadricFamily f : {QuadricFamily::circular_cylinder, QuadricFamily::revolution,
                            QuadricFamily::elliptic_cylinder}) {
      Scored s = best_about_an_axis(m, f, starts, classify);
      if (std::isfinite(s.error)) all.push_back(std::move(s));
    }
  }
  if (all.empty()) return out;
  // The general fit's RMS (the best any candidate should do; a family can beat it slightly,
  // Taubin's ratio being not quite the distance).
  double best_rms = kInf;
  for (const Scored& s : all) best_rms = std::min(best_rms, s.c.rms);
  const double area = m.area();
  const Vec3 centroid{m(1, 0, 0) / area, m(0, 1, 0) / area, m(0, 0, 1) / area};
  const double h2 = (m(2, 0, 0) + m(0, 2, 0) + m(0, 0, 2)) / area - dot(centroid, centroid);
  const double h = std::sqrt(std::max(h2, 0.0));
  const double allowed = std::max((1 + options.slack) * best_rms,
                                  std::min(options.extent_tolerance * h, options.size_tolerance));
  int chosen = -1;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const ModelCandidate& c = all[i].c;
    if (c.rms > allowed && c.rms > best_rms) continue;
    if (chosen < 0 || c.rank < all[chosen].c.rank ||
        (c.rank == all[chosen].c.rank && c.rms < all[chosen].c.rms))
      chosen = static_cast<int>(i);
  }
  // A simpler family of the general fit's own type does not replace it: the type is what the
  // selection is for, and the general fit's parameters fit best.
  if (chosen > 0 && all[chosen].c.type == all[0].c.type) chosen = 0;
  for (Scored& s : all) out.candidates.push_back(std::move(s.c));
  out.chosen = chosen;
  out.surface = out.candidates[chosen].surface;
  out.error = out.candidates[chosen].rms * out.candidates[chosen].rms;
  out.valid = true;
  return out;
}

}  // namespace qc
