#include "export/fit_report.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace qc {

Quadric quadric_in_input_units(const Quadric& q, const Normalization& n) {
  // f_in(p) = f_n((p − center) · scale).
  const Mat3 S{{{n.scale, 0, 0}, {0, n.scale, 0}, {0, 0, n.scale}}};
  return substitute_affine(q, S, -n.scale * n.center).normalized();
}

namespace {

struct Facts {
  std::string type;
  std::vector<double> axes;
  Vec3 center;
  std::array<Vec3, 3> dirs;
  double fit_rms, plane_rms, quadric_rms;
  Quadric coefficients;
};

Facts facts_of(const LoadedMesh& m, const Proxy& p, double region_error) {
  const Normalization& n = m.normalization;
  Facts f;
  f.type = to_string(p.surface.type);
  f.axes = p.surface.axes_in_units(n.scale);
  f.center = n.to_input(p.surface.center);
  for (int k = 0; k < 3; ++k) f.dirs[k] = column(p.surface.rotation, k);
  f.fit_rms = n.length_to_input(std::sqrt(region_error));
  f.plane_rms = n.length_to_input(std::sqrt(p.plane_error));
  f.quadric_rms =
      std::isfinite(p.quadric_error) ? n.length_to_input(std::sqrt(p.quadric_error)) : -1;
  f.coefficients = quadric_in_input_units(p.quadric, n);
  return f;
}

}  // namespace

std::string fit_report_json(const std::string& path, const LoadedMesh& m, const Proxy& p,
                            double region_error, const ProxyOptions& options) {
  const Facts f = facts_of(m, p, region_error);
  nlohmann::ordered_json j;
  j["file"] = path;
  j["type"] = f.type;
  j["axes"] = f.axes;
  j["center"] = {f.center[0], f.center[1], f.center[2]};
  nlohmann::ordered_json dirs = nlohmann::ordered_json::array();
  for (const Vec3& d : f.dirs) dirs.push_back({d[0], d[1], d[2]});
  j["axis_directions"] = dirs;
  j["fit_rms"] = f.fit_rms;
  j["coefficients"] = f.coefficients.c;
  nlohmann::ordered_json decision;
  decision["chosen"] = p.is_plane ? "plane" : "quadric";
  decision["plane_rms"] = f.plane_rms;
  if (f.quadric_rms >= 0)
    decision["quadric_rms"] = f.quadric_rms;
  else
    decision["quadric_rms"] = nullptr;
  decision["quadric_fit_valid"] = p.fit.valid;
  decision["delta_plane"] = options.delta_plane;
  decision["delta_plane_input_units"] = m.normalization.length_to_input(options.delta_plane);
  j["plane_vs_quadric"] = decision;
  j["faces"] = m.mesh.F.size();
  return j.dump(2) + "\n";
}

std::string fit_report_text(const std::string& path, const LoadedMesh& m, const Proxy& p,
                            double region_error, const ProxyOptions& options) {
  const Facts f = facts_of(m, p, region_error);
  std::ostringstream o;
  char buf[512];
  o << "file            " << path << " (" << m.mesh.F.size() << " faces)\n";
  o << "type            " << f.type << "\n";
  o << "axes           ";
  if (f.axes.empty()) o << " (none)";
  for (double a : f.axes) {
    std::snprintf(buf, sizeof buf, " %.6g", a);
    o << buf;
  }
  o << "\n";
  std::snprintf(buf, sizeof buf, "center          %.6g %.6g %.6g\n", f.center[0], f.center[1],
                f.center[2]);
  o << buf;
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    std::snprintf(buf, sizeof buf, "axis %s          %.6f %.6f %.6f\n", names[k], f.dirs[k][0],
                  f.dirs[k][1], f.dirs[k][2]);
    o << buf;
  }
  std::snprintf(buf, sizeof buf, "fit rms         %.6g\n", f.fit_rms);
  o << buf;
  std::snprintf(buf, sizeof buf,
                "decision        %s (plane rms %.6g, quadric rms %s, delta_plane %.6g)\n",
                p.is_plane ? "plane" : "quadric", f.plane_rms,
                f.quadric_rms >= 0 ? std::to_string(f.quadric_rms).c_str() : "none",
                m.normalization.length_to_input(options.delta_plane));
  o << buf;
  return o.str();
}

}  // namespace qc
