#include "roost/skills/kick.hpp"

#include <cmath>

#include "roost/robot/robot_type.hpp"
#include "roost/skills/access.hpp"
#include "roost/skills/attack_target.hpp"
#include "roost/world/angles.hpp"

namespace roost::skills {

using behavior::Capability;
using behavior::Context;
using behavior::Goal;
using behavior::Num;
using behavior::Status;

double kickDirection(double heading, bool left, const KickGeometry& g) {
  return world::normalizeAngle(heading + (left ? 1 : -1) * world::degToRad(g.outwardDeg));
}

double kickHeading(double direction, bool left, const KickGeometry& g) {
  return world::normalizeAngle(direction - (left ? 1 : -1) * world::degToRad(g.outwardDeg));
}

KickChoice chooseKick(const Eigen::Vector2d& ball, const world::Pose2& pose, const Eigen::Vector2d& goal,
                      const KickGeometry& g) {
  KickChoice out;
  out.left = ball.y() >= 0;
  // The ball must be ahead of the toes; behind them no kick reaches it.
  if (ball.x() < 0.05) return out;
  const double dx = (ball.x() - g.spotX) / (ball.x() < g.spotX ? g.nearSideFactor * g.sigmaX : g.sigmaX);
  const double dy = (ball.y() - (out.left ? g.footY : -g.footY)) / g.sigmaY;
  const double reach = std::exp(-0.5 * (dx * dx + dy * dy));
  // The kick goes where the torso faces, turned outward by outwardDeg: the error between that and the
  // direction from the ball to the goal.
  const Eigen::Vector2d ballField = pose.toField(ball);
  const Eigen::Vector2d toGoal = goal - ballField;
  const double aimError =
      world::normalizeAngle(std::atan2(toGoal.y(), toGoal.x()) - kickDirection(pose.heading, out.left, g));
  const double ratio = std::abs(aimError) / world::degToRad(g.aimToleranceDeg);
  const double aim = ratio >= 1 ? 0.0 : 1.0 - ratio * ratio;
  out.value = reach * aim;
  return out;
}

KickGeometry kickGeometry(int robotType) {
  KickGeometry g;
  if (robot::isValidRobotType(robotType)) g.footY = robot::robotType(robotType).hip1RelTorsoX;
  g.outwardDeg = kKickOutwardDeg;
  return g;
}

std::optional<KickChoice> Kick::choice(const Context& c) const {
  const world::WorldModel& world = worldOf(c);
  const auto age = ballAge(world);
  const auto ball = ballLocal(world);
  if (world.fallen() || !ball || !age || *age > maxAge) return std::nullopt;
  KickGeometry g = kickGeometry(playerOf(c).robotType);
  g.spotX = spotX;
  g.sigmaX = sigmaX;
  g.sigmaY = sigmaY;
  g.aimToleranceDeg = aimToleranceDeg;
  g.outwardDeg = outwardDeg;
  KickChoice k = chooseKick(*ball, world.pose(), attackTarget(world.field(), world.ball().position()), g);
  if (foot != "auto") {
    const bool left = foot == "left";
    if (left != k.left) k.value = 0;  // the ball is in front of the other foot
    k.left = left;
  }
  return k;
}

void Kick::onEnter(Context& c) {
  start_ = c.time;
  active_ = true;
  ++run_;
  const auto k = choice(c);
  const bool left = k ? k->left : foot != "right";
  script_ = left ? "kick_left" : "kick_right";
}

Capability Kick::capability(const Context& c, const Goal&) const {
  const bool running = active_ && c.time - lastTick_ <= 0.1 && c.time - start_ < duration;
  if (running && !worldOf(c).fallen()) return {1.0, 1.0};
  const auto k = choice(c);
  if (!k) return {0.0, 1.0};
  const Eigen::Matrix2d cov = worldOf(c).ball().positionCovariance();
  return {k->value, confidenceFromSigma(std::sqrt(std::max(cov(0, 0), cov(1, 1))), 0.05)};
}

Status Kick::tick(Context& c, const Goal&) {
  lastTick_ = c.time;
  if (c.time - start_ >= duration) {
    active_ = false;
    return Status::Success;
  }
  motion::MotionRequest& r = requestOf(c);
  r.kind = motion::MotionRequest::Kind::kScript;
  r.script = script_;
  r.mirrored = false;
  r.scriptRun = run_;
  return Status::Running;
}

namespace {

// The kick choice when its value is at least `min` now.
std::optional<KickChoice> kickableNow(const Context& c, double min) {
  const world::WorldModel& world = worldOf(c);
  const auto age = ballAge(world);
  const auto ball = ballLocal(world);
  if (world.fallen() || !ball || !age || *age > 1.0) return std::nullopt;
  const KickChoice k = chooseKick(*ball, world.pose(), attackTarget(world.field(), world.ball().position()),
                                  kickGeometry(playerOf(c).robotType));
  if (k.value < min) return std::nullopt;
  return k;
}

}  // namespace

bool shotOnGoal(const world::Field& field, const Eigen::Vector2d& ball, double heading, double postMargin) {
  const Eigen::Vector2d goal = field.opponentGoal();
  const double c = std::cos(heading);
  if (!(c > 1e-6) || !ball.allFinite() || ball.x() >= goal.x()) return false;
  const double yAtLine = ball.y() + std::tan(heading) * (goal.x() - ball.x());
  return std::abs(yAtLine) <= field.dims().goalWidth / 2 - postMargin;
}

KickChoice dribbleShot(const Eigen::Vector2d& ball, const world::Pose2& pose, const world::Field& field,
                       const KickGeometry& g, const DribbleShotWindow& w) {
  KickChoice out;
  out.left = ball.y() >= 0;
  if (!ball.allFinite() || ball.x() < w.minX || ball.x() > w.maxX) return out;
  const double outward = std::abs(ball.y()) - g.footY;  // > 0: outside the foot's line
  if (outward > w.outside || outward < -w.inside) return out;
  if (!shotOnGoal(field, pose.toField(ball), kickDirection(pose.heading, out.left, g))) return out;
  out.value = 1;
  return out;
}

void registerKick(behavior::Registry& registry) {
  registry.predicate(
      "kickable_from_dribble",
      [](const Context& c) {
        const world::WorldModel& world = worldOf(c);
        const auto age = ballAge(world);
        const auto ball = ballLocal(world);
        if (world.fallen() || !ball || !age || *age > 1.0) return false;
        return dribbleShot(*ball, world.pose(), world.field(), kickGeometry(playerOf(c).robotType)).value > 0;
      },
      "the ball, seen within 1 s, lies where the dribble leaves it and kick_left / kick_right still reach it "
      "(DribbleShotWindow: 0.165-0.195 m ahead of the torso, from the torso's centre line to 0.015 m "
      "outside the foot's line) and the kicking foot's ball line crosses the goal line 0.15 m inside the "
      "posts (shotOnGoal)");
  registry.predicate(
      "kickable_cleanly",
      [](const Context& c) {
        const world::WorldModel& world = worldOf(c);
        const auto k = kickableNow(c, 0.8);
        return k &&
               shotOnGoal(world.field(), world.ball().position(),
                          kickDirection(world.pose().heading, k->left, kickGeometry(playerOf(c).robotType)));
      },
      "a kick towards attackTarget has at least 0.8 capability now (go_to_ball's ready: the ball within "
      "about 2 cm sideways of the foot's line, where the kick hits it) and the ball's line (the torso's "
      "heading turned kKickOutwardDeg outward, kickDirection) crosses the goal line between the posts, "
      "0.15 m inside them (shotOnGoal)");
  registry.predicate(
      "kickable",
      [](const Context& c, const Goal& g) { return kickableNow(c, g.arg("min", 0.5)).has_value(); },
      "a kick towards attackTarget (into the opponent goal) has at least goal arg min (default 0.5) "
      "capability now");
  registry
      .leaf<Kick>("kick",
                  "kick_left or kick_right by the foot the ball is in front of; Success after the script")
      .param("foot", &Kick::foot, behavior::Str().def("auto").oneOf({"auto", "left", "right"}))
      .param("duration", &Kick::duration,
             Num().def(2.9).range(0.1, 20).unit("s").help("the script's length: Success after it"))
      .param("max_age", &Kick::maxAge,
             Num().def(1).range(0, 10).unit("s").help("the ball must have been seen this recently"))
      .param("spot_x", &Kick::spotX,
             Num().def(0.17).range(0, 0.5).unit("m").help("ideal ball distance ahead of the torso centre"))
      .param("sigma_x", &Kick::sigmaX,
             Num().def(0.06).range(0.005, 0.5).unit("m").help("forward spread of the capability"))
      .param("sigma_y", &Kick::sigmaY,
             Num().def(0.035).range(0.005, 0.5).unit("m").help("sideways spread of the capability"))
      .param("aim_tolerance", &Kick::aimToleranceDeg,
             Num().def(25).range(1, 180).unit("deg").help("largest heading error towards the goal"))
      .param("outward", &Kick::outwardDeg,
             Num()
                 .def(kKickOutwardDeg)
                 .range(-20, 20)
                 .unit("deg")
                 .help("the ball leaves this much outward of the torso's heading (left kick to the left)"));
}

}  // namespace roost::skills
