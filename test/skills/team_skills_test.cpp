// The team-play skills: the tangent detour, the formation and keeper spots, dribbling decisions, the team
// predicates, and the position, guard_goal and dribble leaves against synthetic worlds.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "roost/skills/avoidance.hpp"
#include "roost/skills/dribble.hpp"
#include "roost/skills/events.hpp"
#include "roost/skills/positioning.hpp"
#include "roost/skills/team_predicates.hpp"
#include "roost/skills/walk_leaves.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using behavior::Status;
using Kind = motion::MotionRequest::Kind;
using protocol::PlayMode;
using protocol::Side;
using world::degToRad;

const motion::WalkRequest kMax{0.3, 0.12, 0.24};

void settle(test::SkillWorld& w, Eigen::Vector2d position, double headingDeg,
            std::optional<Eigen::Vector2d> ball = std::nullopt) {
  w.place(position, headingDeg);
  w.setBall(ball);
  if (ball && (*ball - position).norm() < 0.6) w.cam.headPitch = degToRad(-40);
  w.stand(150);
  ASSERT_TRUE(w.world.self().initialized());
  ASSERT_LT((w.world.pose().position - position).norm(), 0.05);
}

TEST(Detour, AFreeWayLeadsStraightToTheTarget) {
  const Eigen::Vector2d from(0, 0), to(4, 0);
  EXPECT_EQ(detour(from, to, {}), to);
  EXPECT_EQ(detour(from, to, {{{2, 1.0}, true}}), to);     // beside the way, beyond the clearance
  EXPECT_EQ(detour(from, to, {{{-1, 0.0}, false}}), to);   // behind the robot
  EXPECT_EQ(detour(from, to, {{{4.2, 0.1}, false}}), to);  // at the target: nothing to walk round
  EXPECT_EQ(detour(from, to, {{{6, 0.0}, false}}), to);    // beyond the target
}

TEST(Detour, ARobotOnTheWayIsPassedOnTheFreeSide) {
  const Eigen::Vector2d from(0, 0), to(4, 0);
  // Slightly left of the line: pass it on the right, clearance + margin from its centre.
  const Eigen::Vector2d w = detour(from, to, {{{2, 0.1}, true}});
  EXPECT_NEAR(w.x(), 2, 1e-9);
  EXPECT_NEAR(w.y(), 0.1 - 0.6, 1e-9);
  // Slightly right: pass on the left.
  EXPECT_GT(detour(from, to, {{{2, -0.1}, true}}).y(), 0.4);
  // The nearer of two robots on the way is walked round first.
  EXPECT_NEAR(detour(from, to, {{{3, 0.0}, false}, {{1, 0.0}, true}}).x(), 1, 1e-9);
  // A second robot where the waypoint would be: the other side.
  EXPECT_GT(detour(from, to, {{{2, 0.1}, true}, {{2, -0.5}, false}}).y(), 0.5);
}

TEST(Detour, NonFiniteInputIsIgnored) {
  const Eigen::Vector2d to(4, 0);
  EXPECT_EQ(detour({0, 0}, to, {{{NAN, 0.0}, true}}), to);
  const Eigen::Vector2d bad(NAN, 0);
  EXPECT_TRUE(detour(bad, to, {{{2, 0.0}, true}}) == to);
}

TEST(Formation, TheSpotFollowsTheBallWithinItsLimits) {
  FormationParams p;  // ball_x 0.5, ball_y 0.3
  const Eigen::Vector2d home(-6, 4);
  EXPECT_TRUE(formationSpot(home, {0, 0}, p).isApprox(home));
  EXPECT_TRUE(formationSpot(home, {8, -5}, p).isApprox(Eigen::Vector2d(-2, 2.5)));
  p.maxX = -4;
  EXPECT_DOUBLE_EQ(formationSpot(home, {8, 0}, p).x(), -4);
  p.minX = -7;
  EXPECT_DOUBLE_EQ(formationSpot(home, {-14, 0}, p).x(), -7);
}

TEST(Formation, AMinimumBallDistancePushesTheSpotOutOfTheCircle) {
  FormationParams p;
  p.ballX = 0;
  p.ballY = 0;
  p.minBallDistance = 2.3;
  const Eigen::Vector2d spot = formationSpot({-6, 0}, {-5, 0}, p);
  EXPECT_NEAR((spot - Eigen::Vector2d(-5, 0)).norm(), 2.3, 1e-9);
  EXPECT_LT(spot.x(), -5);  // pushed away along the line from the ball through home
  // On the ball itself: towards the own goal.
  EXPECT_TRUE(formationSpot({-5, 0}, {-5, 0}, p).isApprox(Eigen::Vector2d(-7.3, 0)));
}

TEST(Guard, TheKeeperStandsOnTheLineFromTheGoalToTheBallInsideThePenaltyArea) {
  const world::Field field;
  const GuardParams p;  // depth 0.8
  const Eigen::Vector2d ahead = guardSpot(field, {0, 0}, p);
  EXPECT_NEAR(ahead.x(), -15 + 0.8, 1e-9);
  EXPECT_NEAR(ahead.y(), 0, 1e-9);
  EXPECT_NEAR(guardSpot(field, {-13, 8}, p).norm(),
              Eigen::Vector2d(-15 + 0.8 * 2 / std::hypot(2, 8), 0.8 * 8 / std::hypot(2, 8)).norm(), 1e-9);
  const Eigen::Vector2d wide = guardSpot(field, {-13, 8}, {1.6, 0.2});
  EXPECT_NEAR(wide.y(), 2.1 / 2 + 0.2, 1e-9);  // no further than the post plus the margin
  EXPECT_GT(wide.x(), -15);
  // A ball behind the goal line still gets a spot in front of it.
  EXPECT_GT(guardSpot(field, {-15.5, 3}, p).x(), -15);
  EXPECT_LE(guardSpot(field, {10, 0}, {1.7, 0.2}).x(), field.ownPenaltyMax().x());
}

TEST(DribbleDecision, TheBallAtTheFeetFacingTheGoalIsPushedForward) {
  const world::Pose2 pose{{0, 0}, 0};
  const auto d = decideDribble(pose, {0.2, 0.03}, {0.2, 0.03}, {15, 0}, kMax, {});
  EXPECT_TRUE(d.inControl);
  EXPECT_DOUBLE_EQ(d.walk.vx, kMax.vx);
  EXPECT_GT(d.walk.vy, 0);  // keeps the ball centred
  EXPECT_DOUBLE_EQ(d.seconds, 0);
}

TEST(DribbleDecision, AtTheFootTheBallIsKeptOnTheNearerFootsKickLine) {
  // Session 8: centred between the feet the ball never lay on a foot's kick line (kick value ~0.3), so no
  // kick came out of the dribble. With the foot's offset (0.055 m) the sideways step holds it there.
  DribbleParams p;
  p.footOffset = 0.055;
  const world::Pose2 pose{{0, 0}, 0};
  const auto onLine = decideDribble(pose, {0.2, 0.055}, {0.2, 0.055}, {15, 0}, kMax, p);
  EXPECT_TRUE(onLine.inControl);
  EXPECT_NEAR(onLine.walk.vy, 0, 1e-12);  // centred would step left by 2 x 0.055
  const auto inside = decideDribble(pose, {0.2, 0.02}, {0.2, 0.02}, {15, 0}, kMax, p);
  EXPECT_TRUE(inside.inControl);
  EXPECT_LT(inside.walk.vy, 0);  // steps right: the ball moves out to the left foot's line
  const auto right = decideDribble(pose, {0.2, -0.08}, {0.2, -0.08}, {15, 0}, kMax, p);
  EXPECT_TRUE(right.inControl);
  EXPECT_LT(right.walk.vy, 0);  // the right foot's line is at -0.055: steps right
  // Beyond the lane measured from the foot's line: not in control (centred, 0.15 m off, neither).
  EXPECT_FALSE(decideDribble(pose, {0.2, 0.15}, {0.2, 0.15}, {15, 0}, kMax, p).inControl);
  // Behind the ball, the approach spot lies beside the line: the ball ahead-left goes to the left foot, so
  // the spot is to the right of the line from the goal through the ball.
  const world::Pose2 back{{-1, -0.3}, 0};
  const auto d = decideDribble(back, {0, 0}, back.toLocal({0, 0}), {15, 0}, kMax, p);
  const auto c = decideDribble(back, {0, 0}, back.toLocal({0, 0}), {15, 0}, kMax, {});
  EXPECT_FALSE(d.inControl);
  EXPECT_LT(d.walk.omega, c.walk.omega + 1e-12);  // the spot further right than the centred one
}

TEST(DribbleDecision, OnTheFarSideOfTheBallItWalksRoundItFirst) {
  // Between the ball and the goal, facing the own goal: the ball is ahead, but the push would go backwards.
  const world::Pose2 pose{{1, 0}, world::kPi};
  const auto d = decideDribble(pose, {0.8, 0}, {0.2, 0}, {15, 0}, kMax, {});
  EXPECT_FALSE(d.inControl);
  EXPECT_GT(d.seconds, 0);
}

TEST(DribbleDecision, BehindTheBallButOffTheLaneItApproachesTheSpotBehindIt) {
  const world::Pose2 pose{{-1, 0.5}, 0};
  const auto d = decideDribble(pose, {0, 0}, {1, -0.5}, {15, 0}, kMax, {});
  EXPECT_FALSE(d.inControl);
  EXPECT_GT(d.walk.vx, 0);
  EXPECT_LT(d.walk.omega, 0);  // the spot behind the ball is to the right
}

TEST(TeamPredicates, SetPlaysAreOursOrTheirsBySide) {
  for (Side side : {Side::kLeft, Side::kRight}) {
    test::SkillWorld w(side);
    const bool left = side == Side::kLeft;
    w.mode = PlayMode::kKickInLeft;
    w.stand(2);
    EXPECT_EQ(isOurSetPlay(w.world), left);
    EXPECT_EQ(isTheirSetPlay(w.world), !left);
    w.mode = PlayMode::kOffsideLeft;  // the left team was offside: the right team's free kick
    w.stand(2);
    EXPECT_EQ(isOurSetPlay(w.world), !left);
    w.mode = PlayMode::kKickOffRight;
    w.stand(2);
    EXPECT_EQ(isTheirKickOff(w.world), left);
    EXPECT_FALSE(isOurSetPlay(w.world));  // a kick-off is not a set play
    EXPECT_FALSE(isTheirSetPlay(w.world));
    w.mode = PlayMode::kGoalRight;
    w.stand(2);
    EXPECT_TRUE(isGoalScored(w.world));
    EXPECT_FALSE(isGameOver(w.world));
    w.mode = PlayMode::kGameOver;
    w.stand(2);
    EXPECT_TRUE(isGameOver(w.world));
  }
}

TEST(TeamPredicates, ClosestToBallComparesWithTheTeammatesInView) {
  test::SkillWorld w;
  settle(w, {-3, 0}, 0, Eigen::Vector2d(0, 0));
  EXPECT_TRUE(isClosestToBall(w.world, 0.3));
  // A teammate 1 m from the ball, this agent 3 m: not the one to go.
  w.others = {{test::SkillWorld::kTeam, 9, {-1, 0.3}}};
  w.stand(30);
  ASSERT_FALSE(w.world.players().teammates().empty());
  EXPECT_FALSE(isClosestToBall(w.world, 0.3));
  // About as near (within the margin): the lower number goes.
  for (int unum : {3, 9}) {
    test::SkillWorld t;
    t.others = {{test::SkillWorld::kTeam, unum, {0, -2.9}}};  // 2.9 m from the ball, this agent (#7) 3 m
    settle(t, {-3, 0}, 0, Eigen::Vector2d(0, 0));
    ASSERT_FALSE(t.world.players().teammates().empty());
    EXPECT_EQ(isClosestToBall(t.world, 0.3), unum > 7) << unum;
  }
  // An opponent there does not count.
  test::SkillWorld o;
  o.others = {{"Other", 9, {-1, 0.3}}};
  settle(o, {-3, 0}, 0, Eigen::Vector2d(0, 0));
  EXPECT_TRUE(isClosestToBall(o.world, 0.3));
  // The keeper counts only when asked to.
  test::SkillWorld k;
  k.others = {{test::SkillWorld::kTeam, 1, {-1, 0.3}}};
  settle(k, {-3, 0}, 0, Eigen::Vector2d(0, 0));
  EXPECT_TRUE(isClosestToBall(k.world, 0.3));
  EXPECT_FALSE(isClosestToBall(k.world, 0.3, /*withKeeper=*/true));
}

TEST(TeamPredicates, BallAreas) {
  test::SkillWorld w;
  settle(w, {-12, 0}, 180, Eigen::Vector2d(-14, 1));
  EXPECT_TRUE(isBallInOwnPenaltyArea(w.world, 0.3));
  EXPECT_FALSE(isBallNearTheirGoal(w.world, 5));
  test::SkillWorld f;
  settle(f, {9, 0}, 0, Eigen::Vector2d(11, 1));
  EXPECT_FALSE(isBallInOwnPenaltyArea(f.world, 0.3));
  EXPECT_TRUE(isBallNearTheirGoal(f.world, 5));
  EXPECT_FALSE(isBallNearTheirGoal(f.world, 3));
}

TEST(PositionLeaf, WalksToTheFormationSpotAndKeepsAwayFromTheBall) {
  test::SkillWorld w;
  w.player.home = {-6, 0};
  settle(w, {-5.9, 0}, 0, Eigen::Vector2d(-4, 0));  // 1.9 m from the ball; the spot is 0.4 m behind
  Position position;
  position.ballX = 0;
  position.ballY = 0;
  position.minBallDistance = 2.3;
  w.resetRequest();
  position.onEnter(w.context);
  EXPECT_EQ(position.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_LT(w.request.walk.vx, 0);  // the spot 2.3 m from the ball is behind: step back
  EXPECT_GT(position.capability(w.context, {}).value, 0.3);
  // At the spot, facing the ball: done.
  test::SkillWorld there;
  there.player.home = {-6, 0};
  settle(there, {-6.3, 0}, 0, Eigen::Vector2d(-4, 0));
  there.resetRequest();
  EXPECT_EQ(position.tick(there.context, {}), Status::Success);
}

TEST(PositionLeaf, WalksRoundATeammateOnTheWay) {
  test::SkillWorld w;
  w.player.home = {0, 0};
  w.others = {{test::SkillWorld::kTeam, 4, {-3, 0.05}}};
  settle(w, {-5, 0}, 0, Eigen::Vector2d(0, 0));
  Position position;
  position.ballX = 0;
  position.ballY = 0;
  w.resetRequest();
  EXPECT_EQ(position.tick(w.context, {}), Status::Running);
  EXPECT_LT(w.request.walk.omega, 0);  // the teammate is a little left of the line: pass it on the right
  position.avoid = false;
  w.resetRequest();
  position.tick(w.context, {});
  EXPECT_NEAR(w.request.walk.omega, 0, 0.02);  // straight on without avoidance
}

TEST(WalkToLeaf, WithoutAvoidanceStillWalksRoundARobotLyingOnTheWay) {
  // The baseline's go_to_ball has avoid off: a standing opponent on the line is walked into, a lying one
  // is walked round (avoid_lying), unless avoid_lying is 0 too.
  const auto omegaWith = [](double headHeight, double avoidLying) {
    test::SkillWorld w;
    w.others = {{"Them", 4, {-3, 0.05}, headHeight}};
    settle(w, {-5, 0}, 0, Eigen::Vector2d(2, 3));
    WalkTo walk;
    walk.x = 0;
    walk.avoid = false;
    walk.avoidLying = avoidLying;
    w.resetRequest();
    EXPECT_EQ(walk.tick(w.context, {}), Status::Running);
    EXPECT_EQ(w.request.kind, Kind::kWalk);
    return w.request.walk.omega;
  };
  EXPECT_LT(omegaWith(0.1, 0.5), -0.1);        // lying a little left of the line: pass it on the right
  EXPECT_NEAR(omegaWith(0.1, 0.0), 0, 0.02);   // avoid_lying 0: straight on
  EXPECT_NEAR(omegaWith(0.54, 0.5), 0, 0.02);  // standing: straight on, as avoid is off
}

TEST(GuardGoalLeaf, TheKeeperWalksBetweenBallAndGoal) {
  test::SkillWorld w(Side::kLeft, 1);
  settle(w, {-14.2, 0.2}, 0, Eigen::Vector2d(-8, -3));  // the spot is (-14.26, -0.32)
  GuardGoal guard;
  w.resetRequest();
  EXPECT_EQ(guard.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_LT(w.request.walk.vy, 0);  // the spot is to the right (towards the ball's side)
  EXPECT_GT(guard.capability(w.context, {}).value, 0.3);
}

TEST(DribbleLeaf, PushesTheBallAtTheFeetAndFailsWithoutABall) {
  test::SkillWorld w;
  settle(w, {-2, 0}, 0, Eigen::Vector2d(-1.8, 0.02));
  Dribble dribble;
  w.resetRequest();
  EXPECT_EQ(dribble.tick(w.context, {}), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_NEAR(w.request.walk.vx, w.player.maxWalk.vx, 1e-9);
  EXPECT_GT(dribble.capability(w.context, {}).value, 0.9);
  test::SkillWorld none;
  settle(none, {-2, 0}, 0);
  none.resetRequest();
  EXPECT_EQ(dribble.tick(none.context, {}), Status::Failure);
  EXPECT_EQ(dribble.capability(none.context, {}).value, 0.0);
  EXPECT_EQ(none.request.kind, Kind::kPosture);
}

TEST(DribbleTarget, TurnsAwayFromAnOpponentInTheLaneAhead) {
  const Eigen::Vector2d ball(0, 0), goal(10, 0);
  const DribbleEvade e{0.8, 0.35, 20, 1.5};
  const auto angleOf = [&](const Eigen::Vector2d& t) {
    return std::atan2(t.y() - ball.y(), t.x() - ball.x());
  };
  // An opponent 0.5 m ahead, a little left of the line: the line turns 20 deg right, as far from the ball.
  const Eigen::Vector2d right = dribbleTarget(ball, goal, {{0.5, 0.1}}, e, 10);
  EXPECT_NEAR(angleOf(right), degToRad(-20), 1e-9);
  EXPECT_NEAR((right - ball).norm(), 10, 1e-9);
  // A little right of it: to the left.
  EXPECT_NEAR(angleOf(dribbleTarget(ball, goal, {{0.5, -0.1}}, e, 10)), degToRad(20), 1e-9);
  // The nearest blocker decides.
  EXPECT_NEAR(angleOf(dribbleTarget(ball, goal, {{0.7, -0.2}, {0.3, 0.2}}, e, 10)), degToRad(-20), 1e-9);
  // Not in the lane: behind the ball, beyond `ahead`, off to the side; and evade off.
  for (const Eigen::Vector2d& o :
       {Eigen::Vector2d(-0.3, 0), Eigen::Vector2d(1.0, 0), Eigen::Vector2d(0.5, 0.5)})
    EXPECT_TRUE(dribbleTarget(ball, goal, {o}, e, 10).isApprox(goal)) << o.transpose();
  EXPECT_TRUE(dribbleTarget(ball, goal, {{0.5, 0.1}}, DribbleEvade{0, 0.35, 20, 1.5}, 10).isApprox(goal));
}

TEST(OpponentAheadOfBall, OnlyAnUprightOpponentInTheLaneBeyondTheBall) {
  // The ball at (11.17, 0.055) in front of the robot, the goal 3.8 m ahead: an opponent 0.28 m beyond the
  // ball blocks a kick; one behind the ball, 0.6 m to the side or 1 m beyond it does not, nor a teammate.
  const auto blocked = [](std::vector<world::test::TruePlayer> others) {
    test::SkillWorld w;
    w.others = std::move(others);
    settle(w, {11.0, 0}, 0, Eigen::Vector2d(11.17, 0.055));
    return isOpponentAheadOfBall(w.world, 0.6, 0.3);
  };
  EXPECT_TRUE(blocked({{"Other", 1, {11.45, 0.12}}}));
  EXPECT_FALSE(blocked({{"Other", 1, {10.6, 0.3}}}));
  EXPECT_FALSE(blocked({{"Other", 1, {11.4, 0.7}}}));
  EXPECT_FALSE(blocked({{"Other", 1, {12.2, 0.0}}}));
  EXPECT_FALSE(blocked({{test::SkillWorld::kTeam, 9, {11.45, 0.12}}}));
  EXPECT_FALSE(blocked({}));
}

TEST(DribbleTarget, DoesNotTurnIntoTheTouchLine) {
  const DribbleEvade e{0.8, 0.35, 20, 1.5};
  // The ball 1 m from the left touch line (y = 9), the opponent right of the line: turning left would head
  // for the touch line, so it turns right.
  const Eigen::Vector2d ball(0, 9), goal(10, 9);
  const Eigen::Vector2d t = dribbleTarget(ball, goal, {{0.5, 8.9}}, e, 10);
  EXPECT_LT(t.y(), ball.y());
  // In midfield the same opponent turns it left.
  EXPECT_GT(dribbleTarget({0, 0}, {10, 0}, {{0.5, -0.1}}, e, 10).y(), 0);
  // Straight ahead of the ball: towards the field's middle.
  EXPECT_LT(dribbleTarget({0, 3}, {10, 3}, {{0.5, 3}}, e, 10).y(), 3);
  EXPECT_GT(dribbleTarget({0, -3}, {10, -3}, {{0.5, -3}}, e, 10).y(), -3);
}

TEST(DribbleLeaf, WithEvadeItTurnsPastAnOpponentAheadAndKeepsTheBall) {
  test::SkillWorld w;
  w.others = {{"Other", 5, {-1.3, 0.1}}};  // 0.5 m beyond the ball, a little left of the line to the goal
  settle(w, {-2, 0}, 0, Eigen::Vector2d(-1.8, 0.02));
  ASSERT_EQ(w.world.players().opponents().size(), 1u);
  Dribble dribble;
  w.resetRequest();
  EXPECT_EQ(dribble.tick(w.context, {}), Status::Running);
  EXPECT_NEAR(w.request.walk.omega, 0, 0.05) << "evade off: straight on into the opponent";
  dribble.evade = 0.8;
  w.resetRequest();
  EXPECT_EQ(dribble.tick(w.context, {}), Status::Running);
  EXPECT_LT(w.request.walk.omega, -0.1) << "turns right, away from the opponent";
  EXPECT_NEAR(w.request.walk.vx, w.player.maxWalk.vx, 1e-9) << "still in control: pushes on";
}

TEST(DribbleHold, RobotAheadOnlyNearAndWithinTheAngleOfTheHeading) {
  const world::Pose2 pose{{1, 2}, degToRad(90)};  // facing +y
  const auto ahead = [&](const Eigen::Vector2d& local, double distance = 0.5, double angle = 50) {
    // `local` in the robot frame (x forward, y left), turned into the field.
    const Eigen::Vector2d field = pose.position + Eigen::Vector2d(-local.y(), local.x());
    return robotAhead(pose, {field}, distance, angle);
  };
  EXPECT_TRUE(ahead({0.3, 0}));
  EXPECT_TRUE(ahead({0.4, 0.2}));   // 27 deg off
  EXPECT_TRUE(ahead({0.3, -0.3}));  // 45 deg off, 0.42 m
  EXPECT_FALSE(ahead({0.2, 0.4}));  // 63 deg off
  EXPECT_FALSE(ahead({0.6, 0}));    // too far
  EXPECT_FALSE(ahead({-0.3, 0}));   // behind
  EXPECT_TRUE(ahead({0.2, 0.4}, 0.5, 90));
  EXPECT_FALSE(ahead({0.3, 0}, 0));  // off
  EXPECT_FALSE(robotAhead(pose, {}, 0.5, 50));
}

TEST(DribbleHold, HoldForwardStopsOnlyTheForwardStep) {
  const motion::WalkRequest w{0.2, -0.05, 0.3};
  const auto held = holdForward(w, true);
  EXPECT_EQ(held.vx, 0.0);
  EXPECT_EQ(held.vy, w.vy);
  EXPECT_EQ(held.omega, w.omega);
  EXPECT_EQ(holdForward(w, false).vx, w.vx);
  EXPECT_EQ(holdForward({-0.1, 0, 0}, true).vx, -0.1);  // a step back stays one
}

TEST(DribbleLeaf, WithHoldItStopsWalkingIntoAnOpponentStandingAhead) {
  // The ball at the feet, an opponent 0.4 m ahead of the torso beyond it (the matches' commonest fall).
  const auto run = [](std::vector<world::test::TruePlayer> others, double hold, double holdLying) {
    test::SkillWorld w;
    w.others = std::move(others);
    settle(w, {-2, 0}, 0, Eigen::Vector2d(-1.8, 0.02));
    Dribble dribble;
    dribble.hold = hold;
    dribble.holdLying = holdLying;
    w.resetRequest();
    EXPECT_EQ(dribble.tick(w.context, {}), Status::Running);
    EXPECT_EQ(w.request.kind, Kind::kWalk);
    return std::pair(w.request.walk.vx, w.player.maxWalk.vx);
  };
  const world::test::TruePlayer close{"Other", 5, {-1.6, 0.05}};
  auto [vx, max] = run({close}, 0, 0);
  EXPECT_NEAR(vx, max, 1e-9) << "hold off: pushes on into it";
  EXPECT_EQ(run({close}, 0.5, 0).first, 0.0) << "steps in place";
  auto [far, max2] = run({{"Other", 5, {-1.3, 0.05}}}, 0.5, 0);
  EXPECT_NEAR(far, max2, 1e-9) << "0.7 m ahead: still pushes";
  auto [mate, max3] = run({{test::SkillWorld::kTeam, 8, {-1.6, 0.05}}}, 0.5, 0);
  EXPECT_NEAR(mate, max3, 1e-9) << "a teammate standing is no opponent";
  // A robot lying 0.5 m ahead (its head seen low): only with hold_lying.
  const world::test::TruePlayer lying{"Other", 5, {-1.5, 0.05}, 0.1};
  auto [lyingOff, max4] = run({lying}, 0.5, 0);
  EXPECT_NEAR(lyingOff, max4, 1e-9) << "lying: not a standing opponent";
  EXPECT_EQ(run({lying}, 0.5, 0.6).first, 0.0);
  EXPECT_EQ(run({{test::SkillWorld::kTeam, 8, {-1.5, 0.05}, 0.1}}, 0.5, 0.6).first, 0.0)
      << "a teammate lying too";
}

TEST(DribbleTurnSide, AwayFromTheBlockerTowardsTheMiddleAndNotIntoTheTouchLine) {
  const Eigen::Vector2d east(1, 0);
  EXPECT_EQ(dribbleTurnSide({0, 0}, east, 0.1, 75, 10, 1.5), -1.0) << "blocker on the left: turn right";
  EXPECT_EQ(dribbleTurnSide({0, 0}, east, -0.1, 75, 10, 1.5), 1.0);
  EXPECT_EQ(dribbleTurnSide({0, 3}, east, 0, 75, 10, 1.5), -1.0) << "straight ahead: towards y = 0";
  EXPECT_EQ(dribbleTurnSide({0, -3}, east, 0, 75, 10, 1.5), 1.0);
  EXPECT_EQ(dribbleTurnSide({0, 9}, east, -0.1, 75, 10, 1.5), -1.0) << "left would head for the touch line";
  // The hold turn's rule: a blocker within 0.15 m of the line counts as straight ahead, and then left.
  EXPECT_EQ(dribbleTurnSide({0, 3}, east, 0.1, 75, 10, 1.5, 0.15, 1.0), 1.0);
  EXPECT_EQ(dribbleTurnSide({0, 3}, east, 0.2, 75, 10, 1.5, 0.15, 1.0), -1.0);
  EXPECT_EQ(dribbleTurnSide({0, 9}, east, 0, 75, 10, 1.5, 0.15, 1.0), -1.0) << "but not into the touch line";
  const Eigen::Vector2d t = turnedTarget({1, 1}, {3, 1}, 90);
  EXPECT_NEAR(t.x(), 1, 1e-12);
  EXPECT_NEAR(t.y(), 3, 1e-12);
}

TEST(DribbleLeaf, HeldByAnOpponentAtTheBallItTurnsTheBallAwayAfterItsPatience) {
  // Two players at the ball facing each other, both with hold (session 17: our tree against itself): the
  // opponent stands 0.4 m ahead, a little right of the line (within 0.15 m: straight ahead), so the turn
  // goes left.
  const auto run = [](double holdTurn, double fromX = -20) {
    test::SkillWorld w;
    w.others = {{"Other", 5, {-1.6, -0.04}}};
    settle(w, {-2, 0}, 0, Eigen::Vector2d(-1.8, 0.02));
    Dribble dribble;
    dribble.hold = 0.5;
    dribble.holdTurnDeg = holdTurn;
    dribble.holdPatience = 1.0;
    dribble.holdTurnTime = 3.0;
    dribble.holdTurnFromX = fromX;
    dribble.onEnter(w.context);
    std::vector<motion::WalkRequest> walks;
    for (int i = 0; i < 100; ++i) {  // 2 s, the world standing still
      w.resetRequest();
      EXPECT_EQ(dribble.tick(w.context, {}), Status::Running);
      walks.push_back(w.request.walk);
      w.stand(1);
    }
    return std::pair(walks, dribble.turning(w.world.time()));
  };
  const auto [off, offTurning] = run(0);
  EXPECT_FALSE(offTurning);
  for (const auto& walk : off)
    EXPECT_LE(walk.vx, 0.0) << "held: no forward step";
  EXPECT_NEAR(off.back().omega, 0, 0.05) << "hold_turn off: keeps facing the goal";
  const auto [on, onTurning] = run(75);
  EXPECT_TRUE(onTurning);
  EXPECT_TRUE(run(75, -2).second) << "the ball at x = -1.8: beyond hold_turn_from_x -2";
  EXPECT_FALSE(run(75, 0).second) << "in the own half with hold_turn_from_x 0: held, no turn";
  EXPECT_NEAR(on[30].omega, 0, 0.05) << "within the patience: still facing the goal";
  EXPECT_GT(on.back().omega, 0.1) << "after it: turns left, away from the opponent";
}

// The scene of the hold turn's standoff rules: the robot at (-2, 0) facing +x with the ball 0.2 m ahead, an
// opponent straight ahead at x = opponentX(cycle) holding it, the ball at ballAt(cycle) if given; hold 0.5 m,
// a turn of 90 deg after a patience of 1 s (unless the dribble has a patience other than the default).
// Ticks the dribble for `seconds` and says whether it is turning then, and whether it stepped forward before.
struct HoldTurnRun {
  bool turning = false;
  bool steppedForwardUnturned = false;
};
HoldTurnRun runHoldTurn(Dribble dribble, double seconds, const std::function<double(int)>& opponentX,
                        const std::function<Eigen::Vector2d(int)>& ballAt = {},
                        skills::SkillEvents* events = nullptr) {
  test::SkillWorld w;
  if (events != nullptr) w.context.bind(*events);
  w.others = {{"Other", 5, {opponentX(0), -0.04}}};
  settle(w, {-2, 0}, 0, Eigen::Vector2d(-1.8, 0.02));
  dribble.hold = 0.5;
  dribble.holdTurnDeg = 90;
  if (dribble.holdPatience == Dribble{}.holdPatience) dribble.holdPatience = 1.0;
  dribble.onEnter(w.context);
  HoldTurnRun out;
  bool turnedBefore = false;
  const int cycles = static_cast<int>(seconds / 0.02 + 0.5);
  for (int i = 0; i < cycles; ++i) {
    w.others[0].position.x() = opponentX(i);
    if (ballAt) w.setBall(ballAt(i));
    w.resetRequest();
    dribble.tick(w.context, {});
    turnedBefore = turnedBefore || dribble.turning(w.world.time());
    if (!turnedBefore && w.request.walk.vx > 0) out.steppedForwardUnturned = true;
    w.stand(1);
  }
  out.turning = dribble.turning(w.world.time());
  return out;
}

TEST(DribbleLeaf, AnOpponentPressingInNearerThanHoldTurnNearIsTurnedFromOnlyAfterHoldTurnAnyway) {
  // With hold_turn_near 0.42 the patience runs only while the opponent stands 0.42 m away or more
  // (session 18: two holding players settle at the hold's edge; the baseline presses in).
  const auto turnsAfter2s = [](double opponentX, double near, double anyway = 0) {
    Dribble dribble;
    dribble.holdTurnNear = near;
    dribble.holdTurnAnyway = anyway;
    const HoldTurnRun run = runHoldTurn(dribble, 2.0, [&](int) { return opponentX; });
    EXPECT_FALSE(run.steppedForwardUnturned) << "held until any turn";
    return run.turning;
  };
  EXPECT_FALSE(turnsAfter2s(-1.6, 0.42)) << "0.40 m away: pressing in, pushed against";
  EXPECT_TRUE(turnsAfter2s(-1.54, 0.42)) << "0.46 m away: at the hold's edge, turned from";
  EXPECT_TRUE(turnsAfter2s(-1.6, 0)) << "hold_turn_near 0: any holder";
  EXPECT_TRUE(turnsAfter2s(-1.6, 0.42, 1.8)) << "held 1.8 s: hold_turn_anyway";
  EXPECT_FALSE(turnsAfter2s(-1.6, 0.42, 2.5)) << "not yet held hold_turn_anyway";
}

TEST(DribbleLeaf, AMomentsDipOfTheHoldersDistanceDoesNotRestartThePatience) {
  // The opponent 0.46 m away; from 0.5 s for 0.06 s it stands 0.36 m away (a seen distance is noisy). The
  // smoothed distance stays over hold_turn_near, so the turn comes after the 1 s patience, not 1 s after
  // the dip.
  Dribble dribble;
  dribble.holdTurnNear = 0.42;
  const auto withDip = [](int i) { return (i >= 25 && i < 28) ? -1.64 : -1.54; };
  EXPECT_TRUE(runHoldTurn(dribble, 1.4, withDip).turning) << "the dip at 0.5 s";
  EXPECT_FALSE(runHoldTurn(dribble, 0.8, withDip).turning) << "not before the patience";
}

TEST(DribbleLeaf, AHoldThatBreaksForUnderTwoSecondsGoesOn) {
  // The opponent 0.46 m away holds; from 0.4 s it stands 3 m away for `away` s. A break under 2 s (the
  // holder on the edge of the hold's sector) does not restart the patience.
  const auto turningAt = [](double away, double seconds) {
    const int breakCycles = static_cast<int>(away / 0.02 + 0.5);
    return runHoldTurn(Dribble{}, seconds,
                       [&](int i) { return (i >= 20 && i < 20 + breakCycles) ? 1.0 : -1.54; })
        .turning;
  };
  EXPECT_TRUE(turningAt(0.3, 1.3)) << "a 0.3 s break";
  EXPECT_TRUE(turningAt(1.5, 2.1)) << "a 1.5 s break";
  EXPECT_FALSE(turningAt(2.5, 3.3)) << "a 2.5 s break: the patience starts again when held again";
}

TEST(DribbleLeaf, HeldWithTheBallLyingStillForHoldTurnStillItTurnsWhateverTheDistance) {
  // The opponent presses in (0.40 m, nearer than hold_turn_near), the patience is off: only the ball lying
  // within 0.5 m of one spot for hold_turn_still (1.5 s) while held turns (session 19: two holding players
  // stand for minutes; against the baseline the ball hardly ever lay 20 s).
  const auto pressing = [](int) { return -1.6; };
  const auto turningAt = [&](double still, double seconds,
                             const std::function<Eigen::Vector2d(int)>& ballAt = {},
                             skills::SkillEvents* events = nullptr) {
    Dribble dribble;
    dribble.holdPatience = 0;
    dribble.holdTurnNear = 0.42;
    dribble.holdTurnStill = still;
    return runHoldTurn(dribble, seconds, pressing, ballAt, events).turning;
  };
  EXPECT_FALSE(turningAt(0, 3.0)) << "hold_turn_still 0 and no patience: held, never turned";
  EXPECT_FALSE(turningAt(1.5, 1.3)) << "the ball still for 1.3 s";
  skills::SkillEvents events;
  EXPECT_TRUE(turningAt(1.5, 1.8, {}, &events)) << "the ball still for 1.8 s";
  ASSERT_EQ(events.lines.size(), 1u);
  EXPECT_NE(events.lines[0].find("dribble: hold turn"), std::string::npos) << events.lines[0];
  EXPECT_NE(events.lines[0].find("(still)"), std::string::npos) << events.lines[0];
  // The ball pushed 0.66 m away at 0.8 s restarts the clock: no turn 1.8 s in, one 1.5 s after the move.
  const auto pushedAway = [](int i) {
    return i < 40 ? Eigen::Vector2d(-1.8, 0.02) : Eigen::Vector2d(-1.2, 0.3);
  };
  EXPECT_FALSE(turningAt(1.5, 1.8, pushedAway)) << "the ball moved at 0.8 s";
  EXPECT_TRUE(turningAt(1.5, 2.8, pushedAway)) << "still again for 1.5 s after it";
  // The ball lay still before the hold began (the opponent 3 m away for the first 1 s): the clock runs
  // from the hold.
  const auto cameLate = [](double still, double seconds) {
    Dribble dribble;
    dribble.holdPatience = 0;
    dribble.holdTurnStill = still;
    return runHoldTurn(dribble, seconds, [](int i) { return i < 50 ? 1.0 : -1.6; }).turning;
  };
  EXPECT_FALSE(cameLate(1.5, 2.2)) << "held 1.2 s of the ball's 2.2 s still";
  EXPECT_TRUE(cameLate(1.5, 2.7)) << "held 1.7 s";
}

TEST(DribbleLeaf, WhileTheHoldTurnLastsOnlyAnOpponentNearTheHeadingHolds) {
  // The robot faces +x with the ball 0.2 m ahead, dribbling towards -y (goal args); an opponent 0.42 m
  // away, 30 deg to its right, holds it. The turn goes left, which turns the line onto +x: in control, the
  // robot pushes on past the opponent, outside hold_turn_cone (20 deg) but inside the hold's 50 deg
  // (session 17: with the full cone the turned robot stood held).
  const auto forward = [](double cone) {
    test::SkillWorld w;
    w.others = {{"Other", 5, {-1.636, -0.21}}};
    settle(w, {-2, 0}, 0, Eigen::Vector2d(-1.8, 0));
    Dribble dribble;
    dribble.hold = 0.5;
    dribble.holdTurnDeg = 90;
    dribble.holdPatience = 0.5;
    dribble.holdTurnConeDeg = cone;
    dribble.onEnter(w.context);
    const test::GoalArgs south{{{"x", -1.8}, {"y", -10}}};
    for (int i = 0; i < 40; ++i) {
      w.resetRequest();
      dribble.tick(w.context, south.goal());
      w.stand(1);
    }
    EXPECT_TRUE(dribble.turning(w.world.time()));
    w.resetRequest();
    dribble.tick(w.context, south.goal());
    return w.request.walk.vx;
  };
  EXPECT_GT(forward(20), 0.05);
  EXPECT_EQ(forward(50), 0.0) << "with the hold's own cone it stays held";
}

TEST(DribbleLeaf, TheHoldTurnGoesAwayFromTheHolderAsTheRobotSeesIt) {
  // The robot 0.1 m right of the ball's line, the opponent on that line beyond the ball: seen from the
  // ball it is centred, seen from the robot it stands 0.1 m to the left, so the turn goes right (session
  // 17: turning left there kept it in the hold's cone).
  test::SkillWorld w;
  w.others = {{"Other", 5, {-1.55, 0.02}}};
  settle(w, {-2, -0.08}, 0, Eigen::Vector2d(-1.8, 0.02));
  Dribble dribble;
  dribble.hold = 0.5;
  dribble.holdTurnDeg = 75;
  dribble.holdPatience = 0.5;
  dribble.onEnter(w.context);
  for (int i = 0; i < 40; ++i) {
    w.resetRequest();
    dribble.tick(w.context, {});
    w.stand(1);
  }
  ASSERT_TRUE(dribble.turning(w.world.time()));
  w.resetRequest();
  dribble.tick(w.context, {});
  EXPECT_LT(w.request.walk.omega, -0.1) << "turns right";
}

TEST(DribbleLeaf, TheHoldTurnEndsAfterItsTimeAndOnReentry) {
  test::SkillWorld w;
  w.others = {{"Other", 5, {-1.6, -0.04}}};
  settle(w, {-2, 0}, 0, Eigen::Vector2d(-1.8, 0.02));
  Dribble dribble;
  dribble.hold = 0.5;
  dribble.holdTurnDeg = 75;
  dribble.holdPatience = 0.5;
  dribble.holdTurnTime = 1.0;
  dribble.onEnter(w.context);
  double began = -1;
  for (int i = 0; i < 60 && began < 0; ++i) {
    w.resetRequest();
    dribble.tick(w.context, {});
    if (dribble.turning(w.world.time())) began = w.world.time();
    w.stand(1);
  }
  ASSERT_GE(began, 0.0);
  w.others.clear();  // the opponent gone: no new turn once this one is over
  w.stand(60);
  w.resetRequest();
  dribble.tick(w.context, {});
  EXPECT_FALSE(dribble.turning(w.world.time())) << "over after hold_turn_time";
  EXPECT_NEAR(w.request.walk.omega, 0, 0.05) << "facing the goal again";
  w.others = {{"Other", 5, {-1.6, -0.04}}};
  for (int i = 0; i < 30; ++i) {
    w.resetRequest();
    dribble.tick(w.context, {});
    w.stand(1);
  }
  ASSERT_TRUE(dribble.turning(w.world.time())) << "held again: turns again";
  dribble.onEnter(w.context);
  EXPECT_FALSE(dribble.turning(w.world.time())) << "a new entry starts unturned";
}

}  // namespace
}  // namespace roost::skills
