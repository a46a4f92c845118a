#include <gtest/gtest.h>

#include "roost/sim/referee.hpp"
#include "roost/sim/simulation.hpp"

namespace roost::sim {
namespace {

using protocol::Side;

void holdZero(Simulation& sim, AgentId a) {
  const robot::JointArray q = sim.jointAngles(a);
  for (std::size_t i = 0; i < robot::kHingeCount; ++i)
    sim.setJointVelocity(a, robot::jointAt(i), -10 * q[i]);
}

TEST(Match, TwentyTwoRobotsOfMixedTypesStandThroughAKickOff) {
  Simulation sim(SimConfig{.seed = 21, .threads = 2});
  Referee referee(sim);
  std::vector<AgentId> ids;
  for (int i = 0; i < 22; ++i) {
    const AgentId a = sim.addAgent(i % 5);
    const Side side = i < 11 ? Side::kLeft : Side::kRight;
    sim.setTeam(a, i % 11 + 1, side, side == Side::kLeft ? "A" : "B");
    ASSERT_TRUE(sim.beam(a, -1.5 - 1.2 * (i % 11), -6 + 1.2 * (i % 11), 0));
    ids.push_back(a);
  }
  for (int c = 0; c < 250; ++c) {
    if (c == 50) referee.kickOff(Side::kLeft);
    for (AgentId a : ids)
      holdZero(sim, a);
    sim.step();
    referee.update();
  }
  EXPECT_EQ(sim.game().playMode, protocol::PlayMode::kKickOffLeft);  // nobody played the ball
  EXPECT_NEAR(sim.game().gameTime, 200 * 0.02, 1e-9);
  for (AgentId a : ids) {
    const AgentTruth t = sim.truth(a);
    EXPECT_GT(t.torsoPosition.z(), 0.35) << a;
    EXPECT_GT((t.torsoOrientation * Eigen::Vector3d::UnitZ()).z(), 0.99) << a;
    EXPECT_LT(std::abs(t.torsoPosition.x()), 15);
  }
}

TEST(Match, RobotsCollideWithEachOther) {
  Simulation sim(SimConfig{.beamNoise = false});
  const AgentId a = sim.addAgent(0), b = sim.addAgent(0);
  sim.setTeam(a, 1, Side::kLeft, "A");
  sim.setTeam(b, 1, Side::kRight, "B");
  // Face to face, torsos 0.3 m apart: the arms, 0.2 m long pointing forward, meet head on; the robots topple
  // into each other, and their parts must not pass through each other.
  sim.place(a, {0, 0, 0.4}, 0);
  sim.place(b, {0.3, 0, 0.4}, 180);
  double closest = 1;
  for (int c = 0; c < 100; ++c) {
    holdZero(sim, a);
    holdZero(sim, b);
    sim.step();
    closest = std::min(closest, (sim.truth(a).torsoPosition - sim.truth(b).torsoPosition).norm());
  }
  EXPECT_GT(closest, 0.095);  // two 0.1 m deep torso boxes
  EXPECT_LT(closest, 0.3);    // they did touch
}

}  // namespace
}  // namespace roost::sim
