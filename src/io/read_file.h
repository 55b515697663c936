#pragma once
/// \file read_file.h
/// A whole file into memory.

#include <string>

namespace qc {

/// Reads a whole file into memory.
/// \throw qc::InputError naming the path when it is missing, not a regular file, or unreadable.
std::string read_file_bytes(const std::string& path);

}  // namespace qc
