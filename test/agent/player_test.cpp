#include "roost/agent/player.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include "roost/motion/posture.hpp"
#include "roost/protocol/action_codec.hpp"

namespace roost::agent {
namespace {

std::vector<std::string> recordedServerMessages() {
  std::ifstream in(std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/server_to_agent.txt");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

protocol::Action parse(const std::string& text) {
  protocol::Action action;
  const auto report = protocol::parseAction(text, action);
  EXPECT_TRUE(report.ok()) << text;
  EXPECT_TRUE(report.warnings.empty()) << text;
  return action;
}

PlayerOptions options(std::string team, int unum, bool sync, std::optional<int> type = std::nullopt) {
  PlayerOptions o;
  o.team = std::move(team);
  o.unum = unum;
  o.sync = sync;
  o.robotType = type;
  return o;
}

AgentConfig configWithKeeper() {
  AgentConfig config;
  PlayerConfig keeper;
  keeper.unum = 1;
  keeper.robotType = 2;
  keeper.playerClass = "keeper";
  keeper.beamX = -14;
  keeper.beamY = 0.5;
  config.players[1] = keeper;
  return config;
}

TEST(Player, GreetsWithTheConfiguredRobotTypeAndSyn) {
  Player player(options("Roost", 1, true), configWithKeeper());
  const auto greeting = parse(player.greeting());
  ASSERT_TRUE(greeting.scene);
  EXPECT_EQ(greeting.scene->path, "rsg/agent/nao/nao_hetero.rsg");
  EXPECT_EQ(greeting.scene->robotType, 2);
  EXPECT_TRUE(greeting.syn);
  Player overridden(options("Roost", 1, false, 0), configWithKeeper());
  EXPECT_EQ(parse(overridden.greeting()).scene->robotType, 0);
  EXPECT_FALSE(parse(overridden.greeting()).syn);
}

TEST(Player, InitsOnceThenBeamsWhenItKnowsItsSideAndHoldsThePosture) {
  const auto messages = recordedServerMessages();
  ASSERT_GE(messages.size(), 3u);
  Player player(options("UTA", 1, true), configWithKeeper());

  const auto first = parse(player.onMessage(messages[0]));  // no unum/side yet
  ASSERT_TRUE(first.init);
  EXPECT_EQ(first.init->unum, 1);
  EXPECT_EQ(first.init->teamName, "UTA");
  EXPECT_FALSE(first.beam);
  EXPECT_TRUE(first.syn);

  const auto second = parse(player.onMessage(messages[2]));  // GS (unum 1) (team left), BeforeKickOff
  EXPECT_FALSE(second.init);
  ASSERT_TRUE(second.beam);
  EXPECT_DOUBLE_EQ(second.beam->x, -14);
  EXPECT_DOUBLE_EQ(second.beam->y, 0.5);
  // Every joint is commanded toward the standing posture: v = gamma * (target - angle), clipped.
  const auto& angles = player.world().body().joints();
  const auto& target = motion::standPosture();
  for (std::size_t j = 0; j < robot::kHingeCount; ++j) {
    ASSERT_TRUE(second.jointVelocities[j]) << robot::kJoints[j].effector;
    const double v = *second.jointVelocities[j];
    EXPECT_LE(std::abs(v), robot::kJoints[j].maxSpeed + 1e-9);
    const double error = target[j] - angles[j];
    if (std::abs(error) > 1e-3) {
      EXPECT_GT(v * error, 0) << robot::kJoints[j].effector;
    }
  }

  // Still BeforeKickOff: no second beam.
  EXPECT_FALSE(parse(player.onMessage(messages[2])).beam);
}

TEST(Player, BrokenServerMessageIsCountedAndAnsweredWithSynOnly) {
  std::vector<std::string> logged;
  Player player(options("Roost", 3, true), AgentConfig{},
                [&](LogLevel, const std::string& text) { logged.push_back(text); });
  player.onMessage(recordedServerMessages()[0]);
  const std::string reply = player.onMessage("(time (now 12.0)(GS (t 0");
  EXPECT_EQ(reply, "(syn)");
  EXPECT_EQ(player.badMessages(), 1u);
  ASSERT_FALSE(logged.empty());
  EXPECT_NE(logged.back().find("byte"), std::string::npos) << logged.back();
  Player noSync(options("Roost", 3, false), AgentConfig{});
  noSync.onMessage(recordedServerMessages()[0]);
  EXPECT_EQ(noSync.onMessage(")("), "");
}

TEST(Player, EveryRecordedMessageGetsAWellFormedReply) {
  Player player(options("UTA", 1, true), configWithKeeper());
  for (const auto& m : recordedServerMessages()) {
    const auto reply = parse(player.onMessage(m));
    EXPECT_TRUE(reply.syn);
  }
  EXPECT_EQ(player.badMessages(), 0u);
}

}  // namespace
}  // namespace roost::agent
