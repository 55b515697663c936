#pragma once
/// \file mesh_info.h
/// The facts `quadcraft info` reports, as JSON and as text, in the input's own units.

#include <string>

#include "io/read_mesh.h"
#include "mesh/mesh_facts.h"

namespace qc {

/// One JSON object with the keys vertices, faces, components, boundary_loops, genus, area,
/// bbox {min, max}, sigma, repairs {kind: count}, input {format, points, polygons} and
/// component_details [{faces, vertices, edges, boundary_loops, euler, genus}]. Lengths and areas
/// are in input units.
std::string mesh_info_json(const std::string& path, const LoadedMesh& mesh, const MeshFacts& facts);

/// The same facts as aligned human-readable lines.
std::string mesh_info_text(const std::string& path, const LoadedMesh& mesh, const MeshFacts& facts);

}  // namespace qc
