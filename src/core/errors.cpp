#include "core/errors.h"

#include <filesystem>

namespace qc {

void throw_check_failure(const char* cond, const char* file, int line, const std::string& msg) {
  throw InternalError(std::string("internal check failed: ") + cond + " (" +
                      std::filesystem::path(file).filename().string() + ":" +
                      std::to_string(line) + "): " + msg);
}

}  // namespace qc
