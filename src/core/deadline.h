#pragma once
/// \file deadline.h
/// A process-wide time limit for long jobs (`--time-limit S`): the stages' outer loops call
/// check_deadline, which throws once the limit has passed, so the job ends cleanly (nothing is
/// written: every output file is written at the end, atomically).

#include "core/errors.h"

namespace qc {

/// The time limit was reached.
class TimeLimitError : public Error {
 public:
  using Error::Error;
  ExitCode exit_code() const override { return ExitCode::time_limit; }
};

/// Sets the limit to `seconds` from now; 0 or less removes it.
void set_time_limit(double seconds);

/// Throws TimeLimitError naming `stage` if the limit has passed. Cheap (one clock read);
/// safe to call from any thread.
void check_deadline(const char* stage);

}  // namespace qc
