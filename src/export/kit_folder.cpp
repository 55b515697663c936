#include "export/kit_folder.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>

#include "core/errors.h"

namespace qc {
namespace fs = std::filesystem;
namespace {

// ---- signal-time cleanup: what a handler may touch (async-signal-safe state only)
char g_temp_dir[4096];
volatile std::sig_atomic_t g_temp_active = 0;  // g_temp_dir names a folder to remove on a signal
volatile std::sig_atomic_t g_critical = 0;     // the kit is being moved into place: hold signals
volatile std::sig_atomic_t g_pending = 0;      // a signal held back during the critical part

/// Removes the files of g_temp_dir and the folder, with system calls only (no allocation).
void remove_temp_dir_now() {
  const int fd = ::open(g_temp_dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) char buf[8192];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long off = 0; off < n;) {
        // struct linux_dirent64: u64 ino, s64 off, u16 reclen, u8 type, char name[]
        unsigned short reclen = 0;
        std::memcpy(&reclen, buf + off + 16, sizeof reclen);
        const char* name = buf + off + 19;
        if (!(name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0))))
          ::unlinkat(fd, name, 0);
        off += reclen;
      }
    }
    ::close(fd);
  }
  ::rmdir(g_temp_dir);
}

void end_by_signal(int sig) {
  if (g_temp_active) remove_temp_dir_now();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

extern "C" void on_signal(int sig) {
  if (g_critical) {
    g_pending = sig;
    return;
  }
  end_by_signal(sig);
}

/// Marks the part during which the kit moves into place: a signal then waits until it ends.
class CriticalSection {
 public:
  CriticalSection() { g_critical = 1; }
  ~CriticalSection() {
    g_critical = 0;
    if (g_pending) end_by_signal(g_pending);
  }
};

/// The name prefix of the temporary folders for `dir`: beside it (`.NAME.qc-tmp-`), or inside
/// it (`.qc-tmp-`) when `inside`.
fs::path temp_prefix(const fs::path& dir, bool inside) {
  return inside ? dir / ".qc-tmp-"
                : dir.parent_path() / ("." + dir.filename().string() + ".qc-tmp-");
}

/// Whether `dir` (existing) is the root of another file system than its parent's (a mounted
/// stick): nothing can be renamed from beside it into it.
bool is_mount_point(const fs::path& dir) {
  struct stat a {
  }, b{};
  return ::stat(dir.c_str(), &a) == 0 && ::stat(dir.parent_path().c_str(), &b) == 0 &&
         a.st_dev != b.st_dev;
}

/// A new, empty temporary folder (PREFIX PID-N, see temp_prefix), removed (with what it
/// holds) at destruction; registered for the signal handlers meanwhile.
class TempFolder {
 public:
  TempFolder(const fs::path& dir, bool inside) {
    static std::atomic<int> counter{0};
    path_ = temp_prefix(dir, inside).string() + std::to_string(::getpid()) + "-" +
            std::to_string(counter++);
    const std::string s = path_.string();
    if (s.size() >= sizeof g_temp_dir) throw OutputError(dir.string() + ": path too long");
    std::memcpy(g_temp_dir, s.c_str(), s.size() + 1);
    g_temp_active = 1;
    if (::mkdir(s.c_str(), 0777) != 0) {
      const int e = errno;
      g_temp_active = 0;
      throw OutputError(s + ": cannot create a temporary folder (" + std::strerror(e) + ")");
    }
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
    g_temp_active = 0;
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

bool is_page_name(const std::string& n) {
  if (n.size() < 10 || n.compare(0, 5, "page-") != 0 || n.compare(n.size() - 4, 4, ".svg") != 0)
    return false;
  for (std::size_t i = 5; i + 4 < n.size(); ++i)
    if (n[i] < '0' || n[i] > '9') return false;
  return true;
}

void write_one(const fs::path& path, const std::string& content) {
  const std::string p = path.string();
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw OutputError(p + ": cannot create (" + std::strerror(errno) + ")");
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : ENOSPC;
      ::close(fd);
      throw OutputError(p + ": write failed (" + std::strerror(e) + ")");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw OutputError(p + ": write failed (" + std::strerror(errno) + ")");
}

/// Removes the temporary folders that earlier runs into `dir` left beside it when they were
/// killed outright (SIGKILL, a power cut): `.NAME.qc-tmp-PID-N` whose process is gone.
void remove_stale_temp_folders(const fs::path& dir, bool inside) {
  const fs::path where = temp_prefix(dir, inside);
  const std::string prefix = where.filename().string();
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(where.parent_path(), ec)) {
    const std::string n = e.path().filename().string();
    if (n.compare(0, prefix.size(), prefix) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(n.c_str() + prefix.size(), &end, 10);
    if (pid <= 0 || *end != '-') continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) stale.push_back(e.path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

/// The parent folders of `dir` that do not exist yet, nearest last.
std::vector<fs::path> missing_parents(const fs::path& dir) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = dir.parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  return missing;
}

/// Whether `dir` (existing) holds kit files only.
bool holds_only_kit_files(const fs::path& dir) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec) || e.is_symlink(ec) ||
        !is_kit_file_name(e.path().filename().string()))
      return false;
  }
  return !ec;
}

/// The temporary folder becomes `dir`; the kit that was there is removed.
void swap_into_place(const TempFolder& temp, const fs::path& dir) {
  const std::string t = temp.path().string(), d = dir.string();
  struct stat st {};
  if (::stat(d.c_str(), &st) == 0)
    ::chmod(t.c_str(), st.st_mode & 07777);  // keep the folder's permissions
  CriticalSection hold;
  if (::rename(t.c_str(), d.c_str()) == 0) return;  // `dir` was missing or empty
  if (errno != EEXIST && errno != ENOTEMPTY)
    throw OutputError(d + ": cannot move the kit into place (" + std::strerror(errno) + ")");
  if (::renameat2(AT_FDCWD, t.c_str(), AT_FDCWD, d.c_str(), RENAME_EXCHANGE) == 0)
    return;  // old kit now at t
  if (errno != EINVAL && errno != ENOSYS)
    throw OutputError(d + ": cannot move the kit into place (" + std::strerror(errno) + ")");
  // A file system without exchange: move the old kit aside, the new one in, and back on failure.
  const std::string aside = t + "-old";
  if (::rename(d.c_str(), aside.c_str()) != 0)
    throw OutputError(d + ": cannot move the old kit aside (" + std::strerror(errno) + ")");
  if (::rename(t.c_str(), d.c_str()) != 0) {
    const int e = errno;
    ::rename(aside.c_str(), d.c_str());
    throw OutputError(d + ": cannot move the kit into place (" + std::strerror(e) + ")");
  }
  ::rename(aside.c_str(), t.c_str());  // removed with the temporary folder
}

/// The kit's files move into `dir` one by one, under a lock and with signals held back; the
/// user's own files stay.
void merge_into_place(const TempFolder& temp, const fs::path& dir,
                      const std::vector<OutputFile>& files) {
  const std::string d = dir.string();
  const int dfd = ::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) throw OutputError(d + ": cannot open the folder (" + std::strerror(errno) + ")");
  const int tfd = ::open(temp.path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (tfd < 0) {
    ::close(dfd);
    throw OutputError(temp.path().string() + ": cannot open (" + std::strerror(errno) + ")");
  }
  while (::flock(dfd, LOCK_EX) != 0 && errno == EINTR) {
  }
  std::string failure;
  {
    CriticalSection hold;
    std::set<std::string> written;
    for (const OutputFile& f : files) {
      if (::renameat(tfd, f.name.c_str(), dfd, f.name.c_str()) != 0) {
        failure = d + "/" + f.name + ": cannot move into place (" + std::strerror(errno) + ")";
        break;  // the first file fails when any does (another file system): nothing moved
      }
      written.insert(f.name);
    }
    std::error_code ec;
    if (failure.empty())
      for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        const std::string n = e.path().filename().string();
        if (is_page_name(n) && !written.count(n)) ::unlinkat(dfd, n.c_str(), 0);
      }
  }
  ::flock(dfd, LOCK_UN);
  ::close(tfd);
  ::close(dfd);
  if (!failure.empty()) throw OutputError(failure);
}

}  // namespace

bool is_kit_file_name(const std::string& name) {
  static const std::set<std::string> names = {"segments.json", "segmentation.ply", "seams.json",
                                              "seams.obj",     "pieces3d.obj",     "report.json",
                                              "pieces.obj",    "patterns.pdf",     "preview.png",
                                              "assembled.obj", "assembled.mtl",    "assembled.png"};
  if (names.count(name) || is_page_name(name)) return true;
  // "NAME.tmp.PID": a temporary file of an earlier version's per-file writes.
  const std::size_t tmp = name.find(".tmp.");
  return tmp != std::string::npos && is_kit_file_name(name.substr(0, tmp));
}

void write_kit_folder(const std::string& dir_name, const std::vector<OutputFile>& files,
                      const std::function<void(const std::string&)>& verify) {
  if (dir_name.empty()) throw OutputError("the output folder name is empty");
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(dir_name), ec).lexically_normal();
  if (dir.has_filename() == false) dir = dir.parent_path();
  if (fs::is_symlink(dir, ec)) dir = fs::canonical(dir, ec);
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw OutputError(dir_name + ": exists and is not a folder");

  const std::vector<fs::path> made = missing_parents(dir);
  if (!made.empty()) {
    fs::create_directories(made.back(), ec);
    if (ec) {
      for (auto it = made.rbegin(); it != made.rend(); ++it) fs::remove(*it, ec);
      throw OutputError(dir_name + ": cannot create folder (" + ec.message() + ")");
    }
  }
  // A mounted folder cannot be swapped or filled from beside it: the temporary folder goes
  // inside it, and the kit moves in file by file.
  const bool inside = fs::exists(dir, ec) && is_mount_point(dir);
  remove_stale_temp_folders(dir, inside);
  try {
    TempFolder temp(dir, inside);
    for (const OutputFile& f : files) write_one(temp.path() / f.name, f.content);
    if (verify) verify(temp.path().string());
    // The working folder is never swapped: this process and the user's shell stay in it.
    const bool is_cwd = fs::exists(dir, ec) && fs::equivalent(dir, fs::current_path(ec), ec);
    if (!inside && (!fs::exists(dir, ec) || (!is_cwd && holds_only_kit_files(dir))))
      swap_into_place(temp, dir);
    else
      merge_into_place(temp, dir, files);
  } catch (...) {
    for (auto it = made.rbegin(); it != made.rend(); ++it) fs::remove(*it, ec);  // only if empty
    throw;
  }
}

void check_output_spares_input(const std::string& dir_name, const std::string& input) {
  std::error_code ec;
  if (input.empty() || !fs::exists(input, ec)) return;
  const fs::path dir(dir_name);
  if (fs::exists(dir, ec) && fs::equivalent(dir, input, ec))
    throw UsageError("-o " + dir_name + ": is the input " + input + " itself");
  const fs::path parent = fs::absolute(input, ec).parent_path();
  if (fs::exists(dir, ec) && fs::equivalent(dir, parent, ec) &&
      is_kit_file_name(fs::path(input).filename().string()))
    throw UsageError("-o " + dir_name + ": writing the kit there would replace its input " + input +
                     " (a file name the kit uses); choose another output folder");
}

void install_output_cleanup_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
}

}  // namespace qc
