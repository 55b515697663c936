#include "export/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/errors.h"

namespace qc {
namespace fs = std::filesystem;

void write_file_atomic(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw OutputError(path + ": cannot create (" + std::strerror(errno) + ")");
  const bool wrote = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const int saved = errno;
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !flushed || !closed) {
    std::remove(tmp.c_str());
    throw OutputError(path + ": write failed (" + std::strerror(wrote ? errno : saved) + ")");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot rename into place (" + std::strerror(e) + ")");
  }
}

void make_output_dir(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw OutputError(dir + ": exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(dir + ": cannot create folder (" + ec.message() + ")");
}

}  // namespace qc
