// conf/behaviors/{keeper,defender,midfielder,attacker,baseline}.xml with the agent's registry, ticked against
// synthetic worlds: every tree loads cleanly, and each play mode leads to the behavior the tree promises.
#include <string>

#include <gtest/gtest.h>

#include "roost/behavior/generic_leaves.hpp"
#include "roost/behavior/loader.hpp"
#include "roost/skills/register.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using Kind = motion::MotionRequest::Kind;
using protocol::PlayMode;
using protocol::Side;

std::string treeFile(const std::string& name) {
  return std::string(ROOST_SOURCE_DIR) + "/conf/behaviors/" + name + ".xml";
}

class TeamTrees : public ::testing::Test {
 protected:
  TeamTrees() {
    registerSkills(registry);
    behavior::registerGenericLeaves(registry);
  }

  std::unique_ptr<behavior::Tree> load(const std::string& name) {
    behavior::LoadResult r = behavior::loadTreeFile(treeFile(name), registry);
    EXPECT_TRUE(r.ok()) << r.errorText();
    EXPECT_TRUE(r.diagnostics.empty()) << r.errorText();
    return std::move(r.tree);
  }

  // Settles the world (localized, ball seen) and ticks the tree a few cycles; the last tick's trace stays.
  void run(behavior::Tree& tree, test::SkillWorld& w, int ticks = 3) {
    for (int i = 0; i < ticks; ++i) {
      w.stand(1);
      w.resetRequest();
      tree.tick(w.context, w.world.time(), &trace);
    }
  }

  void settle(test::SkillWorld& w, Eigen::Vector2d position, double headingDeg, Eigen::Vector2d ball) {
    w.place(position, headingDeg);
    w.setBall(ball);
    if ((ball - position).norm() < 0.6) w.cam.headPitch = world::degToRad(-40);
    w.stand(150);
    ASSERT_TRUE(w.world.self().initialized());
  }

  behavior::Registry registry;
  behavior::Trace trace;
};

TEST_F(TeamTrees, EveryTreeLoadsWithoutErrorsOrWarnings) {
  for (const char* name : {"keeper", "defender", "midfielder", "attacker", "baseline"}) {
    SCOPED_TRACE(name);
    auto tree = load(name);
    ASSERT_TRUE(tree);
    EXPECT_EQ(tree->rootName(), name);
    EXPECT_TRUE(tree->contains("recover"));
  }
}

TEST_F(TeamTrees, TheNearestFieldPlayerDribblesInPlayOn) {
  for (const char* name : {"defender", "midfielder", "attacker"}) {
    SCOPED_TRACE(name);
    auto tree = load(name);
    ASSERT_TRUE(tree);
    test::SkillWorld w;
    settle(w, {-2, 0}, 0, {-1.8, 0.02});
    run(*tree, w);
    EXPECT_TRUE(tree->ranLastTick("dribble_ball")) << trace.compact();
    EXPECT_EQ(w.request.kind, Kind::kWalk);
    EXPECT_GT(w.request.walk.vx, 0);
  }
}

TEST_F(TeamTrees, AnOpponentChestToChestAtTheBallStopsTheForwardStep) {
  // The ball at the feet and an opponent standing 0.4 m ahead of the torso beyond it (session 11: the
  // commonest fall of our ball player, walking into it): every field player steps in place (dribble's
  // hold); with the opponent 0.8 m ahead it pushes on.
  for (const char* name : {"defender", "midfielder", "attacker"}) {
    SCOPED_TRACE(name);
    for (const double ahead : {0.4, 0.8}) {
      auto tree = load(name);
      ASSERT_TRUE(tree);
      test::SkillWorld w;
      w.others = {{"Other", 5, {-2 + ahead, 0.05}}};
      settle(w, {-2, 0}, 0, {-1.8, 0.02});
      ASSERT_EQ(w.world.players().opponents().size(), 1u);
      run(*tree, w);
      EXPECT_TRUE(tree->ranLastTick("dribble_ball")) << trace.compact();
      EXPECT_EQ(w.request.kind, Kind::kWalk);
      if (ahead < 0.5)
        EXPECT_EQ(w.request.walk.vx, 0.0) << trace.compact();
      else
        EXPECT_GT(w.request.walk.vx, 0) << trace.compact();
    }
  }
}

TEST_F(TeamTrees, NearTheirGoalTheAttackerShoots) {
  auto tree = load("attacker");
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  settle(w, {11.0, 0}, 0, {11.17, 0.055});  // the ball at the left foot's kick spot
  run(*tree, w);
  EXPECT_TRUE(tree->ranLastTick("shoot_now")) << trace.compact();
  EXPECT_EQ(w.request.kind, Kind::kScript) << trace.compact();
  EXPECT_EQ(w.request.script, "kick_left");
}

TEST_F(TeamTrees, NearTheirGoalABallOffTheFootIsDribbledNotKicked) {
  // The ball 4 cm beside the left foot's line (a kick capability of about 0.5, which `kickable` took): the
  // kick would brush it or miss it and stand 2.9 s at the ball (session 7's seed 4 at 90-96 s), so the
  // attacker walks it on.
  auto tree = load("attacker");
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  settle(w, {11.0, 0}, 0, {11.17, 0.095});
  run(*tree, w);
  EXPECT_FALSE(tree->ranLastTick("shoot_now")) << trace.compact();
  EXPECT_TRUE(tree->ranLastTick("dribble_past")) << trace.compact();
  EXPECT_EQ(w.request.kind, Kind::kWalk);
}

TEST_F(TeamTrees, NearTheirGoalAnOpponentInFrontOfTheBallStopsTheKick) {
  // The ball at the left foot's kick spot, as in NearTheirGoalTheAttackerShoots, and an opponent (their
  // keeper, session 9's seed 2 at 109-150 s) standing 0.28 m beyond it on the line to the goal: a kick would
  // hit its feet and stand 2.9 s. Every field player walks the ball past it instead, turning to the free side
  // (the opponent a little left of the line: to the right).
  for (const char* name : {"defender", "midfielder", "attacker"}) {
    SCOPED_TRACE(name);
    auto tree = load(name);
    ASSERT_TRUE(tree);
    test::SkillWorld w;
    w.others = {{"Other", 1, {11.45, 0.12}}};
    settle(w, {11.0, 0}, 0, {11.17, 0.055});
    ASSERT_EQ(w.world.players().opponents().size(), 1u);
    run(*tree, w);
    EXPECT_FALSE(tree->ranLastTick("shoot_now")) << trace.compact();
    EXPECT_TRUE(tree->ranLastTick("dribble_past")) << trace.compact();
    EXPECT_EQ(w.request.kind, Kind::kWalk) << trace.compact();
    EXPECT_LT(w.request.walk.omega, 0) << trace.compact();
  }
}

TEST_F(TeamTrees, NearTheirGoalAnOpponentBesideOrBehindTheBallDoesNotStopTheKick) {
  for (const Eigen::Vector2d& o :
       {Eigen::Vector2d(10.6, 0.3), Eigen::Vector2d(11.3, 0.6), Eigen::Vector2d(12.2, 0.0)}) {
    SCOPED_TRACE(o.transpose());
    auto tree = load("attacker");
    ASSERT_TRUE(tree);
    test::SkillWorld w;
    w.others = {{"Other", 1, o}};
    settle(w, {11.0, 0}, 0, {11.17, 0.055});
    run(*tree, w);
    EXPECT_TRUE(tree->ranLastTick("shoot_now")) << trace.compact();
    EXPECT_EQ(w.request.kind, Kind::kScript) << trace.compact();
  }
}

TEST_F(TeamTrees, ATeammateNearerTheBallMakesThePlayerSupport) {
  auto tree = load("midfielder");
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  w.player.home = {-6, 0};
  w.others = {{test::SkillWorld::kTeam, 9, {-0.5, 0.2}}};
  settle(w, {-4, 0}, 0, {0, 0});
  run(*tree, w);
  EXPECT_TRUE(tree->ranLastTick("support")) << trace.compact();
  EXPECT_FALSE(tree->ranLastTick("dribble_ball"));
}

TEST_F(TeamTrees, TheirRestartKeepsTheDistance) {
  for (Side side : {Side::kLeft, Side::kRight}) {
    auto tree = load("attacker");
    ASSERT_TRUE(tree);
    test::SkillWorld w(side);
    w.player.home = {-2.3, 0};  // the spot (ball x 0): 2.3 m from the ball, 0.4 m behind the robot
    w.mode = side == Side::kLeft ? PlayMode::kKickInRight : PlayMode::kKickInLeft;
    settle(w, {-1.9, 0}, 0, {0, 0});
    run(*tree, w);
    EXPECT_TRUE(tree->ranLastTick("their_restart_wait")) << trace.compact();
    EXPECT_EQ(w.request.kind, Kind::kWalk);
    EXPECT_LT(w.request.walk.vx, 0);  // backing away from the ball
  }
}

TEST_F(TeamTrees, OurSetPlayIsTakenByTheNearest) {
  auto tree = load("defender");
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  w.mode = PlayMode::kKickInLeft;
  settle(w, {-5.2, -9.0}, 0, {-5, -9.0});
  run(*tree, w);
  EXPECT_TRUE(tree->ranLastTick("play_ball")) << trace.compact();
}

TEST_F(TeamTrees, KickOffsWaitInTheOwnHalfOrKickOff) {
  auto tree = load("attacker");
  ASSERT_TRUE(tree);
  test::SkillWorld theirs;
  theirs.mode = PlayMode::kKickOffRight;
  theirs.player.home = {-0.7, 0};
  settle(theirs, {-1.9, 0}, 0, {0, 0});  // 1.9 m from the ball, the spot 0.4 m behind
  run(*tree, theirs);
  EXPECT_TRUE(tree->ranLastTick("their_kick_off_wait")) << trace.compact();
  EXPECT_LT(theirs.request.walk.vx, 0);  // out of the centre circle

  auto ours = load("attacker");
  test::SkillWorld w;
  w.mode = PlayMode::kKickOffLeft;
  settle(w, {-0.7, 0}, 0, {0, 0});
  run(*ours, w);
  EXPECT_TRUE(ours->ranLastTick("shoot")) << trace.compact();
  test::SkillWorld other;
  other.mode = PlayMode::kKickOffLeft;
  other.player.home = {-2.5, 7};
  other.others = {{test::SkillWorld::kTeam, 9, {-0.3, 0}}};
  settle(other, {-2.5, 3}, 0, {0, 0});
  auto third = load("attacker");
  run(*third, other);
  EXPECT_TRUE(third->ranLastTick("kick_off_support")) << trace.compact();
}

TEST_F(TeamTrees, GoalsAndGameOverStand) {
  for (PlayMode mode : {PlayMode::kGoalLeft, PlayMode::kGameOver, PlayMode::kBeforeKickOff}) {
    auto tree = load("midfielder");
    ASSERT_TRUE(tree);
    test::SkillWorld w;
    w.mode = mode;
    settle(w, {-2, 0}, 0, {-1, 0});
    run(*tree, w);
    EXPECT_TRUE(tree->ranLastTick("wait_for_kick_off")) << trace.compact();
    EXPECT_EQ(w.request.kind, Kind::kPosture);
  }
}

TEST_F(TeamTrees, TheKeeperGuardsAndClearsInThePenaltyArea) {
  auto tree = load("keeper");
  ASSERT_TRUE(tree);
  test::SkillWorld far(Side::kLeft, 1);
  settle(far, {-14.2, 0}, 0, {-3, 2});
  run(*tree, far);
  EXPECT_TRUE(tree->ranLastTick("guard")) << trace.compact();

  auto tree2 = load("keeper");
  test::SkillWorld near(Side::kLeft, 1);
  settle(near, {-14.2, 0}, 0, {-13.5, 0.5});
  run(*tree2, near);
  EXPECT_TRUE(tree2->ranLastTick("approach_ball")) << trace.compact();

  auto tree3 = load("keeper");
  test::SkillWorld restart(Side::kLeft, 1);
  restart.mode = PlayMode::kCornerKickRight;
  settle(restart, {-14.2, 0}, 0, {-15, 10});
  run(*tree3, restart);
  EXPECT_TRUE(tree3->ranLastTick("guard_restart")) << trace.compact();
}

TEST_F(TeamTrees, TheBaselineGoesForTheBallInEveryRestart) {
  auto tree = load("baseline");
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  w.mode = PlayMode::kKickInRight;
  settle(w, {-3, 0}, 0, {-1, 0});
  run(*tree, w);
  EXPECT_TRUE(tree->ranLastTick("approach_ball")) << trace.compact();
  EXPECT_EQ(w.request.kind, Kind::kWalk);
}

}  // namespace
}  // namespace roost::skills
