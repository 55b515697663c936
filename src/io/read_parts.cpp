#include "io/read_parts.h"

#include "core/errors.h"
#include "io/read_file.h"
#include "io/text_scan.h"

namespace qc {

std::vector<int> read_part_labels(const std::string& path, const LoadedMesh& mesh) {
  return parse_part_labels(path, read_file_bytes(path), mesh);
}

std::vector<int> parse_part_labels(const std::string& path, std::string_view text,
                                   const LoadedMesh& mesh) {
  io_detail::TokenReader tokens(io_detail::without_bom(text));
  std::vector<int> labels;
  for (std::string_view t = tokens.next(); !t.empty(); t = tokens.next()) {
    long long v = 0;
    if (!io_detail::parse_int(t, v) || v < 0 || v > 1'000'000'000)
      throw InputError(path + ":" + std::to_string(tokens.line_number()) + ": bad part label '" +
                       std::string(t) + "' (expected a non-negative integer)");
    labels.push_back(static_cast<int>(v));
  }
  if (static_cast<long long>(labels.size()) != mesh.input.polygons)
    throw InputError(path + ": " + std::to_string(labels.size()) +
                     " part labels, but the mesh has " + std::to_string(mesh.input.polygons) +
                     " faces");
  std::vector<int> out(mesh.face_polygon.size());
  for (std::size_t f = 0; f < out.size(); ++f) out[f] = labels[mesh.face_polygon[f]];
  return out;
}

std::vector<int> part_labels_from_groups(const LoadedMesh& mesh, const std::string& mesh_path) {
  if (mesh.face_group.empty())
    throw InputError(mesh_path +
                     ": has no groups to take parts from (OBJ 'g'/'o' or named meshes)");
  return mesh.face_group;
}

}  // namespace qc
