#include "roost/motion/joint_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roost::motion {

namespace {

void requirePositive(double v, const char* what, JointId id) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(std::string("JointController: ") + what + " of " +
                                std::string(robot::joint(id).perceptor) + " must be finite and > 0, got " +
                                std::to_string(v));
  }
}

std::string describe(double v) {
  return std::isnan(v) ? "NaN" : (v > 0 ? "+inf" : "-inf");
}

}  // namespace

std::vector<std::string> ControlOutput::errors(const JointArray& angles, const JointArray& targets) const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
    if (!((rejected >> i) & 1u)) continue;
    const std::string name(robot::kJoints[i].perceptor);
    if (!std::isfinite(angles[i])) out.push_back(name + ": measured angle is " + describe(angles[i]));
    if (!std::isfinite(targets[i])) out.push_back(name + ": target is " + describe(targets[i]));
  }
  return out;
}

JointController::JointController(std::size_t jointCount, double gain)
    : jointCount_(std::min(jointCount, robot::kMaxJointCount)) {
  setGainAll(gain);
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i)
    maxSpeed_[i] = robot::kJoints[i].maxSpeed;
}

void JointController::setGain(JointId id, double gamma) {
  requirePositive(gamma, "gain", id);
  gain_[robot::index(id)] = gamma;
}

void JointController::setGainAll(double gamma) {
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i)
    setGain(robot::jointAt(i), gamma);
}

void JointController::setMaxSpeed(JointId id, double radPerSec) {
  requirePositive(radPerSec, "max speed", id);
  maxSpeed_[robot::index(id)] = std::min(radPerSec, robot::joint(id).maxSpeed);
}

double JointController::clampToLimits(JointId id, double target) {
  const auto& spec = robot::joint(id);
  return std::clamp(target, spec.minAngle(), spec.maxAngle());
}

ControlOutput JointController::step(const JointArray& angles, const JointArray& targets) const {
  ControlOutput out;
  for (std::size_t i = 0; i < jointCount_; ++i) {
    if (!std::isfinite(angles[i]) || !std::isfinite(targets[i])) {
      out.rejected |= 1u << i;
      continue;
    }
    const double target = clampToLimits(robot::jointAt(i), targets[i]);
    const double v = gain_[i] * (target - angles[i]);
    out.velocity[i] = std::clamp(v, -maxSpeed_[i], maxSpeed_[i]);
  }
  return out;
}

ControlOutput JointController::step(const JointArray& angles, const JointArray& targets,
                                    const JointArray& speedCaps) const {
  ControlOutput out = step(angles, targets);
  for (std::size_t i = 0; i < jointCount_; ++i) {
    const double cap = speedCaps[i];
    if (std::isfinite(cap) && cap > 0.0) out.velocity[i] = std::clamp(out.velocity[i], -cap, cap);
  }
  return out;
}

}  // namespace roost::motion
