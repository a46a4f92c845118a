// The referee's rules that move players and judge the kick-off, on constructed situations in a real
// Simulation (rcssserver3d 0.7's SoccerRuleAspect behaviour; docs/sim.md).
#include <gtest/gtest.h>

#include "roost/sim/referee.hpp"

namespace roost::sim {
namespace {

using protocol::PlayMode;
using protocol::Side;
using robot::BodyPartId;

class RefereeRules : public ::testing::Test {
 protected:
  AgentId player(Side side, int unum, double x, double y, double yawDeg = 0) {
    const AgentId a = sim.addAgent(0);
    sim.setTeam(a, unum, side, side == Side::kLeft ? "L" : "R");
    sim.place(a, {x, y, 0.385}, yawDeg);
    return a;
  }
  void run(int cycles) {
    for (int i = 0; i < cycles; ++i) {
      sim.step();
      ref.update();
    }
  }
  Eigen::Vector3d at(AgentId a) const { return sim.truth(a).torsoPosition; }
  PlayMode mode() const { return sim.game().playMode; }
  std::vector<std::string> eventTexts() {
    std::vector<std::string> out;
    for (const auto& e : ref.takeEvents())
      out.push_back(e.describe());
    return out;
  }
  bool hasEvent(const std::vector<std::string>& events, const std::string& text) {
    return std::find(events.begin(), events.end(), text) != events.end();
  }

  Simulation sim{SimConfig{.beamNoise = false}};
  Referee ref{sim};
};

TEST_F(RefereeRules, BeforeKickOffKeepsEachTeamInItsOwnHalf) {
  const AgentId left = player(Side::kLeft, 2, 3, 2);
  const AgentId right = player(Side::kRight, 2, -4, -2);
  const AgentId home = player(Side::kLeft, 3, -5, 0);
  run(1);
  EXPECT_LE(at(left).x(), -2.2 + 1e-9);
  EXPECT_GE(at(left).x(), -4.4 - 1e-9);
  EXPECT_NEAR(at(left).y(), 2, 0.05);
  EXPECT_GE(at(right).x(), 2.2 - 1e-9);
  EXPECT_NEAR(at(home).x(), -5, 0.05);
  EXPECT_TRUE(sim.ballPosition().head<2>().isZero(1e-9));
}

TEST_F(RefereeRules, KickOffKeepsTheOpponentsOutOfTheCentreCircleAndTheKickersHalf) {
  const AgentId inCircle = player(Side::kRight, 9, 0.8, 0.5, 180);
  const AgentId inKickersHalf = player(Side::kRight, 7, -3, 4, 180);
  const AgentId outside = player(Side::kRight, 8, 5, 0, 180);
  ref.kickOff(Side::kLeft);
  run(1);
  EXPECT_GE(at(inCircle).head<2>().norm(), 2.0);
  EXPECT_GE(at(inCircle).x(), 2.2 - 1e-9);
  EXPECT_GE(at(inKickersHalf).x(), 2.2 - 1e-9);
  EXPECT_NEAR(at(outside).x(), 5, 0.05);
  EXPECT_EQ(mode(), PlayMode::kKickOffLeft);
}

TEST_F(RefereeRules, TheKickingOffTeamMayStandInTheCircleButNotElsewhereInTheOtherHalf) {
  const AgentId kicker = player(Side::kLeft, 9, 0.3, 0);  // wholly inside the centre circle
  const AgentId wing = player(Side::kLeft, 11, 4, 6);
  ref.kickOff(Side::kLeft);
  run(1);
  EXPECT_NEAR(at(kicker).x(), 0.3, 0.05);
  EXPECT_LE(at(wing).x(), -2.2 + 1e-9);
}

TEST_F(RefereeRules, KickInIsHeldForThePauseThenOpponentsKeepTheFreeKickDistance) {
  ref.setPlayMode(PlayMode::kPlayOn);
  sim.setBall({3, 9.8, 0.042}, {0, 2, 0});
  run(10);
  ASSERT_EQ(mode(), PlayMode::kKickInLeft);
  const Eigen::Vector3d spot = sim.ballPosition();
  const AgentId near = player(Side::kRight, 6, spot.x() + 0.5, spot.y() - 0.5, -90);
  const AgentId mate = player(Side::kLeft, 6, spot.x() - 0.5, spot.y() - 0.5, 90);
  sim.setBall(spot + Eigen::Vector3d(0, -1, 0), {0, -1, 0});  // pushed during the pause: put back
  run(10);
  EXPECT_TRUE(sim.ballPosition().isApprox(spot, 1e-9));
  EXPECT_TRUE(ref.paused());
  EXPECT_NEAR(at(near).x(), spot.x() + 0.5, 0.05);  // nobody is moved during the pause
  run(45);                                          // past the 1 s pause
  EXPECT_FALSE(ref.paused());
  EXPECT_GE((at(near).head<2>() - spot.head<2>()).norm(), 2.0);
  EXPECT_NEAR(at(mate).x(), spot.x() - 0.5, 0.05);  // the kicking team is not moved
  EXPECT_EQ(mode(), PlayMode::kKickInLeft);
}

TEST_F(RefereeRules, GoalKickClearsTheOpponentsOutOfThePenaltyArea) {
  ref.setPlayMode(PlayMode::kPlayOn);
  sim.setBall({14.5, 5, 0.042}, {3, 0, 0});
  run(20);
  ASSERT_EQ(mode(), PlayMode::kGoalKickRight);
  const AgentId attacker = player(Side::kLeft, 9, 13.8, 1, 0);
  run(55);
  EXPECT_LE(at(attacker).x(), 13.2 - 2.2 + 1e-9);
  EXPECT_NEAR(at(attacker).y(), 1, 0.05);
}

TEST_F(RefereeRules, AnUntakenRestartIsDroppedWithEveryoneMovedAway) {
  ref.setPlayMode(PlayMode::kPlayOn);
  sim.setBall({-3, -9.8, 0.042}, {0, -2, 0});
  run(10);
  ASSERT_EQ(mode(), PlayMode::kKickInLeft);  // nobody touched it: the left team throws in
  const Eigen::Vector3d spot = sim.ballPosition();
  const AgentId taker = player(Side::kLeft, 5, spot.x() - 0.4, spot.y() + 0.6, 90);
  run(15 * 50 + 5);
  EXPECT_EQ(mode(), PlayMode::kPlayOn);
  EXPECT_GE((at(taker).head<2>() - spot.head<2>()).norm(), 2.0);
}

// The kick-off taker's foot and the ball just touching it, so the next step records the touch.
void ballAgainstFoot(Simulation& sim, AgentId a) {
  const Eigen::Vector3d foot = sim.partPose(a, BodyPartId::kRFoot).translation();
  sim.setBall({foot.x() + 0.08 + 0.03, foot.y(), 0.042});  // overlapping the toe edge
}

TEST_F(RefereeRules, AGoalStraightFromTheKickOffIsNoGoal) {
  const AgentId taker = player(Side::kLeft, 9, -0.3, 0);
  run(20);  // settle
  ref.kickOff(Side::kLeft);
  ballAgainstFoot(sim, taker);
  for (int i = 0; i < 20 && mode() == PlayMode::kKickOffLeft; ++i)
    run(1);
  ASSERT_EQ(mode(), PlayMode::kPlayOn);
  // The kick "goes in": the last touch is still the taker's kick-off kick.
  sim.setBall({14.9, 0.2, 0.2}, {6, 0, 0});
  run(10);
  EXPECT_EQ(sim.game().scoreLeft, 0);
  EXPECT_EQ(mode(), PlayMode::kKickOffRight);
  EXPECT_TRUE(sim.ballPosition().head<2>().isZero(1e-9));
  EXPECT_TRUE(hasEvent(eventTexts(), "foul left 9 kick_off"));
}

TEST_F(RefereeRules, TheKickOffTakerMayNotPlayTheBallAgainFirst) {
  const AgentId taker = player(Side::kLeft, 9, -0.3, 0);
  run(20);
  ref.kickOff(Side::kLeft);
  ballAgainstFoot(sim, taker);
  for (int i = 0; i < 20 && mode() == PlayMode::kKickOffLeft; ++i)
    run(1);
  ASSERT_EQ(mode(), PlayMode::kPlayOn);
  sim.setBall({-0.3, 3, 0.042});  // away from everyone for a while
  run(20);
  EXPECT_EQ(mode(), PlayMode::kPlayOn);
  ballAgainstFoot(sim, taker);  // the taker again, before anyone else
  run(3);
  EXPECT_EQ(mode(), PlayMode::kKickOffRight);
  EXPECT_TRUE(hasEvent(eventTexts(), "foul left 9 kick_off"));
}

TEST_F(RefereeRules, AfterSomeoneElseTouchedItTheTakerMayPlayOn) {
  const AgentId taker = player(Side::kLeft, 9, -0.3, 0);
  const AgentId mate = player(Side::kLeft, 10, -3, 3);
  run(20);
  ref.kickOff(Side::kLeft);
  ballAgainstFoot(sim, taker);
  for (int i = 0; i < 20 && mode() == PlayMode::kKickOffLeft; ++i)
    run(1);
  ASSERT_EQ(mode(), PlayMode::kPlayOn);
  sim.setBall({-0.3, 3, 0.042});
  run(10);
  ballAgainstFoot(sim, mate);
  run(3);
  sim.setBall({-0.3, 3, 0.042});
  run(10);
  ballAgainstFoot(sim, taker);
  run(3);
  EXPECT_EQ(mode(), PlayMode::kPlayOn);
  for (const auto& text : eventTexts())
    EXPECT_EQ(text.find("kick_off"), std::string::npos) << text;
}

TEST_F(RefereeRules, ASelfCollisionFreezesTheCollidingLimbsAndIsLogged) {
  const AgentId a = player(Side::kLeft, 4, -5, 0);
  robot::JointArray q{};
  q[robot::index(robot::JointId::kLLeg2)] = robot::degToRad(-10);  // both legs rolled in: the feet overlap
  q[robot::index(robot::JointId::kRLeg2)] = robot::degToRad(10);
  sim.setPosture(a, q);
  ref.setPlayMode(PlayMode::kPlayOn);
  run(1);
  EXPECT_TRUE(hasEvent(eventTexts(), "foul left 4 self_collision"));
  EXPECT_TRUE(sim.jointFrozen(a, robot::JointId::kLLeg3));
  EXPECT_TRUE(sim.jointFrozen(a, robot::JointId::kRLeg6));
  EXPECT_FALSE(sim.jointFrozen(a, robot::JointId::kHead1));
  // A frozen joint holds still whatever the agent asks.
  const double before = sim.jointAngles(a)[robot::index(robot::JointId::kLLeg3)];
  sim.setJointVelocity(a, robot::JointId::kLLeg3, 3.0);
  sim.step();
  EXPECT_NEAR(sim.jointAngles(a)[robot::index(robot::JointId::kLLeg3)], before, 0.02);
  // One second later the joints move again.
  for (int i = 0; i < 55; ++i)
    sim.step();
  EXPECT_FALSE(sim.jointFrozen(a, robot::JointId::kLLeg3));
}

// naosoccersim.rb's SelfCollisionsTolerance (0.04 m): parts that only touch, or overlap less deeply, are
// no foul; before this, lying robots that pressed an arm against themselves while getting up had their limbs
// frozen every 3 s (2186 such fouls beside the field in one full match).
TEST_F(RefereeRules, AShallowSelfTouchIsNoFoul) {
  const AgentId a = player(Side::kLeft, 4, -5, 0);
  robot::JointArray q{};
  q[robot::index(robot::JointId::kLLeg2)] = robot::degToRad(-4);  // the feet just overlap
  q[robot::index(robot::JointId::kRLeg2)] = robot::degToRad(4);
  sim.setPosture(a, q);
  ASSERT_FALSE(sim.selfCollisions(a).empty());
  EXPECT_TRUE(sim.selfCollisions(a, 0.04).empty());
  ref.setPlayMode(PlayMode::kPlayOn);
  run(1);
  for (const auto& e : eventTexts())
    EXPECT_EQ(e.find("self_collision"), std::string::npos) << e;
  EXPECT_FALSE(sim.jointFrozen(a, robot::JointId::kLLeg3));
}

TEST_F(RefereeRules, NoFoulsAreJudgedWhilePlayIsPaused) {
  RefereeConfig config;
  config.fouls.groundMaxTime = 0.2;
  Referee quick(sim, config);
  const AgentId lying = player(Side::kLeft, 5, -5, 2);
  quick.setPlayMode(PlayMode::kGoalLeft);
  for (int i = 0; i < 40; ++i) {
    sim.place(lying, {-5, 2, 0.06}, 0);
    sim.step();
    quick.update();
  }
  for (const auto& e : quick.takeEvents())
    EXPECT_TRUE(e.foul.empty()) << e.describe();
}

}  // namespace
}  // namespace roost::sim
