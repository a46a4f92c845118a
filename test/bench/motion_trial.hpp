#pragma once
// What the in-process motion trials (bench_motion_*) share: the conf directory they read, a MotionSystem
// loaded from it, the motion layer's input from a simulated perception, and the torso's yaw and tilt from
// the simulator's ground truth.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Geometry>

#include "roost/motion/motion_system.hpp"
#include "roost/protocol/play_mode.hpp"
#include "roost/sim/referee.hpp"
#include "roost/sim/simulation.hpp"
#include "roost/train/fitness.hpp"

namespace roost::trial {

// ROOST_TRIAL_CONF=DIR reads DIR/motions and DIR/gaits instead of the repository's conf (a tuning search
// writes its candidates there).
inline std::filesystem::path confDir() {
  const char* dir = std::getenv("ROOST_TRIAL_CONF");
  return dir != nullptr ? std::filesystem::path(dir) : std::filesystem::path(ROOST_SOURCE_DIR) / "conf";
}

// ROOST_TRIAL_GAIN=G: the controller gain of a trial; the default is the agent's (conf/agent.xml).
inline double trialGain(double fallback = 8.0) {
  const char* g = std::getenv("ROOST_TRIAL_GAIN");
  return g != nullptr ? std::atof(g) : fallback;
}

// The conf's problems are printed, not fatal: a trial of a half-edited conf still says what it can.
inline motion::MotionSystem loadMotionSystem(const motion::MotionConfig& config) {
  std::vector<std::string> errors;
  auto system = motion::MotionSystem::fromConf(confDir(), config, errors);
  for (const auto& e : errors)
    std::fprintf(stderr, "conf: %s\n", e.c_str());
  return system;
}

inline motion::MotionInput inputFrom(const protocol::Perception& p, double fallbackTime) {
  return train::motionInputFrom(p, fallbackTime);
}

inline double yawOf(const sim::AgentTruth& t) {
  const Eigen::Vector3d forward = t.torsoOrientation * Eigen::Vector3d::UnitY();
  return std::atan2(forward.y(), forward.x());
}

inline double tiltDeg(const sim::AgentTruth& t) {
  const Eigen::Vector3d up = t.torsoOrientation * Eigen::Vector3d::UnitZ();
  return robot::radToDeg(std::acos(std::clamp(up.z(), -1.0, 1.0)));
}

// roost-server's self-collision foul in a trial: the server's own Referee in PlayOn (rcssserver3d's rule,
// naosoccersim.rb's figures: two parts of one robot overlapping >= 4 cm freeze the joints of the limbs
// involved for 1 s, and no new foul for 2 s after that), with the positional fouls switched off (a robot
// alone on the field would only risk "incapable", after 15 s on the ground). Call update() after every
// Simulation::step(); with ROOST_TRIAL_TRACE set it prints the referee's events. ROOST_TRIAL_SELF_COLLISION=0
// switches the rule off (the figures before session 6).
inline bool selfCollisionRule() {
  const char* v = std::getenv("ROOST_TRIAL_SELF_COLLISION");
  return v == nullptr || std::atoi(v) != 0;
}

class SelfCollisionReferee {
 public:
  explicit SelfCollisionReferee(sim::Simulation& sim) : on_(selfCollisionRule()), referee_(sim, config()) {
    if (on_) referee_.setPlayMode(protocol::PlayMode::kPlayOn);
  }
  void update() {
    if (!on_) return;
    referee_.update();
    static const bool trace = std::getenv("ROOST_TRIAL_TRACE") != nullptr;
    for (const auto& e : referee_.takeEvents()) {
      if (e.foul == "self_collision") {
        ++fouls_;
        if (e.offenderSide == protocol::Side::kLeft) ++leftFouls_;
      }
      if (trace) std::fprintf(stderr, "  referee t=%.2f: %s\n", e.time, e.describe().c_str());
    }
  }
  int fouls() const { return fouls_; }
  // Only one side's (a trial's own robot plays left; the robots put beside it play right).
  int fouls(protocol::Side side) const {
    return side == protocol::Side::kLeft ? leftFouls_ : fouls_ - leftFouls_;
  }

 private:
  static sim::RefereeConfig config() {
    sim::RefereeConfig c;
    c.halfTime = 1e6;  // (the FoulJudge counts its times in int cycles)
    c.fouls.notStandingMaxTime = c.fouls.goalieNotStandingMaxTime = 1e6;
    c.fouls.groundMaxTime = c.fouls.goalieGroundMaxTime = 1e6;
    c.fouls.useCharging = false;
    return c;
  }
  bool on_;
  sim::Referee referee_;
  int fouls_ = 0;
  int leftFouls_ = 0;
};

// A trial whose one always-working case failed sets this; runBenchmarks then exits non-zero, so the ctest
// smoke run of the benchmark fails on a regression.
inline bool sanityFailed = false;

inline int runBenchmarks(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return sanityFailed ? 1 : 0;
}

}  // namespace roost::trial
