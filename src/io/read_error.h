#pragma once
/// \file read_error.h
/// The readers' errors: qc::InputError naming the file, and the line where there is one.
/// Internal to src/io.

#include <string>

namespace qc::io_detail {

/// \throw qc::InputError "NAME:LINE: problem" ("NAME: problem" when line ≤ 0)
[[noreturn]] void fail_at(const std::string& name, int line, const std::string& problem);
/// \throw qc::InputError "NAME: problem"
[[noreturn]] void fail(const std::string& name, const std::string& problem);

}  // namespace qc::io_detail
