// The shot from where the dribble leaves the ball (session 11): dribbleShot's window and the
// kickable_from_dribble predicate on constructed world states (docs/soccer.md "Session 11: attack").
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "roost/skills/kick.hpp"
#include "roost/skills/register.hpp"
#include "roost/world/angles.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using world::degToRad;

const world::Field kField(protocol::Side::kLeft);

// The robot at (12, 0) facing the goal, the ball at `local` (torso frame).
double shot(const Eigen::Vector2d& local, double headingDeg = 0, const Eigen::Vector2d& at = {12, 0}) {
  return dribbleShot(local, world::Pose2{at, degToRad(headingDeg)}, kField, kickGeometry(0)).value;
}

TEST(DribbleShot, TheBallBetweenTheFeetIsKickedWhereTheCleanKickIsNot) {
  const KickGeometry g = kickGeometry(0);
  // The ball centred 0.18 m ahead: kick_left (the side it is on, y >= 0), value 1; chooseKick's clean-kick
  // value for the same ball is far below kickable_cleanly's 0.8.
  const Eigen::Vector2d centred(0.18, 0.0);
  EXPECT_EQ(shot(centred), 1.0);
  EXPECT_TRUE(dribbleShot(centred, {{12, 0}, 0}, kField, g).left);
  EXPECT_LT(chooseKick(centred, {{12, 0}, 0}, kField.opponentGoal(), g).value, 0.4);
  // Just right of the centre line: the right foot.
  const KickChoice right = dribbleShot({0.18, -0.01}, {{12, 0}, 0}, kField, g);
  EXPECT_FALSE(right.left);
  EXPECT_EQ(right.value, 1.0);
  // In front of either foot and up to 0.015 m outside it.
  EXPECT_EQ(shot({0.17, g.footY}), 1.0);
  EXPECT_EQ(shot({0.19, -g.footY - 0.012}), 1.0);
}

TEST(DribbleShot, OutsideTheMeasuredWindowThereIsNoShot) {
  const KickGeometry g = kickGeometry(0);
  EXPECT_EQ(shot({0.15, 0.0}), 0.0);               // too near: the lift brushes it
  EXPECT_EQ(shot({0.21, 0.0}), 0.0);               // too far: the swing passes over it
  EXPECT_EQ(shot({0.24, 0.03}), 0.0);              // the dribble's far end
  EXPECT_EQ(shot({0.18, g.footY + 0.025}), 0.0);   // outside the left foot: the ball goes off
  EXPECT_EQ(shot({0.18, -g.footY - 0.025}), 0.0);  // outside the right foot
  EXPECT_EQ(shot({0.18, std::numeric_limits<double>::quiet_NaN()}), 0.0);  // no finite ball
}

TEST(DribbleShot, TheBallsLineMustCrossTheGoalMouth) {
  // From (12, 0) the mouth's inner 0.9 m either side is within ~16 deg; facing 30 deg off it is missed.
  EXPECT_EQ(shot({0.18, 0.0}, 30), 0.0);
  EXPECT_EQ(shot({0.18, 0.0}, -30), 0.0);
  EXPECT_EQ(shot({0.18, 0.0}, 8), 1.0);
  // Facing the own goal, and from beside the goal facing down the field past the post.
  EXPECT_EQ(shot({0.18, 0.0}, 180), 0.0);
  EXPECT_EQ(shot({0.18, 0.0}, 0, {13, 2}), 0.0);
}

// kickable_from_dribble and kickable_cleanly for a robot at (13 - 0.18, 0) facing the goal with the ball
// `ahead` m in front of its torso, `aside` m to the left; `seen` false: the ball not in view for 2 s.
struct Predicates {
  bool fromDribble = false, cleanly = false;
};
Predicates predicates(double ahead, double aside, bool seen = true) {
  behavior::Registry r;
  registerSkills(r);
  test::SkillWorld w;
  const Eigen::Vector2d torso(13 - ahead, 0);
  w.place(torso, 0);
  w.setBall(Eigen::Vector2d(13, aside));
  w.cam.headPitch = degToRad(-40);  // a ball at the feet is only in view with the head pitched down
  w.mode = protocol::PlayMode::kPlayOn;
  w.stand(150);
  EXPECT_LT((w.world.pose().position - torso).norm(), 0.05);
  if (!seen) {
    w.setBall(std::nullopt);
    w.stand(100);
  }
  const auto* d = r.findPredicate("kickable_from_dribble");
  const auto* c = r.findPredicate("kickable_cleanly");
  EXPECT_NE(d, nullptr);
  EXPECT_NE(c, nullptr);
  if (d == nullptr || c == nullptr) return {};
  return {d->fn(w.context, {}), c->fn(w.context, {})};
}

TEST(DribbleShot, KickableFromDribbleHoldsForTheDribblesBallAndNotElsewhere) {
  const Predicates centred = predicates(0.18, 0.0);
  EXPECT_TRUE(centred.fromDribble);
  EXPECT_FALSE(centred.cleanly);  // session 10's finding: the clean kick is not there
  const Predicates onTheFoot = predicates(0.18, 0.055);
  EXPECT_TRUE(onTheFoot.fromDribble);
  EXPECT_TRUE(onTheFoot.cleanly);
  EXPECT_FALSE(predicates(0.23, 0.0).fromDribble);         // beyond the kick's reach
  EXPECT_FALSE(predicates(0.18, 0.0, false).fromDribble);  // the ball not seen for 2 s
}

}  // namespace
}  // namespace roost::skills
