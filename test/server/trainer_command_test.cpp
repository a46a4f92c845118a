#include "roost/server/trainer_command.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace roost::server {
namespace {

using ::testing::HasSubstr;

TEST(TrainerCommand, ParsesEveryCommandInOneMessage) {
  const auto m = parseTrainerMessage(
      "(playMode PlayOn)(kickOff Right) (dropBall)(ball (pos 1 2 0.042) (vel -1 0 2.5e-1))"
      "(agent (unum 7) (team Left) (move -3 4 0.4 45))(agent (unum 2)(team Right)(pos 1 1 0.5))"
      "(reqfullstate)(killsim)");
  ASSERT_TRUE(m.errors.empty()) << m.errors.front();
  ASSERT_EQ(m.commands.size(), 8u);
  EXPECT_EQ(std::get<SetPlayModeCommand>(m.commands[0]).mode, protocol::PlayMode::kPlayOn);
  EXPECT_EQ(std::get<KickOffCommand>(m.commands[1]).side, protocol::Side::kRight);
  EXPECT_TRUE(std::holds_alternative<DropBallCommand>(m.commands[2]));
  const auto& ball = std::get<BallCommand>(m.commands[3]);
  ASSERT_TRUE(ball.pos && ball.vel);
  EXPECT_EQ(*ball.pos, Eigen::Vector3d(1, 2, 0.042));
  EXPECT_EQ(*ball.vel, Eigen::Vector3d(-1, 0, 0.25));
  const auto& move = std::get<AgentCommand>(m.commands[4]);
  EXPECT_EQ(move.unum, 7);
  EXPECT_EQ(move.side, protocol::Side::kLeft);
  EXPECT_EQ(*move.pos, Eigen::Vector3d(-3, 4, 0.4));
  EXPECT_EQ(*move.yawDeg, 45);
  const auto& pos = std::get<AgentCommand>(m.commands[5]);
  EXPECT_EQ(pos.side, protocol::Side::kRight);
  EXPECT_FALSE(pos.yawDeg);
  EXPECT_TRUE(std::holds_alternative<RequestFullStateCommand>(m.commands[6]));
  EXPECT_TRUE(std::holds_alternative<KillSimCommand>(m.commands[7]));
}

TEST(TrainerCommand, BadCommandsAreReportedWithTheirOffsetAndTheRestStillCounts) {
  const auto m = parseTrainerMessage("(playMode Nonsense)(kickOff)(ball (pos 1 nan 0))(playMode PlayOn)(x)");
  ASSERT_EQ(m.commands.size(), 1u);
  EXPECT_EQ(std::get<SetPlayModeCommand>(m.commands[0]).mode, protocol::PlayMode::kPlayOn);
  ASSERT_EQ(m.errors.size(), 4u);
  EXPECT_THAT(m.errors[0], HasSubstr("byte 10: (playMode Nonsense): unknown play mode 'Nonsense'"));
  EXPECT_THAT(m.errors[1], HasSubstr("byte 19: (kickOff)"));
  EXPECT_THAT(m.errors[2], HasSubstr("byte 41"));
  EXPECT_THAT(m.errors[2], HasSubstr("'nan' is not a finite number"));
  EXPECT_THAT(m.errors[3], HasSubstr("unknown or unsupported trainer command 'x'"));
}

TEST(TrainerCommand, AgentNeedsUnumAndTeam) {
  auto m = parseTrainerMessage("(agent (unum 3) (pos 1 2 3))");
  ASSERT_EQ(m.errors.size(), 1u);
  EXPECT_THAT(m.errors[0], HasSubstr("needs (unum N) and (team Left|Right)"));
  m = parseTrainerMessage("(agent (unum 3) (team Middle))");
  ASSERT_EQ(m.errors.size(), 1u);
  EXPECT_THAT(m.errors[0], HasSubstr("side 'Middle' is not Left or Right"));
  m = parseTrainerMessage("(agent (unum 3) (team Left) (move 1 2 3))");
  ASSERT_EQ(m.errors.size(), 1u);
  EXPECT_THAT(m.errors[0], HasSubstr("(move X Y Z ROT) needs 4 numbers"));
}

TEST(TrainerCommand, AMalformedSExpressionIsOneErrorWithItsOffset) {
  const auto m = parseTrainerMessage("(playMode PlayOn)(ball (pos 1 2 3)");
  EXPECT_TRUE(m.commands.empty());
  ASSERT_EQ(m.errors.size(), 1u);
  EXPECT_THAT(m.errors[0], HasSubstr("byte "));
}

}  // namespace
}  // namespace roost::server
