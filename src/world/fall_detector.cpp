#include "roost/world/fall_detector.hpp"

#include <algorithm>
#include <cmath>

#include "roost/world/angles.hpp"

namespace roost::world {

void FallDetector::reset() {
  state_ = FallState::kUpright;
  direction_ = FallDirection::kNone;
  tiltDeg_ = 0;
  overCount_ = underCount_ = 0;
}

FallDirection FallDetector::directionOf(const Eigen::Vector3d& up) {
  // Lying on the front, the chest (+y) faces down, so up is towards -y in the torso frame.
  if (std::abs(up.y()) >= std::abs(up.x())) return up.y() < 0 ? FallDirection::kFront : FallDirection::kBack;
  return up.x() > 0 ? FallDirection::kLeft : FallDirection::kRight;
}

void FallDetector::update(const Eigen::Vector3d& upInTorso, double dt) {
  const double previous = tiltDeg_;
  tiltDeg_ = radToDeg(std::acos(std::clamp(upInTorso.z() / std::max(upInTorso.norm(), 1e-9), -1.0, 1.0)));
  const double rate = dt > 0 ? (tiltDeg_ - previous) / dt : 0;

  overCount_ = tiltDeg_ > params_.fallenTiltDeg ? overCount_ + 1 : 0;
  underCount_ = tiltDeg_ < params_.uprightTiltDeg ? underCount_ + 1 : 0;

  if (overCount_ >= params_.confirmCycles) {
    state_ = FallState::kFallen;
  } else if (state_ == FallState::kFallen) {
    if (underCount_ >= params_.uprightCycles) state_ = FallState::kUpright;
  } else if (tiltDeg_ > params_.fallingTiltDeg && rate > params_.fallingRateDegPerSec) {
    state_ = FallState::kFalling;
  } else if (tiltDeg_ < params_.fallingTiltDeg) {
    state_ = FallState::kUpright;
  }
  if (state_ == FallState::kUpright) {
    direction_ = FallDirection::kNone;
  } else if (tiltDeg_ > 15) {
    direction_ = directionOf(upInTorso);
  }
}

}  // namespace roost::world
