#include "io/read_mesh.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/errors.h"
#include "io/read_assimp.h"
#include "io/read_file.h"
#include "io/read_obj.h"
#include "io/read_off.h"
#include "io/read_ply.h"
#include "io/read_stl.h"

namespace qc {
namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// Guesses a format from the first bytes; empty when nothing matches.
std::string sniff_format(const std::string& bytes) {
  std::string_view head(bytes.data(), std::min<std::size_t>(bytes.size(), 256));
  if (head.substr(0, 3) == "\xEF\xBB\xBF") head.remove_prefix(3);
  std::size_t i = 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  head.remove_prefix(i);
  if (head.substr(0, 4) == "ply\n" || head.substr(0, 5) == "ply\r\n") return "ply";
  if (head.substr(0, 3) == "OFF" || head.substr(0, 4) == "COFF" || head.substr(0, 4) == "NOFF")
    return "off";
  if (head.substr(0, 5) == "solid") return "stl";
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84 + 50ull * n == bytes.size()) return "stl";
  }
  if (head.substr(0, 2) == "v " || head.substr(0, 2) == "# ") return "obj";
  return {};
}

/// Rounds normalised coordinates to multiples of 2⁻³⁶ (1.5·10⁻¹¹ of the diagonal): a mesh and a
/// copy of it in other units normalise to coordinates that differ only by rounding (about
/// 10⁻¹⁶), and become the same bits (but for the odd coordinate within 10⁻¹⁶ of a rounding
/// boundary, about one in 10⁵), so that the job does not depend on the units. The grid is far
/// below the stages' own tolerances (10⁻⁹ and up). Left as it is when rounding would make two
/// corners of a face one point.
void snap_normalised(Mesh& mesh) {
  std::vector<Vec3> snapped = mesh.V;
  for (Vec3& p : snapped)
    for (double& x : p) x = std::ldexp(std::nearbyint(std::ldexp(x, 36)), -36);
  for (const Tri& t : mesh.F)
    if (snapped[t[0]] == snapped[t[1]] || snapped[t[1]] == snapped[t[2]] ||
        snapped[t[0]] == snapped[t[2]])
      return;
  mesh.V = std::move(snapped);
}

/// What of a soup's colour outlives its repair: the colours, and the corners and points that
/// tell which input corner each repaired face corner is.
struct SoupColour {
  std::vector<Vec3> points;
  std::vector<int> corners, polygon_start;
  std::vector<std::array<float, 3>> point_colour;
  std::vector<Vec2> uvs;
  std::vector<int> corner_uv, polygon_material;
  std::vector<SurfaceMaterial> materials;
  std::vector<std::string> warnings;
  bool any() const { return !point_colour.empty() || !polygon_material.empty(); }
};

SoupColour take_colour(PolygonSoup& soup) {
  SoupColour c;
  c.point_colour = std::move(soup.point_colour);
  c.uvs = std::move(soup.uvs);
  c.corner_uv = std::move(soup.corner_uv);
  c.polygon_material = std::move(soup.polygon_material);
  c.materials = std::move(soup.materials);
  c.warnings = std::move(soup.warnings);
  if (c.any())
    c.points = soup.points, c.corners = soup.corners, c.polygon_start = soup.polygon_start;
  return c;
}

/// The soup's colour on the repaired mesh (before it is normalised: its points are still the
/// file's): each face corner is the corner of its input polygon at the same point.
SurfaceColour colour_on_mesh(SoupColour c, const RepairedMesh& rep) {
  SurfaceColour out;
  out.warnings = std::move(c.warnings);
  if (!c.any()) return out;
  const Mesh& m = rep.mesh;
  const bool uv = !c.corner_uv.empty(), material = !c.polygon_material.empty(),
             colour = !c.point_colour.empty();
  if (colour) out.vertex.assign(m.V.size(), {1, 1, 1});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (uv) out.face_uv.assign(m.F.size(), {Vec2{nan, nan}, Vec2{nan, nan}, Vec2{nan, nan}});
  if (material) out.face_material.assign(m.F.size(), -1);
  for (std::size_t f = 0; f < m.F.size(); ++f) {
    const int k = rep.face_polygon[f];
    if (material) out.face_material[f] = c.polygon_material[k];
    for (int j = 0; j < 3; ++j) {
      const Vec3& p = m.V[m.F[f][j]];
      int corner = -1;
      double best = std::numeric_limits<double>::infinity();
      for (int q = c.polygon_start[k]; q < c.polygon_start[k + 1]; ++q) {
        const double d = distance(c.points[c.corners[q]], p);
        if (d < best) best = d, corner = q;
        if (d == 0) break;
      }
      if (corner < 0) continue;
      if (colour) out.vertex[m.F[f][j]] = c.point_colour[c.corners[corner]];
      if (uv && c.corner_uv[corner] >= 0) out.face_uv[f][j] = c.uvs[c.corner_uv[corner]];
    }
  }
  out.materials = std::move(c.materials);
  return out;
}

}  // namespace

Normalization normalize_mesh(Mesh& mesh) {
  if (mesh.V.empty()) throw InputError("the mesh has no vertices");
  Vec3 lo = mesh.V[0], hi = mesh.V[0];
  for (const Vec3& p : mesh.V)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  const double diag = distance(lo, hi);
  if (!(diag > 0) || !std::isfinite(diag))
    throw InputError("the bounding box has zero or infinite size");
  Normalization n;
  n.center = 0.5 * (lo + hi);
  n.scale = 1.0 / diag;
  for (Vec3& p : mesh.V) p = n.to_normalized(p);
  return n;
}

int up_axis_of_format(const std::string& format) {
  if (format == "obj") return 1;
  if (format.rfind("assimp:", 0) == 0)
    return format == "assimp:3ds" || format == "assimp:blend" ? 2 : 1;
  return 2;
}

LoadedMesh read_mesh(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  if (bytes.empty()) throw InputError(path + ": empty file");
  std::string ext = lower(fs::path(path).extension().string());
  std::string format;
  if (ext == ".obj" || ext == ".off" || ext == ".stl" || ext == ".ply") {
    format = ext.substr(1);
  } else if (!ext.empty() && io_detail::assimp_supports_extension(ext)) {
    format = "assimp:" + ext.substr(1);
  } else {
    format = sniff_format(bytes);
    if (format.empty())
      throw InputError(path + ": unknown mesh format" +
                       (ext.empty() ? std::string(" (no file extension)") : " '" + ext + "'") +
                       "; supported: .obj .off .stl .ply and the formats assimp reads (.gltf .glb "
                       ".dae .3ds .fbx ...)");
  }
  PolygonSoup soup;
  if (format == "obj")
    soup = io_detail::read_obj(path, bytes);
  else if (format == "off")
    soup = io_detail::read_off(path, bytes);
  else if (format == "stl")
    soup = io_detail::read_stl(path, bytes);
  else if (format == "ply")
    soup = io_detail::read_ply(path, bytes);
  else
    soup = io_detail::read_with_assimp(path);

  LoadedMesh out;
  out.input.format = format;
  out.up_axis = up_axis_of_format(format);
  out.input.points = static_cast<long long>(soup.points.size());
  out.input.polygons = static_cast<long long>(soup.polygon_count());
  if (soup.polygon_count() == 0)
    throw InputError(path + ": no faces (" + std::to_string(soup.points.size()) +
                     " vertices, 0 faces)");

  std::vector<int> polygon_group = std::move(soup.polygon_group);
  std::vector<std::string> group_names = std::move(soup.group_names);
  const std::size_t polygon_count = soup.polygon_count();
  SoupColour colour = take_colour(soup);
  RepairedMesh rep = repair_soup(std::move(soup));
  if (rep.mesh.F.empty())
    throw InputError(path + ": no faces left after repair (all " + std::to_string(polygon_count) +
                     " were degenerate or duplicates)");
  out.colour = colour_on_mesh(std::move(colour), rep);

  try {
    out.normalization = normalize_mesh(rep.mesh);
    snap_normalised(rep.mesh);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }

  out.mesh = std::move(rep.mesh);
  out.repairs = rep.report;
  out.face_polygon = std::move(rep.face_polygon);
  if (!polygon_group.empty()) {
    out.group_names = std::move(group_names);
    out.face_group.resize(out.face_polygon.size());
    for (std::size_t f = 0; f < out.face_polygon.size(); ++f)
      out.face_group[f] = polygon_group[out.face_polygon[f]];
  }
  return out;
}

}  // namespace qc
