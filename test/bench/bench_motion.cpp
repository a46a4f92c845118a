// Cost of one motion cycle: MotionSystem::step while standing, walking (gait + balance + blending) and
// running a script, and the pieces alone. Target: <= 5 us median per MotionSystem::step.
// Run: build/bin/bench_motion --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
//
// BM_SimWalk (only when the simulator library is built) is one 2 s stand + 10 s walk of a Nao driven by
// MotionSystem in the in-process simulation; its counters are what the walk achieved (forward and
// sideways m/s, turn deg/s, fell, cycles with a self-collision), so the gait trials in docs/motion.md can be
// reproduced: build/bin/bench_motion --benchmark_filter=SimWalk

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "roost/motion/gait_loader.hpp"
#include "roost/motion/joint_controller.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/motion/posture.hpp"

#if __has_include("roost/sim/simulation.hpp")
#include "roost/sim/simulation.hpp"
#define ROOST_BENCH_HAVE_SIM 1
#endif

namespace {

using namespace roost::motion;

MotionSystem makeSystem() {
  std::vector<std::string> errors;
  return MotionSystem::fromConf(std::filesystem::path(ROOST_SOURCE_DIR) / "conf", MotionConfig{}, errors);
}

// Feeds the system its own targets back as measured angles (a perfect plant), cycle after cycle.
void runCycles(benchmark::State& state, MotionRequest request) {
  auto motion = makeSystem();
  MotionInput in;
  in.angles = standPosture();
  in.gyroDegPerSec = {3, -2, 1};
  for (auto _ : state) {
    in.time += 0.02;
    const auto& out = motion.step(in, request);
    benchmark::DoNotOptimize(out.velocity.data());
    in.angles = out.targets;
    if (request.kind == MotionRequest::Kind::kScript && !motion.scriptRunning()) ++request.scriptRun;
  }
}

void BM_MotionStepStand(benchmark::State& state) {
  runCycles(state, MotionRequest{});
}

void BM_MotionStepWalk(benchmark::State& state) {
  MotionRequest r;
  r.kind = MotionRequest::Kind::kWalk;
  r.walk = {0.25, 0.05, 0.4};
  r.head = std::array{0.3, -0.2};
  runCycles(state, r);
}

void BM_MotionStepScript(benchmark::State& state) {
  MotionRequest r;
  r.kind = MotionRequest::Kind::kScript;
  r.script = "kick_left";
  runCycles(state, r);
}

void BM_JointController(benchmark::State& state) {
  JointController c;
  roost::robot::JointArray angles = zeroPosture();
  const auto& targets = standPosture();
  for (auto _ : state) {
    const auto out = c.step(angles, targets);
    benchmark::DoNotOptimize(out.velocity.data());
    angles[0] += 1e-9;
  }
}

void BM_EvaluateGait(benchmark::State& state) {
  const auto gait = loadGaitFile(std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "gaits" / "omni.xml");
  roost::robot::JointArray out{};
  double t = 0;
  for (auto _ : state) {
    evaluateGait(gait, t, {0.8, 0.3, -0.5}, 1.0, out);
    benchmark::DoNotOptimize(out.data());
    t += 0.02;
  }
}

#ifdef ROOST_BENCH_HAVE_SIM
// args: vx (mm/s), vy (mm/s), omega (mrad/s), seed.
void BM_SimWalk(benchmark::State& state) {
  const WalkRequest walk{state.range(0) / 1000.0, state.range(1) / 1000.0, state.range(2) / 1000.0};
  double vx = 0, vy = 0, turn = 0, fell = 0, selfHits = 0;
  for (auto _ : state) {
    roost::sim::Simulation sim(roost::sim::SimConfig{.seed = static_cast<std::uint64_t>(state.range(3))});
    const auto agent = sim.addAgent(0);
    sim.setTeam(agent, 1, roost::protocol::Side::kLeft, "Roost");
    sim.beam(agent, -3, 0, 0);
    auto motion = makeSystem();
    MotionRequest request;
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    double yaw = 0, lastYaw = 0;
    fell = selfHits = 0;
    constexpr int kStandCycles = 100, kWalkCycles = 500;
    for (int c = 0; c < kStandCycles + kWalkCycles; ++c) {
      const auto p = sim.perceive(agent);
      MotionInput in;
      in.time = p.time.value_or(c * 0.02);
      for (std::size_t i = 0; i < roost::robot::kHingeCount; ++i) {
        in.angles[i] = roost::robot::degToRad(p.jointAnglesDeg[i].value_or(0));
      }
      if (p.gyroDegPerSec) in.gyroDegPerSec = *p.gyroDegPerSec;
      if (p.acceleration) in.acc = *p.acceleration;
      if (c == kStandCycles) {
        start = sim.truth(agent).torsoPosition;
        request.kind = MotionRequest::Kind::kWalk;
        request.walk = walk;
      }
      const auto& out = motion.step(in, request);
      roost::protocol::Action action;
      for (std::size_t i = 0; i < roost::robot::kHingeCount; ++i)
        action.jointVelocities[i] = out.velocity[i];
      sim.setJointVelocities(agent, action);
      sim.step();
      const auto truth = sim.truth(agent);
      const Eigen::Vector3d forward = truth.torsoOrientation * Eigen::Vector3d::UnitY();
      const double y = std::atan2(forward.y(), forward.x());
      if (c > kStandCycles) {
        yaw += std::remainder(y - lastYaw, 2 * roost::robot::kPi);
        if (!sim.selfCollisions(agent).empty()) ++selfHits;
      }
      lastYaw = y;
      if (truth.torsoPosition.z() < 0.22) fell = 1;
    }
    // Field frame: the robot was beamed facing +x, so field x is forward and field y is to its left.
    const Eigen::Vector3d moved = sim.truth(agent).torsoPosition - start;
    vx = moved.x() / (kWalkCycles * 0.02);
    vy = moved.y() / (kWalkCycles * 0.02);
    turn = roost::robot::radToDeg(yaw) / (kWalkCycles * 0.02);
  }
  state.counters["vx_m_s"] = vx;
  state.counters["vy_m_s"] = vy;
  state.counters["turn_deg_s"] = turn;
  state.counters["fell"] = fell;
  state.counters["self_collision_cycles"] = selfHits;
}
BENCHMARK(BM_SimWalk)
    ->ArgNames({"vx_mm_s", "vy_mm_s", "omega_mrad_s", "seed"})
    ->Args({0, 0, 0, 1})
    ->Args({300, 0, 0, 1})
    ->Args({300, 0, 0, 2})
    ->Args({300, 0, 0, 3})
    ->Args({-300, 0, 0, 1})
    ->Args({0, 160, 0, 1})
    ->Args({0, -160, 0, 1})
    ->Args({0, 0, 900, 1})
    ->Args({0, 0, -900, 1})
    ->Args({300, 0, 150, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
#endif

BENCHMARK(BM_MotionStepStand);
BENCHMARK(BM_MotionStepWalk);
BENCHMARK(BM_MotionStepScript);
BENCHMARK(BM_JointController);
BENCHMARK(BM_EvaluateGait);

}  // namespace

BENCHMARK_MAIN();
