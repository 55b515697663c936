#pragma once
/// \file percentile.h
/// Area-weighted percentiles of per-triangle figures.

#include <algorithm>
#include <array>
#include <vector>

namespace qc {

/// (95th percentile by weight, largest) of (value, weight) samples: the smallest value such that
/// the samples up to it hold at least 95 % of the total weight. (0, 0) without weight. Sorts
/// `samples` by value.
inline std::array<double, 2> weighted_p95_and_max(std::vector<std::array<double, 2>>& samples) {
  double total = 0;
  for (const auto& s : samples) total += s[1];
  if (samples.empty() || !(total > 0)) return {0, 0};
  std::sort(samples.begin(), samples.end(),
            [](const auto& a, const auto& b) { return a[0] < b[0]; });
  double acc = 0;
  for (const auto& s : samples)
    if ((acc += s[1]) >= 0.95 * total) return {s[0], samples.back()[0]};
  return {samples.back()[0], samples.back()[0]};
}

}  // namespace qc
