#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "roost/sim/simulation.hpp"

namespace roost::sim {
namespace {

constexpr int kCycles = 300;

struct Outcome {
  Eigen::Vector3d torso = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d ball = Eigen::Vector3d::Zero();
  std::size_t selfCollisions = 0;  // summed over the cycles (the query collides in the calling thread)
};

// Two robots waving their joints (each seed its own pattern) and a rolling ball: contacts, motors and
// several islands, so that every part of the stepper runs.
std::unique_ptr<Simulation> makeScene(std::uint64_t seed, unsigned threads = 1) {
  SimConfig config;
  config.seed = seed;
  config.threads = threads;
  auto sim = std::make_unique<Simulation>(config);
  const AgentId a = sim->addAgent(0);
  sim->setTeam(a, 1, protocol::Side::kLeft, "A");
  EXPECT_TRUE(sim->beam(a, -3, 0, 0));
  const AgentId b = sim->addAgent(static_cast<int>(seed % 5));
  sim->setTeam(b, 1, protocol::Side::kRight, "B");
  EXPECT_TRUE(sim->beam(b, -3, 1, 0));
  sim->setBall({0, 0, 0.2}, {1.0 + 0.1 * static_cast<double>(seed), 0.5, 0});
  return sim;
}

Outcome run(Simulation& sim, std::uint64_t seed) {
  const std::vector<AgentId> ids = sim.agents();
  std::size_t selfCollisions = 0;
  for (int c = 0; c < kCycles; ++c) {
    for (std::size_t i = 0; i < robot::kHingeCount; ++i) {
      const double phase = static_cast<double>(seed + i) + 0.1 * c;
      for (AgentId id : ids)
        sim.setJointVelocity(id, robot::jointAt(i), 2.0 * std::sin(phase + static_cast<double>(id)));
    }
    sim.step();
    for (AgentId id : ids)
      selfCollisions += sim.selfCollisions(id).size();
  }
  const AgentTruth truth = sim.truth(ids.front());
  return {truth.torsoPosition, truth.torsoOrientation, sim.ballPosition(), selfCollisions};
}

void expectSame(const Outcome& got, const Outcome& want) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(got.torso[k], want.torso[k], 1e-9) << k;
    EXPECT_NEAR(got.ball[k], want.ball[k], 1e-9) << k;
  }
  EXPECT_NEAR(got.orientation.angularDistance(want.orientation), 0, 1e-9);
  EXPECT_EQ(got.selfCollisions, want.selfCollisions);
}

TEST(SimulationThreads, TwoSimulationsInTwoThreadsMatchTheSameRunAlone) {
  const std::uint64_t seeds[2] = {3, 8};
  Outcome alone[2];
  for (int k = 0; k < 2; ++k)
    alone[k] = run(*makeScene(seeds[k]), seeds[k]);
  ASSERT_GT((alone[0].torso - alone[1].torso).norm(), 1e-6) << "the two scenes should differ";

  for (int repeat = 0; repeat < 4; ++repeat) {
    Outcome together[2];
    // One simulation is built here and stepped in the worker, the other is built in its worker: a
    // Simulation may be created in one thread and driven from another.
    std::unique_ptr<Simulation> builtHere = makeScene(seeds[0]);
    std::thread first([&] { together[0] = run(*builtHere, seeds[0]); });
    std::thread second([&] { together[1] = run(*makeScene(seeds[1]), seeds[1]); });
    first.join();
    second.join();
    builtHere.reset();
    for (int k = 0; k < 2; ++k) {
      SCOPED_TRACE(testing::Message() << "repeat " << repeat << " seed " << seeds[k]);
      expectSame(together[k], alone[k]);
    }
  }
}

TEST(SimulationThreads, SameSeedInTwoThreadsGivesTheSameState) {
  Outcome together[2];
  std::thread first([&] { together[0] = run(*makeScene(5), 5); });
  std::thread second([&] { together[1] = run(*makeScene(5), 5); });
  first.join();
  second.join();
  expectSame(together[0], together[1]);
  expectSame(together[0], run(*makeScene(5), 5));
}

// Two worlds with island threads (each its own pool) stepped at once in two threads give what each gives
// stepped alone in one thread (island_threads_test.cpp proves the bits for 22 robots).
TEST(SimulationThreads, TwoPooledSimulationsInTwoThreadsMatchOneThreadAlone) {
  Outcome together[2];
  std::thread first([&] { together[0] = run(*makeScene(3, 2), 3); });
  std::thread second([&] { together[1] = run(*makeScene(8, 2), 8); });
  first.join();
  second.join();
  expectSame(together[0], run(*makeScene(3), 3));
  expectSame(together[1], run(*makeScene(8), 8));
}

}  // namespace
}  // namespace roost::sim
