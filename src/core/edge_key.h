#pragma once
/// \file edge_key.h
/// The edge between two vertices as one key: undirected (whichever way it is walked) or
/// directed.

#include <cstdint>
#include <utility>

namespace qc {

/// An edge as a pair of vertex indices: directed as given, or undirected (edge_key).
using EdgeKey = std::pair<int, int>;

/// The undirected edge ab as (smaller index, larger index): ab and ba give the same key.
inline EdgeKey edge_key(int a, int b) { return a < b ? EdgeKey{a, b} : EdgeKey{b, a}; }

/// The same packed into 64 bits (smaller index high), for hash maps. Indices ≥ 0.
inline std::uint64_t packed_edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

/// The directed edge a → b packed into 64 bits (a high): ab and ba differ. Indices ≥ 0.
inline std::uint64_t packed_directed_edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

}  // namespace qc
