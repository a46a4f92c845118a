#include "roost/skills/walk_leaves.hpp"

#include <algorithm>
#include <cmath>

#include "roost/motion/fine_step.hpp"
#include "roost/skills/access.hpp"
#include "roost/skills/attack_target.hpp"
#include "roost/skills/avoidance.hpp"
#include "roost/skills/kick.hpp"
#include "roost/world/angles.hpp"

namespace roost::skills {

using behavior::Capability;
using behavior::Context;
using behavior::Goal;
using behavior::Num;
using behavior::Status;

namespace {

void requestWalk(Context& c, const motion::WalkRequest& walk) {
  motion::MotionRequest& r = requestOf(c);
  r.kind = motion::MotionRequest::Kind::kWalk;
  r.walk = walk;
}

}  // namespace

void Walk::onEnter(Context& c) {
  start_ = c.time;
}

Capability Walk::capability(const Context& c, const Goal&) const {
  return {worldOf(c).fallen() ? 0.0 : fixedCapability, 1.0};
}

Status Walk::tick(Context& c, const Goal&) {
  const motion::WalkRequest max = maxWalkOf(c);
  requestWalk(c, {vx * max.vx, vy * max.vy, omega * max.omega});
  if (duration > 0 && c.time - start_ >= duration) return Status::Success;
  return Status::Running;
}

WalkTarget WalkToBase::makeTarget(const Eigen::Vector2d& p, std::optional<double> heading) const {
  WalkTarget t;
  t.position = p;
  t.heading = heading;
  t.tolerance = tolerance;
  t.headingTolerance = world::degToRad(headingToleranceDeg);
  return t;
}

Capability WalkToBase::capability(const Context& c, const Goal& g) const {
  const world::WorldModel& world = worldOf(c);
  if (world.fallen()) return {0.0, 1.0};
  const auto t = target(c, g);
  if (!t) return {0.0, 1.0};
  const motion::WalkRequest max = maxWalkOf(c);
  const WalkCommand command = walkToward(world.pose(), *t, max);
  const double value = capabilityFromTime(walkTime(command, max), halfTime);
  return {value, confidenceFromSigma(poseSigma(world), 0.3) * targetConfidence(world)};
}

Status WalkToBase::tick(Context& c, const Goal& g) {
  const world::WorldModel& world = worldOf(c);
  const auto t = target(c, g);
  if (!t) return Status::Failure;
  const motion::WalkRequest max = maxWalkOf(c);
  WalkCommand command = walkToward(world.pose(), *t, max);
  if (command.arrived) return Status::Success;  // the request stays the agent's default stand
  const auto keep = keepOut(c);
  Eigen::Vector2d way = t->position;
  // Round the keep-out disc first (it is larger than a robot), then round the robots on the way there.
  if (keep) way = detour(world.pose().position, way, {{keep->centre, false}}, {keep->radius, 0.3});
  if (avoid) way = detour(world.pose().position, way, obstaclesOf(world), {avoidClearance, 0.15});
  if (avoidLying > 0) way = detour(world.pose().position, way, lyingObstaclesOf(world), {avoidLying, 0.15});
  if (way != t->position) {
    WalkTarget waypoint = *t;
    waypoint.position = way;
    waypoint.heading.reset();
    command = walkToward(world.pose(), waypoint, max);
  }
  if (keep) command.walk = keepOutOf(world.pose(), *keep, command.walk, max);
  requestWalk(c, command.walk);
  return Status::Running;
}

std::optional<WalkTarget> WalkTo::target(const Context&, const Goal& g) const {
  const Eigen::Vector2d p(g.arg("x", x), g.arg("y", y));
  std::optional<double> heading;
  if (g.has("heading")) {
    heading = world::degToRad(g.arg("heading", headingDeg));
  } else if (useHeading) {
    heading = world::degToRad(headingDeg);
  }
  return makeTarget(p, heading);
}

std::optional<WalkTarget> GoHome::target(const Context& c, const Goal&) const {
  const Eigen::Vector2d home = playerOf(c).home;
  if (!home.allFinite()) return std::nullopt;
  return makeTarget(home, 0.0);
}

std::optional<WalkTarget> GoToBall::target(const Context& c, const Goal&) const {
  const world::WorldModel& world = worldOf(c);
  const auto age = ballAge(world);
  if (!world.ball().known() || !age || *age > maxAge) return std::nullopt;
  const Eigen::Vector2d ball = world.ball().position();
  const Eigen::Vector2d toGoal = attackTarget(world.field(), ball) - ball;
  const double norm = toGoal.norm();
  // At the goal's centre (no direction): approach along the robot's own line instead.
  const Eigen::Vector2d dir = norm > 1e-6 ? Eigen::Vector2d(toGoal / norm)
                                          : Eigen::Vector2d((ball - world.pose().position).normalized());
  const Eigen::Vector2d leftOfDir(-dir.y(), dir.x());
  const double footY = kickGeometry(playerOf(c).robotType).footY;
  const double ballY = world.ballRelative().y();
  if (!leftFoot_ || (*leftFoot_ && ballY < -footY) || (!*leftFoot_ && ballY > footY)) leftFoot_ = ballY >= 0;
  const bool leftFoot = *leftFoot_;
  // The kick leaves kKickOutwardDeg outward of the torso's heading: face that much inward, so the ball
  // goes along dir, with the ball at the kick spot in the robot's own frame.
  const double heading =
      kickHeading(std::atan2(dir.y(), dir.x()), leftFoot, kickGeometry(playerOf(c).robotType));
  const Eigen::Vector2d forward(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d leftOfForward(-forward.y(), forward.x());
  const Eigen::Vector2d spot = ball - distance * forward - (leftFoot ? footY : -footY) * leftOfForward;
  // Not behind the ball yet: first to a point beside and behind it, on the robot's side, so the way to
  // the spot does not run through the ball.
  const Eigen::Vector2d fromBall = world.pose().position - ball;
  // The waypoint lies a little deeper than the spot so that walking to it does end the detour.
  if (clearance > 0 && fromBall.dot(dir) > -(behind < 0 ? distance : behind)) {
    const double side = fromBall.dot(leftOfDir) >= 0 ? 1.0 : -1.0;
    return makeTarget(ball - (distance + 0.15) * dir + side * clearance * leftOfDir, std::nullopt);
  }
  return makeTarget(spot, heading);
}

FineDecision decideFineStep(const Eigen::Vector2d& spotOffset, double headingError, bool standing,
                            double stop, double resume, double headingTolerance) {
  FineDecision d;
  const double distance = spotOffset.norm();
  const double turn = std::abs(headingError);
  d.stand = standing ? distance <= resume && turn <= 2 * headingTolerance
                     : distance <= stop && turn <= headingTolerance;
  if (!d.stand) d.walk = motion::fineStepRequest(spotOffset, headingError);
  return d;
}

void GoToBall::onEnter(Context&) {
  leftFoot_.reset();
  standingSince_.reset();
}

Status GoToBall::tick(Context& c, const Goal& g) {
  const world::WorldModel& world = worldOf(c);
  if (fine > 0) {
    const auto t = target(c, g);
    const auto ball = ballLocal(world);
    if (t && t->heading && ball) {  // at the spot's approach, not the detour round the ball
      const world::Pose2& pose = world.pose();
      // The spot relative to the ball, turned into the robot frame, added to the egocentric ball.
      const Eigen::Vector2d fromBall = t->position - world.ball().position();
      const double ch = std::cos(pose.heading), sh = std::sin(pose.heading);
      const Eigen::Vector2d offset = *ball + Eigen::Vector2d(ch * fromBall.x() + sh * fromBall.y(),
                                                             -sh * fromBall.x() + ch * fromBall.y());
      if (offset.norm() <= fine) {
        const double headingError = world::normalizeAngle(*t->heading - pose.heading);
        const FineDecision d = decideFineStep(offset, headingError, standingSince_.has_value(), fineStop,
                                              fineResume, world::degToRad(fineHeadingDeg));
        if (!d.stand) {
          standingSince_.reset();
          requestWalk(c, d.walk);
          return Status::Running;
        }
        if (!standingSince_) standingSince_ = c.time;
        return c.time - *standingSince_ >= settle ? Status::Success : Status::Running;  // stand
      }
    }
    standingSince_.reset();
    return WalkToBase::tick(c, g);
  }
  if (const auto ball = ballLocal(world)) {
    const KickChoice k = chooseKick(*ball, world.pose(), attackTarget(world.field(), world.ball().position()),
                                    kickGeometry(playerOf(c).robotType));
    if (k.value >= ready) return Status::Success;
  }
  return WalkToBase::tick(c, g);
}

double GoToBall::targetConfidence(const world::WorldModel& world) const {
  const Eigen::Matrix2d cov = world.ball().positionCovariance();
  return confidenceFromSigma(std::sqrt(std::max(cov(0, 0), cov(1, 1))), 0.3);
}

std::optional<double> TurnTo::bearing(const Context& c, const Goal& g) const {
  const world::WorldModel& world = worldOf(c);
  Eigen::Vector2d local;
  if (ball) {
    const auto age = ballAge(world);
    const auto b = ballLocal(world);
    if (!b || !age || *age > maxAge) return std::nullopt;
    local = *b;
  } else {
    local = world.pose().toLocal(Eigen::Vector2d(g.arg("x", x), g.arg("y", y)));
  }
  if (local.norm() < 1e-6) return 0.0;
  return std::atan2(local.y(), local.x());
}

Capability TurnTo::capability(const Context& c, const Goal& g) const {
  const world::WorldModel& world = worldOf(c);
  const auto b = bearing(c, g);
  if (world.fallen() || !b) return {0.0, 1.0};
  const double seconds = std::abs(*b) / std::max(maxWalkOf(c).omega, 1e-3);
  return {capabilityFromTime(seconds, 10.0), ball ? 1.0 : confidenceFromSigma(headingSigma(world), 0.2)};
}

Status TurnTo::tick(Context& c, const Goal& g) {
  const auto b = bearing(c, g);
  if (!b) return Status::Failure;
  if (std::abs(*b) <= world::degToRad(toleranceDeg)) return Status::Success;
  const double maxOmega = maxWalkOf(c).omega;
  requestWalk(c, {0.0, 0.0, std::clamp(WalkGains{}.turnGain * *b, -maxOmega, maxOmega)});
  return Status::Running;
}

void registerWalkLeaves(behavior::Registry& registry) {
  registry.leaf<Walk>("walk", "a fixed walk request as fractions of the gait's full speed")
      .param("vx", &Walk::vx, Num().def(0).range(-1, 1).unit("fraction").help("forward"))
      .param("vy", &Walk::vy, Num().def(0).range(-1, 1).unit("fraction").help("to the left"))
      .param("omega", &Walk::omega, Num().def(0).range(-1, 1).unit("fraction").help("turn, left positive"))
      .param("duration", &Walk::duration,
             Num().def(0).range(0, 600).unit("s").help("0: forever, else succeed after it"))
      .param("capability", &Walk::fixedCapability,
             Num().def(0.1).range(0, 1).help("the capability it reports (0 while fallen)"));

  auto walkTo = registry.leaf<WalkTo>("walk_to", "walks to a point of the own field frame (P controller)");
  walkTo.param("x", &WalkTo::x, Num().def(0).range(-20, 20).unit("m").help("goal arg x overrides"))
      .param("y", &WalkTo::y, Num().def(0).range(-15, 15).unit("m").help("goal arg y overrides"))
      .param("heading", &WalkTo::headingDeg,
             Num().def(0).range(-180, 180).unit("deg").help("final heading when use_heading (goal arg too)"))
      .param("use_heading", &WalkTo::useHeading,
             behavior::Bool().def(false).help("turn to heading at the end"));
  walkToParams(walkTo);

  auto home = registry.leaf<GoHome>("go_home", "walks to PlayerInfo::home, facing the opponent goal");
  walkToParams(home);

  auto toBall = registry.leaf<GoToBall>(
      "go_to_ball", "walks to the kick spot behind the ball on the line from the opponent goal");
  toBall
      .param("distance", &GoToBall::distance,
             Num().def(KickGeometry{}.spotX).range(0, 2).unit("m").help("how far behind the ball to stop"))
      .param("max_age", &GoToBall::maxAge,
             Num().def(5).range(0, 60).unit("s").help("the ball must have been seen this recently"))
      .param("ready", &GoToBall::ready,
             Num().def(0.8).range(0, 1).help("Success once a kick from here has this capability"))
      .param("clearance", &GoToBall::clearance,
             Num().def(0.35).range(0, 2).unit("m").help("sideways detour around the ball; 0: none"))
      .param("fine", &GoToBall::fine,
             Num().def(0).range(0, 0.6).unit("m").help(
                 "fine steps (motion::fineStepRequest) within this; 0: off"))
      .param("fine_stop", &GoToBall::fineStop,
             Num().def(0.02).range(0.005, 0.2).unit("m").help("fine: stand within this of the spot"))
      .param("fine_resume", &GoToBall::fineResume,
             Num().def(0.035).range(0.005, 0.3).unit("m").help("fine: step again beyond this"))
      .param("fine_heading", &GoToBall::fineHeadingDeg,
             Num().def(5).range(0.5, 45).unit("deg").help("fine: stand within this heading error"))
      .param("settle", &GoToBall::settle,
             Num().def(0.3).range(0, 10).unit("s").help("fine: Success after standing at the spot this long"))
      .param("behind", &GoToBall::behind,
             Num().def(-1).range(-1, 2).unit("m").help(
                 "no detour round the ball once the robot is this far behind it on the line; negative: "
                 "distance (a robot nearer the ball than the spot steps back instead of walking round)"));
  walkToParams(toBall, 0.01, 2.0);

  registry.leaf<TurnTo>("turn_to", "turns in place to face a field point or the ball")
      .param("x", &TurnTo::x, Num().def(15).range(-20, 20).unit("m").help("goal arg x overrides"))
      .param("y", &TurnTo::y, Num().def(0).range(-15, 15).unit("m").help("goal arg y overrides"))
      .param("ball", &TurnTo::ball, behavior::Bool().def(false).help("face the ball instead of (x, y)"))
      .param("tolerance", &TurnTo::toleranceDeg,
             Num().def(5).range(0.5, 90).unit("deg").help("Success within this bearing"))
      .param("max_age", &TurnTo::maxAge,
             Num().def(5).range(0, 60).unit("s").help("with ball: seen this recently"));
}

}  // namespace roost::skills
