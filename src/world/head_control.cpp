#include "roost/world/head_control.hpp"

#include <algorithm>
#include <cmath>

#include "roost/world/angles.hpp"

namespace roost::world {

namespace {
double positionSigma(const Eigen::Matrix2d& c) {
  return std::sqrt(std::max(c(0, 0), c(1, 1)));
}
}  // namespace

HeadMode HeadControl::choose(const WorldModel& world) const {
  const double t = world.time();
  const auto& self = world.self();
  const double poseSigma = positionSigma(self.covariance().topLeftCorner<2, 2>());
  const double headingSigma = std::sqrt(self.covariance()(2, 2));
  if (!self.initialized() || poseSigma > params_.localizeSigma ||
      headingSigma > degToRad(params_.localizeHeadingDeg)) {
    return HeadMode::kLocalize;
  }
  const auto& ball = world.ball();
  const double ballAge = world.ballLastSeen() ? t - *world.ballLastSeen() : 1e9;
  if (ball.known() && positionSigma(ball.positionCovariance()) < params_.trackBallSigma) {
    const bool glancing = mode_ == HeadMode::kLocalize && t - modeSince_ < params_.glanceDuration;
    if (glancing || (poseSigma > params_.glanceSigma && t - lastLocalize_ > params_.glanceInterval)) {
      return HeadMode::kLocalize;
    }
    return HeadMode::kTrackBall;
  }
  if (ball.known() && ballAge < params_.lostBallAge) return HeadMode::kLookAtBallEstimate;
  return HeadMode::kScan;
}

HeadCommand HeadControl::decide(const WorldModel& world) {
  const double t = world.time();
  const HeadMode wanted = choose(world);
  if (wanted != mode_ && t - modeSince_ >= params_.minHold) {
    if (wanted == HeadMode::kLocalize) {
      localizeYaw_ = world.self().initialized() ? bestLocalizeYaw(world, degToRad(params_.maxYawDeg)) : 0;
    }
    mode_ = wanted;
    modeSince_ = t;
  }
  if (mode_ == HeadMode::kLocalize) lastLocalize_ = t;

  switch (mode_) {
    case HeadMode::kTrackBall:
    case HeadMode::kLookAtBallEstimate:
      return aimAt(world, world.ball().position(), world.field().dims().ballRadius, mode_);
    case HeadMode::kLocalize:
      if (!world.self().initialized()) {
        HeadCommand c = scan(t);
        c.mode = HeadMode::kLocalize;
        return c;
      }
      return clamp({localizeYaw_, degToRad(-10), HeadMode::kLocalize});
    case HeadMode::kScan:
      break;
  }
  return scan(t);
}

double HeadControl::bestLocalizeYaw(const WorldModel& world, double maxYaw) {
  const Pose2& pose = world.pose();
  const double halfView = degToRad(55);
  double bestYaw = 0, bestScore = -1;
  for (double yaw = -maxYaw; yaw <= maxYaw + 1e-9; yaw += degToRad(10)) {
    double score = 0;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector2d local =
          pose.toLocal(world.field().landmark(static_cast<protocol::Landmark>(i)).head<2>());
      const double bearing = std::atan2(local.y(), local.x());
      if (std::abs(normalizeAngle(bearing - yaw)) < halfView) score += 1.0 / (1.0 + local.norm() / 10);
    }
    score -= 0.01 * std::abs(yaw);  // of equals, the one needing the least head turn
    if (score > bestScore) {
      bestScore = score;
      bestYaw = yaw;
    }
  }
  return bestYaw;
}

HeadCommand HeadControl::aimAt(const WorldModel& world, const Eigen::Vector2d& fieldPoint, double height,
                               HeadMode mode) const {
  const Eigen::Vector2d local = world.pose().toLocal(fieldPoint);
  const double cameraHeight =
      world.body().camera().cameraToEgo.translation().z() + world.config().torsoHeight;
  HeadCommand c;
  c.yaw = std::atan2(local.y(), local.x());
  c.pitch = std::atan2(height - cameraHeight, std::max(local.norm(), 0.05));
  c.mode = mode;
  return clamp(c);
}

HeadCommand HeadControl::scan(double time) const {
  // Triangle wave over the yaw range; the pitch alternates between near and far each half sweep.
  const double phase = std::fmod(std::max(time, 0.0) / params_.scanPeriod, 1.0);
  const double wave = phase < 0.5 ? 4 * phase - 1 : 3 - 4 * phase;
  HeadCommand c;
  c.yaw = degToRad(params_.scanYawDeg) * wave;
  c.pitch = degToRad(phase < 0.5 ? -15 : -35);
  c.mode = HeadMode::kScan;
  return clamp(c);
}

HeadCommand HeadControl::clamp(HeadCommand c) const {
  const double maxYaw = degToRad(params_.maxYawDeg);
  c.yaw = std::clamp(normalizeAngle(c.yaw), -maxYaw, maxYaw);
  c.pitch = std::clamp(c.pitch, degToRad(params_.minPitchDeg), degToRad(params_.maxPitchDeg));
  return c;
}

}  // namespace roost::world
