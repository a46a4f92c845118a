#include "roost/motion/fall_detector.hpp"

#include <cmath>

namespace roost::motion {

namespace {
constexpr double kUprightCos = 0.8;  // within ~37 deg of vertical
constexpr double kLyingCos = 0.35;   // more than ~70 deg from vertical
}  // namespace

BodyState FallDetector::update(const Eigen::Vector3d& acc, double dt) {
  if (acc.allFinite() && acc.norm() > 1e-6 && std::isfinite(dt)) {
    const Eigen::Vector3d up = acc.normalized();
    up_ = (up_ + filter_ * (up - up_)).normalized();
  }
  if (up_.z() > kUprightCos) {
    lyingFor_ = 0;
    state_ = BodyState::kUpright;
  } else if (up_.z() < kLyingCos) {
    lyingFor_ += std::isfinite(dt) && dt > 0 ? dt : 0;
    if (lyingFor_ >= lyingTime_) {
      // On a side, the nearer of front and back decides which get-up to try.
      state_ = up_.y() < 0 ? BodyState::kLyingFront : BodyState::kLyingBack;
    } else {
      state_ = BodyState::kTilted;
    }
  } else {
    lyingFor_ = 0;
    state_ = BodyState::kTilted;
  }
  return state_;
}

void FallDetector::reset() {
  up_ = {0, 0, 1};
  lyingFor_ = 0;
  state_ = BodyState::kUpright;
}

}  // namespace roost::motion
