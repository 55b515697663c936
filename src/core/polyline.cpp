#include "core/polyline.h"

#include <algorithm>

namespace qc {

std::pair<Vec2, Vec2> point_at_length(const std::vector<Vec2>& line, double s) {
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 d = line[i + 1] - line[i];
    const double l = length(d);
    if (s <= l || i + 2 == line.size()) {
      const double t = l > 0 ? std::clamp(s / l, 0.0, 1.0) : 0.0;
      return {line[i] + t * d, l > 0 ? (1 / l) * d : Vec2{1, 0}};
    }
    s -= l;
  }
  return {line.empty() ? Vec2{0, 0} : line[0], Vec2{1, 0}};
}

}  // namespace qc
