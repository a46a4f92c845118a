// Simulation speed: simulated seconds per second (of process CPU time, so that a loaded machine does not
// distort it; the Time column is wall time) for one Nao in-process holding a posture, beside the
// bare ODE floor (collision and dWorldStep only, on the same world). Figures: docs/performance.md "## sim".

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "roost/protocol/perception_codec.hpp"
#include "roost/sim/referee.hpp"
#include "roost/sim/simulation.hpp"

namespace {

using roost::sim::AgentId;
using roost::sim::Simulation;

// A crouch held with the agent's joint controller v = gamma * (target - angle).
roost::robot::JointArray crouch() {
  using roost::robot::JointId;
  roost::robot::JointArray q{};
  for (JointId j : {JointId::kLLeg3, JointId::kRLeg3, JointId::kLLeg5, JointId::kRLeg5}) {
    q[roost::robot::index(j)] = roost::robot::degToRad(20);
  }
  for (JointId j : {JointId::kLLeg4, JointId::kRLeg4})
    q[roost::robot::index(j)] = roost::robot::degToRad(-40);
  for (JointId j : {JointId::kLArm1, JointId::kRArm1})
    q[roost::robot::index(j)] = roost::robot::degToRad(-80);
  return q;
}

void hold(Simulation& sim, AgentId a, const roost::robot::JointArray& target) {
  const roost::robot::JointArray q = sim.jointAngles(a);
  roost::protocol::Action action;
  for (std::size_t i = 0; i < roost::robot::kHingeCount; ++i)
    action.jointVelocities[i] = 10 * (target[i] - q[i]);
  sim.setJointVelocities(a, action);
}

std::vector<AgentId> standingRobots(Simulation& sim, int count) {
  std::vector<AgentId> ids;
  for (int i = 0; i < count; ++i) {
    const AgentId a = sim.addAgent(0);
    sim.setTeam(a, i % 11 + 1, i < 11 ? roost::protocol::Side::kLeft : roost::protocol::Side::kRight,
                i < 11 ? "A" : "B");
    sim.beam(a, -1.0 - 1.2 * (i % 11), -6 + 1.2 * (i % 11), 0);
    ids.push_back(a);
  }
  const auto target = crouch();
  for (int c = 0; c < 100; ++c) {  // settle into the posture first
    for (AgentId a : ids)
      hold(sim, a, target);
    sim.step();
  }
  return ids;
}

void setRate(benchmark::State& state) {
  state.counters["sim_s_per_cpu_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 0.02, benchmark::Counter::kIsRate);
}

// Args: robots, ODE island threads.
// Everything a cycle does in-process: controller, motors, drag, collision, dWorldStep, perception.
void BM_SimCycle(benchmark::State& state) {
  Simulation sim(roost::sim::SimConfig{.threads = static_cast<unsigned>(state.range(1))});
  const auto ids = standingRobots(sim, static_cast<int>(state.range(0)));
  const auto target = crouch();
  for (auto _ : state) {
    for (AgentId a : ids)
      hold(sim, a, target);
    sim.step();
    for (AgentId a : ids)
      benchmark::DoNotOptimize(sim.perceive(a));
  }
  setRate(state);
}
BENCHMARK(BM_SimCycle)
    ->ArgNames({"robots", "threads"})
    ->Args({1, 1})
    ->Args({22, 1})
    ->Args({22, 2})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

// The referee's share of a server cycle with 22 robots in PlayOn: fouls (FoulJudge) and self-collision
// checks of every robot, clearing, ball rules. Arg: 1 with the self-collision check, 0 without.
void BM_RefereeUpdate22(benchmark::State& state) {
  Simulation sim;
  standingRobots(sim, 22);
  roost::sim::RefereeConfig config;
  config.foulOnSelfCollision = state.range(0) != 0;
  roost::sim::Referee referee(sim, config);
  referee.setPlayMode(roost::protocol::PlayMode::kPlayOn);
  for (auto _ : state)
    referee.update();
}
BENCHMARK(BM_RefereeUpdate22)
    ->ArgNames({"self_collisions"})
    ->Arg(0)
    ->Arg(1)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);

// The floor: only collision detection and dWorldStep on the same world.
void BM_OdeFloor(benchmark::State& state) {
  Simulation sim(roost::sim::SimConfig{.threads = static_cast<unsigned>(state.range(1))});
  standingRobots(sim, static_cast<int>(state.range(0)));
  for (auto _ : state)
    sim.stepPhysicsOnly();
  setRate(state);
}
BENCHMARK(BM_OdeFloor)
    ->ArgNames({"robots", "threads"})
    ->Args({1, 1})
    ->Args({22, 1})
    ->Args({22, 2})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

// The parts of a cycle beyond the floor, one robot: perception (See on every third call) and the controller.
void BM_Perceive(benchmark::State& state) {
  Simulation sim;
  const auto ids = standingRobots(sim, 1);
  for (auto _ : state)
    benchmark::DoNotOptimize(sim.perceive(ids[0]));
}
BENCHMARK(BM_Perceive)->Unit(benchmark::kMicrosecond);

// What roost-server's perception costs a 22-robot cycle, all 22 perceptions (CPU time): see:1 a cycle with
// See (every third), see:0 one without. The ball is set each time, as a step would, so that what the
// cameras could see is gathered anew every cycle; gather:1 sets it before each perception, so that it is
// gathered for every observer (as before session 5).
void BM_Perceive22(benchmark::State& state) {
  Simulation sim(roost::sim::SimConfig{.visionInterval = state.range(0) != 0 ? 1 : 0});
  const bool perObserver = state.range(1) != 0;
  const auto ids = standingRobots(sim, 22);
  for (auto _ : state) {
    sim.setBall(sim.ballPosition());
    for (AgentId a : ids) {
      if (perObserver) sim.setBall(sim.ballPosition());
      benchmark::DoNotOptimize(sim.perceive(a));
    }
  }
}
BENCHMARK(BM_Perceive22)
    ->ArgNames({"see", "gather"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);

// What roost-server does for each agent after a step, perception and the S-expression it sends (CPU time
// of the 22 of one cycle): see:1 a cycle with See, see:0 one without; write:0 perceives only.
void BM_PerceiveWrite22(benchmark::State& state) {
  Simulation sim(roost::sim::SimConfig{.visionInterval = state.range(0) != 0 ? 1 : 0});
  const bool write = state.range(1) != 0;
  const auto ids = standingRobots(sim, 22);
  std::string out;
  std::size_t bytes = 0;
  for (auto _ : state) {
    sim.setBall(sim.ballPosition());
    for (AgentId a : ids) {
      const auto perception = sim.perceive(a);
      if (!write) continue;
      out.clear();
      benchmark::DoNotOptimize(roost::protocol::writePerception(perception, out));
      bytes += out.size();
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_PerceiveWrite22)
    ->ArgNames({"see", "write"})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);

void BM_See(benchmark::State& state) {
  Simulation sim(roost::sim::SimConfig{.visionInterval = 1});
  const auto ids = standingRobots(sim, 1);
  for (auto _ : state)
    benchmark::DoNotOptimize(sim.perceive(ids[0]));
}
BENCHMARK(BM_See)->Unit(benchmark::kMicrosecond);

void BM_Controller(benchmark::State& state) {
  Simulation sim;
  const auto ids = standingRobots(sim, 1);
  const auto target = crouch();
  for (auto _ : state)
    hold(sim, ids[0], target);
}
BENCHMARK(BM_Controller)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
