#include "roost/skills/walk_control.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "roost/world/angles.hpp"

namespace roost::skills {
namespace {

using world::degToRad;

const motion::WalkRequest kMax{0.3, 0.12, 0.24};

WalkTarget to(double x, double y, std::optional<double> heading = std::nullopt, double tolerance = 0.1,
              double headingTolerance = 0.1) {
  return {{x, y}, heading, tolerance, headingTolerance};
}

TEST(WalkControl, FarTargetAheadWalksStraightAtFullSpeed) {
  const WalkCommand c = walkToward({{0, 0}, 0}, to(5, 0), kMax);
  EXPECT_DOUBLE_EQ(c.walk.vx, kMax.vx);
  EXPECT_DOUBLE_EQ(c.walk.vy, 0);
  EXPECT_DOUBLE_EQ(c.walk.omega, 0);
  EXPECT_NEAR(c.distance, 5, 1e-12);
  EXPECT_FALSE(c.arrived);
}

TEST(WalkControl, TurnsTowardsATargetAndSlowsDownWhileItIsOffToTheSide) {
  // From (1, 1) facing +y (90 deg) the point (1, -4) is straight behind: turn, no forward speed.
  const WalkCommand behind = walkToward({{1, 1}, degToRad(90)}, to(1, -4), kMax);
  EXPECT_NEAR(std::abs(behind.bearing), world::kPi, 1e-9);
  EXPECT_NEAR(std::abs(behind.walk.omega), kMax.omega, 1e-12);
  EXPECT_DOUBLE_EQ(behind.walk.vx, 0);
  // 30 deg to the left, 2 m away: turn left (saturated) and walk at cos^2(30 deg) of the P term.
  const Eigen::Vector2d target(2 * std::cos(degToRad(30)), 2 * std::sin(degToRad(30)));
  const WalkCommand left = walkToward({{0, 0}, 0}, to(target.x(), target.y()), kMax);
  EXPECT_NEAR(left.bearing, degToRad(30), 1e-9);
  EXPECT_GT(left.walk.omega, 0);
  EXPECT_NEAR(left.walk.vx, std::min(kMax.vx, 2 * 0.75), 1e-9);
  // A right-hand target turns right.
  EXPECT_LT(walkToward({{0, 0}, 0}, to(2, -1), kMax).walk.omega, 0);
}

TEST(WalkControl, NearTheTargetStepsSidewaysAndTurnsToTheFinalHeading) {
  const WalkTarget t = to(0.1, 0.3, degToRad(90));
  const WalkCommand c = walkToward({{0, 0}, 0}, t, kMax);
  EXPECT_NEAR(c.walk.vx, 0.1, 1e-9);
  EXPECT_NEAR(c.walk.vy, kMax.vy, 1e-9);  // 0.3 saturated at 0.12
  EXPECT_NEAR(c.walk.omega, kMax.omega, 1e-9);
  EXPECT_NEAR(c.headingError, degToRad(90), 1e-9);
  // Behind and close: step back at most half the forward speed.
  EXPECT_NEAR(walkToward({{0, 0}, 0}, to(-0.5, 0, 0.0), kMax).walk.vx, -0.15, 1e-9);
}

TEST(WalkControl, ArrivesWithinTheTolerancesAndRequestsNothingThen) {
  const WalkTarget t = to(1.05, 2, degToRad(10), 0.1, degToRad(5));
  const WalkCommand there = walkToward({{1, 2}, degToRad(8)}, t, kMax);
  EXPECT_TRUE(there.arrived);
  EXPECT_EQ(there.walk.vx, 0);
  EXPECT_EQ(there.walk.omega, 0);
  // In place, but facing 20 deg off: not arrived, turns on the spot.
  const WalkCommand turning = walkToward({{1, 2}, degToRad(-10)}, t, kMax);
  EXPECT_FALSE(turning.arrived);
  EXPECT_EQ(turning.walk.vx, 0);
  EXPECT_GT(turning.walk.omega, 0);
  // Without a final heading any heading will do.
  EXPECT_TRUE(walkToward({{1, 2}, 3.0}, to(1.05, 2), kMax).arrived);
}

TEST(WalkControl, CapabilityFallsWithTheWalkingTime) {
  const WalkCommand nearC = walkToward({{0, 0}, 0}, to(1, 0), kMax);
  const WalkCommand farC = walkToward({{0, 0}, 0}, to(8, 0), kMax);
  const WalkCommand behindC = walkToward({{0, 0}, 0}, to(-1, 0), kMax);
  EXPECT_NEAR(walkTime(farC, kMax), 8 / 0.3, 1e-9);
  EXPECT_GT(walkTime(behindC, kMax), walkTime(nearC, kMax));  // the same distance plus a half turn
  EXPECT_DOUBLE_EQ(capabilityFromTime(0, 10), 1.0);
  EXPECT_DOUBLE_EQ(capabilityFromTime(10, 10), 0.5);
  EXPECT_GT(capabilityFromTime(walkTime(nearC, kMax), 10), capabilityFromTime(walkTime(farC, kMax), 10));
  EXPECT_EQ(capabilityFromTime(std::nan(""), 10), 0.0);
}

TEST(WalkControl, ASmallRemainingErrorStillGetsARealStep) {
  // 3 cm to the left of the target's tolerance: a P term of 0.03 m/s would be a quarter of the sideways
  // maximum and less than a tenth of the forward one; the gait makes no step for that.
  const WalkCommand side = walkToward({{0, 0}, 0}, to(0, 0.03, 0.0, 0.01, 0.1), kMax);
  EXPECT_FALSE(side.arrived);
  EXPECT_NEAR(side.walk.vy, WalkGains{}.minStepFraction * kMax.vy, 1e-9);
  EXPECT_NEAR(side.walk.vx, 0, 1e-9);
  // The direction stays that of the error: 2 cm ahead and 1 cm left scale together.
  const WalkCommand diag = walkToward({{0, 0}, 0}, to(0.02, 0.01, 0.0, 0.01, 0.1), kMax);
  const double fraction = std::max(diag.walk.vx / kMax.vx, diag.walk.vy / kMax.vy);
  EXPECT_NEAR(fraction, WalkGains{}.minStepFraction, 1e-9);
  EXPECT_NEAR(diag.walk.vx / diag.walk.vy, 2.0, 1e-9);
  // A small heading error gets at least the minimum turn rate, in its direction.
  const WalkCommand turn = walkToward({{0, 0}, 0}, to(0, 0, degToRad(-1.5), 0.01, degToRad(1)), kMax);
  EXPECT_NEAR(turn.walk.omega, -WalkGains{}.minTurnFraction * kMax.omega, 1e-9);
  // Within the tolerances: nothing, as before.
  EXPECT_TRUE(walkToward({{0, 0}, 0}, to(0.005, 0, 0.0, 0.01, 0.1), kMax).arrived);
  // With the minimum switched off the plain P term remains.
  WalkGains plain;
  plain.minStepFraction = 0;
  EXPECT_NEAR(walkToward({{0, 0}, 0}, to(0, 0.03, 0.0, 0.01, 0.1), kMax, plain).walk.vy, 0.03, 1e-9);
}

// The robot at the origin facing +x, the ball 2.5 m ahead: inside the band of a 2.2 m disc.
TEST(WalkControl, KeepOutTakesOutTheStepTowardsTheDiscAndKeepsTheRest) {
  const KeepOut ball{{2.5, 0}, 2.2, 1.0};
  const motion::WalkRequest walk = keepOutOf({{0, 0}, 0}, ball, {0.3, 0.1, 0.2}, kMax);
  EXPECT_NEAR(walk.vx, 0, 1e-12);     // straight at the ball: removed
  EXPECT_DOUBLE_EQ(walk.vy, 0.1);     // across: kept
  EXPECT_DOUBLE_EQ(walk.omega, 0.2);  // turning: kept
  const motion::WalkRequest away = keepOutOf({{0, 0}, 0}, ball, {-0.1, 0, 0}, kMax);
  EXPECT_DOUBLE_EQ(away.vx, -0.1);  // away from it: kept
}

TEST(WalkControl, KeepOutStepsOutOfTheDiscAndIgnoresItBeyondTheBand) {
  const KeepOut ball{{0, 1.0}, 2.2, 1.0};  // 1 m to the left: inside
  const motion::WalkRequest out = keepOutOf({{0, 0}, 0}, ball, {0.3, 0, 0}, kMax);
  EXPECT_LT(out.vy, 0);                   // steps right, away from the ball
  EXPECT_NEAR(out.vx, 0.3, 1e-12);        // the forward part does not approach it
  const KeepOut far{{0, 3.5}, 2.2, 1.0};  // beyond radius + band
  const motion::WalkRequest free = keepOutOf({{0, 0}, 0}, far, {0.3, 0.1, 0}, kMax);
  EXPECT_DOUBLE_EQ(free.vx, 0.3);
  EXPECT_DOUBLE_EQ(free.vy, 0.1);
  const KeepOut nan{{std::nan(""), 0}, 2.2, 1.0};
  const motion::WalkRequest same = keepOutOf({{0, 0}, 0}, nan, {0.3, 0.1, 0}, kMax);
  EXPECT_DOUBLE_EQ(same.vx, 0.3);
}

}  // namespace
}  // namespace roost::skills
