#include "roost/sim/foul_judge.hpp"

#include <gtest/gtest.h>

namespace roost::sim {
namespace {

using protocol::PlayMode;
using protocol::Side;

constexpr double kStanding = 0.38;  // torso centre of a standing Nao

PlayerSample player(AgentId id, Side side, int unum, double x, double y, double z = kStanding) {
  PlayerSample p;
  p.id = id;
  p.side = side;
  p.unum = unum;
  p.position = {x, y, z};
  return p;
}

std::vector<Foul> judgeFor(FoulJudge& judge, const FoulSituation& s, int cycles) {
  std::vector<Foul> last;
  for (int i = 0; i < cycles; ++i)
    last = judge.judge(s);
  return last;
}

TEST(FoulJudge, NobodyFoulsInAnOrdinaryScene) {
  FoulJudge judge;
  FoulSituation s;
  s.ball = {0, 0, 0.042};
  s.players = {player(1, Side::kLeft, 1, -14, 0), player(2, Side::kLeft, 2, -0.5, 0),
               player(3, Side::kRight, 1, 14, 0), player(4, Side::kRight, 2, 0.5, 0)};
  EXPECT_TRUE(judgeFor(judge, s, 100).empty());
}

TEST(FoulJudge, ThirdPlayerCrowdingTheBallWhileAnOpponentIsNear) {
  FoulJudge judge;
  FoulSituation s;
  s.ball = {3, 0, 0.042};
  // Left 2, 3 and 4 within 1 m of the ball; right 2 at 0.5 m of it (closer than MinOppDistance 0.8).
  s.players = {player(1, Side::kLeft, 2, 2.9, 0), player(2, Side::kLeft, 3, 2.5, 0.5),
               player(3, Side::kLeft, 4, 2.2, 0.2), player(4, Side::kRight, 2, 3.5, 0)};
  auto fouls = judge.judge(s);
  // Distances 0.1, 0.71, 0.82: the third closest (unum 4) is within Min3PlDistance 1.0; the second
  // closest (unum 3, 0.71 m) is further than Min2PlDistance 0.4.
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].unum, 4);
  EXPECT_EQ(fouls[0].type, FoulType::kCrowding);
  EXPECT_EQ(foulName(fouls[0].type), "crowding");
  // With the opponent far from the ball there is no crowding.
  s.players[3].position = {6, 0, kStanding};
  FoulJudge calm;
  EXPECT_TRUE(calm.judge(s).empty());
}

TEST(FoulJudge, SecondPlayerTooCloseToTheBall) {
  FoulJudge judge;
  FoulSituation s;
  s.ball = {0, 5, 0.042};
  s.players = {player(1, Side::kLeft, 7, 0.1, 5), player(2, Side::kLeft, 8, -0.2, 5.2),
               player(3, Side::kRight, 9, 0.5, 5)};
  const auto fouls = judge.judge(s);
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].unum, 8);
  EXPECT_EQ(fouls[0].type, FoulType::kCrowding);
}

TEST(FoulJudge, TheKickingOffTeamIsNotJudgedForCrowdingAtItsKickOff) {
  FoulSituation s;
  s.ball = {0, 0, 0.042};
  s.players = {player(1, Side::kLeft, 7, -0.1, 0), player(2, Side::kLeft, 8, -0.3, 0.1),
               player(3, Side::kRight, 9, 0.5, 0)};
  s.mode = PlayMode::kKickOffLeft;
  FoulJudge kickOff;
  EXPECT_TRUE(kickOff.judge(s).empty());
  s.mode = PlayMode::kKickOffRight;
  FoulJudge theirs;
  EXPECT_EQ(theirs.judge(s).size(), 1u);
}

TEST(FoulJudge, TheFourthDefenderToEnterThePenaltyAreaIsIllegalDefence) {
  FoulJudge judge;
  FoulSituation s;
  s.ball = {-10, 0, 0.042};
  // Three players (the goalie counts) inside the left penalty area (x < -13.2, |y| < 3): allowed.
  s.players = {player(1, Side::kLeft, 1, -14.5, 0), player(2, Side::kLeft, 2, -14, 1),
               player(3, Side::kLeft, 3, -14, -1), player(4, Side::kLeft, 4, -12, 2),
               player(5, Side::kLeft, 5, -12, 0)};
  EXPECT_TRUE(judgeFor(judge, s, 10).empty());
  // Number 5 walks in: the fourth of the team inside, and the last to enter.
  s.players[4].position = {-13.4, 0, kStanding};
  const auto fouls = judge.judge(s);
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].unum, 5);
  EXPECT_EQ(fouls[0].type, FoulType::kIllegalDefence);
}

TEST(FoulJudge, FallenPlayersAreIncapableAfterTheTimes) {
  FoulRules rules;
  rules.groundMaxTime = 1;
  rules.notStandingMaxTime = 2;
  FoulJudge judge(rules);
  FoulSituation s;
  s.ball = {5, 5, 0.042};
  s.players = {player(1, Side::kRight, 4, 3, 0, 0.1), player(2, Side::kRight, 6, -3, 0, 0.2)};
  // On the ground (z < 0.15) for more than 1 s: unum 4 at the 51st cycle.
  EXPECT_TRUE(judgeFor(judge, s, 50).empty());
  auto fouls = judge.judge(s);
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].unum, 4);
  EXPECT_EQ(fouls[0].type, FoulType::kIncapable);
  judge.moved(1);
  // Sitting (0.15 <= z < 0.25) for more than 2 s: unum 6 at the 101st cycle.
  EXPECT_TRUE(judgeFor(judge, s, 49).empty());
  fouls = judge.judge(s);
  ASSERT_FALSE(fouls.empty());
  EXPECT_EQ(fouls.back().unum, 6);
  // Standing up for half a second clears the count.
  FoulJudge again(rules);
  judgeFor(again, s, 90);
  s.players[1].position.z() = kStanding;
  judgeFor(again, s, 30);
  s.players[1].position.z() = 0.2;
  for (const auto& f : judgeFor(again, s, 60))
    EXPECT_NE(f.unum, 6);
}

TEST(FoulJudge, OffTheFieldNobodyCountsAsFallen) {
  FoulRules rules;
  rules.groundMaxTime = 0.1;
  FoulJudge judge(rules);
  FoulSituation s;
  s.players = {player(1, Side::kLeft, 3, -1.2, -10.5, 0.1)};
  EXPECT_TRUE(judgeFor(judge, s, 100).empty());
}

TEST(FoulJudge, AThirdRobotJoiningATouchGroupIsTouching) {
  FoulJudge judge;
  FoulSituation s;
  s.ball = {8, 8, 0.042};
  s.players = {player(1, Side::kLeft, 5, 0, 0), player(2, Side::kRight, 5, 0.2, 0),
               player(3, Side::kLeft, 6, -0.2, 0)};
  s.touching = {{1, 2, {0.1, 0, 0.3}}};
  EXPECT_TRUE(judgeFor(judge, s, 5).empty());  // two robots touching: allowed
  s.touching.push_back({3, 1, {-0.1, 0, 0.3}});
  const auto fouls = judge.judge(s);
  // Left 6 joined; its team has 2 of the 3 in the group, so the joiner is called.
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].side, Side::kLeft);
  EXPECT_EQ(fouls[0].unum, 6);
  EXPECT_EQ(fouls[0].type, FoulType::kTouching);
}

TEST(FoulJudge, JoiningAGroupOfOpponentsCallsAnOpponent) {
  FoulJudge judge;
  FoulSituation s;
  s.ball = {8, 8, 0.042};
  s.players = {player(1, Side::kRight, 5, 0, 0), player(2, Side::kRight, 7, 0.2, 0),
               player(3, Side::kLeft, 6, -0.2, 0)};
  s.touching = {{1, 2, {0.1, 0, 0.3}}};
  judgeFor(judge, s, 5);
  s.touching.push_back({3, 1, {-0.1, 0, 0.3}});
  const auto fouls = judge.judge(s);
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].side, Side::kRight);
}

TEST(FoulJudge, RunningIntoAnOpponentAwayFromTheBallIsCharging) {
  FoulJudge judge;
  FoulSituation s;
  s.ball = {10, 5, 0.042};  // far from both, and not in the direction the charger runs
  PlayerSample charger = player(1, Side::kLeft, 9, 0, 0);
  charger.velocity = {0.8, 0, 0};
  PlayerSample victim = player(2, Side::kRight, 4, 0.25, 0);
  s.players = {charger, victim};
  // Running, apart, for a while (the average speed builds up).
  EXPECT_TRUE(judgeFor(judge, s, 60).empty());
  s.touching = {{1, 2, {0.125, 0, 0.3}}};
  std::vector<Foul> fouls;
  int cycles = 0;
  while (fouls.empty() && cycles < 50) {
    fouls = judge.judge(s);
    ++cycles;
  }
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].unum, 9);
  EXPECT_EQ(fouls[0].type, FoulType::kCharging);
  // The charging time counts from before the contact (as in rcssserver3d): called at the first contact.
  EXPECT_EQ(cycles, 1);
}

TEST(FoulJudge, RunningAtTheBallThroughAnOpponentIsNoCharge) {
  FoulJudge judge;
  FoulSituation s;
  s.ball = {0.1, 0.3, 0.042};  // as near to the runner as to the opponent, and the runner heads for it
  PlayerSample runner = player(1, Side::kLeft, 9, 0, 0);
  runner.velocity = Eigen::Vector3d(0.1, 0.3, 0).normalized() * 0.8;
  s.players = {runner, player(2, Side::kRight, 4, 0.25, 0)};
  judgeFor(judge, s, 60);
  s.touching = {{1, 2, {0.125, 0, 0.3}}};
  EXPECT_TRUE(judgeFor(judge, s, 50).empty());
}

TEST(FoulJudge, APlayerWhoJustTouchedTheBallIsImmuneFromCharging) {
  FoulJudge judge;
  FoulSituation s;
  s.ball = {10, 5, 0.042};
  PlayerSample charger = player(1, Side::kLeft, 9, 0, 0);
  charger.velocity = {0.8, 0, 0};
  charger.touchingBall = true;
  s.players = {charger, player(2, Side::kRight, 4, 0.25, 0)};
  judgeFor(judge, s, 60);
  s.touching = {{1, 2, {0.125, 0, 0.3}}};
  EXPECT_TRUE(judgeFor(judge, s, 20).empty());
}

TEST(FoulJudge, PausedCyclesStartTheCountsOver) {
  FoulRules rules;
  rules.groundMaxTime = 1;
  FoulJudge judge(rules);
  FoulSituation s;
  s.players = {player(1, Side::kLeft, 4, 3, 0, 0.1)};
  judgeFor(judge, s, 45);
  judge.reset();
  EXPECT_TRUE(judgeFor(judge, s, 45).empty());
}

}  // namespace
}  // namespace roost::sim
