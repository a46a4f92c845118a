#include "roost/skills/posture_leaves.hpp"

#include <cmath>
#include <vector>

#include "roost/motion/posture.hpp"
#include "roost/skills/access.hpp"

namespace roost::skills {

using behavior::Capability;
using behavior::Context;
using behavior::Goal;
using behavior::Status;

void Stand::onEnter(Context& c) {
  start_ = c.time;
}

Capability Stand::capability(const Context& c, const Goal&) const {
  return {worldOf(c).fallen() ? 0.0 : 1.0, 1.0};
}

Status Stand::tick(Context& c, const Goal&) {
  motion::MotionRequest& r = requestOf(c);
  r.kind = motion::MotionRequest::Kind::kPosture;
  r.posture = posture;
  r.interrupt = interrupt;
  if (duration > 0 && c.time - start_ >= duration) return Status::Success;
  return Status::Running;
}

void GetUp::onEnter(Context& c) {
  const world::WorldModel& world = worldOf(c);
  start_ = c.time;
  ++run_;
  const world::FallDirection direction = world.body().fall().direction();
  bool front = direction == world::FallDirection::kFront;
  if (direction == world::FallDirection::kLeft || direction == world::FallDirection::kRight) {
    // Lying on a side: the chest's tilt towards the ground decides (up points to -y when face down).
    front = world.body().orientation().upInTorso().y() < 0;
  }
  // Did the last run from the back fail? Then it counts towards the roll; a roll gives the back its turn
  // again.
  // A shuffle leaves the robot lying as planned: neither counts, and the back script follows it.
  const bool fellAgain = lastFailed_ || c.time - lastEnd_ < stoodTime;
  if (kind_ == motion::GetUpKind::kBack && fellAgain) {
    ++failedBack_;
  } else if (kind_ == motion::GetUpKind::kRoll || !fellAgain) {
    failedBack_ = 0;
  }
  kind_ = motion::chooseGetUp(front, failedBack_, rollScript.empty() ? -1 : rollAfter,
                              shuffleScript.empty() ? -1 : shuffleAfter,
                              fellAgain ? kind_ : motion::GetUpKind::kNone);
  script_ = kind_ == motion::GetUpKind::kFront     ? frontScript
            : kind_ == motion::GetUpKind::kRoll    ? rollScript
            : kind_ == motion::GetUpKind::kShuffle ? shuffleScript
                                                   : backScript;
}

Capability GetUp::capability(const Context& c, const Goal&) const {
  return {worldOf(c).fallen() ? 1.0 : 0.0, 1.0};
}

Status GetUp::tick(Context& c, const Goal&) {
  const world::WorldModel& world = worldOf(c);
  if (world.body().fall().state() == world::FallState::kUpright) {
    lastFailed_ = false;
    lastEnd_ = c.time;
    return Status::Success;
  }
  const double runTime = kind_ == motion::GetUpKind::kShuffle ? shuffleTime : timeout;
  if (c.time - start_ > runTime && world.fallen()) {
    lastFailed_ = true;
    lastEnd_ = c.time;
    return Status::Failure;
  }
  motion::MotionRequest& r = requestOf(c);
  r.kind = motion::MotionRequest::Kind::kScript;
  r.script = script_;
  r.mirrored = false;
  r.scriptRun = run_;
  // The first tick cuts whatever the gait or a kick was doing; later ones must not restart the script
  // (motion's own autoGetUp may have started the same script under another run number).
  r.interrupt = c.time <= start_;
  const bool fromBack = kind_ != motion::GetUpKind::kFront;
  r.robotAtFeet = fromBack && robotAtFeet(world);
  r.ballAtFeet = fromBack && ballAtFeet(world);
  r.feetBlocked = shuffleFirst && (r.robotAtFeet || r.ballAtFeet);
  r.rollRight = fromBack && leftSideBusier(world);
  return Status::Running;
}

namespace {
bool alongTheLegs(const Eigen::Vector2d& local, double from, double to, double aside) {
  return local.x() >= from && local.x() <= to && std::abs(local.y()) <= aside;
}
}  // namespace

bool GetUp::robotAtFeet(const world::WorldModel& world) {
  for (const auto& p : world.players().players()) {
    if (!p.fallen && alongTheLegs(world.pose().toLocal(p.position), 0.45, 0.9, 0.35)) return true;
  }
  return false;
}

bool GetUp::ballAtFeet(const world::WorldModel& world) {
  return world.ball().known() && alongTheLegs(world.ballRelative(), 0.1, 0.6, 0.2);
}

bool GetUp::leftSideBusier(const world::WorldModel& world) {
  // Lying on the back the egocentric y axis points to the robot's left. The ball within 1.2 m and robots
  // within 1 m, each counted on its side when it is more than 0.1 m aside.
  int left = 0;
  const auto count = [&left](const Eigen::Vector2d& local, double within) {
    if (local.norm() > within || std::abs(local.y()) < 0.1) return;
    left += local.y() > 0 ? 1 : -1;
  };
  if (world.ball().known()) count(world.ballRelative(), 1.2);
  for (const auto& p : world.players().players())
    count(world.pose().toLocal(p.position), 1.0);
  return left > 0;
}

void registerPostureLeaves(behavior::Registry& registry) {
  std::vector<std::string> postures;
  for (auto name : motion::postureNames())
    postures.emplace_back(name);
  registry.leaf<Stand>("stand", "holds a named posture (Running, or Success after duration)")
      .param("posture", &Stand::posture, behavior::Str().def("stand").oneOf(postures).help("posture name"))
      .param("duration", &Stand::duration,
             behavior::Num().def(0).range(0, 600).unit("s").help("0: forever, else succeed after it"))
      .param("interrupt", &Stand::interrupt,
             behavior::Bool().def(false).help("cut a running script or the gait at once"));
  registry
      .leaf<GetUp>("get_up",
                   "plays the get-up script for the side the robot lies on; Success when upright again")
      .param("front_script", &GetUp::frontScript, behavior::Str().def("getup_front").help("lying face down"))
      .param("back_script", &GetUp::backScript, behavior::Str().def("getup_back").help("lying face up"))
      .param(
          "roll_script", &GetUp::rollScript,
          behavior::Str().def("").help("from the back onto the front, after failed back runs; empty: never"))
      .param(
          "roll_after", &GetUp::rollAfter,
          behavior::Int().def(1).range(-1, 10).help("failed back runs in a row before the roll; -1: never"))
      .param("shuffle_script", &GetUp::shuffleScript,
             behavior::Str().def("").help(
                 "pushes the robot towards its head, after failed back runs; empty: never"))
      .param("shuffle_after", &GetUp::shuffleAfter,
             behavior::Int().def(1).range(-1, 10).help(
                 "failed back runs in a row before the shuffle; -1: never"))
      .param("shuffle_first", &GetUp::shuffleFirst,
             behavior::Bool().def(false).help(
                 "lying on the back with the ball or a standing robot at the feet: motion shuffles first"))
      .param("shuffle_time", &GetUp::shuffleTime,
             behavior::Num().def(2.2).range(0.5, 10).unit("s").help("the shuffle run's length"))
      .param("stood_time", &GetUp::stoodTime,
             behavior::Num().def(1.5).range(0, 10).unit("s").help("upright this long after Success: up"))
      .param("timeout", &GetUp::timeout,
             behavior::Num().def(6).range(0.5, 60).unit("s").help("Failure when still lying after it"));
}

}  // namespace roost::skills
