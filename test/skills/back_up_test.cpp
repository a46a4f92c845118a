// The second player at the ball (second_to_ball, backUpSpot, the back_up leaf) and kickable_forward, on
// constructed positions and synthetic worlds (docs/soccer.md, session 8).
#include "roost/skills/back_up.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "roost/skills/register.hpp"
#include "roost/skills/team_predicates.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using behavior::Status;
using Kind = motion::MotionRequest::Kind;
using world::degToRad;

const world::Field kField;  // 30 x 20 m: the own goal at (-15, 0)

void settle(test::SkillWorld& w, Eigen::Vector2d position, double headingDeg, Eigen::Vector2d ball) {
  w.place(position, headingDeg);
  w.setBall(ball);
  if ((ball - position).norm() < 0.6) w.cam.headPitch = degToRad(-40);
  w.stand(150);
  ASSERT_TRUE(w.world.self().initialized());
}

TEST(BackUpSpot, LiesOnTheOwnGoalsSideOfTheBallTurnedToTheGivenSide) {
  const Eigen::Vector2d ball(0, 3);
  const Eigen::Vector2d spot = backUpSpot(kField, ball, -1);
  EXPECT_NEAR((spot - ball).norm(), 1.1, 1e-9);
  EXPECT_LT(spot.x(), ball.x() - 0.8);  // between the ball and the own goal
  // Turned by 30 deg off the line to the own goal's centre, to the -y side.
  const Eigen::Vector2d toGoal = (kField.ownGoal() - ball).normalized();
  const Eigen::Vector2d toSpot = (spot - ball).normalized();
  EXPECT_NEAR(std::acos(toGoal.dot(toSpot)), degToRad(30), 1e-9);
  EXPECT_LT(spot.y(), ball.y() + 1.1 * toGoal.y());
  // Mirrored ball and side, mirrored spot; a ball on the axis, side +1.
  const Eigen::Vector2d mirrored = backUpSpot(kField, {0, -3}, 1);
  EXPECT_NEAR(mirrored.x(), spot.x(), 1e-9);
  EXPECT_NEAR(mirrored.y(), -spot.y(), 1e-9);
  const Eigen::Vector2d axis = backUpSpot(kField, {0, 0}, 1);
  EXPECT_NEAR(axis.x(), -1.1 * std::cos(degToRad(30)), 1e-9);
  EXPECT_NEAR(axis.y(), 1.1 * std::sin(degToRad(30)), 1e-9);
  EXPECT_NEAR(backUpSpot(kField, {0, 0}, -1).y(), -axis.y(), 1e-9);
  // Straight behind the ball with angle 0; a ball in the corner keeps the spot inside the field.
  const Eigen::Vector2d straight = backUpSpot(kField, {0, 0}, 1, {2.0, 0});
  EXPECT_NEAR(straight.x(), -2.0, 1e-9);
  EXPECT_NEAR(straight.y(), 0, 1e-9);
  const Eigen::Vector2d corner = backUpSpot(kField, {-14.9, -9.9}, 1);
  EXPECT_LE(std::abs(corner.y()), 9.8 + 1e-9);
  EXPECT_GE(corner.x(), -14.8 - 1e-9);
}

TEST(BackUpSide, TowardsTheAxisWithHysteresisNearIt) {
  EXPECT_EQ(backUpSide(3, 0), -1);
  EXPECT_EQ(backUpSide(3, 1), -1);
  EXPECT_EQ(backUpSide(-3, -1), 1);
  EXPECT_EQ(backUpSide(0.6, 1), -1);
  // Within 0.5 m of the axis the previous side stays; without one, towards the axis (+1 on it).
  EXPECT_EQ(backUpSide(0.3, 1), 1);
  EXPECT_EQ(backUpSide(-0.3, -1), -1);
  EXPECT_EQ(backUpSide(0.3, 0), -1);
  EXPECT_EQ(backUpSide(0.0, 0), 1);
}

TEST(SecondToBall, IsTheOneNextAfterThePlayerWhoGoes) {
  // Alone: the closest, not the second.
  test::SkillWorld alone;
  settle(alone, {-3, 0}, 0, {0, 0});
  EXPECT_TRUE(isClosestToBall(alone.world, 0.3));
  EXPECT_FALSE(isSecondToBall(alone.world, 0.3));
  EXPECT_EQ(teammatesAheadForBall(alone.world, 0.3), 0);
  // One teammate 1 m from the ball, this agent (#7) 3 m: second.
  test::SkillWorld one;
  one.others = {{test::SkillWorld::kTeam, 9, {-1, 0.3}}};
  settle(one, {-3, 0}, 0, {0, 0});
  ASSERT_EQ(one.world.players().teammates().size(), 1u);
  EXPECT_FALSE(isClosestToBall(one.world, 0.3));
  EXPECT_TRUE(isSecondToBall(one.world, 0.3));
  // Two nearer: third, neither.
  test::SkillWorld two;
  two.others = {{test::SkillWorld::kTeam, 9, {-1, 0.3}}, {test::SkillWorld::kTeam, 5, {-2, -0.4}}};
  settle(two, {-3, 0}, 0, {0, 0});
  ASSERT_EQ(two.world.players().teammates().size(), 2u);
  EXPECT_EQ(teammatesAheadForBall(two.world, 0.3), 2);
  EXPECT_FALSE(isSecondToBall(two.world, 0.3));
  // The keeper nearer does not count: still the one who goes.
  test::SkillWorld keeper;
  keeper.others = {{test::SkillWorld::kTeam, 1, {-1, 0.3}}};
  settle(keeper, {-3, 0}, 0, {0, 0});
  EXPECT_TRUE(isClosestToBall(keeper.world, 0.3));
  EXPECT_FALSE(isSecondToBall(keeper.world, 0.3));
}

TEST(BackUpLeaf, WalksToTheSpotFacingTheBallAndStandsThere) {
  // 4 m behind the ball: walks forward towards the spot.
  test::SkillWorld far;
  settle(far, {-4, 0}, 0, {0, 0});
  BackUp leaf;
  far.resetRequest();
  EXPECT_EQ(leaf.tick(far.context, {}), Status::Running);
  EXPECT_EQ(far.request.kind, Kind::kWalk);
  EXPECT_GT(far.request.walk.vx, 0);
  // At the spot, facing the ball: done, standing.
  // (A ball 0.2 m off the axis on the -y side: a fresh leaf takes side +1, towards the axis.)
  const Eigen::Vector2d ball(0, -0.2);
  const Eigen::Vector2d spot = backUpSpot(kField, ball, 1);
  test::SkillWorld at;
  const Eigen::Vector2d toBall = ball - spot;
  settle(at, spot, world::radToDeg(std::atan2(toBall.y(), toBall.x())), ball);
  BackUp fresh;
  at.resetRequest();
  EXPECT_EQ(fresh.tick(at.context, {}), Status::Success);
  // No ball: no target, no capability.
  test::SkillWorld none;
  none.place({-4, 0}, 0);
  none.stand(150);
  EXPECT_EQ(leaf.capability(none.context, {}).value, 0.0);
}

TEST(BackUpLeaf, APlayerBeyondTheBallGoesRoundItNotThroughIt) {
  // The robot 0.5 m on the far side of the ball, the spot 1.1 m on this side: the way must not cross the
  // ball's 1 m disc, so the first step is not straight at the ball (the crowding rule).
  test::SkillWorld w;
  settle(w, {0.5, 0}, 180, {0, 0});
  BackUp leaf;
  w.resetRequest();
  leaf.tick(w.context, {});
  ASSERT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_LE(w.request.walk.vx, 0.0);  // no step towards the ball, which is straight ahead
}

TEST(KickableForward, ACleanBallAnywhereFacingTheGoalMouth) {
  behavior::Registry registry;
  registerSkills(registry);
  const auto* pred = registry.findPredicate("kickable_forward");
  ASSERT_NE(pred, nullptr);
  // In the own half, facing the goal, the ball at the left foot's kick spot.
  test::SkillWorld w;
  settle(w, {-6, 0}, 0, {-5.83, 0.055});
  EXPECT_GE(kickValueNow(w.context), 0.8);
  EXPECT_TRUE(pred->fn(w.context, {}));
  // The same 4 cm off the foot's line (kickable's 0.5, session 7): not clean.
  test::SkillWorld off;
  settle(off, {-6, 0}, 0, {-5.83, 0.095});
  EXPECT_LT(kickValueNow(off.context), 0.8);
  EXPECT_FALSE(pred->fn(off.context, {}));
  // Facing 20 deg off the goal: the kick would go wide of the mouth.
  test::SkillWorld turned;
  const Eigen::Vector2d foot(0.17 * std::cos(degToRad(20)) - 0.055 * std::sin(degToRad(20)),
                             0.17 * std::sin(degToRad(20)) + 0.055 * std::cos(degToRad(20)));
  settle(turned, {-6, 0}, 20, Eigen::Vector2d(-6, 0) + foot);
  EXPECT_LT(kickValueNow(turned.context), 0.8);
}

}  // namespace
}  // namespace roost::skills
