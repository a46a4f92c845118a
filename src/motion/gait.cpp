#include "roost/motion/gait.hpp"

#include <algorithm>
#include <cmath>

namespace roost::motion {

double gaitWeight(GaitScale scale, double s) {
  switch (scale) {
    case GaitScale::kSigned:
      return s;
    case GaitScale::kPositive:
      return std::max(s, 0.0);
    case GaitScale::kNegative:
      return std::max(-s, 0.0);
    case GaitScale::kAbs:
      return std::abs(s);
  }
  return 0;
}

void evaluateGait(const Gait& gait, double t, const std::array<double, 3>& s, double envelope,
                  robot::JointArray& targets) {
  robot::JointArray pattern;
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
    pattern[i] = ((gait.baseOwned >> i) & 1u) ? 0.0 : gait.rest[i];
  }
  for (const auto& p : gait.patterns) {
    const double w =
        p.input == GaitInput::kBase ? 1.0 : gaitWeight(p.scale, s[static_cast<int>(p.input) - 1]);
    if (w == 0.0) continue;
    for (const auto& j : p.joints) {
      double sum = 0;
      for (const auto& term : j.terms) {
        sum += term.offset;
        if (term.amplitude != 0.0) sum += term.amplitude * std::sin(term.omega * t + term.phase);
      }
      pattern[robot::index(j.joint)] += w * sum;
    }
  }
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
    const bool owned = (gait.owned >> i) & 1u;
    targets[i] = owned ? gait.rest[i] + envelope * (pattern[i] - gait.rest[i]) : gait.rest[i];
  }
}

}  // namespace roost::motion
