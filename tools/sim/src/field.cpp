#include "roost/sim/field.hpp"

#include <cmath>

namespace roost::sim::field {

const std::vector<LineSpec>& lines() {
  static const std::vector<LineSpec> table = [] {
    const double hl = kHalfLength, hw = kHalfWidth;
    const double px = hl - kPenaltyDepth, py = kPenaltyWidth / 2;
    std::vector<LineSpec> t;
    auto add = [&t](double x0, double y0, double x1, double y1) { t.push_back({{x0, y0, 0}, {x1, y1, 0}}); };
    add(-hl, hw, hl, hw);
    add(-hl, -hw, hl, -hw);
    add(-hl, -hw, -hl, hw);
    add(hl, -hw, hl, hw);
    add(0, -hw, 0, hw);
    add(-px, -py, -px, py);
    add(-hl, py, -px, py);
    add(-hl, -py, -px, -py);
    add(px, -py, px, py);
    add(px, py, hl, py);
    add(px, -py, hl, -py);
    constexpr int kSegments = 10;
    const double r = kCenterCircleRadius;
    for (int i = 0; i < kSegments; ++i) {
      const double a0 = 2 * M_PI * i / kSegments, a1 = 2 * M_PI * (i + 1) / kSegments;
      add(r * std::cos(a0), r * std::sin(a0), r * std::cos(a1), r * std::sin(a1));
    }
    return t;
  }();
  return table;
}

}  // namespace roost::sim::field
