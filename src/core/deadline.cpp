#include "core/deadline.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>

namespace qc {
namespace {

using Clock = std::chrono::steady_clock;
std::atomic<long long> deadline_ns{0};  // 0: no limit
std::atomic<double> limit_s{0};

}  // namespace

void set_time_limit(double seconds) {
  limit_s = seconds;
  if (!(seconds > 0)) {
    deadline_ns = 0;
    return;
  }
  const auto now = Clock::now().time_since_epoch();
  deadline_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count() +
                static_cast<long long>(seconds * 1e9);
}

void check_deadline(const char* stage) {
  const long long d = deadline_ns.load(std::memory_order_relaxed);
  if (d == 0) return;
  const long long now =
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
  if (now < d) return;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", limit_s.load());
  throw TimeLimitError(std::string("time limit of ") + buf + " s reached during " + stage +
                       "; nothing was written");
}

}  // namespace qc
