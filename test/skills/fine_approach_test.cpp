// go_to_ball's fine positioning (fine > 0): the decision of one cycle, and the leaf near its kick spot.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "roost/skills/walk_leaves.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using behavior::Status;
using Kind = motion::MotionRequest::Kind;
using world::degToRad;

constexpr double kStop = 0.02, kResume = 0.035;
const double kHeading = degToRad(5);

TEST(DecideFineStep, StepsTowardsASpotAFewCentimetresAway) {
  const FineDecision d = decideFineStep({0.06, -0.03}, 0.0, false, kStop, kResume, kHeading);
  EXPECT_FALSE(d.stand);
  // Small steps: proportional to the offset, at most 0.1 m/s (motion::fineStepRequest).
  EXPECT_NEAR(d.walk.vx, 0.06, 1e-9);
  EXPECT_NEAR(d.walk.vy, -0.03, 1e-9);
  EXPECT_EQ(d.walk.omega, 0.0);
  const FineDecision far = decideFineStep({0.4, 0.0}, 0.0, false, kStop, kResume, kHeading);
  EXPECT_NEAR(far.walk.vx, 0.1, 1e-9);
}

TEST(DecideFineStep, StandsWithinTheStopRadiusAndHeading) {
  EXPECT_TRUE(decideFineStep({0.01, 0.01}, degToRad(2), false, kStop, kResume, kHeading).stand);
  // Close enough but turned away: turn on the spot first.
  const FineDecision turned = decideFineStep({0.01, 0.0}, degToRad(10), false, kStop, kResume, kHeading);
  EXPECT_FALSE(turned.stand);
  EXPECT_GT(turned.walk.omega, 0.0);
  EXPECT_EQ(turned.walk.vx, 0.0);  // within the 1 cm deadband of fineStepRequest
}

TEST(DecideFineStep, KeepsStandingUntilBeyondTheResumeRadius) {
  // 3 cm off: a walking robot goes on stepping, a standing one stays (each start ramps the gait up).
  EXPECT_FALSE(decideFineStep({0.03, 0.0}, 0.0, false, kStop, kResume, kHeading).stand);
  EXPECT_TRUE(decideFineStep({0.03, 0.0}, 0.0, true, kStop, kResume, kHeading).stand);
  EXPECT_FALSE(decideFineStep({0.04, 0.0}, 0.0, true, kStop, kResume, kHeading).stand);
  EXPECT_FALSE(decideFineStep({0.0, 0.0}, degToRad(11), true, kStop, kResume, kHeading).stand);
}

TEST(DecideFineStep, NonFiniteInputGivesNoMotion) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const FineDecision d = decideFineStep({nan, 0.0}, 0.0, false, kStop, kResume, kHeading);
  EXPECT_FALSE(d.stand);
  EXPECT_EQ(d.walk.vx, 0.0);
  EXPECT_EQ(d.walk.vy, 0.0);
  EXPECT_EQ(d.walk.omega, 0.0);
}

void settle(test::SkillWorld& w, Eigen::Vector2d position, Eigen::Vector2d ball) {
  w.place(position, 0);
  w.setBall(ball);
  w.cam.headPitch = degToRad(-40);  // a ball at the feet is only in view with the head pitched down
  w.stand(150);
  ASSERT_TRUE(w.world.ball().known());
}

// A fresh run of `go`: onEnter, then its first tick with the request cleared.
Status enterAndTick(GoToBall& go, test::SkillWorld& w) {
  go.onEnter(w.context);
  w.resetRequest();
  return go.tick(w.context, {});
}

TEST(GoToBallFine, FineStepsTheLastCentimetres) {
  test::SkillWorld w;
  // Ball at (1, 0): the left foot's spot is (0.83, -0.055); the robot stands 6 cm short of it.
  settle(w, {0.77, -0.055}, {1, 0});
  GoToBall go;
  go.fine = 0.15;
  EXPECT_EQ(enterAndTick(go, w), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  // The fine step (about the offset per second), not the walk controller's minimum step of 0.09 m/s.
  EXPECT_GT(w.request.walk.vx, 0.03);
  EXPECT_LT(w.request.walk.vx, 0.08);
  EXPECT_LT(std::abs(w.request.walk.vy), 0.02);

  // Without fine positioning the same place is "ready" at 0.5 (the kick's capability is 0.61 there).
  GoToBall coarse;
  coarse.ready = 0.5;
  w.resetRequest();
  EXPECT_EQ(coarse.tick(w.context, {}), Status::Success);
}

TEST(GoToBallFine, StandsAtTheSpotAndSucceedsAfterSettling) {
  test::SkillWorld w;
  settle(w, {0.83, -0.055}, {1, 0});
  GoToBall go;
  go.fine = 0.15;
  go.settle = 0.3;
  EXPECT_EQ(enterAndTick(go, w), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kPosture);  // the agent's default stand
  int ticks = 1;
  Status s = Status::Running;
  while (s == Status::Running && ticks < 100) {
    w.stand(1);
    w.resetRequest();
    s = go.tick(w.context, {});
    ++ticks;
    EXPECT_NE(w.request.kind, Kind::kWalk);
  }
  EXPECT_EQ(s, Status::Success);
  EXPECT_GE(ticks, 15);  // 0.3 s of 0.02 s cycles
  EXPECT_LE(ticks, 17);
}

TEST(GoToBallFine, FarFromTheSpotItWalksAsBefore) {
  test::SkillWorld w;
  settle(w, {0.3, -0.055}, {1, 0});
  GoToBall go;
  go.fine = 0.15;
  EXPECT_EQ(enterAndTick(go, w), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_GT(w.request.walk.vx, 0.1);  // beyond the fine step's 0.1 m/s
}

TEST(GoToBallFine, NearerTheBallThanTheSpotItStepsBackWithBehind) {
  test::SkillWorld w;
  // Ball at (1, 0), the robot 10 cm behind it on the left foot's line, 7 cm nearer than the spot (0.83):
  // by default that is not "behind the ball" yet, and the robot walks round it (the waypoint 0.35 m to
  // the right); with behind = 0.05 it steps straight back onto the spot (session 9: the shot near their
  // goal starts where the dribble left the ball, 0.1-0.2 m ahead).
  settle(w, {0.9, -0.055}, {1, 0});
  GoToBall round;
  round.fine = 0.15;
  ASSERT_EQ(enterAndTick(round, w), Status::Running);
  ASSERT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_LT(w.request.walk.vy, -0.1);

  GoToBall back;
  back.fine = 0.15;
  back.behind = 0.05;
  ASSERT_EQ(enterAndTick(back, w), Status::Running);
  ASSERT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_LT(w.request.walk.vx, -0.03);
  EXPECT_LT(std::abs(w.request.walk.vy), 0.02);

  // Beside the ball (not 5 cm behind it) the detour stays.
  settle(w, {0.98, -0.2}, {1, 0});
  ASSERT_EQ(enterAndTick(back, w), Status::Running);
  EXPECT_LT(w.request.walk.vx, 0.0);
  EXPECT_LT(w.request.walk.vy, -0.05);
}

TEST(GoToBallFine, KeepsTheFootForABallStraightAhead) {
  test::SkillWorld w;
  // Ball 1 m straight ahead, 1 cm to the left: the spot is for the left foot, 5.5 cm right of the ball's
  // line, so the robot turns a little to the right.
  settle(w, {-1, 0}, {0, 0.01});
  GoToBall go;
  ASSERT_EQ(enterAndTick(go, w), Status::Running);
  EXPECT_LT(w.request.walk.omega, 0.0);
  // The ball now 2 cm to the right: still the left foot's spot (further right), where a leaf that had
  // chosen nothing yet takes the right foot's (to the left).
  w.setBall(Eigen::Vector2d(0, -0.02));
  w.stand(30);
  w.resetRequest();
  ASSERT_EQ(go.tick(w.context, {}), Status::Running);
  EXPECT_LT(w.request.walk.omega, 0.0);
  GoToBall fresh;
  ASSERT_EQ(enterAndTick(fresh, w), Status::Running);
  EXPECT_GT(w.request.walk.omega, 0.0);
}

}  // namespace
}  // namespace roost::skills
