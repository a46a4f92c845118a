// The shot out of the dribble (session 12): stepDribbleShot's phases, dribbleShotReady's entry test and
// the dribble_shot leaf's requests on constructed world states (docs/soccer.md "Session 12: shot").
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "roost/skills/dribble_shot.hpp"
#include "roost/skills/register.hpp"
#include "roost/world/angles.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using Kind = ShotAction::Kind;
using world::degToRad;

constexpr double kFootY = 0.055;
const world::Field kField(protocol::Side::kLeft);

TEST(DribbleShotStep, StandsFirstWhileTheGaitStops) {
  ShotState s;
  s.start = 10;
  const Eigen::Vector2d ball(0.30, 0.02);  // far from the kick window: only the stop phase stands here
  EXPECT_EQ(stepDribbleShot(s, ball, 10.0, kFootY, 2.9).kind, Kind::kStand);
  EXPECT_EQ(stepDribbleShot(s, ball, 11.1, kFootY, 2.9).kind, Kind::kStand);
  EXPECT_EQ(s.phase, ShotPhase::kStop);
  // After stopTime (1.2 s) the fine steps walk the ball's offset from the window: forward, to the left.
  const ShotAction step = stepDribbleShot(s, ball, 11.3, kFootY, 2.9);
  EXPECT_EQ(s.phase, ShotPhase::kFine);
  ASSERT_EQ(step.kind, Kind::kStep);
  EXPECT_GT(step.walk.vx, 0.05);
  EXPECT_NEAR(step.walk.vy, -0.015, 0.005);  // the goal is 0.035 m left (the left foot's line less 0.02)
}

TEST(DribbleShotStep, TheKickStartsOnlyAfterStandingInTheWindowForSettle) {
  ShotState s;
  const Eigen::Vector2d inWindow(0.17, -0.04);  // right of the centre: the right foot, 0.005 m off its goal
  EXPECT_EQ(stepDribbleShot(s, inWindow, 1.3, kFootY, 2.9).kind, Kind::kStand);
  EXPECT_EQ(s.phase, ShotPhase::kFine);
  ASSERT_TRUE(s.standingSince.has_value());
  EXPECT_EQ(stepDribbleShot(s, inWindow, 3.7, kFootY, 2.9).kind, Kind::kStand);  // 2.4 s of 2.5
  const ShotAction kick = stepDribbleShot(s, inWindow, 3.85, kFootY, 2.9);
  ASSERT_EQ(kick.kind, Kind::kKick);
  EXPECT_FALSE(kick.left);
  EXPECT_EQ(s.phase, ShotPhase::kKick);
  // The kick runs its duration whatever the ball does (it leaves the foot), then Success.
  EXPECT_EQ(stepDribbleShot(s, std::nullopt, 5.0, kFootY, 2.9).kind, Kind::kKick);
  EXPECT_EQ(stepDribbleShot(s, std::nullopt, 6.8, kFootY, 2.9).kind, Kind::kDone);
}

TEST(DribbleShotStep, AStepOutOfTheWindowRestartsTheSettle) {
  ShotState s;
  stepDribbleShot(s, Eigen::Vector2d(0.165, 0.035), 1.3, kFootY, 2.9);
  ASSERT_TRUE(s.standingSince.has_value());
  // The ball pushed 5 cm on (beyond fine_resume 0.035 m): step again, and the settle starts afresh.
  EXPECT_EQ(stepDribbleShot(s, Eigen::Vector2d(0.215, 0.035), 2.0, kFootY, 2.9).kind, Kind::kStep);
  EXPECT_FALSE(s.standingSince.has_value());
  stepDribbleShot(s, Eigen::Vector2d(0.17, 0.035), 2.5, kFootY, 2.9);
  EXPECT_EQ(stepDribbleShot(s, Eigen::Vector2d(0.17, 0.035), 4.9, kFootY, 2.9).kind, Kind::kStand);
  EXPECT_EQ(stepDribbleShot(s, Eigen::Vector2d(0.17, 0.035), 5.0, kFootY, 2.9).kind, Kind::kKick);
}

TEST(DribbleShotStep, FailsWithoutTheBallWhenItIsLostOrTooLate) {
  ShotState none;
  EXPECT_EQ(stepDribbleShot(none, std::nullopt, 0.5, kFootY, 2.9).kind, Kind::kFail);
  ShotState gone;
  EXPECT_EQ(stepDribbleShot(gone, Eigen::Vector2d(0.45, 0.25), 0.5, kFootY, 2.9).kind, Kind::kFail);
  ShotState nan;
  const Eigen::Vector2d bad(0.2, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(stepDribbleShot(nan, bad, 0.5, kFootY, 2.9).kind, Kind::kFail);
  ShotState slow;
  const Eigen::Vector2d far(0.32, 0.0);  // stepping towards it all the time
  EXPECT_EQ(stepDribbleShot(slow, far, 7.9, kFootY, 2.9).kind, Kind::kStep);
  EXPECT_EQ(stepDribbleShot(slow, far, 8.1, kFootY, 2.9).kind, Kind::kFail);
}

TEST(DribbleShotReady, TheBallInFrontWithTheLaneToTheMouthAndNobodyNear) {
  const world::Pose2 atGoal{{11, 0}, 0};
  EXPECT_TRUE(dribbleShotReady({0.2, 0.0}, atGoal, kField, {}));
  EXPECT_TRUE(dribbleShotReady({0.34, -0.09}, atGoal, kField, {{14, 2}}));
  EXPECT_FALSE(dribbleShotReady({0.05, 0.0}, atGoal, kField, {}));                  // under the feet
  EXPECT_FALSE(dribbleShotReady({0.40, 0.0}, atGoal, kField, {}));                  // not at the feet
  EXPECT_FALSE(dribbleShotReady({0.2, 0.15}, atGoal, kField, {}));                  // off to the side
  EXPECT_FALSE(dribbleShotReady({0.2, 0.0}, {{11, 0}, degToRad(30)}, kField, {}));  // facing past the post
  EXPECT_FALSE(dribbleShotReady({0.2, 0.0}, atGoal, kField, {{11.9, 0.6}}));        // an opponent 0.9 m away
  ShotEntry near;
  near.clear = 0.5;
  EXPECT_TRUE(dribbleShotReady({0.2, 0.0}, atGoal, kField, {{11.9, 0.6}}, near));
}

TEST(DribbleShotLeaf, StandsStepsAndKicksOnASettledWorld) {
  behavior::Registry r;
  registerSkills(r);
  test::SkillWorld w;
  w.place({12, 0}, 0);
  w.setBall(Eigen::Vector2d(12.25, 0.03));  // 0.25 m ahead, left of the centre line
  w.cam.headPitch = degToRad(-40);
  w.mode = protocol::PlayMode::kPlayOn;
  w.stand(150);
  const auto* ready = r.findPredicate("dribble_shot_ready");
  ASSERT_NE(ready, nullptr);
  EXPECT_TRUE(ready->fn(w.context, {}));
  DribbleShot leaf;
  w.resetRequest();
  leaf.onEnter(w.context);
  EXPECT_EQ(leaf.capability(w.context, {}).value, 1.0);
  EXPECT_EQ(leaf.tick(w.context, {}), behavior::Status::Running);
  EXPECT_EQ(w.request.kind, motion::MotionRequest::Kind::kPosture);  // the stop
  w.stand(65);                                                       // 1.3 s
  w.resetRequest();
  EXPECT_EQ(leaf.tick(w.context, {}), behavior::Status::Running);
  ASSERT_EQ(w.request.kind, motion::MotionRequest::Kind::kWalk);  // towards the ball: 0.085 m forward
  EXPECT_GT(w.request.walk.vx, 0.03);
  EXPECT_EQ(leaf.phase(), ShotPhase::kFine);
}

TEST(DribbleShotLeaf, NoCapabilityWithoutARecentBall) {
  test::SkillWorld w;
  w.place({12, 0}, 0);
  w.setBall(std::nullopt);
  w.mode = protocol::PlayMode::kPlayOn;
  w.stand(60);
  DribbleShot leaf;
  EXPECT_EQ(leaf.capability(w.context, {}).value, 0.0);
  behavior::Registry r;
  registerSkills(r);
  const auto* ready = r.findPredicate("dribble_shot_ready");
  ASSERT_NE(ready, nullptr);
  EXPECT_FALSE(ready->fn(w.context, {}));
}

}  // namespace
}  // namespace roost::skills
