#pragma once
// Checks of command-line values for CLI11: every number finite and within its range, with a
// message that names the option, the value and the range as a person reads them.
#include <CLI/CLI.hpp>
#include <string>

namespace qc::cli {

/// A finite number in [lo, hi], or in (lo, hi] when `lo_open`. "nan", "inf" and words are
/// refused: "--size: 'nan' is not a finite number (expected 1 to 100000)".
CLI::Validator number_in(double lo, double hi, bool lo_open = false);

/// A whole number in [lo, hi].
CLI::Validator whole_number_in(long long lo, long long hi);

/// A path that is not empty.
CLI::Validator non_empty_path();

}  // namespace qc::cli
