// The position leaf's loose-ball spot (near_ball, near_angle) and its distance from robots lying
// (lying_distance), on constructed positions and synthetic worlds (docs/soccer.md, session 10). With both
// parameters at their defaults the spot is the formation spot of before.
#include "roost/skills/positioning.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "skill_world.hpp"

namespace roost::skills {
namespace {

using behavior::Status;
using Kind = motion::MotionRequest::Kind;
using world::degToRad;

void settle(test::SkillWorld& w, Eigen::Vector2d position, double headingDeg, Eigen::Vector2d ball) {
  w.place(position, headingDeg);
  w.setBall(ball);
  w.stand(150);
  ASSERT_TRUE(w.world.self().initialized());
}

TEST(NearBallSpot, AtTheAngleOffTheirGoalsDirectionOnTheGivenSide) {
  const FormationParams open;  // the clamp of the defaults: [-14, 13] x [-9, 9]
  const Eigen::Vector2d ball(2, 1);
  const Eigen::Vector2d left = nearBallSpot(ball, 1, 1.8, 60, open);
  EXPECT_NEAR((left - ball).norm(), 1.8, 1e-9);
  EXPECT_NEAR(left.x(), 2 + 1.8 * std::cos(degToRad(60)), 1e-9);  // ahead of the ball, towards their goal
  EXPECT_NEAR(left.y(), 1 + 1.8 * std::sin(degToRad(60)), 1e-9);
  const Eigen::Vector2d right = nearBallSpot(ball, -1, 1.8, 60, open);
  EXPECT_NEAR(right.x(), left.x(), 1e-9);
  EXPECT_NEAR(right.y(), 1 - 1.8 * std::sin(degToRad(60)), 1e-9);
  // 180 deg: straight behind the ball, on the own goal's side.
  const Eigen::Vector2d behind = nearBallSpot(ball, 1, 1.5, 180, open);
  EXPECT_NEAR(behind.x(), 0.5, 1e-9);
  EXPECT_NEAR(behind.y(), 1, 1e-9);
  // At the touch line the spot stays inside the clamp.
  const Eigen::Vector2d edge = nearBallSpot({12.5, 8.5}, 1, 1.8, 60, open);
  EXPECT_LE(edge.x(), 13 + 1e-9);
  EXPECT_LE(edge.y(), 9 + 1e-9);
}

TEST(NearBallSide, TheHomesSideOrTowardsTheAxisWhenLevel) {
  EXPECT_EQ(nearBallSide({-5, 4}, {0, 1}), 1);
  EXPECT_EQ(nearBallSide({-5, -4}, {0, 1}), -1);
  // Level with the ball (within 0.5 m): towards the long axis; on the axis, +y.
  EXPECT_EQ(nearBallSide({-5, 3.2}, {0, 3}), -1);
  EXPECT_EQ(nearBallSide({-5, -3.2}, {0, -3}), 1);
  EXPECT_EQ(nearBallSide({-5, 0}, {0, 0}), 1);
}

TEST(AwayFromLying, ThePushOutOfEveryLyingRobotsCircle) {
  const Eigen::Vector2d spot(0, 0);
  // Nobody near, or distance 0: unchanged.
  EXPECT_EQ(awayFromLying(spot, {{2, 0}}, 0.7), spot);
  EXPECT_EQ(awayFromLying(spot, {{0.2, 0}}, 0), spot);
  // A robot lying 0.3 m ahead: the spot moves away from it to 0.7 m.
  const Eigen::Vector2d moved = awayFromLying(spot, {{0.3, 0}}, 0.7);
  EXPECT_NEAR(moved.x(), 0.3 - 0.7, 1e-9);
  EXPECT_NEAR(moved.y(), 0, 1e-9);
  // Two robots lying 0.9 m apart with the spot between them: no point on their line is clear, so the
  // spot goes sideways, clear of both.
  const std::vector<Eigen::Vector2d> two = {{0, 0.3}, {0, -0.6}};
  const Eigen::Vector2d both = awayFromLying(spot, two, 0.7);
  EXPECT_GE((both - two[0]).norm(), 0.7 - 1e-9);
  EXPECT_GE((both - two[1]).norm(), 0.7 - 1e-9);
  EXPECT_GT(std::abs(both.x()), 0.3);
  EXPECT_LT((both - spot).norm(), 0.8);  // the nearest clear point, not anywhere
}

TEST(PositionSpot, DefaultsKeepTheFormationSpot) {
  test::SkillWorld w;
  w.player.home = {-6, 2};
  // A robot lying on the formation spot changes nothing by default.
  w.others = {{"Other", 4, {-5.5, 2.3}, 0.1}};
  settle(w, {-8, 0}, 0, {1, 1});
  ASSERT_EQ(w.world.players().opponents().size(), 1u);
  ASSERT_TRUE(w.world.players().opponents().front().fallen);
  Position leaf;
  const Eigen::Vector2d formation = formationSpot(w.player.home, w.world.ball().position(), leaf.formation());
  EXPECT_LT((leaf.spot(w.world, w.player.home) - formation).norm(), 1e-9);
  EXPECT_NEAR(formation.x(), -6 + 0.5 * w.world.ball().position().x(), 1e-9);
}

TEST(PositionSpot, NearBallStandsAheadBesideTheBallAndWalksThere) {
  test::SkillWorld w;
  w.player.home = {-6, 3};  // home on the +y side of the ball
  settle(w, {-3, 0}, 0, {0, 0});
  Position leaf;
  leaf.nearBall = 1.8;
  leaf.nearAngleDeg = 60;
  const Eigen::Vector2d ball = w.world.ball().position();
  const Eigen::Vector2d spot = leaf.spot(w.world, w.player.home);
  EXPECT_NEAR((spot - ball).norm(), 1.8, 1e-6);
  EXPECT_GT(spot.x(), ball.x() + 0.8);  // on their goal's side
  EXPECT_GT(spot.y(), ball.y() + 1.5);  // and on the home's side
  // min_ball_distance larger than near_ball: the larger radius.
  leaf.minBallDistance = 2.3;
  EXPECT_NEAR((leaf.spot(w.world, w.player.home) - ball).norm(), 2.3, 1e-6);
  leaf.minBallDistance = 0;
  // From 3 m behind the ball the leaf walks (and not straight at the ball: the spot is 1.56 m to the left).
  w.resetRequest();
  EXPECT_EQ(leaf.tick(w.context, {}), Status::Running);
  ASSERT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_GT(w.request.walk.vx + std::abs(w.request.walk.vy) + std::abs(w.request.walk.omega), 0);
  // At the spot facing the ball: Success (the agent stands).
  test::SkillWorld at;
  at.player.home = w.player.home;
  const Eigen::Vector2d toBall = Eigen::Vector2d(0, 0) - spot;
  settle(at, spot, world::radToDeg(std::atan2(toBall.y(), toBall.x())), {0, 0});
  at.resetRequest();
  EXPECT_EQ(leaf.tick(at.context, {}), Status::Success);
}

TEST(PositionSpot, LyingDistanceKeepsTheSpotAwayFromARobotOnTheGround) {
  test::SkillWorld w;
  w.player.home = {-6, 2};
  const Eigen::Vector2d ball(1, 1);
  Position leaf;
  leaf.lyingDistance = 0.7;
  const Eigen::Vector2d formation = formationSpot(w.player.home, ball, leaf.formation());
  // An opponent lying 0.3 m from the formation spot, a teammate standing 0.3 m from it on the other side.
  w.others = {{"Other", 4, formation + Eigen::Vector2d(0.3, 0), 0.1},
              {test::SkillWorld::kTeam, 3, formation + Eigen::Vector2d(0, -0.3)}};
  settle(w, {-8, 0}, 0, ball);
  ASSERT_EQ(w.world.players().players().size(), 2u);
  const Eigen::Vector2d spot = leaf.spot(w.world, w.player.home);
  const auto& lying = w.world.players().opponents().front();
  ASSERT_TRUE(lying.fallen);
  EXPECT_GE((spot - lying.position).norm(), 0.7 - 1e-6);
  EXPECT_LT((spot - formation).norm(), 0.6);  // moved only as far as it takes (about 0.4 m)
  EXPECT_LT(spot.x(), formation.x());         // away from the robot on the ground
  // The same robot standing: the formation spot (walking round standing robots is avoidance's job).
  test::SkillWorld standing;
  standing.player.home = w.player.home;
  standing.others = {{"Other", 4, formation + Eigen::Vector2d(0.3, 0)}};
  settle(standing, {-8, 0}, 0, ball);
  EXPECT_LT((leaf.spot(standing.world, standing.player.home) -
             formationSpot(standing.player.home, standing.world.ball().position(), leaf.formation()))
                .norm(),
            1e-9);
}

}  // namespace
}  // namespace roost::skills
