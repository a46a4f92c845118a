// The first loop, end to end: roost-server in sync mode with one real roost-agent that connects, beams
// and holds its standing posture for 10 simulated seconds.
#include <cmath>
#include <fstream>
#include <iterator>

#include "match_fixture.hpp"
#include "roost/motion/posture.hpp"
#include "roost/robot/joints.hpp"

namespace roost::test {
namespace {

using StandTest = MatchFixture;

TEST_F(StandTest, AgentBeamsAndHoldsItsPostureForTenSeconds) {
  startServer({"--sync", "--stop-after", "10", "--log-joints", "--seed", "7"});
  auto& agent = startAgent("Roost", 1);
  ASSERT_EQ(waitForServer(), 0);
  const auto agentStatus = agent.wait(std::chrono::seconds(30));
  ASSERT_TRUE(agentStatus) << "the agent did not exit after the server stopped";
  EXPECT_EQ(*agentStatus, 0);

  const auto cycles = readLog();
  ASSERT_EQ(cycles.size(), 500u);  // 10 s of 20 ms cycles
  const auto& target = motion::standPosture();
  int withAgent = 0;
  int tracked = 0;
  const double start = cycles.front()["t"].get<double>();
  for (const auto& cycle : cycles) {
    ASSERT_TRUE(cycle.contains("mode") && cycle.contains("ball") && cycle.contains("score"));
    if (cycle["agents"].empty()) continue;
    ++withAgent;
    const auto& a = cycle["agents"][0];
    EXPECT_EQ(a["team"], "left");
    EXPECT_EQ(a["unum"], 1);
    const double z = a["pos"][2].get<double>();
    EXPECT_GT(z, 0.35) << "torso too low at t = " << cycle["t"];
    // Once beamed (x = -14 from conf/agent.xml, +-0.05 m of noise) it stays there.
    if (cycle["t"].get<double>() - start > 1.0) {
      EXPECT_NEAR(a["pos"][0].get<double>(), -14.0, 0.15);
      EXPECT_NEAR(a["pos"][1].get<double>(), 0.0, 0.15);
      ++tracked;
      // The arms and legs hold the standing posture; the head (hj1, hj2) belongs to the head behavior of
      // the player's tree (tracking the ball or looking around), so it is not part of the posture.
      for (std::size_t j = robot::index(robot::JointId::kLArm1); j < robot::kHingeCount; ++j) {
        const std::string name(robot::kJoints[j].perceptor);
        ASSERT_TRUE(a["joints"].contains(name)) << name;
        EXPECT_NEAR(a["joints"][name].get<double>(), robot::radToDeg(target[j]), 2.0)
            << name << " at t = " << cycle["t"];
      }
    }
  }
  EXPECT_GE(withAgent, 495);
  EXPECT_GE(tracked, 440);
}

TEST_F(StandTest, SameSeedSameAgentGivesTheSameLog) {
  std::vector<std::string> logs;
  for (int run = 0; run < 2; ++run) {
    startServer({"--sync", "--stop-after", "3", "--seed", "11"});
    auto& agent = startAgent("Roost", 4);
    ASSERT_EQ(waitForServer(), 0);
    ASSERT_TRUE(agent.wait(std::chrono::seconds(30)));
    std::ifstream in(logPath_);
    logs.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    agents_.clear();
  }
  ASSERT_FALSE(logs[0].empty());
  EXPECT_EQ(logs[0], logs[1]);
}

}  // namespace
}  // namespace roost::test
