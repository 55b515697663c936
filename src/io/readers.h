#pragma once
/// \file readers.h
/// One reader per file format. Internal to src/io: callers use `read_mesh` (read_mesh.h).
///
/// Every reader returns the polygons as stored, with indices checked against the points and
/// coordinates checked to be finite; it throws qc::InputError "NAME:LINE: problem" (or
/// "NAME: problem" for binary data) on anything malformed.

#include <string>
#include <string_view>

#include "io/polygon_soup.h"

namespace qc::io_detail {

PolygonSoup read_obj(const std::string& name, std::string_view text);
PolygonSoup read_off(const std::string& name, std::string_view text);
/// ASCII or binary STL, told apart by the binary header's triangle count and the file size.
PolygonSoup read_stl(const std::string& name, std::string_view bytes);
/// PLY in ascii, binary_little_endian or binary_big_endian.
PolygonSoup read_ply(const std::string& name, std::string_view bytes);
/// Any format assimp reads (glTF/GLB, 3DS, DAE, FBX, ...). Scene node transforms are applied.
PolygonSoup read_with_assimp(const std::string& path);
/// True when assimp has an importer for this file extension (with the leading dot).
bool assimp_supports_extension(const std::string& ext);

[[noreturn]] void fail_at(const std::string& name, int line, const std::string& problem);
[[noreturn]] void fail(const std::string& name, const std::string& problem);

}  // namespace qc::io_detail
