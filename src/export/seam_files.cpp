#include "export/seam_files.h"

#include <nlohmann/json.hpp>

#include "core/number_text.h"

namespace qc {

std::string seams_json(const LoadedMesh& m, const SeamGraph& g) {
  const Normalization& n = m.normalization;
  auto point = [&](const Vec3& p) {
    const Vec3 q = n.to_input(p);
    return nlohmann::ordered_json::array({q[0], q[1], q[2]});
  };
  nlohmann::ordered_json j;
  nlohmann::ordered_json seams = nlohmann::ordered_json::array();
  double worst_residual = 0, worst_deviation = 0;
  int fallbacks = 0;
  for (std::size_t i = 0; i < g.seams.size(); ++i) {
    const Seam& s = g.seams[i];
    nlohmann::ordered_json js;
    js["id"] = i;
    js["regions"] = {s.regions[0], s.regions[1]};
    js["closed"] = s.closed;
    js["length"] = n.length_to_input(s.length);
    js["max_residual"] = n.length_to_input(s.max_residual);
    js["max_deviation"] = n.length_to_input(s.max_deviation);
    js["method"] = to_string(s.method);
    js["junctions"] = {s.junctions[0], s.junctions[1]};
    js["tangent"] = s.tangent;
    if (!s.failure.empty()) js["failure"] = s.failure;
    nlohmann::ordered_json pts = nlohmann::ordered_json::array();
    for (const Vec3& p : s.points) pts.push_back(point(p));
    js["points"] = pts;
    seams.push_back(js);
    worst_residual = std::max(worst_residual, s.max_residual);
    worst_deviation = std::max(worst_deviation, s.max_deviation);
    fallbacks += s.method == SeamMethod::fallback;
  }
  j["seams"] = seams;
  nlohmann::ordered_json junctions = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < g.junctions.size(); ++i) {
    const Junction& jn = g.junctions[i];
    junctions.push_back({{"id", i},
                         {"regions", jn.regions},
                         {"point", point(jn.point)},
                         {"residual", n.length_to_input(jn.residual)},
                         {"solved", jn.solved}});
  }
  j["junctions"] = junctions;
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < g.regions.size(); ++i) {
    nlohmann::ordered_json loops = nlohmann::ordered_json::array();
    for (const auto& loop : g.regions[i].loops) {
      nlohmann::ordered_json jl = nlohmann::ordered_json::array();
      for (const SeamRef& r : loop) jl.push_back({{"seam", r.seam}, {"reversed", r.reversed}});
      loops.push_back(jl);
    }
    regions.push_back({{"id", i}, {"loops", loops}, {"surface_refit", g.regions[i].surface_refit}});
  }
  j["regions"] = regions;
  j["summary"] = {{"seams", g.seams.size()},
                  {"junctions", g.junctions.size()},
                  {"fallbacks", fallbacks},
                  {"max_residual", n.length_to_input(worst_residual)},
                  {"max_deviation", n.length_to_input(worst_deviation)}};
  return j.dump(1) + "\n";
}

std::string seams_obj(const LoadedMesh& m, const SeamGraph& g) {
  std::string out = "# quadcraft seams: one polyline per seam, input units\n";
  std::size_t base = 1;
  for (std::size_t i = 0; i < g.seams.size(); ++i) {
    const Seam& s = g.seams[i];
    out += "o seam-" + std::to_string(i) + "\n";
    for (const Vec3& p : s.points) {
      const Vec3 q = m.normalization.to_input(p);
      out += 'v';
      for (int k = 0; k < 3; ++k) out += ' ', append_general(out, q[k], 9);
      out += '\n';
    }
    out += "l";
    for (std::size_t k = 0; k < s.points.size(); ++k) out += " " + std::to_string(base + k);
    if (s.closed && !s.points.empty()) out += " " + std::to_string(base);
    out += "\n";
    base += s.points.size();
  }
  return out;
}

}  // namespace qc
