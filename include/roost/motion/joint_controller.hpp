#pragma once
// The BATS joint controller: per joint v = gamma * (target - angle), the target clamped into the joint's
// stops and the velocity clipped to the joint's (and the server's) maximum speed.

#include <cstdint>
#include <string>
#include <vector>

#include "roost/robot/joints.hpp"

namespace roost::motion {

using robot::JointArray;
using robot::JointId;

// One cycle's result. A joint whose angle or target is not finite is rejected: its velocity is 0 and its
// bit is set in `rejected` (bit i = JointId i).
struct ControlOutput {
  JointArray velocity{};
  std::uint32_t rejected = 0;

  bool ok() const { return rejected == 0; }
  bool isRejected(JointId id) const { return (rejected >> robot::index(id)) & 1u; }
  // One line per rejected joint, e.g. "llj3: target is NaN".
  std::vector<std::string> errors(const JointArray& angles, const JointArray& targets) const;
};

class JointController {
 public:
  // 10 /s moves a joint 20% of the remaining error per 20 ms cycle: stable with the one-cycle delay of the
  // server and fast enough to hold a posture against gravity.
  static constexpr double kDefaultGain = 10.0;

  // Controls the first `jointCount` joints (22, or 24 for robot type 4); the others always get 0.
  explicit JointController(std::size_t jointCount = robot::kHingeCount, double gain = kDefaultGain);

  // Throws std::invalid_argument for a gain or speed that is not finite and positive (speed: > 0). The max
  // speed is itself capped at robot::joint(id).maxSpeed, the server's limit.
  void setGain(JointId id, double gamma);
  void setGainAll(double gamma);
  void setMaxSpeed(JointId id, double radPerSec);

  double gain(JointId id) const { return gain_[robot::index(id)]; }
  double maxSpeed(JointId id) const { return maxSpeed_[robot::index(id)]; }
  std::size_t jointCount() const { return jointCount_; }

  // Target clamped into the joint's stops.
  static double clampToLimits(JointId id, double target);

  ControlOutput step(const JointArray& angles, const JointArray& targets) const;
  // As above with a per-joint speed cap for this cycle (rad/s; a non-positive or non-finite cap means
  // "no extra cap").
  ControlOutput step(const JointArray& angles, const JointArray& targets, const JointArray& speedCaps) const;

 private:
  std::size_t jointCount_;
  JointArray gain_{};
  JointArray maxSpeed_{};
};

}  // namespace roost::motion
