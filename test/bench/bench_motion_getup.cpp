// Getting up after real falls in the in-process simulation, driven as the agent drives the robot:
// MotionSystem::fromConf("conf") with autoGetUp on (the agent's default) and the agent's controller gain
// (8, conf/agent.xml; ROOST_TRIAL_GAIN overrides), fed the simulator's perception every 20 ms cycle.
//
// BM_GetUpAfterFall/type:T/fall:F/trials:1: one attempt per case by default, so that the ctest smoke run
// (every case once) stays short; the figures in docs/motion.md are ROOST_TRIAL_N=20 runs. A Nao of type T is
// beamed (yaw varied by the seed) and walks; after 2-3 s it is knocked over (the ball hits its torso 0.30 m
// up on consecutive cycles, repeated until it lies), and the walk request stays on, so only the
// MotionSystem's fall detection and get-up get it up. Falls F:
//   0 forward walk, pushed from behind      1 backward walk, pushed from the front
//   2 walking left, pushed from the right   3 walking right, pushed from the left
//   4 turning left, pushed from a random side (seeded)
//   5 forward walk, lifted to 0.9 m and dropped (the integration test's fall)
//   6 stepping in place, thrown sideways (lying on a side)
//   7 forward walk, pushed from behind, then the referee moves the lying robot beside the field
//   8 as 1, then a robot (held joints, standing) is put at its feet, torso to torso 0.45-0.7 m (seeded)
//   9 as 1, then that robot is put beside it (left or right, seeded)
//   10 as 5 (the drop), then the robot at its feet
//   11 as 1, then a robot lying on its side at its feet, torso to torso 0.55-0.8 m (seeded)
//   12 as 11, but the lying robot is a type 3 with its own MotionSystem (autoGetUp on), which tries to get
//      up and fails, its legs and arms thrashing at our feet, as the baseline's types 1 and 3 do in the
//      matches (docs/motion.md, "Down more than 10 s in the session-8 matches")
//   13 as 1, then the ball is put between the lying robot's feet (0.38 m from the torso along the legs, as
//      the session-10 matches' ball players lay with it after falling in a duel: docs/motion.md "Session 11")
//   14 as 8 (a robot standing at the feet), with the ball between the feet as 13
//   15 as 1, then a type 0 lying on its back is put beside it (left or right, seeded, torso to torso
//      0.35-0.5 m), with its own MotionSystem: both get up at once, as two robots that fell together in a
//      match (session 15: a robot lay within 0.6 m in 33 % of the cycles of the matches' stretches over 10 s,
//      6 % of those under 6 s)
// Play runs (PlayOn) all the time, with roost-server's self-collision foul judged by its own Referee
// (trial::SelfCollisionReferee: parts of the robot overlapping >= 4 cm freeze those limbs' joints for 1 s),
// as in a match; ROOST_TRIAL_SELF_COLLISION=0 switches the rule off (the figures before session 6).
// Success: the torso's up axis within 25 deg of vertical and its centre above 0.3 m, held for 0.5 s, the
// hold starting within 4 s of the moment the fall detector first reported lying (= the get-up's start).
// Counters: successes, attempts, mean/worst time to upright of the successes (from the get-up's start),
// p50/p90 of those times, up_eventually: up (held 0.5 s) at any time in the attempt's 20 s, retries
// included, fouled: attempts with a self-collision foul from the fall on, and fouls: those fouls summed.
//
// Environment: ROOST_TRIAL_TRACE=1 prints every attempt (the accelerometer when the get-up starts, each
// script started, the outcome); ROOST_TRIAL_TRACE=2 also a line every 0.2 s (4: every 0.1 s with
// joint angles; 5: every cycle, with the gyro). ROOST_TRIAL_CONF=DIR reads
// DIR/motions and DIR/gaits. ROOST_TRIAL_N overrides N; ROOST_TRIAL_GAIN the controller gain;
// ROOST_TRIAL_HOLD=S asks for an upright hold of S s instead of 0.5; ROOST_TRIAL_WINDOW=S counts a success
// within S s instead of 4 (retries included); ROOST_TRIAL_OTHERS=N puts N more robots 3-8 m away;
// ROOST_TRIAL_SEED0=S starts the seeds at S (default 1); ROOST_TRIAL_CUT_FAILED=0 keeps playing a failed
// get-up to its end (MotionConfig::cutFailedGetUp); ROOST_TRIAL_ROLL_AFTER=K and ROOST_TRIAL_ROLL_SCRIPT=NAME
// set the escalation (rollAfterFailedBack, getUpRoll; K=0 plays NAME at once from the back, for tuning a
// roll); the counter mean_min_up_y is the lowest chest-up component in the window (-1: was face down).
// ROOST_TRIAL_SHUFFLE_AFTER=K and ROOST_TRIAL_SHUFFLE_SCRIPT=NAME set the other escalation
// (shuffleAfterFailedBack, getUpShuffle; K=-1 switches it off: the figures before session 9);
// ROOST_TRIAL_NEIGHBOUR_TYPE=T makes fall 12's neighbour a type T (default 3). ROOST_TRIAL_FAIL_MARK=0
// and ROOST_TRIAL_ENTRY_MARK=0 switch off MotionConfig::failIfLyingMark / entryAfterShuffle (the scripts'
// fail=lying and entry=after_shuffle lines: the figures before session 10). ROOST_TRIAL_FEET_BLOCKED=1 sets
// the request's feetBlocked while a robot or the ball is at the feet (falls 8, 10-14; session 11).
// ROOST_TRIAL_BACK_AFTER_SHUFFLE=NAME sets MotionConfig::getUpBackAfterShuffle (the rock-up after a
// shuffle; empty: getUpBack; session 12). ROOST_TRIAL_FAIL_LYING_TIME=S and ROOST_TRIAL_FAIL_EARLY_LINES=K
// set MotionConfig::failIfLyingTime / failIfLyingEarlyLines (how soon a rock-up falling back is cut).
// ROOST_TRIAL_FALLING_BACK=0|1 sets MotionConfig::failIfFallingBack, ROOST_TRIAL_FALLING_BACK_TILT / _RISE /
// _RATE / _EARLY its fallingBackTilt / Rise / Rate / EarlyLines (session 13). The request's robotAtFeet is
// set while a robot stands at the feet (falls 8, 10, 14), ballAtFeet while the ball is there (13, 14);
// ROOST_TRIAL_ROLL_FIRST=1 sets MotionConfig::rollFirstIfRobotAtFeet, ROOST_TRIAL_ROLL_FIRST_BALL=1
// rollFirstIfBallAtFeet, ROOST_TRIAL_ROLL_ALWAYS=1 rollFirstFromBack (session 15), and
// ROOST_TRIAL_REST_HOLD=S its holdRestWhileRobotAtFeet (session 14; rollAfterFailedBack is -1 by default
// since then: ROOST_TRIAL_ROLL_AFTER=1 for the old escalation).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "motion_trial.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/sim/physics.hpp"
#include "roost/sim/simulation.hpp"

namespace {

using namespace roost;
using motion::MotionInput;
using motion::MotionRequest;
using motion::MotionSystem;
using motion::WalkRequest;
using robot::JointId;
using trial::inputFrom;
using trial::tiltDeg;
using trial::trialGain;
using trial::yawOf;

constexpr double kCycle = 0.02;
using trial::sanityFailed;

int traceLevel() {
  static const int level = [] {
    const char* t = std::getenv("ROOST_TRIAL_TRACE");
    return t != nullptr ? std::max(1, std::atoi(t)) : 0;
  }();
  return level;
}

// ROOST_TRIAL_CUT=1: an attempt ends once it can no longer succeed (for tuning searches).
bool cutOff() {
  static const bool on = std::getenv("ROOST_TRIAL_CUT") != nullptr;
  return on;
}

// ROOST_TRIAL_HOLD=S: the upright hold a success needs, s (default 0.5; a search for get-ups that also
// stay up through the settling and the walk that follows asks for more).
double holdNeeded() {
  static const double s = [] {
    const char* h = std::getenv("ROOST_TRIAL_HOLD");
    return h != nullptr ? std::atof(h) : 0.5;
  }();
  return s;
}

// ROOST_TRIAL_WINDOW=S: a success must stand within S s of the get-up's start instead of 4 (the roll onto
// the front and the front get-up after it take longer than one get-up).
double window() {
  static const double s = [] {
    const char* w = std::getenv("ROOST_TRIAL_WINDOW");
    return w != nullptr ? std::atof(w) : 4.0;
  }();
  return s;
}

int othersCount() {
  static const int n = [] {
    const char* o = std::getenv("ROOST_TRIAL_OTHERS");
    return o != nullptr ? std::atoi(o) : 0;
  }();
  return n;
}

MotionSystem makeSystem(int robotType) {
  motion::MotionConfig config;
  config.jointCount = robot::jointCountForType(robotType);  // as the agent does
  config.robotType = robotType;  // NAME_typeT.mot over NAME.mot, as the agent should set it
  config.gain = trialGain();
  config.autoGetUp = true;
  if (const char* r = std::getenv("ROOST_TRIAL_ROLL_AFTER")) config.rollAfterFailedBack = std::atoi(r);
  if (const char* c = std::getenv("ROOST_TRIAL_CUT_FAILED")) config.cutFailedGetUp = std::atoi(c) != 0;
  if (const char* s = std::getenv("ROOST_TRIAL_ROLL_SCRIPT")) config.getUpRoll = s;
  if (const char* v = std::getenv("ROOST_TRIAL_ROLL_FIRST"))
    config.rollFirstIfRobotAtFeet = std::atoi(v) != 0;
  if (const char* v = std::getenv("ROOST_TRIAL_ROLL_FIRST_BALL"))
    config.rollFirstIfBallAtFeet = std::atoi(v) != 0;
  if (const char* v = std::getenv("ROOST_TRIAL_REST_HOLD")) config.holdRestWhileRobotAtFeet = std::atof(v);
  if (const char* v = std::getenv("ROOST_TRIAL_ROLL_ALWAYS")) config.rollFirstFromBack = std::atoi(v) != 0;
  if (const char* k = std::getenv("ROOST_TRIAL_SHUFFLE_AFTER")) config.shuffleAfterFailedBack = std::atoi(k);
  if (const char* s = std::getenv("ROOST_TRIAL_SHUFFLE_SCRIPT")) config.getUpShuffle = s;
  if (const char* s = std::getenv("ROOST_TRIAL_BACK_AFTER_SHUFFLE")) config.getUpBackAfterShuffle = s;
  if (const char* t = std::getenv("ROOST_TRIAL_FAIL_LYING_TIME")) config.failIfLyingTime = std::atof(t);
  if (const char* k = std::getenv("ROOST_TRIAL_FAIL_EARLY_LINES"))
    config.failIfLyingEarlyLines = std::atoi(k);
  if (const char* v = std::getenv("ROOST_TRIAL_FALLING_BACK")) config.failIfFallingBack = std::atoi(v) != 0;
  if (const char* v = std::getenv("ROOST_TRIAL_FALLING_BACK_TILT")) config.fallingBackTilt = std::atof(v);
  if (const char* v = std::getenv("ROOST_TRIAL_FALLING_BACK_RISE")) config.fallingBackRise = std::atof(v);
  if (const char* v = std::getenv("ROOST_TRIAL_FALLING_BACK_RATE")) config.fallingBackRate = std::atof(v);
  if (const char* v = std::getenv("ROOST_TRIAL_FALLING_BACK_EARLY"))
    config.fallingBackEarlyLines = std::atoi(v);
  if (const char* m = std::getenv("ROOST_TRIAL_FAIL_MARK")) config.failIfLyingMark = std::atoi(m) != 0;
  if (const char* m = std::getenv("ROOST_TRIAL_ENTRY_MARK")) config.entryAfterShuffle = std::atoi(m) != 0;
  return trial::loadMotionSystem(config);
}

// ROOST_TRIAL_SEED0=S: the attempts use seeds S, S+1, ... instead of 1, 2, ... (a search trains on other
// seeds than the ones docs/motion.md reports).
int firstSeed() {
  static const int s = [] {
    const char* v = std::getenv("ROOST_TRIAL_SEED0");
    return v != nullptr ? std::max(1, std::atoi(v)) : 1;
  }();
  return s;
}

struct Lcg {
  std::uint64_t s;
  double uniform(double lo, double hi) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(s >> 11) / 9007199254740992.0;
  }
};

struct FallCase {
  WalkRequest walk;
  bool walking;
  int fallDir;  // 0 forward, 1 backward, 2 to the left, 3 to the right, -1 seeded, -2 drop, -3 a side
  bool refereeMove;
  int neighbour = 0;        // 1: a robot stands at the lying robot's feet, 2: beside it, 3: lies at its feet,
                            // 4: lies at its feet and tries to get up (a type 3 with its own MotionSystem),
                            // 5: lies on its back beside it and gets up (a type 0 with its own MotionSystem)
  bool ballAtFeet = false;  // the ball put between the feet once it lies (falls 13, 14)
};

bool feetBlockedHint() {
  static const bool on = [] {
    const char* v = std::getenv("ROOST_TRIAL_FEET_BLOCKED");
    return v != nullptr && std::atoi(v) != 0;
  }();
  return on;
}

FallCase fallCase(int f) {
  switch (f) {
    case 0:
      return {{0.3, 0, 0}, true, 0, false};
    case 1:
      return {{-0.3, 0, 0}, true, 1, false};
    case 2:
      return {{0, 0.16, 0}, true, 2, false};
    case 3:
      return {{0, -0.16, 0}, true, 3, false};
    case 4:
      return {{0, 0, 0.9}, true, -1, false};
    case 5:
      return {{0.3, 0, 0}, true, -2, false};
    case 6:
      return {{0, 0, 0}, false, -3, false};
    case 7:
      return {{0.3, 0, 0}, true, 0, true};
    case 8:
      return {{-0.3, 0, 0}, true, 1, false, 1};
    case 9:
      return {{-0.3, 0, 0}, true, 1, false, 2};
    case 10:
      return {{0.3, 0, 0}, true, -2, false, 1};
    case 11:
      return {{-0.3, 0, 0}, true, 1, false, 3};
    case 13:
      return {{-0.3, 0, 0}, true, 1, false, 0, true};
    case 14:
      return {{-0.3, 0, 0}, true, 1, false, 1, true};
    case 15:
      return {{-0.3, 0, 0}, true, 1, false, 5};
    default:
      return {{-0.3, 0, 0}, true, 1, false, 4};
  }
}

// Targets that throw the robot over: forward (ankles toes-up, hips flexed), backward (the opposite), or to a
// side (both legs rolled over), scaled by strength in [0, 1].
robot::JointArray toppleTargets(robot::JointArray targets, int dir, double strength) {
  const auto set = [&](JointId j, double deg) { targets[robot::index(j)] = robot::degToRad(strength * deg); };
  switch (dir) {
    case 0:
      for (auto j : {JointId::kLLeg5, JointId::kRLeg5})
        set(j, 60);
      for (auto j : {JointId::kLLeg3, JointId::kRLeg3})
        set(j, 100);
      break;
    case 1:
      for (auto j : {JointId::kLLeg5, JointId::kRLeg5})
        set(j, -45);
      for (auto j : {JointId::kLLeg3, JointId::kRLeg3})
        set(j, -25);
      break;
    default: {
      const double s = dir == 2 ? 1 : -1;  // left: the legs lean right of the torso, the body goes left
      for (auto j : {JointId::kLLeg2, JointId::kRLeg2})
        set(j, s * 25);
      for (auto j : {JointId::kLLeg6, JointId::kRLeg6})
        set(j, -s * 25);
    }
  }
  return targets;
}

struct Attempt {
  bool fell = false;
  bool success = false;
  bool upEventually = false;  // up within the 20 s of the attempt, retries included
  double timeToUp = 0;        // s from the get-up's start to the upright hold
  int scripts = 0;            // get-up scripts started
  int fouls = 0;              // self-collision fouls from the fall on
  double best = 0;  // highest (torso height / 0.36, capped at 1) + up axis z after the get-up's start: 2 = up
  double minUpY = 1;  // lowest y of the world's up in the torso frame in the window: -1 = lying face down
};

Attempt attempt(int type, int fall, std::uint64_t seed) {
  Lcg rng{seed * 15485863 + static_cast<std::uint64_t>(fall) * 101 + static_cast<std::uint64_t>(type)};
  const FallCase fc = fallCase(fall);
  sim::Simulation sim(sim::SimConfig{.seed = seed});
  const auto a = sim.addAgent(type);
  sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
  sim.beam(a, rng.uniform(-5, -2), rng.uniform(-2, 2), rng.uniform(-180, 180));
  // ROOST_TRIAL_OTHERS=N: N more robots (type 0, no agent: their joints held) stand at seeded spots 3-8 m
  // away, so that the world, as in a match, holds more than this robot (docs/motion.md: the back get-up was
  // tuned alone in this world and failed in a quarter of the matches' attempts).
  for (int k = 0; k < othersCount(); ++k) {
    const auto o = sim.addAgent(0);
    sim.setTeam(o, 2 + k, protocol::Side::kRight, "Others");
    const double angle = rng.uniform(-3.14159, 3.14159), distance = rng.uniform(3, 8);
    sim.beam(o, -3.5 + distance * std::cos(angle), distance * std::sin(angle), rng.uniform(-180, 180));
  }
  // Falls 8-10: a second robot (no agent: its joints held, it stands like a statue) waits off the field
  // and is put next to the robot once it lies, as the matches' failed back get-ups had one (docs/motion.md).
  std::optional<sim::AgentId> neighbour;
  // Fall 12's neighbour: a type that does not get up under the rule (ROOST_TRIAL_NEIGHBOUR_TYPE=T: type T,
  // e.g. 0, the type that lay at our robots' feet most often in the session-8 matches).
  static const int kThrashingType = [] {
    const char* t = std::getenv("ROOST_TRIAL_NEIGHBOUR_TYPE");
    return t != nullptr ? std::clamp(std::atoi(t), 0, 4) : 3;
  }();
  std::optional<MotionSystem> neighbourMotion;
  const bool lyingNeighbour = fc.neighbour >= 3;
  const bool besideNeighbour = fc.neighbour == 5;
  if (fc.neighbour > 0) {
    neighbour = sim.addAgent(fc.neighbour == 4 ? kThrashingType : 0);
    sim.setTeam(*neighbour, 1, protocol::Side::kRight, "Others");
    sim.beam(*neighbour, -8, 8, 0);
  }
  const double drawn = rng.uniform(0.45, 0.7);  // torso to torso, m
  const double neighbourDistance =
      besideNeighbour ? 0.35 + 0.6 * (drawn - 0.45) : drawn;  // fall 15: 0.35-0.5
  const double neighbourSide = rng.uniform(-1, 1) < 0 ? -1 : 1;
  bool neighbourPlaced = false;
  motion::JointController neighbourController;
  std::optional<robot::JointArray> neighbourTargets;
  bool touchingNeighbour = false;  // for the trace
  trial::SelfCollisionReferee referee(sim);
  int foulsBeforeFall = 0;
  std::vector<std::pair<robot::BodyPartId, robot::BodyPartId>> overlapping;  // for the trace
  auto motion = makeSystem(type);
  MotionRequest req;
  const double pushAt = 2 + rng.uniform(2, 3);
  int fallDir = fc.fallDir;
  if (fallDir == -1) fallDir = static_cast<int>(rng.uniform(0, 4)) % 4;
  if (fallDir == -3) fallDir = rng.uniform(0, 1) < 0.5 ? 2 : 3;
  const double strength = rng.uniform(0.7, 1.0);
  motion::JointController toppleController;
  Attempt r;
  double getUpStart = -1, holdStart = -1;
  int lastRunLine = -1;
  bool moved = false;
  bool ballPlaced = false;
  constexpr int kCycles = 1000;  // 20 s
  for (int c = 0; c < kCycles; ++c) {
    const auto in = inputFrom(sim.perceive(a), c * kCycle);
    const double t = c * kCycle;
    const auto truth = sim.truth(a);
    if (t >= 2 && fc.walking) {
      req.kind = MotionRequest::Kind::kWalk;
      req.walk = fc.walk;
    }
    // The knock-over: from pushAt, for 0.6 s, the hips and ankles are driven to throw the robot over in
    // the fall's direction (the rest of the body keeps following the walk), or it is lifted and dropped;
    // again every 1.5 s until it lies.
    const bool toppling = !r.fell && t >= pushAt && std::fmod(t - pushAt, 1.5) < 0.6;
    if (toppling && fallDir == -2 && t - pushAt < kCycle) {
      sim.place(a, {truth.torsoPosition.x(), truth.torsoPosition.y(), 0.9}, robot::radToDeg(yawOf(truth)));
    }
    if (!r.fell && truth.torsoPosition.z() < 0.2) {
      r.fell = true;
      foulsBeforeFall = referee.fouls(protocol::Side::kLeft);
    }
    if (r.fell && fc.refereeMove && !moved && motion.fallDetector().fallen()) {
      // The referee puts the lying robot just outside the touch line.
      sim.move(
          a, {truth.torsoPosition.x(), truth.torsoPosition.y() > 0 ? 10.3 : -10.3, truth.torsoPosition.z()});
      sim.setBall({0, 0, 0.042});
      moved = true;
      continue;
    }
    if (fc.ballAtFeet && r.fell && !ballPlaced && motion.fallDetector().fallen()) {
      // Between the feet: 0.38 m from the torso along its -z axis on the ground, at rest on the ground.
      const Eigen::Vector3d axis = truth.torsoOrientation * Eigen::Vector3d(0, 0, -1);
      const Eigen::Vector2d dir = Eigen::Vector2d(axis.x(), axis.y()).normalized();
      const Eigen::Vector2d at = truth.torsoPosition.head<2>() + 0.38 * dir;
      sim.setBall({at.x(), at.y(), sim::physics::kBallRadius});
      ballPlaced = true;
    }
    if (neighbour && lyingNeighbour && !neighbourPlaced && t >= 0.5) {
      // Fall 11: the neighbour is thrown onto its side where it waits (its hips and ankles rolled, then
      // held there), so that it lies when it is moved to the robot's feet.
      const auto pose = sim.jointAngles(*neighbour);
      if (!neighbourTargets) neighbourTargets = toppleTargets(pose, besideNeighbour ? 1 : 2, 1.0);
      const auto velocity = neighbourController.step(pose, *neighbourTargets).velocity;
      protocol::Action hold;
      for (std::size_t i = 0; i < robot::kHingeCount; ++i)
        hold.jointVelocities[i] = velocity[i];
      sim.setJointVelocities(*neighbour, hold);
    }
    if (neighbourMotion) {  // falls 12, 15: the neighbour's own motion layer, lying, gets up (or tries)
      const auto& out = neighbourMotion->step(inputFrom(sim.perceive(*neighbour), t), MotionRequest{});
      protocol::Action own;
      for (std::size_t i = 0; i < robot::kHingeCount; ++i)
        own.jointVelocities[i] = out.velocity[i];
      sim.setJointVelocities(*neighbour, own);
    }
    if (neighbour && lyingNeighbour && r.fell && !neighbourPlaced &&
        (motion.fallDetector().fallen() || besideNeighbour)) {
      // Lying (as it fell, on its side) with its torso 0.55-0.8 m beyond the robot's feet, dropped from 3 cm;
      // fall 15: lying on its back, 0.35-0.5 m beside the robot (its torso's x axis), put there as soon as
      // the robot is down (before its get-up starts: the get_up leaf knows where the other robot is).
      const Eigen::Vector3d local =
          besideNeighbour ? Eigen::Vector3d(neighbourSide, 0, 0) : Eigen::Vector3d(0, 0, -1);
      const Eigen::Vector3d axis = truth.torsoOrientation * local;
      const Eigen::Vector2d dir = Eigen::Vector2d(axis.x(), axis.y()).normalized();
      const double distance = besideNeighbour ? neighbourDistance : neighbourDistance + 0.1;
      const Eigen::Vector2d at = truth.torsoPosition.head<2>() + distance * dir;
      sim.move(*neighbour, {at.x(), at.y(), sim.truth(*neighbour).torsoPosition.z() + 0.03});
      neighbourPlaced = true;
      if (fc.neighbour == 4) neighbourMotion.emplace(makeSystem(kThrashingType));
      if (besideNeighbour) neighbourMotion.emplace(makeSystem(0));
    }
    if (neighbour && r.fell && !neighbourPlaced && motion.fallDetector().fallen()) {
      // At its feet (the torso's -z axis on the ground) or beside it (its x axis), facing it.
      const Eigen::Vector3d local =
          fc.neighbour == 1 ? Eigen::Vector3d(0, 0, -1) : Eigen::Vector3d(neighbourSide, 0, 0);
      const Eigen::Vector3d axis = truth.torsoOrientation * local;
      const Eigen::Vector2d dir = Eigen::Vector2d(axis.x(), axis.y()).normalized();
      const Eigen::Vector2d at = truth.torsoPosition.head<2>() + neighbourDistance * dir;
      sim.place(*neighbour, {at.x(), at.y(), 0.4}, robot::radToDeg(std::atan2(-dir.y(), -dir.x())));
      neighbourPlaced = true;
    }
    // ROOST_TRIAL_FEET_BLOCKED=1: the request says so while a robot (falls 8, 10-12, 14) or the ball (13, 14)
    // is at the feet, as the get_up leaf does from the world model: the shuffle comes first.
    req.feetBlocked =
        feetBlockedHint() && ((neighbourPlaced && fc.neighbour != 2 && !besideNeighbour) || ballPlaced);
    // The get_up leaf's robotAtFeet, from the truth: a robot standing at the feet (falls 8, 10, 14).
    req.robotAtFeet = neighbourPlaced && fc.neighbour == 1;
    req.ballAtFeet = ballPlaced;
    // The get_up leaf's rollRight: the robot beside (falls 9, 15) is on its left (the torso's -x side).
    req.rollRight = neighbourPlaced && (fc.neighbour == 2 || besideNeighbour) && neighbourSide < 0;
    const auto& out = motion.step(in, req);
    protocol::Action action;
    for (std::size_t i = 0; i < robot::kHingeCount; ++i)
      action.jointVelocities[i] = out.velocity[i];
    if (toppling && fallDir >= 0) {
      const auto velocity =
          toppleController.step(in.angles, toppleTargets(out.targets, fallDir, strength)).velocity;
      for (auto j : {JointId::kLLeg2, JointId::kRLeg2, JointId::kLLeg3, JointId::kRLeg3, JointId::kLLeg5,
                     JointId::kRLeg5, JointId::kLLeg6, JointId::kRLeg6}) {
        action.jointVelocities[robot::index(j)] = velocity[robot::index(j)];
      }
    }
    sim.setJointVelocities(a, action);
    if (motion.scriptRunning()) {
      const int line = static_cast<int>(motion.scriptPlayer().lineIndex());
      if (lastRunLine < 0 || line < lastRunLine) {
        ++r.scripts;
        if (getUpStart < 0) getUpStart = t;
        if (traceLevel() >= 1) {
          std::fprintf(
              stderr, "  t=%.2f start %s, acc %.1f %.1f %.1f, up-in-torso %.2f %.2f %.2f, z=%.3f tilt=%.0f\n",
              t, motion.activeScript().c_str(), in.acc.x(), in.acc.y(), in.acc.z(),
              motion.fallDetector().up().x(), motion.fallDetector().up().y(), motion.fallDetector().up().z(),
              truth.torsoPosition.z(), tiltDeg(truth));
        }
      }
      lastRunLine = line;
    } else {
      lastRunLine = -1;
    }
    sim.step();
    referee.update();
    r.fouls = r.fell ? referee.fouls(protocol::Side::kLeft) - foulsBeforeFall : 0;
    if (traceLevel() >= 1 && trial::selfCollisionRule()) {  // where each overlap >= 4 cm starts and ends
      const auto pairs = sim.selfCollisions(a, 0.04);
      if (pairs != overlapping) {
        std::string what;
        for (const auto& [p, q] : pairs) {
          what.append(" ").append(robot::bodyPartName(p)).append("/").append(robot::bodyPartName(q));
        }
        std::fprintf(stderr, "    t=%.2f overlap >= 4 cm:%s (%s line %zu)\n", t,
                     pairs.empty() ? " none" : what.c_str(),
                     motion.scriptRunning() ? motion.activeScript().c_str() : "-",
                     motion.scriptPlayer().lineIndex());
        overlapping = pairs;
      }
    }
    if (traceLevel() >= 1 && neighbourPlaced) {  // when the robot starts and stops touching the neighbour
      bool touching = false;
      Eigen::Vector3d point = Eigen::Vector3d::Zero();
      for (const auto& contact : sim.robotContacts()) {
        if ((contact.a == a && contact.b == *neighbour) || (contact.a == *neighbour && contact.b == a)) {
          touching = true;
          point = contact.point;
        }
      }
      if (touching != touchingNeighbour) {
        std::fprintf(stderr, "    t=%.2f %s the neighbour at z=%.2f (%s line %zu)\n", t,
                     touching ? "touches" : "leaves", point.z(),
                     motion.scriptRunning() ? motion.activeScript().c_str() : "-",
                     motion.scriptPlayer().lineIndex());
        touchingNeighbour = touching;
      }
    }
    if (traceLevel() >= 3 && c % 10 == 0) {
      std::fprintf(stderr, "    t=%.2f z=%.3f tilt=%.1f ball %.2f %.2f %.2f\n", t,
                   sim.truth(a).torsoPosition.z(), tiltDeg(sim.truth(a)), sim.ballPosition().x(),
                   sim.ballPosition().y(), sim.ballPosition().z());
    }
    if (getUpStart < 0) continue;
    const auto after = sim.truth(a);
    const double tt = (c + 1) * kCycle - getUpStart;
    if (traceLevel() >= 2 && c % (traceLevel() >= 5 ? 1 : traceLevel() >= 4 ? 5 : 10) == 0) {
      const Eigen::Vector3d u = motion.fallDetector().up();
      std::fprintf(stderr, "    t=%.2f z=%.3f tilt=%.1f up-in-torso %.2f %.2f %.2f %s line=%zu fouls=%d", tt,
                   after.torsoPosition.z(), tiltDeg(after), u.x(), u.y(), u.z(),
                   motion.scriptRunning() ? motion.activeScript().c_str() : "-",
                   motion.scriptPlayer().lineIndex(), r.fouls);
      if (neighbourPlaced) {  // the neighbour's torso: distance (horizontal, torso to torso) and tilt
        const auto other = sim.truth(*neighbour);
        std::fprintf(stderr, " neighbour %.2f m tilt=%.0f",
                     (other.torsoPosition - after.torsoPosition).head<2>().norm(), tiltDeg(other));
      }
      if (ballPlaced) {  // the ball: along the legs (the torso's -z on the ground) and aside, from the torso
        const Eigen::Vector3d axis = after.torsoOrientation * Eigen::Vector3d(0, 0, -1);
        const Eigen::Vector2d dir = Eigen::Vector2d(axis.x(), axis.y()).normalized();
        const Eigen::Vector2d d = sim.ballPosition().head<2>() - after.torsoPosition.head<2>();
        std::fprintf(stderr, " ball along %.2f aside %.2f z %.2f", d.dot(dir),
                     dir.x() * d.y() - dir.y() * d.x(), sim.ballPosition().z());
      }
      if (traceLevel() >= 5) {  // the gyro (deg/s, torso frame), as MotionSystem reads it
        std::fprintf(stderr, " gyro %.0f %.0f %.0f pitch %.1f", in.gyroDegPerSec.x(), in.gyroDegPerSec.y(),
                     in.gyroDegPerSec.z(), robot::radToDeg(motion.stanceBalance().pitch()));
      }
      if (traceLevel() >= 4) {  // the left arm's and leg's pitch joints, deg
        for (auto j : {JointId::kLArm1, JointId::kLArm2, JointId::kLLeg1, JointId::kLLeg3, JointId::kLLeg4,
                       JointId::kLLeg5}) {
          std::fprintf(stderr, " %s=%.0f", std::string(robot::joint(j).perceptor).c_str(),
                       robot::radToDeg(in.angles[robot::index(j)]));
        }
      }
      std::fprintf(stderr, "\n");
    }
    const bool up = tiltDeg(after) < 25 && after.torsoPosition.z() > 0.3;
    if (tt <= window()) {
      const Eigen::Vector3d upAxis = after.torsoOrientation * Eigen::Vector3d::UnitZ();
      r.best = std::max(r.best, std::min(after.torsoPosition.z() / 0.36, 1.0) + upAxis.z());
      r.minUpY = std::min(r.minUpY, (after.torsoOrientation.inverse() * Eigen::Vector3d::UnitZ()).y());
    }
    if (!up) {
      holdStart = -1;
      if (cutOff() && tt > window()) break;
      continue;
    }
    if (holdStart < 0) holdStart = tt;
    if (tt - holdStart >= holdNeeded()) {
      r.upEventually = true;
      r.success = holdStart <= window();
      r.timeToUp = holdStart;
      break;
    }
  }
  if (traceLevel() >= 1) {
    std::fprintf(stderr,
                 "type %d fall %d seed %llu: %s%s (%.2f s, %d get-up scripts, %d self-collision fouls)\n",
                 type, fall, static_cast<unsigned long long>(seed), r.fell ? "" : "NO FALL ",
                 r.success ? "UP" : "miss", r.timeToUp, r.scripts, r.fouls);
  }
  return r;
}

void BM_GetUpAfterFall(benchmark::State& state) {
  const int type = static_cast<int>(state.range(0));
  const int fall = static_cast<int>(state.range(1));
  const char* n = std::getenv("ROOST_TRIAL_N");
  const int trials = n != nullptr ? std::atoi(n) : static_cast<int>(state.range(2));
  int ok = 0, fell = 0, eventually = 0, fouled = 0, fouls = 0;
  double best = 0, minUpY = 0;
  std::vector<double> times;
  for (auto _ : state) {
    ok = fell = eventually = fouled = fouls = 0;
    times.clear();
    for (int i = 0; i < trials; ++i) {
      const auto r = attempt(type, fall, static_cast<std::uint64_t>(firstSeed() + i));
      if (r.fell) ++fell;
      if (r.upEventually) ++eventually;
      if (r.fouls > 0) ++fouled;
      fouls += r.fouls;
      best += r.best / trials;
      minUpY += r.minUpY / trials;
      if (!r.success) continue;
      ++ok;
      times.push_back(r.timeToUp);
    }
  }
  std::sort(times.begin(), times.end());
  const auto pct = [&](double p) {
    return times.empty() ? 0.0
                         : times[std::min(times.size() - 1, static_cast<std::size_t>(p * times.size()))];
  };
  double sum = 0;
  for (double x : times)
    sum += x;
  state.counters["successes"] = ok;
  state.counters["up_eventually"] = eventually;
  state.counters["fell"] = fell;
  state.counters["attempts"] = trials;
  state.counters["fouled"] = fouled;
  state.counters["fouls"] = fouls;
  state.counters["mean_s"] = times.empty() ? 0 : sum / times.size();
  state.counters["p50_s"] = pct(0.5);
  state.counters["p90_s"] = pct(0.9);
  state.counters["worst_s"] = times.empty() ? 0 : times.back();
  state.counters["mean_best_upright"] = best;  // 2 = standing; for a tuning search
  state.counters["mean_min_up_y"] = minUpY;    // -1 = was face down at some time (a roll's search)
  // The one case that has always worked (docs/motion.md: 20 of 20): a failure here is a regression, and
  // the program's exit code says so (the ctest smoke run checks it).
  if (type == 0 && fall == 0 && ok < trials) {
    state.SkipWithError("type 0, forward fall: not up within 4 s");
    sanityFailed = true;
  }
}
BENCHMARK(BM_GetUpAfterFall)
    ->ArgNames({"type", "fall", "trials"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1, 2, 3, 4, 5, 6, 7}, {1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
// The falls with a neighbour (two robots: twice the cost) for the types the team fields.
BENCHMARK(BM_GetUpAfterFall)
    ->ArgNames({"type", "fall", "trials"})
    ->ArgsProduct({{0, 2, 4}, {8, 9, 10, 11, 12}, {1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
// The ball between the feet (session 11) and a robot lying beside (session 15), type 0 only, so that the
// smoke run stays short.
BENCHMARK(BM_GetUpAfterFall)
    ->ArgNames({"type", "fall", "trials"})
    ->ArgsProduct({{0}, {13, 14, 15}, {1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  return roost::trial::runBenchmarks(argc, argv);
}
