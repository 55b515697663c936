#pragma once
/// \file piece_files.h
/// The files `quadcraft cut` adds: pieces3d.obj and the pieces in report.json.

#include <nlohmann/json.hpp>
#include <string>

#include "cut/cut_pieces.h"
#include "io/read_mesh.h"
#include "unfold/flatten_pieces.h"

namespace qc {

/// pieces3d.obj: one `o piece-<id>` per piece, `v` its 3D vertices in input units, `vt` the
/// quadric's (u, v) of each vertex, `f v/vt` triangles (outward orientation).
std::string pieces3d_obj(const LoadedMesh& mesh, const PieceSet& pieces);

/// The pieces and cuts as report.json entries: {"pieces": [{"id", "region", "type",
/// "triangles", "vertices", "cuts": [cut ids], "boundary_loops", "area", "notes"}],
/// "cuts": [{"id", "region", "rule", "parameter", "pieces", "length", "closed"}], "cut_notes":
/// [...]}. Lengths and areas in input units.
nlohmann::ordered_json pieces_report(const LoadedMesh& mesh, const PieceSet& pieces);

/// pieces.obj: one `o piece-<id>` per piece, `v` its 3D vertices in input units, `vt` the same
/// vertices flat on paper in millimetres (`mm_per_unit` millimetres per normalised unit),
/// `f v/vt` triangles.
std::string pieces_obj(const LoadedMesh& mesh, const FlatSet& flat, double mm_per_unit);

/// pieces.obj of the kit: as pieces_obj, but `vt` = each piece's position on its page in mm
/// (origin at the page's top-left corner, y down), `page_uv[i]` for piece i.
std::string pieces_on_pages_obj(const LoadedMesh& mesh, const PieceSet& pieces,
                                const std::vector<std::vector<Vec2>>& page_uv);

/// The unfolding's entries of report.json: per piece {"id", "region", "type", "method",
/// "stretch_max", "stretch_mean", "boundary_error", "D", "splits", ...} (D in millimetres).
nlohmann::ordered_json flat_pieces_report(const LoadedMesh& mesh, const FlatSet& flat,
                                          double mm_per_unit);

}  // namespace qc
