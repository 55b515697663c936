#pragma once
/// \file seam_files.h
/// The files `quadcraft seams` writes: seams.json and seams.obj.

#include <string>

#include "io/read_mesh.h"
#include "seams/seam_graph.h"

namespace qc {

/// seams.json: {"seams": [{"id", "regions": [a, b] (b = -1 on the border), "closed", "length",
/// "max_residual", "max_deviation", "method", "junctions", "points"}], "junctions": [{"id",
/// "regions", "point", "residual", "solved"}], "regions": [{"id", "loops": [[{"seam",
/// "reversed"}]]}], "summary": {...}}. Lengths and points in input units.
std::string seams_json(const LoadedMesh& mesh, const SeamGraph& graph);

/// seams.obj: one `o seam-<id>` per seam, its points as `v` (input units) and one `l` polyline.
std::string seams_obj(const LoadedMesh& mesh, const SeamGraph& graph);

}  // namespace qc
