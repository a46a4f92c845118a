// The robot is carried far away without being told (a trainer, a referee's repositioning): when the localizer
// restarts at the new place, what was seen relative to the robot since the move must come along, and what
// was known before the move must stay where it was.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "roost/world/angles.hpp"
#include "roost/world/ball_tracker.hpp"
#include "roost/world/player_tracker.hpp"
#include "roost/world/world_model.hpp"
#include "synthetic_vision.hpp"

namespace roost::world {
namespace {

class Scene {
 public:
  Scene() : field_(protocol::Side::kLeft), vision_(field_, 5), world_(config()) {
    protocol::Perception first;
    first.time = 0;
    protocol::GameState gs;
    gs.unum = 4;
    gs.side = protocol::Side::kLeft;
    gs.playMode = protocol::PlayMode::kBeforeKickOff;
    first.gameState = gs;
    world_.update(first);
  }

  // One cycle; every third one with a See of the ball (if any) and the players from where the camera is.
  const UpdateReport& step(const test::TrueCamera& where, const std::optional<Eigen::Vector3d>& ball,
                           const std::vector<test::TruePlayer>& players) {
    ++cycle_;
    const double t = cycle_ * 0.02;
    test::TrueCamera cam = where;
    cam.headYaw = degToRad(80) * std::sin(t * 1.5);
    cam.headPitch = degToRad(-25);
    std::optional<protocol::Vision> v;
    if (cycle_ % 3 == 0) v = vision_.see(cam, ball, players);
    return world_.update(test::standingPerception(t, cam, v));
  }

  double time() const { return cycle_ * 0.02; }
  const WorldModel& world() const { return world_; }

 private:
  static WorldModelConfig config() {
    WorldModelConfig c;
    c.teamName = "Roost";
    return c;
  }
  Field field_;
  test::SyntheticVision vision_;
  WorldModel world_;
  int cycle_ = 0;
};

const test::TrueCamera kBefore{{{-7, 2}, degToRad(-20)}};
const test::TrueCamera kAfter{{{6, -4}, degToRad(30)}};

Eigen::Vector3d onGround(const Eigen::Vector2d& p) {
  return {p.x(), p.y(), 0.042};
}

TEST(PoseJump, BallAndPlayersSeenSinceTheMoveComeAlongWhenTheLocalizerRestarts) {
  Scene scene;
  const Eigen::Vector3d ballBefore = onGround(kBefore.pose.toField({1.5, 0.3}));
  const std::vector<test::TruePlayer> playersBefore{{"Other", 2, kBefore.pose.toField({3, -0.5})}};
  // 6 s: the head (80 degrees * sin(1.5 t)) then turns through 33 degrees towards the front, so the ball and
  // the opponent are in view in the vision frames after the move, before the localizer restarts.
  for (int i = 0; i < 300; ++i)
    scene.step(kBefore, ballBefore, playersBefore);
  ASSERT_LT((scene.world().pose().position - kBefore.pose.position).norm(), 0.05);
  ASSERT_LT((scene.world().ball().position() - ballBefore.head<2>()).norm(), 0.05);

  // The trainer puts the robot, the ball and the opponent somewhere else (as the localization course does).
  const double moved = scene.time();
  const Eigen::Vector3d ballAfter = onGround(kAfter.pose.toField({1.5, 0.3}));
  const Eigen::Vector2d opponentAfter = kAfter.pose.toField({3, -0.5});
  const std::vector<test::TruePlayer> playersAfter{{"Other", 2, opponentAfter}};
  bool restarted = false;
  for (int i = 0; i < 300 && !restarted; ++i)
    restarted = scene.step(kAfter, ballAfter, playersAfter).localization.reinitialized;
  ASSERT_TRUE(restarted);
  const WorldModel& w = scene.world();
  ASSERT_LT((w.pose().position - kAfter.pose.position).norm(), 0.3);
  // The precondition of the test: the ball and the opponent were seen (with the old pose) after the move.
  ASSERT_TRUE(w.ballLastSeen());
  ASSERT_GT(*w.ballLastSeen(), moved);
  const TrackedPlayer* opponent = w.players().find(false, 2);
  ASSERT_NE(opponent, nullptr);
  ASSERT_GT(opponent->lastSeen, moved);

  // In the very cycle of the restart both are where they truly are, not where the old pose put them.
  EXPECT_LT((w.ball().position() - ballAfter.head<2>()).norm(), 0.3);
  EXPECT_LT((opponent->position - opponentAfter).norm(), 0.4);
  EXPECT_LT((w.ballRelative() - Eigen::Vector2d(1.5, 0.3)).norm(), 0.3);
}

TEST(PoseJump, WhatWasNotSeenSinceTheMoveStaysWhereItWas) {
  Scene scene;
  const Eigen::Vector3d ball = onGround(kBefore.pose.toField({1.5, 0.3}));
  const Eigen::Vector2d mate = kBefore.pose.toField({2.5, 1.0});
  for (int i = 0; i < 250; ++i)
    scene.step(kBefore, ball, {{"Roost", 9, mate}});
  ASSERT_LT((scene.world().ball().position() - ball.head<2>()).norm(), 0.05);

  // Only the robot is carried away; the ball and the teammate stay, out of its view from there.
  bool restarted = false;
  for (int i = 0; i < 300 && !restarted; ++i)
    restarted = scene.step(kAfter, std::nullopt, {}).localization.reinitialized;
  ASSERT_TRUE(restarted);
  const WorldModel& w = scene.world();
  ASSERT_LT((w.pose().position - kAfter.pose.position).norm(), 0.3);
  EXPECT_LT((w.ball().position() - ball.head<2>()).norm(), 0.1);
  const TrackedPlayer* teammate = w.players().find(true, 9);
  ASSERT_NE(teammate, nullptr);
  EXPECT_LT((teammate->position - mate).norm(), 0.15);
}

TEST(PoseJump, BallTrackerKeepsItsPlaceRelativeToTheRobot) {
  BallTracker ball;
  ball.reset({-2, 1}, Eigen::Matrix2d::Identity() * 0.01);
  const Pose2 from{{-3, 1}, 0}, to{{5, 5}, kPi / 2};
  ball.moveWithPose(from, to, Eigen::Matrix2d::Identity() * 0.04);
  // 1 m ahead of the robot before, 1 m ahead (now +y) after.
  EXPECT_NEAR(ball.position().x(), 5, 1e-12);
  EXPECT_NEAR(ball.position().y(), 6, 1e-12);
  EXPECT_NEAR(ball.positionCovariance()(0, 0), 0.05, 1e-12);
  EXPECT_NEAR(ball.positionCovariance()(1, 1), 0.05, 1e-12);
  EXPECT_NEAR(ball.positionCovariance()(0, 1), 0, 1e-12);
}

TEST(PoseJump, BallTrackerTurnsTheVelocityWithTheRobot) {
  BallTracker ball;
  ball.reset({0, 0}, Eigen::Matrix2d::Identity() * 0.01);
  ball.update({0.0, 0.0}, Eigen::Matrix2d::Identity() * 0.01);
  ball.predict(0.02);
  ASSERT_TRUE(ball.update({0.02, 0.0}, Eigen::Matrix2d::Identity() * 1e-4));
  const Eigen::Vector2d v = ball.velocity();
  ASSERT_GT(v.x(), 0.1);
  ball.moveWithPose(Pose2{{0, 0}, 0}, Pose2{{0, 0}, kPi}, Eigen::Matrix2d::Zero());
  EXPECT_NEAR(ball.velocity().x(), -v.x(), 1e-9);
  EXPECT_NEAR(ball.velocity().y(), -v.y(), 1e-9);
}

TEST(PoseJump, PlayerTrackerMovesOnlyRecentSightings) {
  PlayerTracker players;
  const Eigen::Matrix2d c = Eigen::Matrix2d::Identity() * 0.01;
  players.observe(false, 3, {1, 0}, c, 1.0, false, true);  // seen before the cut
  players.observe(false, 4, {2, 0}, c, 2.0, false, true);  // seen after it
  players.observe(true, 5, {3, 0}, c, 2.0, false, false);  // heard: its own field coordinates
  players.moveWithPose(Pose2{{0, 0}, 0}, Pose2{{0, 0}, kPi / 2}, 1.5, Eigen::Matrix2d::Zero());
  EXPECT_NEAR(players.find(false, 3)->position.x(), 1, 1e-12);
  EXPECT_NEAR(players.find(false, 4)->position.x(), 0, 1e-12);
  EXPECT_NEAR(players.find(false, 4)->position.y(), 2, 1e-12);
  EXPECT_NEAR(players.find(true, 5)->position.x(), 3, 1e-12);
}

}  // namespace
}  // namespace roost::world
