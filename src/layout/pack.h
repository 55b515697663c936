#pragma once
/// \file pack.h
/// Packing rectangles onto as few equal pages as possible (MaxRects, Jylänki 2010).

#include <vector>

namespace qc {

/// Where one rectangle went.
struct PackedRect {
  int page = -1;         ///< 0-based; −1 if it fits no empty page
  double x = 0, y = 0;   ///< its lower-left corner on the page (page units, origin at a corner)
  bool turned = false;   ///< placed with width and height swapped
};

/// Places rectangles (width[i], height[i]) on pages of width × height without overlap:
/// largest first (by area, then by index), each at the free spot that leaves the shortest
/// leftover side ("best short side fit") on the earliest page that has one, turned a quarter
/// if that fits better, a new page when none has room. Deterministic.
/// \return one PackedRect per input rectangle
std::vector<PackedRect> pack_rectangles(const std::vector<double>& width, const std::vector<double>& height,
                                        double page_width, double page_height);

}  // namespace qc
