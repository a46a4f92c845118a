#pragma once
// Leaves that hold a posture or run the get-up scripts.

#include <cstdint>
#include <string>

#include "roost/behavior/leaf.hpp"
#include "roost/behavior/registry.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/world/world_model.hpp"

namespace roost::skills {

// stand: the named posture for every joint; Running, or Success after `duration` s when that is above 0.
class Stand : public behavior::Leaf {
 public:
  std::string posture = "stand";
  double duration = 0;  // s; 0: forever
  bool interrupt = false;

  void onEnter(behavior::Context& c) override;
  behavior::Capability capability(const behavior::Context& c, const behavior::Goal& g) const override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;

 private:
  double start_ = 0;
};

// get_up: plays the get-up script for the side the robot lies on (getup_front when on the front,
// getup_back otherwise: a side fall is taken by the sign of the chest's tilt), chosen when the leaf starts.
// Success once the world model reports the robot upright again; Failure when it is still lying after
// `timeout` s (the script then restarts on the next run). Escalation as motion's autoGetUp does it
// (motion::chooseGetUp): a run from the back that ended in Failure, or whose Success the robot did not keep
// for `stoodTime` s, failed; after `rollAfter` such runs in a row the next run from the back plays
// `rollScript` (onto the front) instead; empty (the default while no roll script ships): never, since a
// request for a script that is not loaded would leave the robot lying with an error. Without a roll, after
// `shuffleAfter` failed runs in a row the next run from the back plays `shuffleScript` (shuffle_back: the
// robot pushes itself towards its head, away from a robot at its feet) for `shuffleTime` s and ends in
// Failure, and the run after it plays the back script; empty (the default): never. (In the agent motion's
// autoGetUp does all this itself, with the shuffle on; the leaf's requests wait while it plays.)
class GetUp : public behavior::Leaf {
 public:
  std::string frontScript = "getup_front";
  std::string backScript = "getup_back";
  std::string rollScript;     // empty: never roll
  int rollAfter = 1;          // < 0: never roll
  std::string shuffleScript;  // empty: never shuffle
  int shuffleAfter = 1;       // < 0: never shuffle
  double shuffleTime = 2.2;   // s, the shuffle run's length (shuffle_back takes at most 2.0 s)
  double timeout = 6;         // s
  double stoodTime = 1.5;     // s
  // Session 11: while lying on the back, tell motion (MotionRequest::feetBlocked) when the world model has
  // the ball or a standing robot at the feet, so that autoGetUp shuffles first (docs/motion.md "Session 11").
  // Off by default until measured in matches.
  bool shuffleFirst = false;

  // Lying on the back the world model's egocentric x axis points to the feet. A robot not fallen 0.45-0.9 m
  // along the legs and 0.35 m aside: every run not from the front tells motion (MotionRequest::robotAtFeet),
  // whose MotionConfig decides what to do with it (docs/motion.md "Session 14").
  static bool robotAtFeet(const world::WorldModel& world);
  // The ball within 0.1-0.6 m along the legs and 0.2 m aside (MotionRequest::ballAtFeet), told the same way.
  // Either of the two is the request's feetBlocked when shuffleFirst is on.
  static bool ballAtFeet(const world::WorldModel& world);
  // More of the ball (within 1.2 m) and robots (within 1 m) beside the left than the right: the request's
  // rollRight, so that a roll goes the other way.
  static bool leftSideBusier(const world::WorldModel& world);

  void onEnter(behavior::Context& c) override;
  behavior::Capability capability(const behavior::Context& c, const behavior::Goal& g) const override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;

  const std::string& script() const { return script_; }
  int failedBackRuns() const { return failedBack_; }

 private:
  std::string script_;
  double start_ = 0;
  std::uint32_t run_ = 0;
  motion::GetUpKind kind_ = motion::GetUpKind::kNone;  // of the current or last run
  bool lastFailed_ = false;                            // the last run ended in Failure
  double lastEnd_ = -1e9;                              // when the last run ended (Success or Failure)
  int failedBack_ = 0;
};

void registerPostureLeaves(behavior::Registry& registry);

}  // namespace roost::skills
