// attackTarget, the dribble's turn in place near its spot and limitTurnWhileStepping, on constructed
// positions (docs/soccer.md, session 7).
#include "roost/skills/attack_target.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "roost/skills/dribble.hpp"
#include "roost/skills/kick.hpp"
#include "roost/skills/walk_control.hpp"
#include "roost/world/angles.hpp"

namespace roost::skills {
namespace {

using world::degToRad;

const world::Field kField;                        // 30 x 20 m, goal 2.1 m wide: the opponent goal at (15, 0)
const motion::WalkRequest kGait{0.3, 0.16, 0.9};  // conf/gaits/omni.xml's <speed>

TEST(AttackTarget, FromTheMiddleOfTheFieldItIsInsideTheGoalAtTheBallsSideKeptOffThePosts) {
  const Eigen::Vector2d centre = attackTarget(kField, {0, 0});
  EXPECT_DOUBLE_EQ(centre.x(), 15.5);
  EXPECT_DOUBLE_EQ(centre.y(), 0);
  const Eigen::Vector2d wide = attackTarget(kField, {5, 6});
  EXPECT_DOUBLE_EQ(wide.x(), 15.5);
  EXPECT_DOUBLE_EQ(wide.y(), 2.1 / 2 - 0.3);  // the ball's side, 0.3 m inside the post
  EXPECT_DOUBLE_EQ(attackTarget(kField, {5, -6}).y(), -(2.1 / 2 - 0.3));
}

TEST(AttackTarget, ABallJustBeforeTheGoalLineIsPushedStraightIn) {
  // Session 6, seed 3 at 287 s: the ball 4 cm short of the line, 0.5 m off the centre. Towards the goal's
  // centre the line ran along the goal line; now it goes in.
  const Eigen::Vector2d ball(14.96, 0.5);
  const Eigen::Vector2d line = attackTarget(kField, ball) - ball;
  EXPECT_GT(line.x(), 0);
  EXPECT_NEAR(line.y(), 0, 1e-12);
}

TEST(AttackTarget, FromTheGoalLineBesideTheGoalItAimsBackInFrontOfTheGoal) {
  // Our corner (SoccerCornerTest): the ball on the goal line, 5.5 m off the centre. The line into the goal
  // would be 83 deg off the x axis (along the goal line, the push going out); the target is in front of
  // the goal instead.
  const Eigen::Vector2d ball(14.96, 5.5);
  const Eigen::Vector2d t = attackTarget(kField, ball);
  EXPECT_DOUBLE_EQ(t.x(), 15 - 1.5);
  EXPECT_DOUBLE_EQ(t.y(), 2.1 / 2 - 0.3);
  // The same ball 3 m out from the goal line still goes into the goal.
  EXPECT_DOUBLE_EQ(attackTarget(kField, {12, 5.5}).x(), 15.5);
  // A ball beyond the goal line (not in play) gets a target in the field, not behind it.
  EXPECT_LT(attackTarget(kField, {15.8, 0}).x(), 15);
}

TEST(DribbleDecision, NearTheSpotWithALargeTurnLeftItTurnsInPlaceFirst) {
  // 0.3 m behind the ball on the line to the goal, but facing the touch line (+y): turn, no step.
  const world::Pose2 pose{{-0.3, 0}, degToRad(90)};
  const Eigen::Vector2d ball(0, 0);
  const auto d = decideDribble(pose, ball, pose.toLocal(ball), {15, 0}, kGait, {});
  EXPECT_FALSE(d.inControl);
  EXPECT_DOUBLE_EQ(d.walk.vx, 0);
  EXPECT_DOUBLE_EQ(d.walk.vy, 0);
  EXPECT_DOUBLE_EQ(d.walk.omega, -kGait.omega);  // to the right, at the gait's full turn
  // Facing within the 45 deg: it steps and turns together as before.
  const world::Pose2 almost{{-0.3, 0}, degToRad(30)};
  const auto e = decideDribble(almost, ball, almost.toLocal(ball), {15, 0}, kGait, {});
  EXPECT_NE(e.walk.vx, 0);
  EXPECT_LT(e.walk.omega, 0);
}

TEST(DribbleDecision, OnTheWayRoundTheBallItTurnsTowardsTheAimOnceNearTheWaypoint) {
  // Beside the ball on the goal's side, facing the own goal (-x): the waypoint is 0.35 m behind and
  // beside the ball; within the near distance of it the robot turns to the aim (+x) first.
  const world::Pose2 pose{{0.1, 0.4}, world::kPi};
  const Eigen::Vector2d ball(0, 0);
  const auto d = decideDribble(pose, ball, pose.toLocal(ball), {15, 0}, kGait, {});
  EXPECT_FALSE(d.inControl);
  EXPECT_DOUBLE_EQ(d.walk.vx, 0);
  EXPECT_DOUBLE_EQ(std::abs(d.walk.omega), kGait.omega);
}

TEST(ShotOnGoal, TheTorsosLineFromTheBallMustCrossTheGoalLineInsideThePosts) {
  EXPECT_TRUE(shotOnGoal(kField, {11, 0}, 0));
  // Session 7's seed 4 at 109 s: from (11.78, -1.32) facing straight ahead the ball went to y = -1.29,
  // past the post at -1.05.
  EXPECT_FALSE(shotOnGoal(kField, {11.78, -1.32}, 0));
  EXPECT_TRUE(shotOnGoal(kField, {11.78, -1.32}, std::atan2(1.32, 3.22)));  // at the goal's centre
  // 0.15 m inside the post is the margin: 0.85 m off the centre at the line is in, 0.95 m is not.
  EXPECT_TRUE(shotOnGoal(kField, {13, 0.85}, 0));
  EXPECT_FALSE(shotOnGoal(kField, {13, 0.95}, 0));
  EXPECT_FALSE(shotOnGoal(kField, {13, 0}, world::kPi));  // facing the own goal
  EXPECT_FALSE(shotOnGoal(kField, {15.2, 0}, 0));         // beyond the goal line
}

TEST(LimitTurnWhileStepping, StandingTurnsAtTheFullRateAFullStepAtTheSteppingFraction) {
  const motion::WalkRequest turn = limitTurnWhileStepping({0, 0, 0.9}, kGait, 0.27);
  EXPECT_DOUBLE_EQ(turn.omega, 0.9);
  const motion::WalkRequest walking = limitTurnWhileStepping({0.3, 0, -0.9}, kGait, 0.27);
  EXPECT_DOUBLE_EQ(walking.vx, 0.3);  // the step is left alone
  EXPECT_NEAR(walking.omega, -0.27 * 0.9, 1e-12);
  // Half a sideways step: half way between.
  EXPECT_NEAR(limitTurnWhileStepping({0, 0.08, 0.9}, kGait, 0.27).omega, 0.9 * (1 - 0.73 * 0.5), 1e-12);
  // A small turn is not touched.
  EXPECT_DOUBLE_EQ(limitTurnWhileStepping({0.3, 0, 0.1}, kGait, 0.27).omega, 0.1);
}

}  // namespace
}  // namespace roost::skills
