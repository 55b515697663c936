#pragma once
/// \file read_stl.h
/// The STL reader. Returns the polygons as stored, with indices checked against the points and
/// coordinates checked to be finite; throws qc::InputError "NAME:LINE: problem" (or "NAME: problem"
/// for binary data) on anything malformed. Internal to src/io: callers use `read_mesh`
/// (read_mesh.h).

#include <string>
#include <string_view>

#include "io/polygon_soup.h"

namespace qc::io_detail {

/// ASCII or binary STL, told apart by the binary header's triangle count and the file size.
PolygonSoup read_stl(const std::string& name, std::string_view bytes);

}  // namespace qc::io_detail
