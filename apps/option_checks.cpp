#include "option_checks.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/errors.h"

namespace qc::cli {
namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string range_text(double lo, double hi, bool lo_open) {
  return (lo_open ? "more than " + number_text(lo) + " and at most " : number_text(lo) + " to ") +
         number_text(hi);
}

}  // namespace

CLI::Validator number_in(double lo, double hi, bool lo_open) {
  const std::string range = range_text(lo, hi, lo_open);
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        double v = 0;
        const char* end = s.data() + s.size();
        const char* begin = s.data() + (!s.empty() && s.front() == '+');
        const auto r = std::from_chars(begin, end, v);
        if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
          return "'" + printable(s, 40) + "' is not a finite number (expected " + range + ")";
        if (v < lo || v > hi || (lo_open && v == lo))
          return s + " is out of range (expected " + range + ")";
        return {};
      },
      "NUMBER in " + range, "number_in");
}

CLI::Validator whole_number_in(long long lo, long long hi) {
  const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        long long v = 0;
        const char* end = s.data() + s.size();
        const char* begin = s.data() + (!s.empty() && s.front() == '+');
        const auto r = std::from_chars(begin, end, v);
        if (r.ec != std::errc() || r.ptr != end)
          return "'" + printable(s, 40) + "' is not a whole number (expected " + range + ")";
        if (v < lo || v > hi) return s + " is out of range (expected " + range + ")";
        return {};
      },
      "INTEGER in " + range, "whole_number_in");
}

CLI::Validator non_empty_path() {
  return CLI::Validator(
      [](std::string& s) -> std::string { return s.empty() ? "an empty path" : std::string(); },
      "PATH", "non_empty_path");
}

}  // namespace qc::cli
