#pragma once
/// \file errors.h
/// The project's exception types and the exit code each one maps to at the command line.
///
/// Bad input or an unsolvable request throws one of these; expected outcomes of an algorithm
/// (a piece that overlaps, an ill-conditioned seam) are data in the stage's result instead.

#include <stdexcept>
#include <string>
#include <string_view>

namespace qc {

/// Process exit codes of the `quadcraft` program (documented in README.md).
enum class ExitCode : int {
  ok = 0,
  internal_error = 1,  ///< a bug or an invariant that did not hold
  usage = 2,           ///< bad command line
  bad_input = 3,       ///< the input file is missing, unreadable, malformed or empty
  output_error = 4,    ///< an output file or folder could not be written
  check_failed = 5,    ///< `evaluate --strict`: the kit overlaps or its glued edges do not match
  time_limit = 6,      ///< `--time-limit` reached: the job stopped, nothing was written
  kit_failed = 7,      ///< the kit was written but fails its own strict check (evaluate --strict)
};

/// Base of every error the project throws on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  virtual ExitCode exit_code() const { return ExitCode::internal_error; }
};

/// The input (a mesh file, a parts file, ...) is missing, unreadable or malformed.
/// The message names the file and, where known, the line.
class InputError : public Error {
 public:
  using Error::Error;
  ExitCode exit_code() const override { return ExitCode::bad_input; }
};

/// A command-line value that parses but makes no sense (an unknown paper size, margins that
/// leave nothing to print on).
class UsageError : public Error {
 public:
  using Error::Error;
  ExitCode exit_code() const override { return ExitCode::usage; }
};

/// An output file could not be written.
class OutputError : public Error {
 public:
  using Error::Error;
  ExitCode exit_code() const override { return ExitCode::output_error; }
};

/// The kit that was made fails its own strict check (the checks of `evaluate --strict`): it is
/// written whole, to be looked at, but the run is no success.
class KitCheckError : public Error {
 public:
  using Error::Error;
  ExitCode exit_code() const override { return ExitCode::kit_failed; }
};

/// A numerical problem that has no solution for this input (singular system, no convergence).
class SolverError : public Error {
 public:
  using Error::Error;
};

/// An internal invariant failed: a bug, never the user's fault.
class InternalError : public Error {
 public:
  using Error::Error;
};

/// `text` made fit for a one-line message: control bytes, a NUL and bytes that are not valid
/// UTF-8 become `\xNN`, and text beyond `max_bytes` is cut with "...". For quoting what a file
/// or a user gave (a token of a binary file, a file name with a newline).
std::string printable(std::string_view text, std::size_t max_bytes = 200);

[[noreturn]] void throw_check_failure(const char* cond, const char* file, int line,
                                      const std::string& msg);

}  // namespace qc

/// Checks an internal invariant; stays on in release builds. Throws qc::InternalError with the
/// file and line.
#define QC_CHECK(cond, msg)                                                   \
  do {                                                                        \
    if (!(cond)) ::qc::throw_check_failure(#cond, __FILE__, __LINE__, (msg)); \
  } while (0)
