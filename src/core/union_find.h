#pragma once
/// \file union_find.h
/// Disjoint sets of the integers 0 … n−1 (union-find with path halving).

#include <numeric>
#include <vector>

namespace qc {

/// Disjoint sets over 0 … size()−1, each starting alone. The root of a set is its smallest
/// member, so the roots do not depend on the order of the unions.
class UnionFind {
 public:
  explicit UnionFind(int n = 0) : parent_(static_cast<std::size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int size() const { return static_cast<int>(parent_.size()); }
  /// Adds a new element in a set of its own; returns its index.
  int add() {
    parent_.push_back(size());
    return size() - 1;
  }
  /// The root (smallest member) of x's set. Precondition: 0 ≤ x < size().
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  /// Joins the sets of a and b; returns the root of the joined set.
  int unite(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return a;
    if (b < a) std::swap(a, b);
    parent_[b] = a;
    return a;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace qc
