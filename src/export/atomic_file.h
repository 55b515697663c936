#pragma once
/// \file atomic_file.h
/// Writing output files so that a reader never sees a half-written one.

#include <string>
#include <string_view>

namespace qc {

/// Writes `content` to `path` through a temporary file in the same folder, renamed over `path`
/// only once everything is written and flushed. On failure the temporary file is removed and
/// `path` is untouched.
/// \throw qc::OutputError naming the path and the reason.
void write_file_atomic(const std::string& path, std::string_view content);

/// Creates a folder (and its parents) for output.
/// \throw qc::OutputError when it cannot be created or exists as a file.
void make_output_dir(const std::string& dir);

}  // namespace qc
