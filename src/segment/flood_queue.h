#pragma once
/// \file flood_queue.h
/// The priority queue of the segmentation's flood (segment/segmentation.cpp): entries
/// (error, face, region), the least error first.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace qc {

/// A 4-ary min-heap of (error, face, region): half the depth of a binary heap, so half the
/// levels per operation, which is what a flood over 10⁵ faces spends its time on. Ties break
/// by face then region, so the result does not depend on push order. An entry is kept as one
/// 128-bit key (the error's bits, then face and region): a non-negative double's bits order
/// as the double does, so one integer comparison orders two entries, and the smallest of four
/// children is chosen by conditional moves instead of branches the processor cannot predict.
/// Preconditions of `push`: error ≥ 0 (−0 counts as 0) and not NaN, face ≥ 0, region ≥ 0.
class FloodQueue {
 public:
  struct Item {
    double error;  ///< ≥ 0
    int face, region;
  };
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  void clear() { heap_.clear(); }  ///< keeps the storage
  void push(const Item& it) {
    const Key key = key_of(it);
    std::size_t i = heap_.size();
    heap_.push_back(key);
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!(key < heap_[parent])) break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i] = key;
  }
  /// The least entry, removed. Precondition: not empty.
  Item pop() {
    const Item top = item_of(heap_.front());
    const Key last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n == 0) return top;
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      if (first + 4 <= n) {
        const std::size_t a = heap_[first + 1] < heap_[first] ? first + 1 : first;
        const std::size_t b = heap_[first + 3] < heap_[first + 2] ? first + 3 : first + 2;
        best = heap_[b] < heap_[a] ? b : a;
      } else {
        for (std::size_t c = first + 1; c < n; ++c)
          if (heap_[c] < heap_[best]) best = c;
      }
      if (!(heap_[best] < last)) break;
      heap_[i] = heap_[best];
      i = best;
    }
    heap_[i] = last;
    return top;
  }

 private:
  __extension__ using Key = unsigned __int128;
  static Key key_of(const Item& it) {
    // + 0.0 makes −0 into +0, whose bits are the least.
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(it.error + 0.0);
    const std::uint64_t tie =
        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(it.face)) << 32) |
        static_cast<std::uint32_t>(it.region);
    return (static_cast<Key>(bits) << 64) | tie;
  }
  static Item item_of(Key key) {
    const auto bits = static_cast<std::uint64_t>(key >> 64);
    const auto tie = static_cast<std::uint64_t>(key);
    return {std::bit_cast<double>(bits), static_cast<int>(tie >> 32),
            static_cast<int>(static_cast<std::uint32_t>(tie))};
  }
  std::vector<Key> heap_;
};

}  // namespace qc
