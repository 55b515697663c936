#pragma once
/// \file segmentation_files.h
/// The files `quadcraft segment` writes: segments.json and segmentation.ply.

#include <string>

#include "io/read_mesh.h"
#include "segment/segmentation.h"

namespace qc {

/// segments.json: {"faces", "iterations", "total_error", "total_rms", "error_history",
/// "parameters", "regions": [{"id", "type", "faces", "area", "area_fraction", "fit_rms",
/// "max_face_error", "axes", "center", "axis_directions", "coefficients", "is_plane", "part"}]}.
/// Errors are mean squared distances (input units²), rms and lengths in input units, areas in
/// input units², coefficients in input coordinates.
std::string segments_json(const std::string& mesh_path, const LoadedMesh& mesh,
                          const Segmentation& seg, const SegmentOptions& options);

/// segmentation.ply: the repaired mesh in input coordinates (binary little-endian PLY), each
/// face with uchar red, green, blue (a colour per region) and int region.
std::string segmentation_ply(const LoadedMesh& mesh, const Segmentation& seg);

/// A distinct, stable colour for region i (golden-ratio hue steps).
std::array<unsigned char, 3> region_colour(int i);

}  // namespace qc
