#include "unfold/method.h"

namespace qc {

const char* to_string(UnfoldMethod m) {
  switch (m) {
    case UnfoldMethod::lscm:
      return "lscm";
    case UnfoldMethod::abf:
      return "abf";
    case UnfoldMethod::bff:
      return "bff";
    case UnfoldMethod::arap:
      return "arap";
    case UnfoldMethod::best:
      return "best";
  }
  return "unknown";
}

std::optional<UnfoldMethod> parse_unfold_method(std::string_view name) {
  for (UnfoldMethod m : all_unfold_methods())
    if (name == to_string(m)) return m;
  return std::nullopt;
}

const std::vector<UnfoldMethod>& all_unfold_methods() {
  static const std::vector<UnfoldMethod> all{UnfoldMethod::lscm, UnfoldMethod::abf,
                                             UnfoldMethod::bff, UnfoldMethod::arap,
                                             UnfoldMethod::best};
  return all;
}

}  // namespace qc
