// Cost of one motion cycle: MotionSystem::step while standing, walking (gait + balance + blending) and
// running a script, and the pieces alone. Target: <= 5 us median per MotionSystem::step.
// Run: build/bin/bench_motion --benchmark_repetitions=10 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "roost/motion/gait_loader.hpp"
#include "roost/motion/joint_controller.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/motion/posture.hpp"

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

BENCHMARK(BM_MotionStepStand);
BENCHMARK(BM_MotionStepWalk);
BENCHMARK(BM_MotionStepScript);
BENCHMARK(BM_JointController);
BENCHMARK(BM_EvaluateGait);

}  // namespace

BENCHMARK_MAIN();
