#include "roost/skills/dribble.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "roost/skills/access.hpp"
#include "roost/skills/attack_target.hpp"
#include "roost/skills/avoidance.hpp"
#include "roost/skills/events.hpp"
#include "roost/skills/kick.hpp"
#include "roost/world/angles.hpp"

namespace roost::skills {

using behavior::Capability;
using behavior::Context;
using behavior::Goal;
using behavior::Num;
using behavior::Status;

std::optional<double> blockerAhead(const Eigen::Vector2d& ballField, const Eigen::Vector2d& target,
                                   const std::vector<Eigen::Vector2d>& opponents, double ahead,
                                   double width) {
  const Eigen::Vector2d line = target - ballField;
  const double length = line.norm();
  if (!(ahead > 0) || !(length > 1e-6) || !ballField.allFinite()) return std::nullopt;
  const Eigen::Vector2d dir = line / length;
  const Eigen::Vector2d left(-dir.y(), dir.x());
  std::optional<double> blockerSide;  // the nearest blocker's offset to the left of the line
  double nearest = ahead;
  for (const auto& o : opponents) {
    const Eigen::Vector2d r = o - ballField;
    const double along = r.dot(dir), across = r.dot(left);
    if (!std::isfinite(along) || along <= 0 || along > nearest || std::abs(across) > width) continue;
    nearest = along;
    blockerSide = across;
  }
  return blockerSide;
}

std::vector<Eigen::Vector2d> standingOpponents(const world::WorldModel& world, double maxAge) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : world.players().opponents())
    if (!p.fallen && world.time() - p.lastSeen <= maxAge) out.push_back(p.position);
  return out;
}

std::optional<Eigen::Vector2d> nearestRobotAhead(const world::Pose2& pose,
                                                 const std::vector<Eigen::Vector2d>& robots, double distance,
                                                 double angleDeg) {
  if (!(distance > 0)) return std::nullopt;
  const double maxAngle = world::degToRad(angleDeg);
  std::optional<Eigen::Vector2d> nearest;
  double nearestDistance = distance;
  for (const auto& r : robots) {
    const Eigen::Vector2d local = pose.toLocal(r);
    if (!local.allFinite() || local.norm() > nearestDistance) continue;
    if (std::abs(std::atan2(local.y(), local.x())) > maxAngle) continue;
    nearest = r;
    nearestDistance = local.norm();
  }
  return nearest;
}

bool robotAhead(const world::Pose2& pose, const std::vector<Eigen::Vector2d>& robots, double distance,
                double angleDeg) {
  return nearestRobotAhead(pose, robots, distance, angleDeg).has_value();
}

motion::WalkRequest holdForward(const motion::WalkRequest& walk, bool blocked) {
  motion::WalkRequest out = walk;
  if (blocked) out.vx = std::min(out.vx, 0.0);
  return out;
}

namespace {
Eigen::Vector2d rotate(const Eigen::Vector2d& v, double angle) {
  return {std::cos(angle) * v.x() - std::sin(angle) * v.y(),
          std::sin(angle) * v.x() + std::cos(angle) * v.y()};
}
}  // namespace

double dribbleTurnSide(const Eigen::Vector2d& ballField, const Eigen::Vector2d& dir, double blockerLeft,
                       double angleDeg, double fieldHalfWidth, double touchMargin, double centred,
                       double centredTurn) {
  const Eigen::Vector2d left(-dir.y(), dir.x());
  double turn = blockerLeft > centred ? -1.0 : blockerLeft < -centred ? 1.0 : centredTurn;  // +1: to the left
  if (turn == 0) turn = (left.y() * ballField.y() <= 0) ? 1.0 : -1.0;  // straight ahead: towards y = 0
  // Not into the touch line: the ball near it and the turned line heading for it take the other side.
  const Eigen::Vector2d turned = rotate(dir, turn * world::degToRad(angleDeg));
  if (std::abs(ballField.y()) > fieldHalfWidth - touchMargin && (turned.y() - dir.y()) * ballField.y() > 0)
    turn = -turn;
  return turn;
}

Eigen::Vector2d turnedTarget(const Eigen::Vector2d& ballField, const Eigen::Vector2d& target,
                             double angleDeg) {
  return ballField + rotate(target - ballField, world::degToRad(angleDeg));
}

Eigen::Vector2d dribbleTarget(const Eigen::Vector2d& ballField, const Eigen::Vector2d& target,
                              const std::vector<Eigen::Vector2d>& opponents, const DribbleEvade& e,
                              double fieldHalfWidth) {
  const std::optional<double> blockerSide = blockerAhead(ballField, target, opponents, e.ahead, e.width);
  if (!blockerSide) return target;
  const Eigen::Vector2d dir = (target - ballField).normalized();  // blockerAhead: finite and not zero
  const double turn =
      dribbleTurnSide(ballField, dir, *blockerSide, e.angleDeg, fieldHalfWidth, e.touchMargin);
  return turnedTarget(ballField, target, turn * e.angleDeg);
}

DribbleDecision decideDribble(const world::Pose2& pose, const Eigen::Vector2d& ballField,
                              const Eigen::Vector2d& ballLocal, const Eigen::Vector2d& target,
                              const motion::WalkRequest& max, const DribbleParams& p) {
  DribbleDecision out;
  Eigen::Vector2d dir = target - ballField;
  dir = dir.norm() > 1e-6 ? Eigen::Vector2d(dir.normalized()) : Eigen::Vector2d(1, 0);
  const double aim = std::atan2(dir.y(), dir.x());
  const double aimError = world::normalizeAngle(aim - pose.heading);
  const WalkGains gains;
  // +1: the ball is on the left foot's side; the sideways offset the ball is kept at.
  const double footSide = ballLocal.y() >= 0 ? 1.0 : -1.0;
  const double offY = ballLocal.y() - footSide * p.footOffset;
  if (ballLocal.x() > 0 && ballLocal.x() <= p.reach && std::abs(offY) <= p.lane &&
      std::abs(aimError) <= world::degToRad(p.aimToleranceDeg)) {
    out.inControl = true;
    out.walk.vx = p.speed * max.vx;
    out.walk.vy = std::clamp(2.0 * offY, -max.vy, max.vy);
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
    // Facing the aim already on the way round: within the walk's near distance the turn then overlaps the
    // last steps instead of following them (session 7: at our corner the robot reached the waypoint facing
    // the touch line and turned 150 deg at the walk's slow near-target rate before it could push).
    t.heading = aim;
    t.headingTolerance = world::degToRad(90);
  } else {
    // With a foot offset the spot lies beside the line, so the ball comes in front of the nearer foot.
    t.position = ballField - p.behind * dir - footSide * p.footOffset * left;
    t.heading = aim;
  }
  const WalkCommand command = walkToward(pose, t, max, gains);
  out.walk = command.walk;
  // Near the spot with a large turn still to make: turn in place first. The omni gait turns at ~47 deg/s
  // in place but far slower while it steps as well (session 7, our corner: 150 deg took 7 s), so the
  // combined motion of the near mode would spend most of the approach turning.
  if (t.heading && command.distance <= gains.nearDistance &&
      std::abs(command.headingError) > world::degToRad(p.turnFirstDeg)) {
    out.walk = {0.0, 0.0, std::copysign(max.omega, command.headingError)};
  }
  if (command.arrived) {
    // At the spot but not yet in control (the ball just out of the lane): creep on towards it.
    out.walk.vx = 0.3 * max.vx;
    out.walk.vy = std::clamp(2.0 * offY, -max.vy, max.vy);
  }
  out.seconds = walkTime(command, max);
  return out;
}

Eigen::Vector2d Dribble::targetOf(const world::WorldModel& world, const Goal& g) const {
  if (intoGoal && !g.has("x") && !g.has("y")) return attackTarget(world.field(), world.ball().position());
  return {g.arg("x", x), g.arg("y", y)};
}

std::optional<DribbleDecision> Dribble::decide(const Context& c, const Goal& g) const {
  const world::WorldModel& world = worldOf(c);
  const auto age = ballAge(world);
  const auto local = ballLocal(world);
  if (world.fallen() || !local || !age || *age > maxAge) return std::nullopt;
  Eigen::Vector2d target = targetOf(world, g);
  if (evade > 0) {
    target = dribbleTarget(world.ball().position(), target, standingOpponents(world, 1.0),
                           {evade, evadeWidth, evadeAngleDeg}, world.field().halfWidth());
  }
  if (turning(c.time)) target = turnedTarget(world.ball().position(), target, turnSign_ * holdTurnDeg);
  return decideDribble(world.pose(), world.ball().position(), *local, target, maxWalkOf(c),
                       {speed, reach, lane, aimToleranceDeg, behind, clearance, DribbleParams{}.turnFirstDeg,
                        atFoot ? kickGeometry(playerOf(c).robotType).footY : 0.0});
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

void Dribble::onEnter(Context&) {
  heldSince_ = -1;
  patienceSince_ = -1;
  turnUntil_ = 0;
  turnSign_ = 0;
}

std::optional<Eigen::Vector2d> Dribble::holder(const world::WorldModel& world) const {
  if (!(hold > 0)) return std::nullopt;
  if (auto standing = nearestRobotAhead(world.pose(), standingOpponents(world, 0.5), hold, holdAngleDeg))
    return standing;
  if (holdLying > 0) return nearestRobotAhead(world.pose(), lyingRobots(world, 1.0), holdLying, holdAngleDeg);
  return std::nullopt;
}

void Dribble::updateHoldTurn(Context& c, const Goal& g, const std::optional<Eigen::Vector2d>& holdingRobot) {
  const world::WorldModel& world = worldOf(c);
  const Eigen::Vector2d ball = world.ball().position();
  if (turning(c.time) && (ball - turnFrom_).norm() >= 0.6) turnUntil_ = c.time;  // turned away: done
  // A break of the hold shorter than this does not end it: at the ball the holder stands on the edge of the
  // hold's sector (0.5 m, 50 deg), so the hold flickers, with breaks of up to ~3 s as the robot steps and
  // turns (session 18, a belief log), and a hold of 10 s without a break then hardly ever came.
  constexpr double kHoldBreak = 2.0;    // s
  constexpr double kStillRadius = 0.5;  // m
  if (stillSince_ < 0 || c.time - stillCheckedAt_ > kHoldBreak ||
      !((ball - stillFrom_).norm() <= kStillRadius)) {
    stillSince_ = c.time;
    stillFrom_ = ball;
  }
  stillCheckedAt_ = c.time;
  if (!holdingRobot) {
    if (c.time - heldAt_ > kHoldBreak) heldSince_ = -1;
    return;
  }
  // A holder nearer than hold_turn_near presses in (the baseline walks into the ball; pushed against, it
  // falls or kicks the ball into its own goal): the patience runs only while it keeps its distance, as a
  // robot that holds as well does, at the hold's edge (session 18). The distance is smoothed: seen, it is
  // noisy by ~0.015 m, which at the edge would restart the patience every second or so.
  const double distance = (world.pose().position - *holdingRobot).norm();
  if (heldSince_ < 0 || c.time - heldAt_ > kHoldBreak) {
    heldSince_ = c.time;
    holderDistance_ = distance;
  } else {
    constexpr double kSmoothing = 0.5;  // s
    holderDistance_ += std::clamp((c.time - heldAt_) / kSmoothing, 0.0, 1.0) * (distance - holderDistance_);
  }
  heldAt_ = c.time;
  if (holderDistance_ < holdTurnNear) patienceSince_ = c.time;
  const bool patienceOver = holdPatience > 0 && c.time - std::max(heldSince_, patienceSince_) >= holdPatience;
  // Two holding players that met once turned can stand closer than the hold's edge (session 18): a hold
  // that lasts on breaks anyway.
  const bool heldTooLong = holdTurnAnyway > 0 && c.time - heldSince_ >= holdTurnAnyway;
  // Held all along with the ball lying still this long is a standoff whatever the distance: two players
  // that both hold stand for minutes (our tree against itself), where against a team that comes for the
  // ball that hardly ever lasted 20 s (session 19: 4 times in 14 full matches against the baseline). The
  // hold counts too: a ball lying in a pile of the baseline's robots before ours came was turned from.
  const double stillHeld = c.time - std::max(stillSince_, heldSince_);
  const bool ballStill = holdTurnStill > 0 && stillHeld >= holdTurnStill;
  if (!(holdTurnDeg > 0) || turning(c.time) || !(patienceOver || heldTooLong || ballStill)) return;
  if (!(ball.x() >= holdTurnFromX)) return;
  const Eigen::Vector2d line = targetOf(world, g) - ball;
  if (!(line.norm() > 1e-6) || !ball.allFinite()) return;
  const Eigen::Vector2d dir = line.normalized();
  // The side as the robot sees the holder (the hold's cone is the robot's): turned away from it by more
  // than hold_angle, it is out of the cone. From the ball's side instead, a robot beside the line with
  // the holder on the line turned towards it and stayed held (session 17).
  const double holderLeft = world.pose().toLocal(*holdingRobot).y();
  turnSign_ = dribbleTurnSide(ball, dir, holderLeft, holdTurnDeg, world.field().halfWidth(),
                              DribbleEvade{}.touchMargin, 0.05, 1.0);
  turnUntil_ = c.time + holdTurnTime;
  turnFrom_ = ball;
  const char* why = ballStill ? "still" : heldTooLong ? "anyway" : "patience";
  reportEvent(c,
              fmt::format("dribble: hold turn {:+.0f} deg at {:.2f} s, ball ({:.2f}, {:.2f}): held {:.1f} s, "
                          "holder at {:.2f} m, ball still while held {:.1f} s ({})",
                          turnSign_ * holdTurnDeg, c.time, ball.x(), ball.y(), c.time - heldSince_, distance,
                          stillHeld, why));
  heldSince_ = c.time;
  patienceSince_ = c.time;
  stillSince_ = c.time;
  stillFrom_ = ball;
}

Status Dribble::tick(Context& c, const Goal& g) {
  const world::WorldModel& world = worldOf(c);
  const std::optional<Eigen::Vector2d> holdingRobot = holder(world);
  if (world.ball().known()) updateHoldTurn(c, g, holdingRobot);
  const auto d = decide(c, g);
  if (!d) return Status::Failure;
  const Eigen::Vector2d target = targetOf(world, g);
  if (until > 0 && (world.ball().position() - target).norm() <= until) return Status::Success;
  motion::MotionRequest& r = requestOf(c);
  r.kind = motion::MotionRequest::Kind::kWalk;
  // While turning, only a robot straight on the turned line holds: the holder stands next to the ball,
  // so from any spot behind it the holder is within ~45 deg of the heading (session 17).
  const bool held = turning(c.time) ? nearestRobotAhead(world.pose(), standingOpponents(world, 0.5), hold,
                                                        std::min(holdAngleDeg, holdTurnConeDeg))
                                          .has_value()
                                    : holdingRobot.has_value();
  r.walk = holdForward(d->walk, held);
  return Status::Running;
}

void registerDribble(behavior::Registry& registry) {
  registry.leaf<Dribble>("dribble", "walks the ball forward towards a target (the opponent goal)")
      .param("x", &Dribble::x, Num().def(15).range(-20, 20).unit("m").help("target; goal arg x overrides"))
      .param("y", &Dribble::y, Num().def(0).range(-15, 15).unit("m").help("target; goal arg y overrides"))
      .param("into_goal", &Dribble::intoGoal,
             behavior::Bool().def(true).help(
                 "without goal args x, y: the target is attackTarget (into the goal mouth, or back in front "
                 "of the goal from the goal line beside it) instead of x, y"))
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
      .param("at_foot", &Dribble::atFoot,
             behavior::Bool().def(false).help(
                 "keep the ball in front of the nearer foot (its kick line), not between the feet"))
      .param("evade", &Dribble::evade,
             Num().def(0).range(0, 3).unit("m").help(
                 "an opponent this far ahead of the ball in the lane turns the line; 0: never"))
      .param("evade_width", &Dribble::evadeWidth,
             Num().def(0.35).range(0.05, 2).unit("m").help("the lane's half width for evade"))
      .param("evade_angle", &Dribble::evadeAngleDeg,
             Num().def(20).range(5, 45).unit("deg").help("how far the line turns away from the opponent"))
      .param("hold", &Dribble::hold,
             Num().def(0).range(0, 2).unit("m").help(
                 "an opponent standing this near ahead of the torso stops the forward walk; 0: never"))
      .param("hold_angle", &Dribble::holdAngleDeg,
             Num().def(50).range(5, 180).unit("deg").help("how far off the heading `hold` looks"))
      .param("hold_lying", &Dribble::holdLying,
             Num().def(0).range(0, 2).unit("m").help(
                 "with hold > 0: a robot lying this near ahead stops the forward walk too; 0: never"))
      .param("hold_turn", &Dribble::holdTurnDeg,
             Num().def(0).range(0, 120).unit("deg").help(
                 "held hold_patience s: the line turns this far away from the robot that holds it; 0: never"))
      .param("hold_patience", &Dribble::holdPatience,
             Num().def(1.5).range(0, 30).unit("s").help(
                 "held this long (breaks under 2 s do not count): the hold turn; 0: never by patience"))
      .param("hold_turn_time", &Dribble::holdTurnTime,
             Num().def(4).range(0.5, 30).unit("s").help(
                 "the hold turn lasts this long, or until the ball is 0.6 m from where it began"))
      .param("hold_turn_cone", &Dribble::holdTurnConeDeg,
             Num().def(20).range(0, 180).unit("deg").help(
                 "while the hold turn lasts, only an opponent this near the heading stops the forward walk"))
      .param(
          "hold_turn_near", &Dribble::holdTurnNear,
          Num().def(0).range(0, 2).unit("m").help(
              "the hold turn's patience runs only while the holder stands at least this far from the torso"))
      .param("hold_turn_anyway", &Dribble::holdTurnAnyway,
             Num().def(0).range(0, 600).unit("s").help("held this long (breaks under 2 s do not count), the "
                                                       "turn comes whatever the distance; 0: never"))
      .param("hold_turn_still", &Dribble::holdTurnStill,
             Num().def(0).range(0, 600).unit("s").help(
                 "held this long (breaks under 2 s do not count) with the ball within 0.5 m of one spot all "
                 "the while: the turn, whatever the distance and hold_patience; 0: never"))
      .param("hold_turn_from_x", &Dribble::holdTurnFromX,
             Num().def(-20).range(-20, 20).unit("m").help(
                 "the hold turn only with the ball at this x (own frame) or beyond"))
      .param("max_age", &Dribble::maxAge, Num().def(2).range(0, 60).unit("s").help("ball seen this recently"))
      .param("half_time", &Dribble::halfTime,
             Num().def(10).range(0.1, 600).unit("s").help("time to the ball at which the capability is 0.5"))
      .param("until", &Dribble::until,
             Num().def(0).range(0, 30).unit("m").help(
                 "Success once the ball is this close to the target; 0: never"));
}

}  // namespace roost::skills
