#include "roost/skills/dribble_shot.hpp"

#include <cmath>

#include "roost/skills/access.hpp"
#include "roost/skills/dribble.hpp"
#include "roost/skills/kick.hpp"
#include "roost/skills/walk_leaves.hpp"

namespace roost::skills {

using behavior::Capability;
using behavior::Context;
using behavior::Goal;
using behavior::Num;
using behavior::Status;

ShotAction stepDribbleShot(ShotState& s, const std::optional<Eigen::Vector2d>& ball, double now, double footY,
                           double kickDuration, const DribbleShotParams& p) {
  ShotAction a;
  if (s.phase == ShotPhase::kKick) {
    a.left = s.left;
    a.kind = now - s.kickStart >= kickDuration ? ShotAction::Kind::kDone : ShotAction::Kind::kKick;
    return a;
  }
  if (!ball || !ball->allFinite() || ball->norm() > p.lost || now - s.start > p.timeout) {
    a.kind = ShotAction::Kind::kFail;
    return a;
  }
  if (s.phase == ShotPhase::kStop) {
    if (now - s.start < p.stopTime) return a;  // stand: the gait stops
    s.phase = ShotPhase::kFine;
  }
  const bool left = ball->y() >= 0;
  const Eigen::Vector2d goal(p.goalX, (left ? 1 : -1) * (footY - p.goalInside));
  const FineDecision d =
      decideFineStep(*ball - goal, 0.0, s.standingSince.has_value(), p.fineStop, p.fineResume, 1.0);
  if (!d.stand) {
    s.standingSince.reset();
    a.kind = ShotAction::Kind::kStep;
    a.walk = d.walk;
    return a;
  }
  if (!s.standingSince) s.standingSince = now;
  if (now - *s.standingSince < p.settle) return a;  // stand
  s.phase = ShotPhase::kKick;
  s.kickStart = now;
  s.left = left;
  a.kind = ShotAction::Kind::kKick;
  a.left = left;
  return a;
}

bool dribbleShotReady(const Eigen::Vector2d& ball, const world::Pose2& pose, const world::Field& field,
                      const std::vector<Eigen::Vector2d>& opponents, const ShotEntry& e) {
  if (!ball.allFinite() || ball.x() < e.minX || ball.x() > e.maxX || std::abs(ball.y()) > e.width)
    return false;
  const Eigen::Vector2d ballField = pose.toField(ball);
  if (!shotOnGoal(field, ballField, pose.heading)) return false;
  for (const auto& o : opponents) {
    if ((o - ballField).norm() < e.clear) return false;
  }
  return true;
}

namespace {

DribbleShotParams paramsOf(const DribbleShot& l) {
  DribbleShotParams p;
  p.stopTime = l.stopTime;
  p.settle = l.settle;
  p.goalX = l.goalX;
  p.goalInside = l.goalInside;
  p.lost = l.lost;
  p.timeout = l.timeout;
  p.maxAge = l.maxAge;
  return p;
}

std::optional<Eigen::Vector2d> recentBall(const world::WorldModel& world, double maxAge) {
  const auto age = ballAge(world);
  const auto ball = ballLocal(world);
  if (world.fallen() || !ball || !age || *age > maxAge) return std::nullopt;
  return ball;
}

}  // namespace

void DribbleShot::onEnter(Context& c) {
  state_ = ShotState{};
  state_.start = c.time;
  active_ = true;
  ++run_;
}

Capability DribbleShot::capability(const Context& c, const Goal&) const {
  const bool running = active_ && c.time - lastTick_ <= 0.1;
  if (running && !worldOf(c).fallen()) return {1.0, 1.0};
  return {recentBall(worldOf(c), maxAge) ? 1.0 : 0.0, 1.0};
}

Status DribbleShot::tick(Context& c, const Goal&) {
  lastTick_ = c.time;
  const world::WorldModel& world = worldOf(c);
  const double footY = kickGeometry(playerOf(c).robotType).footY;
  const ShotAction a =
      stepDribbleShot(state_, recentBall(world, maxAge), c.time, footY, kickDuration, paramsOf(*this));
  motion::MotionRequest& r = requestOf(c);
  switch (a.kind) {
    case ShotAction::Kind::kFail:
      active_ = false;
      return Status::Failure;
    case ShotAction::Kind::kDone:
      active_ = false;
      return Status::Success;
    case ShotAction::Kind::kStep:
      r.kind = motion::MotionRequest::Kind::kWalk;
      r.walk = a.walk;
      return Status::Running;
    case ShotAction::Kind::kKick:
      r.kind = motion::MotionRequest::Kind::kScript;
      r.script = a.left ? "kick_left" : "kick_right";
      r.mirrored = false;
      r.scriptRun = run_;
      return Status::Running;
    case ShotAction::Kind::kStand:
      break;
  }
  r.kind = motion::MotionRequest::Kind::kPosture;
  r.posture = "stand";
  return Status::Running;
}

void registerDribbleShot(behavior::Registry& registry) {
  registry.predicate(
      "dribble_shot_ready",
      [](const Context& c, const Goal& g) {
        const world::WorldModel& world = worldOf(c);
        const auto ball = recentBall(world, 1.0);
        if (!ball) return false;
        ShotEntry e;
        e.clear = g.arg("clear", e.clear);
        return dribbleShotReady(*ball, world.pose(), world.field(), standingOpponents(world, 1.0), e);
      },
      "a dribble_shot may start: the ball (seen within 1 s) 0.1-0.35 m ahead of the torso and within 0.1 m "
      "of its centre line, the torso's line from the ball into the goal mouth 0.15 m inside the posts "
      "(shotOnGoal), no upright opponent seen within 1 s nearer the ball than goal arg clear (default 1 m)");
  registry
      .leaf<DribbleShot>(
          "dribble_shot",
          "the shot out of the dribble: stand until the gait has stopped, fine steps until the "
          "ball lies in the standing kick's window, stand until settled, kick")
      .param("stop", &DribbleShot::stopTime,
             Num().def(1.2).range(0, 5).unit("s").help("standing first, while the gait stops"))
      .param("settle", &DribbleShot::settle,
             Num().def(2.5).range(0, 5).unit("s").help("standing at the spot before the kick"))
      .param(
          "goal_x", &DribbleShot::goalX,
          Num().def(0.165).range(0.1, 0.3).unit("m").help("the ball's place ahead of the torso for the kick"))
      .param("goal_inside", &DribbleShot::goalInside,
             Num().def(0.02).range(-0.02, 0.06).unit("m").help("the ball's place inside the foot's line"))
      .param("lost", &DribbleShot::lost,
             Num().def(0.5).range(0.1, 2).unit("m").help("the ball further from the torso: Failure"))
      .param("timeout", &DribbleShot::timeout,
             Num().def(8).range(1, 20).unit("s").help("Failure when the kick has not started by then"))
      .param("max_age", &DribbleShot::maxAge,
             Num().def(1).range(0, 10).unit("s").help("the ball must have been seen this recently"))
      .param("duration", &DribbleShot::kickDuration,
             Num().def(2.9).range(0.1, 20).unit("s").help("the kick script's length: Success after it"));
}

}  // namespace roost::skills
