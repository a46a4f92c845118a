#include <gtest/gtest.h>

#include "roost/sim/rng.hpp"
#include "roost/sim/simulation.hpp"

namespace roost::sim {
namespace {

// Agents may send anything: random full-speed joint commands for 20 s on two robots next to each other and
// the ball must leave the world finite and bounded, the robots on or above the ground.
TEST(Stress, RandomFullSpeedCommandsKeepTheWorldFinite) {
  Simulation sim(SimConfig{.seed = 4});
  const AgentId a = sim.addAgent(0), b = sim.addAgent(3);
  sim.setTeam(a, 1, protocol::Side::kLeft, "A");
  sim.setTeam(b, 2, protocol::Side::kLeft, "A");
  sim.beam(a, -0.5, 0, 0);
  sim.beam(b, -0.5, 0.35, 0);
  sim.setBall({-0.2, 0.1, 0.042});
  Rng rng(17);
  for (int c = 0; c < 1000; ++c) {
    if (c % 10 == 0) {
      for (AgentId id : {a, b}) {
        for (std::size_t j = 0; j < robot::kHingeCount; ++j) {
          sim.setJointVelocity(id, robot::jointAt(j), rng.uniform(-20, 20));
        }
      }
    }
    sim.step();
    for (AgentId id : {a, b}) {
      const protocol::Perception p = sim.perceive(id);
      ASSERT_TRUE(p.acceleration->allFinite()) << c;
      for (std::size_t i = 0; i < robot::kBodyPartCount; ++i) {
        const Eigen::Vector3d pos = sim.partPose(id, robot::bodyPartAt(i)).translation();
        ASSERT_TRUE(pos.allFinite()) << c;
        ASSERT_LT(pos.norm(), 5) << c;
        ASSERT_GT(pos.z(), -0.05) << c << " " << robot::bodyPartName(robot::bodyPartAt(i));
      }
      for (std::size_t j = 0; j < robot::kHingeCount; ++j) {
        const robot::HingeSpec* h = robot::BodyModel::forType(id == a ? 0 : 3).hinge(robot::jointAt(j));
        const double q = sim.jointAngles(id)[j];
        ASSERT_GT(q, h->minAngle - 0.2) << robot::kJoints[j].perceptor;
        ASSERT_LT(q, h->maxAngle + 0.2) << robot::kJoints[j].perceptor;
      }
    }
    ASSERT_TRUE(sim.ballPosition().allFinite());
  }
}

}  // namespace
}  // namespace roost::sim
