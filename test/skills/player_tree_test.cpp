// conf/behaviors/player.xml with the registry the agent builds, ticked against synthetic worlds.
#include <string>

#include <gtest/gtest.h>

#include "roost/behavior/generic_leaves.hpp"
#include "roost/behavior/loader.hpp"
#include "roost/skills/kick.hpp"
#include "roost/skills/register.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using behavior::Status;
using Kind = motion::MotionRequest::Kind;

const std::string kPlayerXml = std::string(ROOST_SOURCE_DIR) + "/conf/behaviors/player.xml";

class PlayerTree : public ::testing::Test {
 protected:
  PlayerTree() {
    registerSkills(registry);
    behavior::registerGenericLeaves(registry);
  }

  std::unique_ptr<behavior::Tree> load() {
    behavior::LoadResult r = behavior::loadTreeFile(kPlayerXml, registry);
    EXPECT_TRUE(r.ok()) << r.errorText();
    EXPECT_TRUE(r.diagnostics.empty()) << r.errorText();  // not even a warning
    return std::move(r.tree);
  }

  // One agent cycle: a fresh default request, then the tick.
  Status tick(behavior::Tree& tree, test::SkillWorld& w) {
    w.resetRequest();
    return tree.tick(w.context, w.world.time(), &trace);
  }

  behavior::Registry registry;
  behavior::Trace trace;
};

TEST_F(PlayerTree, LoadsWithoutErrorsOrWarnings) {
  auto tree = load();
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->rootName(), "field_player");
  for (const char* name : {"recover", "attack", "approach_ball", "kick_ball", "look_at_ball", "scan"})
    EXPECT_TRUE(tree->contains(name)) << name;
}

TEST_F(PlayerTree, FallenRequestsAGetUpScript) {
  auto tree = load();
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  w.place({-2, 0}, 0);
  w.setBall(Eigen::Vector2d(0, 0));
  w.stand(150);
  EXPECT_EQ(tick(*tree, w), Status::Running);
  EXPECT_EQ(w.request.kind, Kind::kWalk);  // PlayOn: attacking
  w.fall(-1);
  EXPECT_EQ(tick(*tree, w), Status::Running) << trace.compact();
  EXPECT_EQ(w.request.kind, Kind::kScript) << trace.compact();
  EXPECT_EQ(w.request.script, "getup_front");
  EXPECT_TRUE(tree->ranLastTick("recover"));
  // Up again: back to the ball.
  w.rise();
  tick(*tree, w);
  tick(*tree, w);
  EXPECT_FALSE(tree->ranLastTick("recover")) << trace.compact();
  EXPECT_EQ(w.request.kind, Kind::kWalk) << trace.compact();
}

TEST_F(PlayerTree, PlayOnWithTheBallAheadWalksTowardsItAndLooksAtIt) {
  auto tree = load();
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  w.place({-3, 1}, 0);
  w.setBall(Eigen::Vector2d(-1, 1));  // 2 m ahead
  w.stand(150);
  EXPECT_EQ(tick(*tree, w), Status::Running) << trace.compact();
  EXPECT_TRUE(tree->ranLastTick("approach_ball")) << trace.compact();
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_GT(w.request.walk.vx, 0.2);
  EXPECT_LT(std::abs(w.request.walk.omega), 0.1);
  ASSERT_TRUE(w.request.head);
  EXPECT_TRUE(tree->ranLastTick("look_at_ball"));
  EXPECT_NEAR((*w.request.head)[0], 0, world::degToRad(5));
}

TEST_F(PlayerTree, KicksWhenTheBallIsAtTheFoot) {
  auto tree = load();
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  w.place({0, 0}, 0);
  w.setBall(Eigen::Vector2d(0.17, -0.055));
  w.cam.headPitch = world::degToRad(-40);  // the ball at the feet is in view
  w.stand(150);
  tick(*tree, w);
  EXPECT_TRUE(tree->ranLastTick("kick_ball")) << trace.compact();
  EXPECT_EQ(w.request.kind, Kind::kScript);
  EXPECT_EQ(w.request.script, "kick_right");
  EXPECT_TRUE(tree->isCommitted("kick_ball"));
}

TEST_F(PlayerTree, BeforeKickOffStandsAndWithoutBallLooksAround) {
  auto tree = load();
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  w.mode = protocol::PlayMode::kBeforeKickOff;
  w.place({-5, 0}, 0);
  w.stand(20);
  EXPECT_EQ(tick(*tree, w), Status::Running) << trace.compact();
  EXPECT_TRUE(tree->ranLastTick("wait_for_kick_off"));
  EXPECT_EQ(w.request.kind, Kind::kPosture);
  EXPECT_EQ(w.request.posture, "stand");
  EXPECT_TRUE(tree->ranLastTick("scan"));
  EXPECT_TRUE(w.request.head);
}

TEST_F(PlayerTree, PlayOnWithoutBallSearchesByTurning) {
  auto tree = load();
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  w.place({-5, 0}, 0);
  w.stand(150);
  tick(*tree, w);
  EXPECT_TRUE(tree->ranLastTick("search_ball")) << trace.compact();
  EXPECT_GT(w.request.walk.omega, 0);
}

TEST_F(PlayerTree, ABadParameterIsReportedWithFileAndLine) {
  const char* xml = R"(<behaviors>
  <priority name="p">
    <leaf type="kick" foot="middle"/>
    <leaf type="walk" vx="3"/>
  </priority>
</behaviors>)";
  behavior::LoadResult r = behavior::loadTreeString(xml, "bad.xml", registry);
  EXPECT_FALSE(r.ok());
  const std::string text = r.errorText();
  EXPECT_NE(text.find("bad.xml:3"), std::string::npos) << text;
  EXPECT_NE(text.find("foot"), std::string::npos) << text;
  EXPECT_NE(text.find("bad.xml:4"), std::string::npos) << text;
  EXPECT_NE(text.find("out of range"), std::string::npos) << text;
}

}  // namespace
}  // namespace roost::skills

namespace roost::skills {
namespace {

// Walking the whole way: the true pose moves as the walk request says and the head goes where it is asked
// (no physics), until the tree kicks. Returns whether it kicked; `closest` is the nearest the torso came to
// the ball (at the origin) while not yet behind it (x > -0.1).
bool approach(behavior::Tree& tree, test::SkillWorld& w, behavior::Trace& trace, double& closest) {
  closest = 1e9;
  for (int i = 0; i < 5000; ++i) {
    w.resetRequest();
    tree.tick(w.context, w.world.time(), &trace);
    if (w.request.kind == Kind::kScript && w.request.script.rfind("kick_", 0) == 0) return true;
    if (w.request.kind == Kind::kWalk) {
      const auto& v = w.request.walk;
      const world::Pose2 p = w.cam.pose;
      w.place(p.toField(Eigen::Vector2d(v.vx * 0.02, v.vy * 0.02)),
              world::radToDeg(p.heading + v.omega * 0.02));
    }
    if (w.request.head) {
      w.cam.headYaw = (*w.request.head)[0];
      w.cam.headPitch = (*w.request.head)[1];
    }
    if (w.cam.pose.position.x() > -0.1) closest = std::min(closest, w.cam.pose.position.norm());
    w.stand(1);
  }
  return false;
}

TEST_F(PlayerTree, ApproachEndsInAKick) {
  auto tree = load();
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  w.place({-2, 0.5}, 20);
  w.setBall(Eigen::Vector2d(0, 0));
  w.stand(150);
  double closest = 0;
  EXPECT_TRUE(approach(*tree, w, trace, closest)) << trace.compact();
  const Eigen::Vector2d ballLocal = w.cam.pose.toLocal(Eigen::Vector2d(0, 0));
  // player.xml kicks once the kick's capability reaches 0.7 (true pose and ball here).
  EXPECT_GE(chooseKick(ballLocal, w.cam.pose, {15, 0}, KickGeometry{}).value, 0.6);
  EXPECT_NEAR(ballLocal.x(), 0.17, 0.05);
  EXPECT_NEAR(std::abs(ballLocal.y()), 0.055, 0.03);
}

TEST_F(PlayerTree, FromInFrontOfTheBallItWalksAroundIt) {
  auto tree = load();
  ASSERT_TRUE(tree);
  test::SkillWorld w;
  w.place({1.2, 0.05}, 180);  // between the ball and the opponent goal, facing the ball
  w.setBall(Eigen::Vector2d(0, 0));
  w.cam.headPitch = world::degToRad(-30);
  w.stand(150);
  double closest = 0;
  EXPECT_TRUE(approach(*tree, w, trace, closest)) << trace.compact();
  EXPECT_GT(closest, 0.25);  // it went around the ball, not over it
  const Eigen::Vector2d ballLocal = w.cam.pose.toLocal(Eigen::Vector2d(0, 0));
  EXPECT_NEAR(ballLocal.x(), 0.17, 0.05);
  EXPECT_NEAR(std::abs(ballLocal.y()), 0.055, 0.03);
}

}  // namespace
}  // namespace roost::skills

namespace roost::skills {
namespace {

TEST_F(PlayerTree, OnTheRightSideOurKickOffAttacksAndTheirsWatches) {
  auto tree = load();
  ASSERT_TRUE(tree);
  test::SkillWorld w(protocol::Side::kRight);
  w.mode = protocol::PlayMode::kKickOffRight;
  w.place({-2, 0}, 0);  // own frame: facing the opponent goal
  w.setBall(Eigen::Vector2d(0, 0));
  w.stand(150);
  tick(*tree, w);
  EXPECT_TRUE(tree->ranLastTick("approach_ball")) << trace.compact();
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_GT(w.request.walk.vx, 0.2);
  w.mode = protocol::PlayMode::kKickOffLeft;  // the opponent's kick-off: back home (-3, 0), behind us
  w.stand(1);
  tick(*tree, w);
  EXPECT_TRUE(tree->ranLastTick("walk_home")) << trace.compact();
  EXPECT_EQ(w.request.kind, Kind::kWalk);
  EXPECT_DOUBLE_EQ(w.request.walk.vx, 0);  // turning round first
  EXPECT_NE(w.request.walk.omega, 0);
}

}  // namespace
}  // namespace roost::skills
