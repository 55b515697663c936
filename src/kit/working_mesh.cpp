#include "kit/working_mesh.h"

#include <cmath>

namespace qc {
namespace {

/// Whether two texture coordinates are the same, NaN (no coordinate) equal to NaN.
bool same_uv(const Vec2& a, const Vec2& b) {
  for (int k = 0; k < 2; ++k)
    if (std::isnan(a[k]) != std::isnan(b[k]) || (!std::isnan(a[k]) && a[k] != b[k])) return false;
  return true;
}

/// Marks with 1 the vertices whose faces carry different values of `label` (one per face).
void lock_label_boundaries(const Mesh& mesh, const std::vector<int>& label,
                           std::vector<char>& locked) {
  if (label.size() != mesh.F.size()) return;
  std::vector<int> first(mesh.V.size(), -1);
  std::vector<char> seen(mesh.V.size(), 0);
  for (std::size_t f = 0; f < mesh.F.size(); ++f)
    for (int v : mesh.F[f]) {
      if (!seen[v]) {
        seen[v] = 1;
        first[v] = label[f];
      } else if (first[v] != label[f] && !locked[v]) {
        locked[v] = 1;
      }
    }
}

/// Each vertex's texture coordinates where its corners all agree; marks with 2 (kept, and
/// nothing collapsed into it) the vertices whose corners differ.
std::vector<Vec2> lock_texture_seams(const Mesh& mesh, const std::vector<std::array<Vec2, 3>>& uv,
                                     std::vector<char>& locked) {
  const double nan = std::nan("");
  std::vector<Vec2> of_vertex(mesh.V.size(), Vec2{nan, nan});
  if (uv.size() != mesh.F.size()) return of_vertex;
  std::vector<char> seen(mesh.V.size(), 0);
  for (std::size_t f = 0; f < mesh.F.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F[f][k];
      if (!seen[v]) {
        seen[v] = 1;
        of_vertex[v] = uv[f][k];
      } else if (!same_uv(of_vertex[v], uv[f][k])) {
        locked[v] = 2;
      }
    }
  return of_vertex;
}

/// One value per simplified face: that of the input face it was.
template <class T>
std::vector<T> per_face(const std::vector<T>& input, const std::vector<int>& face_of) {
  if (input.empty()) return {};
  std::vector<T> out(face_of.size());
  for (std::size_t f = 0; f < face_of.size(); ++f) out[f] = input[face_of[f]];
  return out;
}

}  // namespace

WorkingMesh simplified_loaded_mesh(const LoadedMesh& input, const std::vector<int>& face_part,
                                   const SimplifyOptions& options) {
  const Mesh& in = input.mesh;
  std::vector<char> locked(in.V.size(), 0);
  lock_label_boundaries(in, input.face_group, locked);
  lock_label_boundaries(in, input.colour.face_material, locked);
  lock_label_boundaries(in, face_part, locked);
  const std::vector<Vec2> vertex_uv = lock_texture_seams(in, input.colour.face_uv, locked);
  SimplifiedMesh s = simplify_mesh(in, locked, options);

  WorkingMesh w;
  LoadedMesh& out = w.loaded;
  out.mesh = std::move(s.mesh);
  out.normalization = input.normalization;
  out.input = input.input;
  out.repairs = input.repairs;
  out.up_axis = input.up_axis;
  out.group_names = input.group_names;
  out.face_polygon = per_face(input.face_polygon, s.face_of);
  out.face_group = per_face(input.face_group, s.face_of);
  SurfaceColour& c = out.colour;
  c.materials = input.colour.materials;
  c.warnings = input.colour.warnings;
  c.face_material = per_face(input.colour.face_material, s.face_of);
  if (!input.colour.vertex.empty())
    for (int v : s.vertex_of) c.vertex.push_back(input.colour.vertex[v]);
  if (!input.colour.face_uv.empty()) {
    // A corner still at its input vertex keeps its coordinates; one moved went into a vertex
    // off every seam, whose corners all have the same.
    c.face_uv.resize(out.mesh.F.size());
    for (std::size_t f = 0; f < out.mesh.F.size(); ++f) {
      const int g = s.face_of[f];
      for (int k = 0; k < 3; ++k) {
        const int v = s.vertex_of[out.mesh.F[f][k]];
        c.face_uv[f][k] = vertex_uv[v];
        for (int j = 0; j < 3; ++j)
          if (in.F[g][j] == v) c.face_uv[f][k] = input.colour.face_uv[g][j];
      }
    }
  }
  w.face_of = std::move(s.face_of);
  w.largest_error = s.largest_error;
  w.collapses = s.collapses;
  return w;
}

}  // namespace qc
