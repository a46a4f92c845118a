#include "roost/sim/referee.hpp"

#include <gtest/gtest.h>

#include <map>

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

// rcssserver3d's spots put left #8 and right #6 on the same place (x = 0.6): the second one goes to the
// next free spot, both lying robots rest on the ground (neither dropped nor sunk in), and a player lying
// beside the field is not judged again (rcssserver3d counts not standing only inside the field).
TEST_F(RefereeTest, PlayersSentOutsideDoNotLandOnEachOtherAndRestOnTheGround) {
  RefereeConfig config;
  config.fouls.notStandingMaxTime = 1.0;
  Referee quick(sim, config);
  const AgentId left8 = sim.addAgent(0), right6 = sim.addAgent(0);
  sim.setTeam(left8, 8, Side::kLeft, "A");
  sim.setTeam(right6, 6, Side::kRight, "B");
  quick.setPlayMode(PlayMode::kPlayOn);
  std::map<AgentId, int> fouls;
  std::map<AgentId, Eigen::Vector3d> movedTo;
  std::map<AgentId, double> lowestAfterMove;
  for (int c = 0; c < 100; ++c) {
    sim.step();
    quick.update();
    for (const auto& e : quick.takeEvents()) {
      if (!e.repositioned) continue;
      ++fouls[*e.repositioned];
      movedTo[*e.repositioned] = sim.truth(*e.repositioned).torsoPosition;
      lowestAfterMove[*e.repositioned] = sim.lowestPointZ(*e.repositioned);
    }
    // Held lying on the field (the right one a few cycles later) until sent out.
    if (!fouls.count(left8)) sim.place(left8, {-5, 2, 0.06}, 0);
    if (!fouls.count(right6) && c >= 10) sim.place(right6, {5, 2, 0.06}, 0);
    if (c < 10) sim.place(right6, {5, 3, 0.385}, 0);
  }
  ASSERT_EQ(fouls[left8], 1);
  ASSERT_EQ(fouls[right6], 1);
  EXPECT_NEAR(movedTo[left8].x(), 0.6, 1e-6);  // rcssserver3d's spot: -0.6 (7 - 8)
  EXPECT_NEAR(movedTo[left8].y(), -10.5, 1e-6);
  EXPECT_GE((movedTo[right6] - movedTo[left8]).head<2>().norm(), 0.9);
  EXPECT_NEAR(movedTo[right6].y(), -10.5, 1e-6);
  EXPECT_GT(movedTo[right6].x(), 0.6);  // further along the line, on its own team's side
  for (const AgentId a : {left8, right6}) {
    EXPECT_NEAR(lowestAfterMove[a], 0.01, 1e-6);
    EXPECT_GT(sim.lowestPointZ(a), -0.01);  // resting on the ground, not sunk in
  }
  // Lying there for twice the limit: not judged again.
  for (int c = 0; c < 100; ++c) {
    for (const AgentId a : {left8, right6})
      sim.place(a, {movedTo[a].x(), movedTo[a].y(), 0.06}, 0);
    sim.step();
    quick.update();
    for (const auto& e : quick.takeEvents())
      EXPECT_FALSE(e.repositioned) << e.describe();
  }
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
