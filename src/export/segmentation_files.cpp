#include "export/segmentation_files.h"

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "export/fit_report.h"

namespace qc {

std::array<unsigned char, 3> region_colour(int i) {
  const double h = std::fmod(0.13 + 0.618033988749895 * i, 1.0) * 6.0;
  const double s = i % 2 ? 0.55 : 0.75, v = i % 3 == 2 ? 0.80 : 0.95;
  const int k = static_cast<int>(h);
  const double f = h - k, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r, g, b;
  switch (k % 6) {
    case 0:
      r = v, g = t, b = p;
      break;
    case 1:
      r = q, g = v, b = p;
      break;
    case 2:
      r = p, g = v, b = t;
      break;
    case 3:
      r = p, g = q, b = v;
      break;
    case 4:
      r = t, g = p, b = v;
      break;
    default:
      r = v, g = p, b = q;
      break;
  }
  auto byte = [](double x) { return static_cast<unsigned char>(std::lround(255 * x)); };
  return {byte(r), byte(g), byte(b)};
}

std::string segments_json(const std::string& mesh_path, const LoadedMesh& m,
                          const Segmentation& seg, const SegmentOptions& options) {
  const Normalization& n = m.normalization;
  const double a2 = n.area_to_input(1.0);  // normalised units² → input units²
  nlohmann::ordered_json j;
  j["file"] = mesh_path;
  j["faces"] = m.mesh.F.size();
  j["iterations"] = seg.iterations;
  if (seg.coarse_faces > 0) j["coarse_faces"] = seg.coarse_faces;  // found coarse to fine
  j["total_error"] = seg.total_error * a2;
  j["total_rms"] = n.length_to_input(std::sqrt(seg.total_error));
  nlohmann::ordered_json hist = nlohmann::ordered_json::array();
  for (double e : seg.error_history) hist.push_back(e * a2);
  j["error_history"] = hist;
  double total_area = 0;
  for (const Region& r : seg.regions) total_area += r.area;
  j["parameters"] = {{"proxies", options.proxies},
                     {"max_error", options.max_error},
                     {"max_error_input_units", n.length_to_input(options.max_error)},
                     {"kappa", options.kappa},
                     {"delta_plane", options.proxy.delta_plane},
                     {"iterations", options.iterations},
                     {"parts", !options.face_part.empty()}};
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < seg.regions.size(); ++i) {
    const Region& r = seg.regions[i];
    const CanonicalQuadric& s = r.proxy.surface;
    nlohmann::ordered_json jr;
    jr["id"] = i;
    jr["type"] = to_string(s.type);
    jr["faces"] = r.faces.size();
    jr["area"] = r.area * a2;
    jr["area_fraction"] = total_area > 0 ? r.area / total_area : 0.0;
    jr["fit_rms"] = n.length_to_input(std::sqrt(r.error));
    jr["max_face_error"] = n.length_to_input(r.max_face_error);
    jr["axes"] = s.axes_in_units(n.scale);
    const Vec3 c = n.to_input(s.center);
    jr["center"] = {c[0], c[1], c[2]};
    nlohmann::ordered_json dirs = nlohmann::ordered_json::array();
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = column(s.rotation, k);
      dirs.push_back({d[0], d[1], d[2]});
    }
    jr["axis_directions"] = dirs;
    jr["coefficients"] = quadric_in_input_units(r.proxy.quadric, n).c;
    jr["is_plane"] = r.proxy.is_plane;
    jr["part"] = r.part;
    // What the type was chosen from: the plane and the curved surfaces tried
    // (select_quadric_model), each with its RMS distance over the moments the proxy was fitted to
    // (fuzzy band included).
    nlohmann::ordered_json candidates = nlohmann::ordered_json::array();
    candidates.push_back({{"type", "plane"},
                          {"family", "plane"},
                          {"rms", n.length_to_input(std::sqrt(r.proxy.plane_error))},
                          {"chosen", r.proxy.is_plane}});
    for (std::size_t k = 0; k < r.proxy.candidates.size(); ++k) {
      const ModelCandidate& mc = r.proxy.candidates[k];
      candidates.push_back(
          {{"type", to_string(mc.type)},
           {"family", mc.family},
           {"rms", n.length_to_input(mc.rms)},
           {"chosen", !r.proxy.is_plane && static_cast<int>(k) == r.proxy.chosen_candidate}});
    }
    jr["candidates"] = candidates;
    regions.push_back(jr);
  }
  j["regions"] = regions;
  return j.dump(2) + "\n";
}

std::string segmentation_ply(const LoadedMesh& m, const Segmentation& seg) {
  std::string s = "ply\nformat binary_little_endian 1.0\ncomment quadcraft segmentation\n";
  s += "element vertex " + std::to_string(m.mesh.V.size()) +
       "\nproperty double x\nproperty double y\nproperty double z\n";
  s += "element face " + std::to_string(m.mesh.F.size()) +
       "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\n"
       "property uchar blue\nproperty int region\nend_header\n";
  auto put = [&](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  for (const Vec3& v : m.mesh.V) {
    const Vec3 p = m.normalization.to_input(v);
    put(p.data(), 24);
  }
  for (std::size_t f = 0; f < m.mesh.F.size(); ++f) {
    const unsigned char three = 3;
    put(&three, 1);
    put(m.mesh.F[f].data(), 12);
    const int region = seg.face_region[f];
    const auto col = region_colour(region);
    put(col.data(), 3);
    put(&region, 4);
  }
  return s;
}

}  // namespace qc
