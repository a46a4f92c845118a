#include "roost/skills/walk_control.hpp"

#include <algorithm>
#include <cmath>

#include "roost/world/angles.hpp"

namespace roost::skills {

WalkCommand walkToward(const world::Pose2& pose, const WalkTarget& target, const motion::WalkRequest& max,
                       const WalkGains& gains) {
  WalkCommand out;
  const Eigen::Vector2d local = pose.toLocal(target.position);
  out.distance = local.norm();
  out.bearing = out.distance > 1e-9 ? std::atan2(local.y(), local.x()) : 0.0;
  if (target.heading) out.headingError = world::normalizeAngle(*target.heading - pose.heading);
  out.arrived = out.distance <= target.tolerance &&
                (!target.heading || std::abs(out.headingError) <= target.headingTolerance);
  if (out.arrived) return out;

  motion::WalkRequest& w = out.walk;
  if (out.distance > gains.nearDistance) {
    const double c = std::max(0.0, std::cos(out.bearing));
    w.vx = gains.distanceGain * out.distance * c * c;
    w.omega = gains.turnGain * out.bearing;
  } else {
    if (out.distance > target.tolerance) {
      w.vx = gains.distanceGain * local.x();
      w.vy = gains.distanceGain * local.y();
    }
    const double turn =
        target.heading ? out.headingError : (out.distance > target.tolerance ? out.bearing : 0.0);
    w.omega = gains.turnGain * turn;
  }
  w.vx = std::clamp(w.vx, -gains.backwardFraction * max.vx, max.vx);
  w.vy = std::clamp(w.vy, -max.vy, max.vy);
  w.omega = std::clamp(w.omega, -max.omega, max.omega);
  if (out.distance <= gains.nearDistance) {
    const double fraction =
        std::max(max.vx > 0 ? std::abs(w.vx) / max.vx : 0.0, max.vy > 0 ? std::abs(w.vy) / max.vy : 0.0);
    if (fraction > 1e-9 && fraction < gains.minStepFraction) {
      w.vx *= gains.minStepFraction / fraction;
      w.vy *= gains.minStepFraction / fraction;
    }
    const bool turning = target.heading ? std::abs(out.headingError) > target.headingTolerance
                                        : out.distance > target.tolerance;
    if (turning && std::abs(w.omega) > 1e-9 && std::abs(w.omega) < gains.minTurnFraction * max.omega)
      w.omega = std::copysign(gains.minTurnFraction * max.omega, w.omega);
  }
  return out;
}

motion::WalkRequest keepOutOf(const world::Pose2& pose, const KeepOut& keep, motion::WalkRequest walk,
                              const motion::WalkRequest& max) {
  const Eigen::Vector2d local = pose.toLocal(keep.centre);
  const double distance = local.norm();
  if (!(distance > 1e-6) || distance >= keep.radius + keep.band) return walk;
  const Eigen::Vector2d toward = local / distance;
  Eigen::Vector2d v(walk.vx, walk.vy);
  const double approach = v.dot(toward);
  if (approach > 0) v -= approach * toward;
  if (distance < keep.radius) v -= 0.5 * Eigen::Vector2d(max.vx, max.vy).cwiseProduct(toward);
  walk.vx = std::clamp(v.x(), -max.vx, max.vx);
  walk.vy = std::clamp(v.y(), -max.vy, max.vy);
  return walk;
}

motion::WalkRequest limitTurnWhileStepping(motion::WalkRequest walk, const motion::WalkRequest& max,
                                           double steppingFraction) {
  const double step = std::min(1.0, std::max(max.vx > 0 ? std::abs(walk.vx) / max.vx : 0.0,
                                             max.vy > 0 ? std::abs(walk.vy) / max.vy : 0.0));
  const double limit = max.omega * (1.0 - (1.0 - steppingFraction) * step);
  walk.omega = std::clamp(walk.omega, -limit, limit);
  return walk;
}

double walkTime(const WalkCommand& command, const motion::WalkRequest& max) {
  const double forward = max.vx > 0 ? command.distance / max.vx : 0.0;
  const double turnRate = max.omega > 0 ? max.omega : 1.0;
  const double turns = (std::abs(command.bearing) + std::abs(command.headingError)) / turnRate;
  return forward + turns;
}

double capabilityFromTime(double seconds, double halfTime) {
  if (!std::isfinite(seconds)) return 0.0;
  return 1.0 / (1.0 + std::max(seconds, 0.0) / std::max(halfTime, 1e-6));
}

}  // namespace roost::skills
