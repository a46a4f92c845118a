// Trials of the shipped get-up and kick scripts in the in-process simulation, driven exactly as the agent
// drives the robot: MotionSystem::fromConf("conf"), fed the simulator's perception (joint angles, gyro,
// acc) every 20 ms cycle, its velocities sent with setJointVelocities. The .mot files are read at run
// time, so a script can be edited and re-measured without rebuilding.
//
// BM_GetUp/side:0 (front) | 1 (back)/trials:N: the robot is toppled onto its front or back (the stand
// posture with the ankles and hips driven over; Simulation::place can only set an upright torso), held in
// the stand posture for 1 s to settle, then the get-up script is requested. An attempt succeeds when the
// torso's up axis is within 25 deg of vertical and its centre above 0.3 m for 0.5 s, that hold starting
// at most 4 s after the request. Seeds vary yaw, position and how hard the robot was toppled.
// Counters: successes, attempts, worst and mean time to upright of the successes.
//
// BM_Kick/leg:0 (left) | 1 (right)/dx_mm: the standing robot, the ball's centre dx ahead of the kicking
// foot's centre (the toe is 0.08 m ahead of it; skills' kick spot, 0.17 m ahead of the torso, is about
// 0.137 m ahead of the foot); the ball is measured when it has stopped (7 s). Counters: distance (m),
// direction off straight ahead (deg, positive = left), whether the kicker fell.
//
// Environment: ROOST_TRIAL_TRACE=1 prints each attempt (and a line every 0.2 s of it) to stderr;
// ROOST_TRIAL_CONF=DIR reads the scripts from DIR/motions (and DIR/gaits) instead of the repository's conf;
// ROOST_TRIAL_N overrides the number of get-up attempts; ROOST_KICK_DX_MM the ball's distance ahead.
// The start variations hardly change the lying pose the robot settles into (flat ground, same fall), so
// the attempts are close to one another; the counters say so in their spread (worst_s vs mean_s).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "motion_trial.hpp"
#include "roost/motion/joint_controller.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/motion/posture.hpp"
#include "roost/sim/simulation.hpp"

namespace {

using namespace roost;
using motion::MotionInput;
using motion::MotionRequest;
using motion::MotionSystem;
using robot::JointId;
using trial::inputFrom;
using trial::tiltDeg;
using trial::yawOf;

bool traceOn() {
  static const bool on = std::getenv("ROOST_TRIAL_TRACE") != nullptr;
  return on;
}

MotionSystem makeSystem() {
  motion::MotionConfig config;
  config.autoGetUp = false;  // the trial asks for the script itself
  return trial::loadMotionSystem(config);
}

void send(sim::Simulation& sim, sim::AgentId a, const robot::JointArray& velocity) {
  protocol::Action action;
  for (std::size_t i = 0; i < robot::kHingeCount; ++i)
    action.jointVelocities[i] = velocity[i];
  sim.setJointVelocities(a, action);
}

// A small deterministic generator for the start variations (independent of the simulator's streams).
struct Lcg {
  std::uint64_t s;
  double uniform(double lo, double hi) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(s >> 11) / 9007199254740992.0;
  }
};

struct GetUpResult {
  bool success = false;
  double timeToUp = 0;  // s from the request to the start of the upright hold
  bool detectedRightSide = false;
  double best = 0;  // highest of (torso height / 0.36, capped at 1) + (up axis . vertical): 2 is standing
};

// Topples the robot with the joint controller alone (front: ankles toes-up and hips forward; back: the
// opposite), so it lands as a fall does.
void topple(sim::Simulation& sim, sim::AgentId a, bool front, Lcg& rng) {
  motion::JointController controller;
  robot::JointArray targets = motion::standPosture();
  const double ankle = front ? rng.uniform(35, 45) : rng.uniform(-45, -35);
  const double hip = front ? rng.uniform(50, 80) : rng.uniform(-25, -10);
  for (auto leg : {JointId::kLLeg5, JointId::kRLeg5})
    targets[robot::index(leg)] = robot::degToRad(ankle);
  for (auto leg : {JointId::kLLeg3, JointId::kRLeg3})
    targets[robot::index(leg)] = robot::degToRad(hip);
  for (int c = 0; c < 75; ++c) {
    const auto angles = sim.jointAngles(a);
    send(sim, a, controller.step(angles, targets).velocity);
    sim.step();
  }
}

GetUpResult getUpAttempt(bool front, std::uint64_t seed) {
  Lcg rng{seed * 7919 + (front ? 1 : 2)};
  sim::Simulation sim(sim::SimConfig{.seed = seed});
  const auto a = sim.addAgent(0);
  sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
  const double yaw = rng.uniform(-30, 30);
  sim.setPosture(a, motion::standPosture());
  sim.place(a, {rng.uniform(-4, -2), rng.uniform(-1, 1), 0.37}, yaw);
  topple(sim, a, front, rng);

  auto motion = makeSystem();
  MotionRequest request;  // stand posture while it settles
  double t0 = 0;
  GetUpResult r;
  double holdStart = -1;
  constexpr int kSettleCycles = 50, kTrialCycles = 250;  // 1 s, then 5 s
  for (int c = 0; c < kSettleCycles + kTrialCycles; ++c) {
    const auto in = inputFrom(sim.perceive(a), c * 0.02);
    if (c == kSettleCycles) {
      r.detectedRightSide = motion.fallDetector().state() ==
                            (front ? motion::BodyState::kLyingFront : motion::BodyState::kLyingBack);
      request.kind = MotionRequest::Kind::kScript;
      request.script = front ? "getup_front" : "getup_back";
      t0 = in.time;
    }
    send(sim, a, motion.step(in, request).velocity);
    sim.step();
    if (c < kSettleCycles) continue;
    const auto truth = sim.truth(a);
    const double t = sim.time() - t0;
    const bool up = tiltDeg(truth) < 25 && truth.torsoPosition.z() > 0.3;
    const Eigen::Vector3d upAxis = truth.torsoOrientation * Eigen::Vector3d::UnitZ();
    r.best = std::max(r.best, std::min(truth.torsoPosition.z() / 0.36, 1.0) + upAxis.z());
    if (traceOn() && (c - kSettleCycles) % 10 == 0) {
      std::fprintf(stderr, "  t=%.2f z=%.3f tilt=%.1f line=%zu\n", t, truth.torsoPosition.z(), tiltDeg(truth),
                   motion.scriptPlayer().lineIndex());
    }
    if (!up) {
      holdStart = -1;
      continue;
    }
    if (holdStart < 0) holdStart = t;
    if (holdStart > 4.0) break;
    if (t - holdStart >= 0.5) {
      r.success = true;
      r.timeToUp = holdStart;
      break;
    }
  }
  if (traceOn()) {
    std::fprintf(stderr, "%s seed %llu: %s (%.2f s), detected side %s\n", front ? "front" : "back",
                 static_cast<unsigned long long>(seed), r.success ? "UP" : "miss", r.timeToUp,
                 r.detectedRightSide ? "ok" : "WRONG");
  }
  return r;
}

void BM_GetUp(benchmark::State& state) {
  const bool front = state.range(0) == 0;
  const char* n = std::getenv("ROOST_TRIAL_N");
  const int trials = n != nullptr ? std::atoi(n) : static_cast<int>(state.range(1));
  int ok = 0, wrongSide = 0;
  double worst = 0, sum = 0, best = 0;
  for (auto _ : state) {
    ok = wrongSide = 0;
    worst = sum = best = 0;
    for (int i = 0; i < trials; ++i) {
      const auto r = getUpAttempt(front, static_cast<std::uint64_t>(i + 1));
      if (!r.detectedRightSide) ++wrongSide;
      best += r.best / trials;
      if (!r.success) continue;
      ++ok;
      sum += r.timeToUp;
      worst = std::max(worst, r.timeToUp);
    }
  }
  state.counters["successes"] = ok;
  state.counters["attempts"] = trials;
  state.counters["worst_s"] = worst;
  state.counters["mean_s"] = ok > 0 ? sum / ok : 0;
  state.counters["lying_misdetected"] = wrongSide;
  state.counters["mean_best_upright"] = best;  // 2 = standing; for a tuning search
}
BENCHMARK(BM_GetUp)
    ->ArgNames({"side", "trials"})
    ->Args({0, 20})
    ->Args({1, 20})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

void BM_Kick(benchmark::State& state) {
  const bool left = state.range(0) == 0;
  const char* dxEnv = std::getenv("ROOST_KICK_DX_MM");
  const double dx = (dxEnv != nullptr ? std::atof(dxEnv) : static_cast<double>(state.range(1))) / 1000.0;
  double distance = 0, direction = 0, fell = 0;
  for (auto _ : state) {
    sim::Simulation sim(sim::SimConfig{.seed = static_cast<std::uint64_t>(state.range(2))});
    const auto a = sim.addAgent(0);
    sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
    sim.setPosture(a, motion::standPosture());
    sim.place(a, {-3, 0, 0.37}, 0);
    auto motion = makeSystem();
    MotionRequest request;
    Eigen::Vector3d ballStart = Eigen::Vector3d::Zero();
    fell = 0;
    constexpr int kStandCycles = 100, kKickCycles = 350;
    for (int c = 0; c < kStandCycles + kKickCycles; ++c) {
      const auto in = inputFrom(sim.perceive(a), c * 0.02);
      if (c == kStandCycles) {
        // Field frame: the robot faces +x, its left is +y.
        const auto foot = sim.partPose(a, left ? robot::BodyPartId::kLFoot : robot::BodyPartId::kRFoot);
        ballStart = {foot.translation().x() + dx, foot.translation().y(), 0.042};
        sim.setBall(ballStart);
        request.kind = MotionRequest::Kind::kScript;
        request.script = "kick_left";
        request.mirrored = !left;
      }
      send(sim, a, motion.step(in, request).velocity);
      sim.step();
      if (c > kStandCycles && sim.truth(a).torsoPosition.z() < 0.22) fell = 1;
    }
    const Eigen::Vector3d moved = sim.ballPosition() - ballStart;
    distance = std::hypot(moved.x(), moved.y());
    direction = robot::radToDeg(std::atan2(moved.y(), moved.x()));
  }
  state.counters["distance_m"] = distance;
  state.counters["direction_deg"] = direction;
  state.counters["fell"] = fell;
}
BENCHMARK(BM_Kick)
    ->ArgNames({"leg", "dx_mm", "seed"})
    ->Args({0, 130, 1})
    ->Args({1, 130, 1})
    ->Args({0, 110, 1})
    ->Args({0, 150, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
