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

TEST(TrainerCommand, SelectKillReposTimeAndScore) {
  const auto m = parseTrainerMessage(
      "(select)(select (unum 3) (team Right))(kill)(kill (unum 9)(team Left))(repos)(repos (team Left)(unum "
      "2))"
      "(time 123.5)(time (now 7))(score (left 2) (right 1))(score 4 0)(score (right 3))");
  ASSERT_TRUE(m.errors.empty()) << m.errors.front();
  ASSERT_EQ(m.commands.size(), 11u);
  EXPECT_FALSE(std::get<SelectCommand>(m.commands[0]).agent.named());
  const auto& select = std::get<SelectCommand>(m.commands[1]).agent;
  EXPECT_EQ(select.unum, 3);
  EXPECT_EQ(select.side, protocol::Side::kRight);
  EXPECT_FALSE(std::get<KillCommand>(m.commands[2]).agent.named());
  EXPECT_EQ(std::get<KillCommand>(m.commands[3]).agent.unum, 9);
  EXPECT_FALSE(std::get<ReposCommand>(m.commands[4]).agent.named());
  EXPECT_EQ(std::get<ReposCommand>(m.commands[5]).agent.side, protocol::Side::kLeft);
  EXPECT_EQ(std::get<TimeCommand>(m.commands[6]).gameTime, 123.5);
  EXPECT_EQ(std::get<TimeCommand>(m.commands[7]).gameTime, 7);
  const auto& score = std::get<ScoreCommand>(m.commands[8]);
  EXPECT_EQ(score.left, 2);
  EXPECT_EQ(score.right, 1);
  EXPECT_EQ(std::get<ScoreCommand>(m.commands[9]).left, 4);
  const auto& right = std::get<ScoreCommand>(m.commands[10]);
  EXPECT_FALSE(right.left);
  EXPECT_EQ(right.right, 3);
}

TEST(TrainerCommand, BadSelectTimeAndScoreAreReported) {
  const auto m = parseTrainerMessage(
      "(select (unum 3))(kill (unum 0)(team Left))(repos (foo 1))(time -1)(time nan)(time (then 3))"
      "(score (left -1))(score)(score 1 x)");
  EXPECT_TRUE(m.commands.empty());
  ASSERT_EQ(m.errors.size(), 9u);
  EXPECT_THAT(m.errors[0], HasSubstr("byte 0"));
  EXPECT_THAT(m.errors[0], HasSubstr("both (unum N) and (team Left|Right), or neither"));
  EXPECT_THAT(m.errors[1], HasSubstr("uniform number"));
  EXPECT_THAT(m.errors[3], HasSubstr("cannot be negative"));
  EXPECT_THAT(m.errors[4], HasSubstr("not a finite number"));
  EXPECT_THAT(m.errors[6], HasSubstr("not a score"));
}

TEST(TrainerCommand, SynIsTheLockstepExtensionAndTakesNoArguments) {
  const auto m = parseTrainerMessage("(ball (pos 1 2 0.042))(syn)");
  ASSERT_TRUE(m.errors.empty()) << m.errors.front();
  ASSERT_EQ(m.commands.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<BallCommand>(m.commands[0]));
  EXPECT_TRUE(std::holds_alternative<SyncCommand>(m.commands[1]));
  const auto bad = parseTrainerMessage("(syn now)");
  ASSERT_EQ(bad.errors.size(), 1u);
  EXPECT_THAT(bad.errors[0], HasSubstr("byte 0"));
  EXPECT_TRUE(bad.commands.empty());
}

}  // namespace
}  // namespace roost::server
