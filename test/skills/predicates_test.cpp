#include "roost/skills/predicates.hpp"

#include <gtest/gtest.h>

#include "roost/behavior/generic_leaves.hpp"
#include "roost/skills/register.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using protocol::PlayMode;

bool check(const behavior::Registry& r, const char* name, const behavior::Context& c,
           const behavior::Goal& g = {}) {
  const auto* p = r.findPredicate(name);
  EXPECT_NE(p, nullptr) << name;
  return p != nullptr && p->fn(c, g);
}

TEST(Skills, RegisterEveryLeafAndPredicateOnce) {
  behavior::Registry r;
  registerSkills(r);
  behavior::registerGenericLeaves(r);
  for (const char* leaf : {"stand", "get_up", "walk", "walk_to", "turn_to", "go_to_ball", "go_home", "kick",
                           "track_ball", "look_around"}) {
    EXPECT_NE(r.findLeaf(leaf), nullptr) << leaf;
  }
  for (const char* p : {"fallen", "ball_seen_recently", "play_on", "before_kick_off", "our_kick_off",
                        "ball_near", "localized", "kickable"}) {
    EXPECT_NE(r.findPredicate(p), nullptr) << p;
  }
  // Every parameter has a default: a bare <leaf type="..."/> is valid for each type.
  for (const auto& type : r.leafTypes()) {
    for (const auto& param : r.findLeaf(type)->params)
      EXPECT_FALSE(param.required()) << type << "." << param.name;
  }
  EXPECT_NE(r.describe().find("kick"), std::string::npos);
  EXPECT_THROW(registerSkills(r), std::invalid_argument);
}

TEST(Predicates, FollowThePlayModeAndSide) {
  behavior::Registry r;
  registerSkills(r);
  test::SkillWorld left(protocol::Side::kLeft);
  left.mode = PlayMode::kBeforeKickOff;
  left.stand(1);
  EXPECT_TRUE(check(r, "before_kick_off", left.context));
  EXPECT_FALSE(check(r, "play_on", left.context));
  left.mode = PlayMode::kKickOffLeft;
  left.stand(1);
  EXPECT_TRUE(check(r, "our_kick_off", left.context));
  EXPECT_FALSE(check(r, "before_kick_off", left.context));
  left.mode = PlayMode::kKickOffRight;
  left.stand(1);
  EXPECT_FALSE(check(r, "our_kick_off", left.context));
  left.mode = PlayMode::kPlayOn;
  left.stand(1);
  EXPECT_TRUE(check(r, "play_on", left.context));

  test::SkillWorld right(protocol::Side::kRight);
  right.mode = PlayMode::kKickOffRight;
  right.stand(1);
  EXPECT_TRUE(check(r, "our_kick_off", right.context));
}

TEST(Predicates, FallenFollowsTheFallDetector) {
  behavior::Registry r;
  registerSkills(r);
  test::SkillWorld w;
  w.stand(10);
  EXPECT_FALSE(check(r, "fallen", w.context));
  w.fall(-1);
  EXPECT_TRUE(check(r, "fallen", w.context));
  w.rise();
  EXPECT_FALSE(check(r, "fallen", w.context));
}

TEST(Predicates, BallSeenRecentlyAndNearReadTheirGoalArguments) {
  behavior::Registry r;
  registerSkills(r);
  test::SkillWorld w;
  EXPECT_FALSE(check(r, "ball_seen_recently", w.context));  // never seen
  EXPECT_FALSE(check(r, "ball_near", w.context));
  w.place({0, 0}, 0);
  w.setBall(Eigen::Vector2d(0.5, 0));
  w.stand(60);
  EXPECT_TRUE(check(r, "ball_seen_recently", w.context));
  EXPECT_FALSE(check(r, "ball_near", w.context));  // 0.5 m > the default 0.3 m
  test::GoalArgs wide{{{"distance", 0.6}}};
  EXPECT_TRUE(check(r, "ball_near", w.context, wide.goal()));
  w.setBall(std::nullopt);
  w.stand(110);  // 2.2 s without the ball
  EXPECT_FALSE(check(r, "ball_seen_recently", w.context));
  test::GoalArgs longer{{{"seconds", 5}}};
  EXPECT_TRUE(check(r, "ball_seen_recently", w.context, longer.goal()));
}

TEST(Predicates, LocalizedOnceThePoseIsCertain) {
  behavior::Registry r;
  registerSkills(r);
  test::SkillWorld w;
  EXPECT_FALSE(check(r, "localized", w.context));  // no pose yet
  w.place({-5, 2}, 30);
  w.stand(150);
  EXPECT_TRUE(check(r, "localized", w.context));
  test::GoalArgs strict{{{"sigma", 1e-6}}};
  EXPECT_FALSE(check(r, "localized", w.context, strict.goal()));
}

}  // namespace
}  // namespace roost::skills
