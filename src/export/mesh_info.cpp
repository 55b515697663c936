#include "export/mesh_info.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace qc {
namespace {

/// How many faces have texture coordinates on all three corners.
std::size_t faces_with_uv(const SurfaceColour& c) {
  std::size_t n = 0;
  for (const auto& t : c.face_uv)
    n += std::isfinite(t[0][0]) && std::isfinite(t[1][0]) && std::isfinite(t[2][0]);
  return n;
}

nlohmann::ordered_json colour_json(const SurfaceColour& c) {
  nlohmann::ordered_json j;
  j["vertex_colours"] = !c.vertex.empty();
  j["faces_with_uv"] = faces_with_uv(c);
  std::size_t with_material = 0;
  for (int m : c.face_material) with_material += m >= 0;
  j["faces_with_material"] = with_material;
  nlohmann::ordered_json mats = nlohmann::ordered_json::array();
  for (const SurfaceMaterial& m : c.materials) {
    nlohmann::ordered_json jm{
        {"name", m.name}, {"diffuse", m.diffuse}, {"texture", m.texture_name}};
    jm["texture_size"] = m.texture.empty()
                             ? nlohmann::ordered_json()
                             : nlohmann::ordered_json{m.texture.width, m.texture.height};
    mats.push_back(jm);
  }
  j["materials"] = mats;
  j["warnings"] = c.warnings;
  return j;
}

std::string colour_text(const SurfaceColour& c) {
  if (!c.any()) return "colour          none\n";
  std::ostringstream o;
  o << "colour         ";
  if (!c.vertex.empty()) o << " vertex colours";
  if (!c.materials.empty()) {
    if (!c.vertex.empty()) o << ";";
    o << " " << c.materials.size() << (c.materials.size() == 1 ? " material" : " materials");
    if (!c.face_uv.empty()) o << ", texture coordinates on " << faces_with_uv(c) << " faces";
  }
  o << "\n";
  for (const SurfaceMaterial& m : c.materials) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "  %-22s diffuse %.3g %.3g %.3g", m.name.c_str(), m.diffuse[0],
                  m.diffuse[1], m.diffuse[2]);
    o << buf;
    if (!m.texture.empty())
      o << ", texture " << m.texture_name << " (" << m.texture.width << " × " << m.texture.height
        << ")";
    else if (!m.texture_name.empty())
      o << ", texture " << m.texture_name << " not read";
    o << "\n";
  }
  return o.str();
}

}  // namespace

std::string mesh_info_json(const std::string& path, const LoadedMesh& m, const MeshFacts& facts) {
  const Normalization& n = m.normalization;
  nlohmann::ordered_json j;
  j["file"] = path;
  j["vertices"] = m.mesh.V.size();
  j["faces"] = m.mesh.F.size();
  j["components"] = facts.components.size();
  j["boundary_loops"] = facts.boundary_loops.size();
  j["genus"] = facts.genus_total();
  j["area"] = n.area_to_input(facts.area);
  const Vec3 lo = n.to_input(facts.bbox_min), hi = n.to_input(facts.bbox_max);
  j["bbox"] = {{"min", {lo[0], lo[1], lo[2]}}, {"max", {hi[0], hi[1], hi[2]}}};
  j["diagonal"] = n.length_to_input(distance(facts.bbox_min, facts.bbox_max));
  j["sigma"] = n.length_to_input(facts.sigma);
  nlohmann::ordered_json rep;
  for (const auto& [name, count] : m.repairs.items()) rep[name] = count;
  j["repairs"] = rep;
  j["input"] = {
      {"format", m.input.format}, {"points", m.input.points}, {"polygons", m.input.polygons}};
  nlohmann::ordered_json comps = nlohmann::ordered_json::array();
  for (const ComponentFacts& c : facts.components)
    comps.push_back({{"faces", c.faces},
                     {"vertices", c.vertices},
                     {"edges", c.edges},
                     {"boundary_loops", c.boundary_loops},
                     {"euler", c.euler},
                     {"genus", c.genus}});
  j["component_details"] = comps;
  j["colour"] = colour_json(m.colour);
  return j.dump(2) + "\n";
}

std::string mesh_info_text(const std::string& path, const LoadedMesh& m, const MeshFacts& facts) {
  const Normalization& n = m.normalization;
  std::ostringstream o;
  char buf[256];
  const Vec3 lo = n.to_input(facts.bbox_min), hi = n.to_input(facts.bbox_max);
  o << "file            " << path << " (" << m.input.format << ", " << m.input.points << " points, "
    << m.input.polygons << " polygons)\n";
  o << "vertices        " << m.mesh.V.size() << "\n";
  o << "faces           " << m.mesh.F.size() << "\n";
  o << "components      " << facts.components.size() << "\n";
  o << "boundary loops  " << facts.boundary_loops.size() << "\n";
  o << "genus           " << facts.genus_total() << "\n";
  std::snprintf(buf, sizeof buf, "bbox            [%.6g, %.6g, %.6g] .. [%.6g, %.6g, %.6g]\n",
                lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  o << buf;
  std::snprintf(buf, sizeof buf, "diagonal        %.6g\n",
                n.length_to_input(distance(facts.bbox_min, facts.bbox_max)));
  o << buf;
  std::snprintf(buf, sizeof buf, "area            %.6g\n", n.area_to_input(facts.area));
  o << buf;
  std::snprintf(buf, sizeof buf, "sigma           %.6g\n", n.length_to_input(facts.sigma));
  o << buf;
  if (m.repairs.total() == 0) {
    o << "repairs         none\n";
  } else {
    o << "repairs\n";
    for (const auto& [name, count] : m.repairs.items())
      if (count) {
        std::snprintf(buf, sizeof buf, "  %-22s %lld\n", name.c_str(), count);
        o << buf;
      }
  }
  o << colour_text(m.colour);
  return o.str();
}

}  // namespace qc
