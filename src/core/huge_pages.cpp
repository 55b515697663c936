#include "core/huge_pages.h"

#include <cstdlib>
#include <fstream>
#include <iterator>

#if defined(__linux__)
#include <unistd.h>
#endif

namespace qc {

std::string tunables_for_huge_pages(const char* current, const std::string& thp_enabled) {
  if (thp_enabled.find("[madvise]") == std::string::npos) return {};
  const std::string now = current ? current : "";
  if (now.find("glibc.malloc.hugetlb") != std::string::npos) return {};
  return now.empty() ? "glibc.malloc.hugetlb=1" : now + ":glibc.malloc.hugetlb=1";
}

void rerun_with_huge_pages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  const std::string mode((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string tunables = tunables_for_huge_pages(std::getenv("GLIBC_TUNABLES"), mode);
  if (tunables.empty() || argv == nullptr || argv[0] == nullptr) return;
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not run again: go on as we are; the variable only asks the allocator for huge pages.
#else
  (void)argv;
#endif
}

}  // namespace qc
