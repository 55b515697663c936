#pragma once
/// \file read_parts.h
/// Part labels for pre-segmentation (thesis §3.2): from a file or from the mesh file's groups.

#include <string>
#include <string_view>
#include <vector>

#include "io/read_mesh.h"

namespace qc {

/// Reads a parts file: whitespace-separated integer labels, one per face of the input file in
/// file order ('#' starts a comment). Faces made by triangulating a polygon inherit its label.
/// \return #F label per face of `mesh.mesh`
/// \throw qc::InputError naming the file (and line) when it is missing, malformed, or has a
///        different number of labels than the input has faces
std::vector<int> read_part_labels(const std::string& path, const LoadedMesh& mesh);

/// The same from the file's bytes; `path` names it in messages.
std::vector<int> parse_part_labels(const std::string& path, std::string_view text,
                                   const LoadedMesh& mesh);

/// Part labels from the input's groups (OBJ g/o, one per assimp mesh).
/// \throw qc::InputError when the input has no groups
std::vector<int> part_labels_from_groups(const LoadedMesh& mesh, const std::string& mesh_path);

}  // namespace qc
