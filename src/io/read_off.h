#pragma once
/// \file read_off.h
/// The OFF reader. Returns the polygons as stored, with indices checked against the points and
/// coordinates checked to be finite; throws qc::InputError "NAME:LINE: problem" (or "NAME: problem"
/// for binary data) on anything malformed. Internal to src/io: callers use `read_mesh`
/// (read_mesh.h).

#include <string>
#include <string_view>

#include "io/polygon_soup.h"

namespace qc::io_detail {

PolygonSoup read_off(const std::string& name, std::string_view text);

}  // namespace qc::io_detail
