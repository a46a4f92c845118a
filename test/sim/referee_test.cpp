#include "roost/sim/referee.hpp"

#include <gtest/gtest.h>

namespace roost::sim {
namespace {

using protocol::PlayMode;
using protocol::Side;

class RefereeTest : public ::testing::Test {
 protected:
  void run(int cycles) {
    for (int i = 0; i < cycles; ++i) {
      sim.step();
      ref.update();
    }
  }
  PlayMode mode() const { return sim.game().playMode; }

  Simulation sim{SimConfig{.beamNoise = false}};
  Referee ref{sim};
};

TEST_F(RefereeTest, BeforeKickOffWaitsAndTimeStandsStill) {
  run(50);
  EXPECT_EQ(mode(), PlayMode::kBeforeKickOff);
  EXPECT_EQ(sim.game().gameTime, 0);
  EXPECT_TRUE(ref.takeEvents().empty());
}

TEST_F(RefereeTest, KickOffWaitsForARobotToTouchTheBall) {
  ref.kickOff(Side::kLeft);
  EXPECT_EQ(mode(), PlayMode::kKickOffLeft);
  EXPECT_TRUE(sim.ballPosition().isApprox(Eigen::Vector3d(0, 0, 0.042)));
  run(10);
  EXPECT_EQ(mode(), PlayMode::kKickOffLeft);
  // Rolling without a touch does not start play (rcssserver3d waits for a colliding agent).
  sim.setBall({0, 0, 0.042}, {1, 0, 0});
  run(10);
  EXPECT_EQ(mode(), PlayMode::kKickOffLeft);
  const AgentId a = sim.addAgent(0);
  sim.setTeam(a, 9, Side::kLeft, "A");
  sim.place(a, {-0.3, 0, 0.385}, 0);
  run(5);
  const Eigen::Vector3d foot = sim.partPose(a, robot::BodyPartId::kRFoot).translation();
  sim.setBall({foot.x() + 0.08 + 0.03, foot.y(), 0.042});
  run(2);
  EXPECT_EQ(mode(), PlayMode::kPlayOn);
  const auto events = ref.takeEvents();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].playMode, PlayMode::kKickOffLeft);
  EXPECT_EQ(events[1].playMode, PlayMode::kPlayOn);
}

TEST_F(RefereeTest, RestartIsDroppedAfterFifteenSeconds) {
  ref.kickOff(Side::kRight);
  run(749);
  EXPECT_EQ(mode(), PlayMode::kKickOffRight);
  run(2);
  EXPECT_EQ(mode(), PlayMode::kPlayOn);
}

TEST_F(RefereeTest, GoalScoresPausesAndTheOtherTeamKicksOff) {
  ref.setPlayMode(PlayMode::kPlayOn);
  sim.setBall({14, 0.3, 0.2}, {5, 0, 0});
  run(40);
  EXPECT_EQ(mode(), PlayMode::kGoalLeft);
  EXPECT_EQ(sim.game().scoreLeft, 1);
  EXPECT_EQ(sim.game().scoreRight, 0);
  EXPECT_TRUE(sim.game().beamAllowed());
  run(150);  // 3 s pause
  EXPECT_EQ(mode(), PlayMode::kKickOffRight);
  EXPECT_TRUE(sim.ballPosition().head<2>().isZero(1e-9));
  bool goalEvent = false;
  for (const auto& e : ref.takeEvents())
    goalEvent |= e.goal && e.scoringSide == Side::kLeft;
  EXPECT_TRUE(goalEvent);
}

TEST_F(RefereeTest, BallOverTheGoalLineBesideTheGoalIsAGoalKick) {
  ref.setPlayMode(PlayMode::kPlayOn);
  sim.setBall({14.5, 5, 0.042}, {3, 0, 0});
  run(30);
  // Nobody touched it: the defenders (right) get the goal kick.
  EXPECT_EQ(mode(), PlayMode::kGoalKickRight);
  EXPECT_NEAR(sim.ballPosition().x(), 15 - 1.0, 1e-9);  // GoalKickDist
  EXPECT_NEAR(sim.ballPosition().y(), 0, 1e-9);
}

TEST_F(RefereeTest, BallOverTheTouchLineIsAKickIn) {
  ref.setPlayMode(PlayMode::kPlayOn);
  sim.setBall({3, 9.8, 0.042}, {0, 2, 0});
  run(30);
  EXPECT_EQ(mode(), PlayMode::kKickInLeft);
  EXPECT_NEAR(sim.ballPosition().y(), 10 - 0.042, 1e-9);  // on the line, inside the field
  EXPECT_NEAR(sim.ballPosition().x(), 3, 0.1);
}

TEST_F(RefereeTest, TouchByARobotDecidesTheRestart) {
  const AgentId a = sim.addAgent(0);
  sim.setTeam(a, 1, Side::kRight, "B");
  ASSERT_TRUE(sim.beam(a, -14.4, -3, 0));  // right team: at (14.4, 3), facing -x
  ref.setPlayMode(PlayMode::kPlayOn);
  // Ball rolls into the robot's feet and on over the right goal line off the robot.
  sim.setBall({14.0, 3.0, 0.042}, {4, 0, 0});
  for (int i = 0; i < 100 && mode() == PlayMode::kPlayOn; ++i) {
    sim.step();
    ref.update();
  }
  const auto touch = sim.lastBallTouch();
  ASSERT_TRUE(touch);
  EXPECT_EQ(touch->agent, a);
  EXPECT_EQ(touch->side, Side::kRight);
  if (mode() != PlayMode::kPlayOn) {
    EXPECT_TRUE(mode() == PlayMode::kCornerKickLeft || mode() == PlayMode::kKickInLeft) << int(mode());
  }
}

TEST_F(RefereeTest, PlayersLyingOnTheGroundAreRepositionedBesideTheField) {
  RefereeConfig config;
  config.fouls.notStandingMaxTime = 1.0;
  config.fouls.goalieNotStandingMaxTime = 2.0;
  Referee quick(sim, config);
  const AgentId player = sim.addAgent(0), goalie = sim.addAgent(0);
  sim.setTeam(player, 5, Side::kLeft, "A");
  sim.setTeam(goalie, 1, Side::kLeft, "A");
  quick.setPlayMode(PlayMode::kPlayOn);
  // Hold both torsos low (placed at z 0.06, the contacts push them up to about 0.19: not standing, as
  // rcssserver3d judges it by the torso height) until the referee acts.
  int repositionedPlayerAt = -1, repositionedGoalieAt = -1;
  std::string text;
  Eigen::Vector3d playerMovedTo, goalieMovedTo;
  for (int c = 0; c < 150; ++c) {
    sim.step();
    quick.update();
    for (const auto& e : quick.takeEvents()) {
      if (e.repositioned == player) {
        repositionedPlayerAt = c;
        text = e.describe();
        playerMovedTo = sim.truth(player).torsoPosition;
      }
      if (e.repositioned == goalie) {
        repositionedGoalieAt = c;
        goalieMovedTo = sim.truth(goalie).torsoPosition;
      }
    }
    if (repositionedPlayerAt < 0) sim.place(player, {-5, 2, 0.06}, 0);
    if (repositionedGoalieAt < 0) sim.place(goalie, {-12, 2, 0.06}, 0);
  }
  EXPECT_NEAR(repositionedPlayerAt, 50, 1);
  EXPECT_NEAR(repositionedGoalieAt, 100, 1);
  EXPECT_EQ(text, "foul left 5 incapable (repositioned)");
  // rcssserver3d's RepositionOutsidePos: x = -0.6 (7 - unum) for the left team, beside the touch line away
  // from the ball (the ball is at y = 0: the -y side).
  EXPECT_NEAR(playerMovedTo.x(), -1.2, 1e-6);
  EXPECT_NEAR(playerMovedTo.y(), -10.5, 1e-6);
  EXPECT_NEAR(goalieMovedTo.x(), -3.6, 1e-6);
}

TEST_F(RefereeTest, HalvesAndGameOver) {
  RefereeConfig config;
  config.halfTime = 1.0;
  Referee shortGame(sim, config);
  shortGame.kickOff(Side::kUnknown);
  EXPECT_EQ(mode(), PlayMode::kKickOffLeft);
  for (int i = 0; i < 51; ++i) {
    sim.step();
    shortGame.update();
  }
  // Half time: BeforeKickOff, the clock stopped at the end of the first half, until the next kick-off.
  EXPECT_EQ(sim.game().half, 2);
  EXPECT_EQ(mode(), PlayMode::kBeforeKickOff);
  EXPECT_DOUBLE_EQ(sim.game().gameTime, 1.0);
  EXPECT_TRUE(sim.game().beamAllowed());
  for (int i = 0; i < 20; ++i) {
    sim.step();
    shortGame.update();
  }
  EXPECT_DOUBLE_EQ(sim.game().gameTime, 1.0);
  // The team that did not kick off the first half kicks off the second.
  shortGame.kickOff(Side::kUnknown);
  EXPECT_EQ(mode(), PlayMode::kKickOffRight);
  for (int i = 0; i < 60; ++i) {
    sim.step();
    shortGame.update();
  }
  EXPECT_EQ(mode(), PlayMode::kGameOver);
  EXPECT_NEAR(sim.game().gameTime, 2.0, 1e-9);
  const double t = sim.game().gameTime;
  for (int i = 0; i < 10; ++i) {
    sim.step();
    shortGame.update();
  }
  EXPECT_EQ(sim.game().gameTime, t);
  int gameOvers = 0;
  for (const auto& e : shortGame.takeEvents())
    gameOvers += e.modeChange && e.playMode == PlayMode::kGameOver;
  EXPECT_EQ(gameOvers, 1);
}

}  // namespace
}  // namespace roost::sim
