#pragma once
/// \file method.h
/// The unfolding methods by name.

#include <optional>
#include <string_view>
#include <vector>

namespace qc {

/// Which flattening to use for a paper piece. `to_string` gives the names used on the command
/// line and in output files.
enum class UnfoldMethod {
  lscm,  ///< least squares conformal map (lscm.h)
  abf,   ///< ABF++ angles, then their least-squares layout (abf.h)
  bff,   ///< boundary first flattening, boundary lengths kept (bff.h)
  arap,  ///< as-rigid-as-possible from the best conformal map (arap.h)
  best,  ///< all of the above, chosen by choose_unfolding's rule (choose.h)
};

/// "lscm", "abf", "bff", "arap" or "best".
const char* to_string(UnfoldMethod m);
/// The method named `name` (exactly as `to_string` spells it), or nothing.
std::optional<UnfoldMethod> parse_unfold_method(std::string_view name);
/// All methods in declaration order.
const std::vector<UnfoldMethod>& all_unfold_methods();

}  // namespace qc
