#pragma once
/// \file read_ply.h
/// The PLY reader. Returns the polygons as stored, with indices checked against the points and
/// coordinates checked to be finite; throws qc::InputError "NAME:LINE: problem" (or "NAME: problem"
/// for binary data) on anything malformed. Internal to src/io: callers use `read_mesh`
/// (read_mesh.h).

#include <string>
#include <string_view>

#include "io/polygon_soup.h"

namespace qc::io_detail {

/// PLY in ascii, binary_little_endian or binary_big_endian.
PolygonSoup read_ply(const std::string& name, std::string_view bytes);

}  // namespace qc::io_detail
