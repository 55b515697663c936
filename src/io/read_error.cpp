#include "io/read_error.h"

#include "core/errors.h"

namespace qc::io_detail {

void fail_at(const std::string& name, int line, const std::string& problem) {
  if (line <= 0) fail(name, problem);
  throw InputError(name + ":" + std::to_string(line) + ": " + printable(problem));
}

void fail(const std::string& name, const std::string& problem) {
  throw InputError(name + ": " + printable(problem));
}

}  // namespace qc::io_detail
