// Fine positioning in the in-process simulation: can a small walk request move the robot a few
// centimetres and stop there? Driven as the agent drives the robot (MotionSystem::fromConf("conf"), the
// agent's controller gain 8 unless ROOST_TRIAL_GAIN, perception fed back every 20 ms cycle).
//
// BM_SmallRequest/vx_mm_s:X/vy_mm_s:Y: 2 s standing, then the constant request (X, Y mm/s) for 6 s;
// counters: the speed achieved over the last 4 s (m/s, robot frame) and the yaw drift (deg/s).
//
// BM_FineApproach/dir:D/runs:N: the robot stands, a goal point is set 0.10 m ahead (D=0), to the left (1),
// behind (2), to the right (3), or diagonally ahead-left (4, 0.07+0.07), keeping the heading; a
// controller closes the gap from the true pose each cycle, exactly as a skill would from the world model:
// motion::fineStepRequest(offset, heading error) while the offset is above 0.02 m, then the stand posture.
// Counters: final distance to the goal (mean, worst) 3 s after the stop, runs within 0.03 m, time to arrive.
//
// Environment: ROOST_TRIAL_TRACE=1 prints every run; ROOST_TRIAL_CONF=DIR; ROOST_TRIAL_GAIN.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "motion_trial.hpp"
#include "roost/motion/fine_step.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/sim/simulation.hpp"

namespace {

using namespace roost;
using motion::MotionInput;
using motion::MotionRequest;
using motion::MotionSystem;
using motion::WalkRequest;
using trial::inputFrom;
using trial::tiltDeg;
using trial::trialGain;
using trial::yawOf;

constexpr double kCycle = 0.02;

bool traceOn() {
  static const bool on = std::getenv("ROOST_TRIAL_TRACE") != nullptr;
  return on;
}

MotionSystem makeSystem() {
  motion::MotionConfig config;
  config.gain = trialGain();
  config.autoGetUp = false;
  return trial::loadMotionSystem(config);
}

// The torso centre projected to the ground is what the world model's pose tracks.
Eigen::Vector2d groundPosition(const sim::AgentTruth& t) {
  return {t.torsoPosition.x(), t.torsoPosition.y()};
}

void send(sim::Simulation& sim, sim::AgentId a, const motion::MotionOutput& out) {
  protocol::Action action;
  for (std::size_t i = 0; i < robot::kHingeCount; ++i)
    action.jointVelocities[i] = out.velocity[i];
  sim.setJointVelocities(a, action);
}

void BM_SmallRequest(benchmark::State& state) {
  const WalkRequest walk{static_cast<double>(state.range(0)) / 1000,
                         static_cast<double>(state.range(1)) / 1000, 0};
  Eigen::Vector2d speed = Eigen::Vector2d::Zero();
  double yawRate = 0;
  bool fell = false;
  for (auto _ : state) {
    sim::Simulation sim(sim::SimConfig{.seed = 1});
    const auto a = sim.addAgent(0);
    sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
    sim.beam(a, -3, 0, 0);
    auto motion = makeSystem();
    MotionRequest req;
    Eigen::Vector2d p0 = Eigen::Vector2d::Zero();
    double yaw0 = 0;
    for (int c = 0; c < 400; ++c) {
      const auto in = inputFrom(sim.perceive(a), c * kCycle);
      if (c == 100) {
        req.kind = MotionRequest::Kind::kWalk;
        req.walk = walk;
      }
      if (c == 200) {
        p0 = groundPosition(sim.truth(a));
        yaw0 = yawOf(sim.truth(a));
      }
      send(sim, a, motion.step(in, req));
      sim.step();
      if (sim.truth(a).torsoPosition.z() < 0.22) fell = true;
    }
    const auto t = sim.truth(a);
    speed = Eigen::Rotation2Dd(-yaw0) * (groundPosition(t) - p0) / 4.0;
    yawRate = robot::radToDeg(std::remainder(yawOf(t) - yaw0, 2 * robot::kPi)) / 4.0;
  }
  state.counters["vx_m_s"] = speed.x();
  state.counters["vy_m_s"] = speed.y();
  state.counters["yaw_deg_s"] = yawRate;
  state.counters["fell"] = fell;
}
BENCHMARK(BM_SmallRequest)
    ->ArgNames({"vx_mm_s", "vy_mm_s"})
    ->Args({0, 0})
    ->Args({10, 0})
    ->Args({20, 0})
    ->Args({40, 0})
    ->Args({80, 0})
    ->Args({-20, 0})
    ->Args({-40, 0})
    ->Args({0, 20})
    ->Args({0, 40})
    ->Args({0, -40})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

struct ApproachResult {
  double error = 0;       // m, 3 s after the stop
  double arriveTime = 0;  // s from the goal being set to the stop
  bool arrived = false;
  bool fell = false;
};

ApproachResult approach(int dir, std::uint64_t seed) {
  sim::Simulation sim(sim::SimConfig{.seed = seed});
  const auto a = sim.addAgent(0);
  sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
  const double yawDeg = static_cast<double>(seed % 7) * 40 - 120;
  sim.beam(a, -3, 0, yawDeg);
  auto motion = makeSystem();
  MotionRequest req;
  ApproachResult r;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double goalYaw = 0;
  constexpr int kStand = 100, kMax = 100 + 15 * 50;
  int stopCycle = -1;
  for (int c = 0; c < kMax; ++c) {
    const auto in = inputFrom(sim.perceive(a), c * kCycle);
    const auto truth = sim.truth(a);
    if (c == kStand) {
      const Eigen::Vector2d local = std::array<Eigen::Vector2d, 5>{
          Eigen::Vector2d(0.1, 0), Eigen::Vector2d(0, 0.1), Eigen::Vector2d(-0.1, 0),
          Eigen::Vector2d(0, -0.1), Eigen::Vector2d(0.07, 0.07)}[static_cast<std::size_t>(dir)];
      goalYaw = yawOf(truth);
      goal = groundPosition(truth) + Eigen::Rotation2Dd(goalYaw) * local;
    }
    if (c >= kStand && stopCycle < 0) {
      const Eigen::Vector2d offset = Eigen::Rotation2Dd(-yawOf(truth)) * (goal - groundPosition(truth));
      const double headingError = std::remainder(goalYaw - yawOf(truth), 2 * robot::kPi);
      if (offset.norm() <= 0.02) {
        stopCycle = c;
        r.arrived = true;
        r.arriveTime = (c - kStand) * kCycle;
        req = MotionRequest{};  // stand
      } else {
        req.kind = MotionRequest::Kind::kWalk;
        req.walk = motion::fineStepRequest(offset, headingError);
      }
    }
    send(sim, a, motion.step(in, req));
    sim.step();
    if (sim.truth(a).torsoPosition.z() < 0.22) r.fell = true;
    if (stopCycle >= 0 && c - stopCycle >= 150) break;
  }
  r.error = (goal - groundPosition(sim.truth(a))).norm();
  if (traceOn()) {
    // Where the robot ended, in the goal's frame (x forward, y left).
    const Eigen::Vector2d end = Eigen::Rotation2Dd(-goalYaw) * (groundPosition(sim.truth(a)) - goal);
    std::fprintf(stderr, "dir %d seed %llu: %s after %.2f s, error %.3f m (at %+.3f, %+.3f)%s\n", dir,
                 static_cast<unsigned long long>(seed), r.arrived ? "stopped" : "NOT arrived", r.arriveTime,
                 r.error, end.x(), end.y(), r.fell ? " FELL" : "");
  }
  return r;
}

void BM_FineApproach(benchmark::State& state) {
  const int dir = static_cast<int>(state.range(0));
  const int runs = static_cast<int>(state.range(1));
  double sum = 0, worst = 0, time = 0, worstTime = 0;
  int within = 0, arrived = 0, falls = 0;
  for (auto _ : state) {
    for (int i = 0; i < runs; ++i) {
      const auto r = approach(dir, static_cast<std::uint64_t>(i + 1));
      sum += r.error;
      worst = std::max(worst, r.error);
      if (r.error <= 0.03 && !r.fell) ++within;
      if (r.fell) ++falls;
      if (!r.arrived) continue;
      ++arrived;
      time += r.arriveTime;
      worstTime = std::max(worstTime, r.arriveTime);
    }
  }
  state.counters["within_3cm"] = within;
  state.counters["runs"] = runs;
  state.counters["arrived"] = arrived;
  state.counters["falls"] = falls;
  state.counters["mean_error_m"] = sum / runs;
  state.counters["worst_error_m"] = worst;
  state.counters["mean_time_s"] = arrived > 0 ? time / arrived : 0;
  state.counters["worst_time_s"] = worstTime;
}
BENCHMARK(BM_FineApproach)
    ->ArgNames({"dir", "runs"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {10}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
