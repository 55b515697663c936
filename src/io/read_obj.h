#pragma once
/// \file read_obj.h
/// The OBJ reader (with its MTL materials). Returns the polygons as stored, with indices checked
/// against the points and coordinates checked to be finite; throws qc::InputError "NAME:LINE:
/// problem" (or "NAME: problem" for binary data) on anything malformed. Internal to src/io: callers
/// use `read_mesh` (read_mesh.h).

#include <string>
#include <string_view>

#include "io/polygon_soup.h"

namespace qc::io_detail {

PolygonSoup read_obj(const std::string& name, std::string_view text);

}  // namespace qc::io_detail
