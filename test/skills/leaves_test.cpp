// Each leaf against a real world model fed with synthetic perceptions of a known pose and ball.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "roost/skills/attack_target.hpp"
#include "roost/skills/head_leaves.hpp"
#include "roost/skills/kick.hpp"
#include "roost/skills/posture_leaves.hpp"
#include "roost/skills/walk_leaves.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using behavior::Goal;
using behavior::Status;
using Kind = motion::MotionRequest::Kind;
using world::degToRad;

// Localized at `position`/`headingDeg`, the ball (if any) seen, PlayOn.
void settle(test::SkillWorld& w, Eigen::Vector2d position, double headingDeg,
            std::optional<Eigen::Vector2d> ball = std::nullopt) {
  w.place(position, headingDeg);
  w.setBall(ball);
  // A ball at the feet is only in view with the head pitched down.
  if (ball && (*ball - position).norm() < 0.6) w.cam.headPitch = degToRad(-40);
  w.stand(150);
  ASSERT_TRUE(w.world.self().initialized());
  ASSERT_LT((w.world.pose().position - position).norm(), 0.05);
  if (ball) {
    ASSERT_TRUE(w.world.ball().known());
  }
}

TEST(Stand, RequestsTheNamedPostureAndSucceedsAfterItsDuration) {
  test::SkillWorld w;
  w.stand(3);
  Stand stand;
  stand.posture = "walk_ready";
  stand.duration = 0.04;
  w.resetRequest().kind = Kind::kWalk;  // something else before the tick
  stand.onEnter(w.context);
  EXPECT_EQ(stand.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kPosture);
  EXPECT_EQ(w.request.posture, "walk_ready");
  EXPECT_DOUBLE_EQ(stand.capability(w.context, {}).value, 1.0);
  w.stand(2);
  w.resetRequest();
  EXPECT_EQ(stand.tick(w.context, {}), Status::Success);
}

class GetUpOnASide : public ::testing::TestWithParam<int> {};

TEST_P(GetUpOnASide, PlaysTheScriptForTheSideItLiesOnUntilUpright) {
  const int direction = GetParam();
  test::SkillWorld w;
  w.stand(10);
  GetUp getUp;
  EXPECT_EQ(getUp.capability(w.context, {}).value, 0.0);  // upright: nothing to do
  w.fall(direction);
  ASSERT_TRUE(w.world.fallen());
  EXPECT_EQ(getUp.capability(w.context, {}).value, 1.0);
  w.resetRequest();
  getUp.onEnter(w.context);
  EXPECT_EQ(getUp.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kScript);
  EXPECT_EQ(w.request.script, direction > 0 ? "getup_back" : "getup_front");
  EXPECT_TRUE(w.request.interrupt);  // the first tick cuts a kick or the gait
  const auto run = w.request.scriptRun;
  w.stand(1);
  w.resetRequest();
  EXPECT_EQ(getUp.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.scriptRun, run);  // the same run: the script is not restarted
  EXPECT_FALSE(w.request.interrupt);
  w.rise();
  ASSERT_FALSE(w.world.fallen());
  w.resetRequest();
  EXPECT_EQ(getUp.tick(w.context, {}), Status::Success);
  EXPECT_EQ(w.request.kind, Kind::kPosture);  // left at the agent's default
}

INSTANTIATE_TEST_SUITE_P(BackAndFront, GetUpOnASide, ::testing::Values(1, -1));

// As motion's autoGetUp (motion::chooseGetUp): a back run whose Success did not last is a failed one, and
// the next run from the back rolls onto the front; after the roll the back script has its turn again, and
// a robot that stayed up starts from nothing.
// By default no roll script is named (none ships): a failed back run is followed by the back script again,
// never by a request for a script that is not loaded.
TEST(GetUp, WithoutARollScriptAFailedBackRunIsRetriedFromTheBack) {
  test::SkillWorld w;
  w.stand(10);
  GetUp getUp;
  for (int run = 0; run < 3; ++run) {
    w.fall(1);
    w.resetRequest();
    getUp.onEnter(w.context);
    EXPECT_EQ(getUp.tick(w.context, {}), Status::Running);
    EXPECT_EQ(w.request.script, "getup_back") << "run " << run;
    w.rise();
    w.resetRequest();
    EXPECT_EQ(getUp.tick(w.context, {}), Status::Success);
  }
}

TEST(GetUp, RollsOntoTheFrontAfterAFailedRunFromTheBack) {
  test::SkillWorld w;
  w.stand(10);
  GetUp getUp;
  getUp.rollScript = "roll_to_front";
  getUp.stoodTime = 3;  // s; SkillWorld::fall takes 1.5 s
  const auto runFromTheBack = [&] {
    w.fall(1);
    w.resetRequest();
    getUp.onEnter(w.context);
    EXPECT_EQ(getUp.tick(w.context, {}), Status::Running);
    return w.request.script;
  };
  EXPECT_EQ(runFromTheBack(), "getup_back");
  w.rise();  // sat up: the world model says upright, the leaf succeeds...
  w.resetRequest();
  EXPECT_EQ(getUp.tick(w.context, {}), Status::Success);
  EXPECT_EQ(runFromTheBack(), "roll_to_front");  // ...and the robot fell back at once
  EXPECT_EQ(getUp.failedBackRuns(), 1);
  EXPECT_EQ(runFromTheBack(), "getup_back");  // the roll left it on its back: the back script again
  EXPECT_EQ(getUp.failedBackRuns(), 0);
  w.rise();
  w.resetRequest();
  EXPECT_EQ(getUp.tick(w.context, {}), Status::Success);
  w.stand(200);  // 4 s up
  EXPECT_EQ(runFromTheBack(), "getup_back");
  getUp.rollAfter = -1;  // never roll
  w.rise();
  w.resetRequest();
  EXPECT_EQ(getUp.tick(w.context, {}), Status::Success);
  EXPECT_EQ(runFromTheBack(), "getup_back");
  EXPECT_EQ(getUp.failedBackRuns(), 1);
}

TEST(Walk, ScalesItsFractionsByThePlayersFullSpeed) {
  test::SkillWorld w;
  w.player.maxWalk = {0.4, 0.2, 1.0};
  w.stand(3);
  Walk walk;
  walk.vx = 0.5;
  walk.vy = -1;
  walk.omega = 0.25;
  w.resetRequest();
  walk.onEnter(w.context);
  EXPECT_EQ(walk.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_DOUBLE_EQ(w.request.walk.vx, 0.2);
  EXPECT_DOUBLE_EQ(w.request.walk.vy, -0.2);
  EXPECT_DOUBLE_EQ(w.request.walk.omega, 0.25);
  EXPECT_DOUBLE_EQ(walk.capability(w.context, {}).value, 0.1);
}

TEST(WalkTo, WalksFromThePoseEstimateTowardsTheTargetAndSucceedsThere) {
  test::SkillWorld w;
  settle(w, {-3, 1}, 0);
  WalkTo walkTo;
  walkTo.x = 1;
  walkTo.y = 1;  // 4 m straight ahead
  w.resetRequest();
  EXPECT_EQ(walkTo.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_NEAR(w.request.walk.vx, w.player.maxWalk.vx, 1e-9);
  EXPECT_NEAR(w.request.walk.omega, 0, 0.02);
  const double farCapability = walkTo.capability(w.context, {}).value;

  // Goal arguments override the parameters: (-3, 3) is 2 m to the left, so turn left, hardly forward.
  test::GoalArgs left{{{"x", -3}, {"y", 3}}};
  w.resetRequest();
  EXPECT_EQ(walkTo.tick(w.context, left.goal()), Status::Running);
  EXPECT_NEAR(w.request.walk.omega, w.player.maxWalk.omega, 1e-9);
  EXPECT_LT(w.request.walk.vx, 0.01);

  // The point it stands on: Success, nothing requested; with a heading of 90 deg it must turn first.
  test::GoalArgs here{{{"x", -3}, {"y", 1}}};
  w.resetRequest();
  EXPECT_EQ(walkTo.tick(w.context, here.goal()), Status::Success);
  EXPECT_EQ(w.request.kind, Kind::kPosture);
  EXPECT_GT(walkTo.capability(w.context, here.goal()).value, farCapability);
  test::GoalArgs facing{{{"x", -3}, {"y", 1}, {"heading", 90}}};
  w.resetRequest();
  EXPECT_EQ(walkTo.tick(w.context, facing.goal()), Status::Running);
  EXPECT_GT(w.request.walk.omega, 0);
}

TEST(WalkTo, CannotWhileFallen) {
  test::SkillWorld w;
  settle(w, {-3, 1}, 0);
  w.fall(1);
  WalkTo walkTo;
  EXPECT_EQ(walkTo.capability(w.context, {}).value, 0.0);
}

TEST(GoHome, WalksToThePlayersHome) {
  test::SkillWorld w;
  settle(w, {-1, 0}, 0);
  w.player.home = {-1, -2};  // 2 m to the right
  GoHome home;
  w.resetRequest();
  EXPECT_EQ(home.tick(w.context, {}), Status::Running);
  EXPECT_LT(w.request.walk.omega, 0);
  w.player.home = {-1.02, 0.01};  // here, facing the opponent goal already
  w.resetRequest();
  EXPECT_EQ(home.tick(w.context, {}), Status::Success);
}

TEST(TurnTo, FacesTheBallOrAFieldPoint) {
  test::SkillWorld w;
  settle(w, {0, 0}, 0, Eigen::Vector2d(1, 1));  // ball 45 deg to the left
  TurnTo turn;
  turn.ball = true;
  ASSERT_TRUE(turn.bearing(w.context, {}));
  EXPECT_NEAR(*turn.bearing(w.context, {}), degToRad(45), degToRad(2));
  w.resetRequest();
  EXPECT_EQ(turn.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.walk.vx, 0);
  EXPECT_GT(w.request.walk.omega, 0);
  // The opponent goal is straight ahead: done.
  turn.ball = false;
  w.resetRequest();
  EXPECT_EQ(turn.tick(w.context, {}), Status::Success);
  EXPECT_GT(turn.capability(w.context, {}).value, 0.9);
  // Without a ball, no ball target.
  test::SkillWorld empty;
  settle(empty, {0, 0}, 0);
  turn.ball = true;
  EXPECT_EQ(turn.capability(empty.context, {}).value, 0.0);
  EXPECT_EQ(turn.tick(empty.context, {}), Status::Failure);
}

TEST(GoToBall, WalksToTheKickSpotBehindTheBall) {
  test::SkillWorld w;
  settle(w, {-2, 0}, 0, Eigen::Vector2d(0, 0.3));  // ball 2 m ahead, a little left
  GoToBall go;
  const auto c = go.capability(w.context, {});
  EXPECT_GT(c.value, 0.2);
  EXPECT_GT(c.confidence, 0.5);
  w.resetRequest();
  EXPECT_EQ(go.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_GT(w.request.walk.vx, 0.2);
  EXPECT_GT(w.request.walk.omega, 0);  // the spot is a little to the left
  // Nothing known about the ball: not capable, and the tick fails.
  test::SkillWorld empty;
  settle(empty, {-2, 0}, 0);
  EXPECT_EQ(go.capability(empty.context, {}).value, 0.0);
  EXPECT_EQ(go.tick(empty.context, {}), Status::Failure);
}

TEST(GoToBall, SucceedsAtTheSpotWhereTheBallIsInFrontOfAFoot) {
  test::SkillWorld w;
  // Ball at (1, 0); the spot for the left foot is 0.17 m behind it and 0.055 m to the right.
  settle(w, {1 - 0.17, -0.055}, 0, Eigen::Vector2d(1, 0));
  GoToBall go;
  w.resetRequest();
  EXPECT_EQ(go.tick(w.context, {}), Status::Success);
}

// The kick leaves kKickOutwardDeg outward of the torso's heading, so the spot faces that much inward and
// puts the ball at the kick spot of the robot's own frame.
TEST(GoToBall, FacesInwardByTheKicksOutwardAngle) {
  struct Probe : GoToBall {
    using GoToBall::target;
  };
  for (const double ballY : {0.3, -0.3}) {  // ball left of the robot: left foot; right: right foot
    test::SkillWorld w;
    settle(w, {0, 0}, 0, Eigen::Vector2d(1, ballY));
    Probe go;
    const auto t = go.target(w.context, {});
    ASSERT_TRUE(t && t->heading);
    const Eigen::Vector2d ball = w.world.ball().position();
    const Eigen::Vector2d toGoal = attackTarget(w.world.field(), ball) - ball;
    const double direction = std::atan2(toGoal.y(), toGoal.x());
    const bool left = ballY > 0;
    const double inward = (left ? -1 : 1) * degToRad(kKickOutwardDeg);
    EXPECT_NEAR(world::normalizeAngle(*t->heading - direction), inward, 1e-9);
    EXPECT_NEAR(kickDirection(*t->heading, left, kickGeometry(0)), direction, 1e-9);
    // The ball in the frame of a robot standing at the spot with that heading.
    const Eigen::Vector2d d = ball - t->position;
    const double c = std::cos(*t->heading), s = std::sin(*t->heading);
    EXPECT_NEAR(c * d.x() + s * d.y(), go.distance, 1e-9);
    EXPECT_NEAR(-s * d.x() + c * d.y(), (left ? 1 : -1) * kickGeometry(0).footY, 1e-9);
  }
}

TEST(Kick, ChoosesTheFootTheBallIsInFrontOf) {
  test::SkillWorld w;
  settle(w, {0, 0}, 0, Eigen::Vector2d(0.17, 0.055));
  Kick kick;
  const auto c = kick.capability(w.context, {});
  EXPECT_GT(c.value, 0.8);
  w.resetRequest();
  kick.onEnter(w.context);
  EXPECT_EQ(kick.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kScript);
  EXPECT_EQ(w.request.script, "kick_left");
  EXPECT_EQ(kick.script(), "kick_left");

  test::SkillWorld right;
  settle(right, {0, 0}, 0, Eigen::Vector2d(0.18, -0.05));
  Kick other;
  EXPECT_GT(other.capability(right.context, {}).value, 0.8);
  right.resetRequest();
  other.onEnter(right.context);
  other.tick(right.context, {});
  EXPECT_EQ(right.request.script, "kick_right");
  other.foot = "left";                                        // forced onto the wrong foot
  EXPECT_EQ(other.capability(right.context, {}).value, 1.0);  // still running: the kick is not cut
}

TEST(Kick, RunsForItsDurationThenSucceeds) {
  test::SkillWorld w;
  settle(w, {0, 0}, 0, Eigen::Vector2d(0.17, 0.055));
  Kick kick;
  kick.duration = 0.1;
  w.resetRequest();
  kick.onEnter(w.context);
  EXPECT_EQ(kick.tick(w.context, {}), Status::Running);
  const auto run = w.request.scriptRun;
  w.stand(6);
  w.resetRequest();
  EXPECT_EQ(kick.tick(w.context, {}), Status::Success);
  kick.onEnter(w.context);  // a second kick is a new run of the script
  kick.tick(w.context, {});
  EXPECT_NE(w.request.scriptRun, run);
}

TEST(Kick, CapabilityFallsWithTheBallsOffsetAndTheAim) {
  const world::Pose2 pose{{0, 0}, 0};
  const Eigen::Vector2d goal(15, 0);
  const KickGeometry g;
  const double best = chooseKick({g.spotX, g.footY}, pose, goal, g).value;
  EXPECT_GT(best, 0.99);
  EXPECT_LT(chooseKick({g.spotX + 0.06, g.footY}, pose, goal, g).value, 0.65);
  EXPECT_LT(chooseKick({g.spotX, g.footY + 0.05}, pose, goal, g).value, 0.4);
  EXPECT_EQ(chooseKick({-0.1, g.footY}, pose, goal, g).value, 0.0);  // behind the feet
  // Facing 40 deg away from the goal: beyond the 25 deg aim tolerance.
  const world::Pose2 turned{{0, 0}, degToRad(40)};
  EXPECT_EQ(chooseKick({g.spotX, g.footY}, turned, goal, g).value, 0.0);
  // 10 deg off: reduced, not zero.
  const double off = chooseKick({g.spotX, g.footY}, {{0, 0}, degToRad(10)}, goal, g).value;
  EXPECT_GT(off, 0.5);
  EXPECT_LT(off, best);
  EXPECT_TRUE(chooseKick({0.2, 0.01}, pose, goal, g).left);
  EXPECT_FALSE(chooseKick({0.2, -0.01}, pose, goal, g).left);
}

TEST(Kick, NoCapabilityWithoutARecentBall) {
  test::SkillWorld w;
  settle(w, {0, 0}, 0, Eigen::Vector2d(0.17, 0.055));
  w.setBall(std::nullopt);
  w.cam.headYaw = 0;
  w.place({0, 0}, 180);  // turned away: the ball is out of view from now on
  w.stand(100);          // 2 s
  Kick kick;
  EXPECT_EQ(kick.capability(w.context, {}).value, 0.0);
}

TEST(TrackBall, AimsTheHeadAtTheBall) {
  test::SkillWorld w;
  settle(w, {0, 0}, 0, Eigen::Vector2d(2, 2));  // 45 deg left, 2.83 m
  for (bool active : {false, true}) {
    TrackBall track;
    track.active = active;
    EXPECT_GT(track.capability(w.context, {}).value, 0.9);
    w.resetRequest();
    EXPECT_EQ(track.tick(w.context, {}), Status::Running);
    ASSERT_TRUE(w.request.head) << active;
    EXPECT_NEAR((*w.request.head)[0], degToRad(45), degToRad(2)) << active;
    // Looks down at the ball: the camera is about 0.5 m above the ground.
    EXPECT_NEAR((*w.request.head)[1], std::atan2(0.042 - 0.5, std::hypot(2, 2)), degToRad(3)) << active;
  }
}

TEST(TrackBall, CapabilityAgesWithTheSighting) {
  test::SkillWorld w;
  settle(w, {0, 0}, 0, Eigen::Vector2d(2, 0));
  TrackBall track;
  LookAround look;
  const double fresh = track.capability(w.context, {}).value;
  const double lookFresh = look.capability(w.context, {}).value;
  w.setBall(std::nullopt);
  w.stand(75);  // 1.5 s without the ball
  EXPECT_LT(track.capability(w.context, {}).value, fresh);
  EXPECT_NEAR(track.capability(w.context, {}).value, 0.5, 0.05);
  EXPECT_GT(look.capability(w.context, {}).value, lookFresh);
  w.stand(100);
  EXPECT_EQ(track.capability(w.context, {}).value, 0.0);
  EXPECT_DOUBLE_EQ(look.capability(w.context, {}).value, 1.0);
}

TEST(LookAround, SweepsTheHeadWithinTheAmplitude) {
  test::SkillWorld w;
  w.stand(3);
  LookAround look;
  look.amplitudeDeg = 90;
  look.period = 2;
  w.resetRequest();
  look.onEnter(w.context);
  double minYaw = 0, maxYaw = 0;
  for (int i = 0; i < 100; ++i) {  // one period
    w.stand(1);
    w.resetRequest();
    EXPECT_EQ(look.tick(w.context, {}), Status::Running);
    ASSERT_TRUE(w.request.head);
    minYaw = std::min(minYaw, (*w.request.head)[0]);
    maxYaw = std::max(maxYaw, (*w.request.head)[0]);
    EXPECT_LE(std::abs((*w.request.head)[0]), degToRad(90) + 1e-9);
  }
  EXPECT_NEAR(maxYaw, degToRad(90), degToRad(4));
  EXPECT_NEAR(minYaw, -degToRad(90), degToRad(4));
}

TEST(Leaves, ThrowANamedErrorWhenTheWorldIsNotBound) {
  behavior::Context empty;
  WalkTo walkTo;
  try {
    walkTo.tick(empty, {});
    FAIL() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("nothing bound"), std::string::npos);
  }
}

}  // namespace
}  // namespace roost::skills

namespace roost::skills {
namespace {

TEST(Leaves, IgnoreNonFiniteOrNegativePlayerInfo) {
  test::SkillWorld w;
  settle(w, {-1, 0}, 0);
  w.player.maxWalk = {std::nan(""), -1, std::numeric_limits<double>::infinity()};
  w.player.home = {std::nan(""), 0};
  Walk walk;
  walk.vx = 1;
  walk.omega = 1;
  w.resetRequest();
  walk.tick(w.context, {});
  const PlayerInfo defaults;
  EXPECT_DOUBLE_EQ(w.request.walk.vx, defaults.maxWalk.vx);
  EXPECT_DOUBLE_EQ(w.request.walk.omega, defaults.maxWalk.omega);
  GoHome home;
  EXPECT_EQ(home.capability(w.context, {}).value, 0.0);
  w.resetRequest();
  EXPECT_EQ(home.tick(w.context, {}), behavior::Status::Failure);
  EXPECT_EQ(w.request.kind, motion::MotionRequest::Kind::kPosture);
}

}  // namespace
}  // namespace roost::skills
