#include "roost/skills/dribble.hpp"

#include <algorithm>
#include <cmath>

#include "roost/skills/access.hpp"
#include "roost/world/angles.hpp"

namespace roost::skills {

using behavior::Capability;
using behavior::Context;
using behavior::Goal;
using behavior::Num;
using behavior::Status;

DribbleDecision decideDribble(const world::Pose2& pose, const Eigen::Vector2d& ballField,
                              const Eigen::Vector2d& ballLocal, const Eigen::Vector2d& target,
                              const motion::WalkRequest& max, const DribbleParams& p) {
  DribbleDecision out;
  Eigen::Vector2d dir = target - ballField;
  dir = dir.norm() > 1e-6 ? Eigen::Vector2d(dir.normalized()) : Eigen::Vector2d(1, 0);
  const double aim = std::atan2(dir.y(), dir.x());
  const double aimError = world::normalizeAngle(aim - pose.heading);
  const WalkGains gains;
  if (ballLocal.x() > 0 && ballLocal.x() <= p.reach && std::abs(ballLocal.y()) <= p.lane &&
      std::abs(aimError) <= world::degToRad(p.aimToleranceDeg)) {
    out.inControl = true;
    out.walk.vx = p.speed * max.vx;
    out.walk.vy = std::clamp(2.0 * ballLocal.y(), -max.vy, max.vy);
    out.walk.omega = std::clamp(gains.turnGain * aimError, -max.omega, max.omega);
    return out;
  }
  const Eigen::Vector2d left(-dir.y(), dir.x());
  const Eigen::Vector2d fromBall = pose.position - ballField;
  WalkTarget t;
  t.tolerance = 0.04;
  t.headingTolerance = world::degToRad(p.aimToleranceDeg / 2);
  if (p.clearance > 0 && fromBall.dot(dir) > -p.behind) {
    const double side = fromBall.dot(left) >= 0 ? 1.0 : -1.0;
    t.position = ballField - (p.behind + 0.15) * dir + side * p.clearance * left;
  } else {
    t.position = ballField - p.behind * dir;
    t.heading = aim;
  }
  const WalkCommand command = walkToward(pose, t, max, gains);
  out.walk = command.walk;
  if (command.arrived) {
    // At the spot but not yet in control (the ball just out of the lane): creep on towards it.
    out.walk.vx = 0.3 * max.vx;
    out.walk.vy = std::clamp(2.0 * ballLocal.y(), -max.vy, max.vy);
  }
  out.seconds = walkTime(command, max);
  return out;
}

std::optional<DribbleDecision> Dribble::decide(const Context& c, const Goal& g) const {
  const world::WorldModel& world = worldOf(c);
  const auto age = ballAge(world);
  const auto local = ballLocal(world);
  if (world.fallen() || !local || !age || *age > maxAge) return std::nullopt;
  const Eigen::Vector2d target(g.arg("x", x), g.arg("y", y));
  return decideDribble(world.pose(), world.ball().position(), *local, target, maxWalkOf(c),
                       {speed, reach, lane, aimToleranceDeg, behind, clearance});
}

Capability Dribble::capability(const Context& c, const Goal& g) const {
  const auto d = decide(c, g);
  if (!d) return {0.0, 1.0};
  const world::WorldModel& world = worldOf(c);
  const Eigen::Matrix2d cov = world.ball().positionCovariance();
  const double ballSigma = std::sqrt(std::max(cov(0, 0), cov(1, 1)));
  return {capabilityFromTime(d->seconds, halfTime),
          confidenceFromSigma(poseSigma(world), 0.3) * confidenceFromSigma(ballSigma, 0.3)};
}

Status Dribble::tick(Context& c, const Goal& g) {
  const auto d = decide(c, g);
  if (!d) return Status::Failure;
  const world::WorldModel& world = worldOf(c);
  const Eigen::Vector2d target(g.arg("x", x), g.arg("y", y));
  if (until > 0 && (world.ball().position() - target).norm() <= until) return Status::Success;
  motion::MotionRequest& r = requestOf(c);
  r.kind = motion::MotionRequest::Kind::kWalk;
  r.walk = d->walk;
  return Status::Running;
}

void registerDribble(behavior::Registry& registry) {
  registry.leaf<Dribble>("dribble", "walks the ball forward towards a target (the opponent goal)")
      .param("x", &Dribble::x, Num().def(15).range(-20, 20).unit("m").help("target; goal arg x overrides"))
      .param("y", &Dribble::y, Num().def(0).range(-15, 15).unit("m").help("target; goal arg y overrides"))
      .param("speed", &Dribble::speed, Num().def(1).range(0.1, 1).unit("fraction").help("forward in control"))
      .param("reach", &Dribble::reach,
             Num().def(0.35).range(0.1, 1).unit("m").help("ball this far ahead: at the feet"))
      .param("lane", &Dribble::lane,
             Num().def(0.09).range(0.02, 0.5).unit("m").help("ball this far sideways: at the feet"))
      .param("aim_tolerance", &Dribble::aimToleranceDeg,
             Num().def(25).range(1, 90).unit("deg").help("facing error allowed while pushing"))
      .param("behind", &Dribble::behind,
             Num().def(0.2).range(0.05, 1).unit("m").help("approach spot behind the ball"))
      .param("clearance", &Dribble::clearance,
             Num().def(0.35).range(0, 2).unit("m").help("sideways round the ball from its far side; 0: none"))
      .param("max_age", &Dribble::maxAge, Num().def(2).range(0, 60).unit("s").help("ball seen this recently"))
      .param("half_time", &Dribble::halfTime,
             Num().def(10).range(0.1, 600).unit("s").help("time to the ball at which the capability is 0.5"))
      .param("until", &Dribble::until,
             Num().def(0).range(0, 30).unit("m").help(
                 "Success once the ball is this close to the target; 0: never"));
}

}  // namespace roost::skills
