// The kick's aim correction (docs/motion.md, "Kick series (session 8)"): the ball leaves kKickOutwardDeg
// outward of the torso's heading, so the kick's aim and kickable_cleanly judge the ball's line, not the
// torso's. Constructed states.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "roost/skills/kick.hpp"
#include "roost/skills/register.hpp"
#include "roost/world/angles.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using world::degToRad;

TEST(KickAim, TheBallGoesOutwardOfTheTorsoAndKickHeadingTurnsItBack) {
  KickGeometry g;
  EXPECT_EQ(g.outwardDeg, 0);  // the plain geometry has none: kickGeometry(type) sets it
  EXPECT_EQ(kickGeometry(0).outwardDeg, kKickOutwardDeg);
  g.outwardDeg = 3.5;
  EXPECT_NEAR(kickDirection(0, /*left=*/true, g), degToRad(3.5), 1e-12);    // a left kick goes left
  EXPECT_NEAR(kickDirection(0, /*left=*/false, g), degToRad(-3.5), 1e-12);  // a right kick goes right
  EXPECT_NEAR(kickHeading(degToRad(20), true, g), degToRad(16.5), 1e-12);   // the torso aims inward
  EXPECT_NEAR(kickHeading(degToRad(20), false, g), degToRad(23.5), 1e-12);
  for (const bool left : {true, false}) {
    for (const double h : {-3.1, -1.0, 0.0, 0.7, 3.1})
      EXPECT_NEAR(world::normalizeAngle(kickHeading(kickDirection(h, left, g), left, g) - h), 0, 1e-12);
  }
}

TEST(KickAim, TheKickIsBestWithTheTorsoTurnedInwardByTheOutwardAngle) {
  KickGeometry g;
  g.outwardDeg = 3.5;
  const Eigen::Vector2d goal(15, 0);
  for (const bool left : {true, false}) {
    const Eigen::Vector2d ball(g.spotX, left ? g.footY : -g.footY);  // in front of that foot
    // From the ball at the origin of the own frame the goal lies straight ahead (the pose's position is
    // the torso's, ball.x() behind it).
    const double toGoal = std::atan2(goal.y() - ball.y(), goal.x() - ball.x());
    const world::Pose2 facingGoal{{0, 0}, toGoal};
    const world::Pose2 inward{{0, 0}, kickHeading(toGoal, left, g)};
    const KickChoice straight = chooseKick(ball, facingGoal, goal, g);
    const KickChoice aimed = chooseKick(ball, inward, goal, g);
    EXPECT_EQ(aimed.left, left);
    EXPECT_GT(aimed.value, 0.999) << left;
    EXPECT_LT(straight.value, aimed.value) << left;
    // The same 3.5 deg turned outward instead doubles the ball's error: less again.
    const world::Pose2 outward{{0, 0}, world::normalizeAngle(2 * toGoal - inward.heading)};
    EXPECT_LT(chooseKick(ball, outward, goal, g).value, straight.value) << left;
  }
}

// kickable_cleanly for a robot facing straight down the field (heading 0) with the ball at its kick spot
// 2 m before the goal line, `ballY` m off the centre line (left foot for ballY > 0, right for < 0).
bool kickableCleanly(double ballY) {
  behavior::Registry r;
  registerSkills(r);
  test::SkillWorld w;
  const KickGeometry g = kickGeometry(w.player.robotType);
  const bool left = ballY > 0;
  const Eigen::Vector2d ball(13, ballY);
  const Eigen::Vector2d torso = ball - Eigen::Vector2d(g.spotX, left ? g.footY : -g.footY);
  w.place(torso, 0);
  w.setBall(ball);
  w.cam.headPitch = degToRad(-40);  // a ball at the feet is only in view with the head pitched down
  w.mode = protocol::PlayMode::kPlayOn;
  w.stand(150);
  EXPECT_LT((w.world.pose().position - torso).norm(), 0.05);
  EXPECT_TRUE(w.world.ball().known());
  const auto* p = r.findPredicate("kickable_cleanly");
  EXPECT_NE(p, nullptr);
  return p != nullptr && p->fn(w.context, {});
}

TEST(KickAim, KickableCleanlyJudgesTheBallsLineNotTheTorsos) {
  // The goal is 2.1 m wide, shotOnGoal keeps 0.15 m off the posts: the line must cross within |y| 0.9.
  // The torso's line from y 0.85 crosses at 0.85 (inside), the ball's, kKickOutwardDeg (2-5 deg) outward
  // over 2 m, at 0.92-1.02 (outside the margin): no clean shot. From 0.7 the ball's line crosses at
  // 0.77-0.87: clean.
  ASSERT_GT(kKickOutwardDeg, 2.0);
  ASSERT_LT(kKickOutwardDeg, 5.0);
  EXPECT_FALSE(kickableCleanly(0.85));
  EXPECT_FALSE(kickableCleanly(-0.85));  // the right foot's kick goes right
  EXPECT_TRUE(kickableCleanly(0.7));
  EXPECT_TRUE(kickableCleanly(-0.7));
}

}  // namespace
}  // namespace roost::skills
