#pragma once
/// \file read_assimp.h
/// Every other format, through assimp. Returns the polygons as stored, with indices checked against
/// the points and coordinates checked to be finite; throws qc::InputError "NAME:LINE: problem" (or
/// "NAME: problem" for binary data) on anything malformed. Internal to src/io: callers use
/// `read_mesh` (read_mesh.h).

#include <string>

#include "io/polygon_soup.h"

namespace qc::io_detail {

/// Any format assimp reads (glTF/GLB, 3DS, DAE, FBX, ...). Scene node transforms are applied.
PolygonSoup read_with_assimp(const std::string& path);
/// True when assimp has an importer for this file extension (with the leading dot).
bool assimp_supports_extension(const std::string& ext);

}  // namespace qc::io_detail
