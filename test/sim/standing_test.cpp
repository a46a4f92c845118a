#include <gtest/gtest.h>

#include <cmath>

#include "roost/sim/simulation.hpp"

namespace roost::sim {
namespace {

using robot::JointId;

// The agent's joint controller: v = gamma * (target - angle), clipped by the simulation to the max speed.
void holdPosture(Simulation& sim, AgentId a, const robot::JointArray& target, double gamma = 10.0) {
  const robot::JointArray q = sim.jointAngles(a);
  protocol::Action action;
  for (std::size_t i = 0; i < robot::kHingeCount; ++i)
    action.jointVelocities[i] = gamma * (target[i] - q[i]);
  sim.setJointVelocities(a, action);
}

AgentId beamedAgent(Simulation& sim) {
  const AgentId a = sim.addAgent(0);
  sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
  EXPECT_TRUE(sim.beam(a, -3, 0, 0));
  return a;
}

TEST(Standing, ZeroPostureStandsForTenSeconds) {
  Simulation sim(SimConfig{.seed = 7});
  const AgentId a = beamedAgent(sim);
  const robot::JointArray zero{};
  double minZ = 1, maxZ = 0;
  for (int cycle = 0; cycle < 500; ++cycle) {
    holdPosture(sim, a, zero);
    sim.step();
    const double z = sim.truth(a).torsoPosition.z();
    if (cycle > 25) {
      minZ = std::min(minZ, z);
      maxZ = std::max(maxZ, z);
    }
  }
  EXPECT_NEAR(minZ, 0.385, 0.01);
  EXPECT_NEAR(maxZ, 0.385, 0.01);
  // Upright: the torso's z axis still points up.
  const Eigen::Vector3d up = sim.truth(a).torsoOrientation * Eigen::Vector3d::UnitZ();
  EXPECT_GT(up.z(), 0.99);
  // Still near where it was beamed (noise is at most 5 cm).
  const Eigen::Vector3d p = sim.truth(a).torsoPosition;
  EXPECT_NEAR(p.x(), -3, 0.1);
  EXPECT_NEAR(p.y(), 0, 0.1);
}

TEST(Standing, CommandedCrouchIsReachedAndHeld) {
  Simulation sim(SimConfig{.seed = 3});
  const AgentId a = beamedAgent(sim);
  robot::JointArray target{};
  for (JointId j : {JointId::kLLeg3, JointId::kRLeg3, JointId::kLLeg5, JointId::kRLeg5}) {
    target[robot::index(j)] = robot::degToRad(20);
  }
  for (JointId j : {JointId::kLLeg4, JointId::kRLeg4})
    target[robot::index(j)] = robot::degToRad(-40);
  for (int cycle = 0; cycle < 500; ++cycle) {
    holdPosture(sim, a, target);
    sim.step();
  }
  const protocol::Perception p = sim.perceive(a);
  for (std::size_t i = 0; i < robot::kHingeCount; ++i) {
    ASSERT_TRUE(p.jointAnglesDeg[i]);
    EXPECT_NEAR(*p.jointAnglesDeg[i], robot::radToDeg(target[i]), 2.0) << robot::kJoints[i].perceptor;
  }
  const Eigen::Vector3d up = sim.truth(a).torsoOrientation * Eigen::Vector3d::UnitZ();
  EXPECT_GT(up.z(), 0.99);
  EXPECT_GT(sim.truth(a).torsoPosition.z(), 0.35);
  EXPECT_LT(sim.truth(a).torsoPosition.z(), 0.385);
}

}  // namespace
}  // namespace roost::sim
