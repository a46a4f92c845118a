#include <gtest/gtest.h>

#include "roost/sim/simulation.hpp"

namespace roost::sim {
namespace {

using protocol::Side;

TEST(Hear, SayIsHeardAfterTheNextStepWithDirectionAndQuota) {
  Simulation sim(SimConfig{.beamNoise = false});
  const AgentId a = sim.addAgent(0), mate = sim.addAgent(0), mate2 = sim.addAgent(0), opp = sim.addAgent(0);
  sim.setTeam(a, 1, Side::kLeft, "A");
  sim.setTeam(mate, 2, Side::kLeft, "A");
  sim.setTeam(mate2, 3, Side::kLeft, "A");
  sim.setTeam(opp, 1, Side::kRight, "B");
  sim.beam(a, -5, 0, 0);     // facing +x
  sim.beam(mate, -5, 3, 0);  // 3 m to a's left
  sim.beam(mate2, -8, 0, 0);
  sim.beam(opp, -5, 0, 0);  // at (5, 0), straight ahead of a
  sim.game().gameTime = 12.3;
  EXPECT_TRUE(sim.say(mate, "hello"));
  EXPECT_TRUE(sim.say(mate2, "second"));
  EXPECT_TRUE(sim.say(opp, "theirs"));
  EXPECT_TRUE(sim.say(a, "mine"));
  EXPECT_TRUE(sim.perceive(a).heard.empty());  // not before the step
  sim.step();
  const auto heard = sim.perceive(a).heard;
  ASSERT_EQ(heard.size(), 3u);  // one teammate (the first), one opponent, self
  EXPECT_EQ(heard[0].message, "hello");
  EXPECT_EQ(heard[0].team, "A");
  EXPECT_FALSE(heard[0].self);
  EXPECT_NEAR(heard[0].directionDeg, 90, 1.0);
  EXPECT_NEAR(heard[0].time, 12.3, 1e-9);
  EXPECT_EQ(heard[1].message, "theirs");
  EXPECT_NEAR(heard[1].directionDeg, 0, 1.0);
  EXPECT_EQ(heard[2].message, "mine");
  EXPECT_TRUE(heard[2].self);
  sim.step();
  EXPECT_TRUE(sim.perceive(a).heard.empty());  // heard once
}

TEST(Hear, InvalidMessagesAndTeamlessSpeakersAreDropped) {
  Simulation sim;
  const AgentId a = sim.addAgent(0);
  EXPECT_FALSE(sim.say(a, "ok"));  // no team yet
  sim.setTeam(a, 1, Side::kLeft, "A");
  EXPECT_FALSE(sim.say(a, ""));
  EXPECT_FALSE(sim.say(a, "has space"));
  EXPECT_FALSE(sim.say(a, "(paren"));
  EXPECT_FALSE(sim.say(a, std::string(21, 'x')));
  EXPECT_FALSE(sim.say(a, "tab\there"));
  EXPECT_TRUE(sim.say(a, std::string(20, 'x')));
  EXPECT_TRUE(Simulation::validSayMessage("a~b!1.5,-3"));
}

}  // namespace
}  // namespace roost::sim
