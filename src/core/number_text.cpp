#include "core/number_text.h"

#include <charconv>
#include <system_error>

#include "core/errors.h"

namespace qc {
namespace {

/// Enough for any double in either format at precision ≤ 17: sign, 309 integer digits, point,
/// 17 decimals, exponent.
constexpr int kLongest = 340;

void append_chars(std::string& out, double x, std::chars_format format, int precision) {
  char buf[kLongest];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x, format, precision);
  QC_CHECK(r.ec == std::errc(), "a number fits its buffer");
  out.append(buf, r.ptr);
}

}  // namespace

void append_general(std::string& out, double x, int precision) {
  QC_CHECK(precision >= 1 && precision <= 17, "precision of %g between 1 and 17");
  append_chars(out, x, std::chars_format::general, precision);
}

void append_fixed(std::string& out, double x, int precision) {
  QC_CHECK(precision >= 0 && precision <= 17, "precision of %f between 0 and 17");
  append_chars(out, x, std::chars_format::fixed, precision);
}

void append_decimal(std::string& out, std::size_t n) {
  char buf[24];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, n);
  out.append(buf, r.ptr);
}

}  // namespace qc
