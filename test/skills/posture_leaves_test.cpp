// The get_up leaf's shuffle (motion::chooseGetUp, as motion's autoGetUp): after a failed run from the back
// it plays shuffle_back for shuffleTime s, which ends in Failure with the robot still lying, and the run
// after it plays the back script; a roll, when named, comes first.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "roost/skills/posture_leaves.hpp"
#include "skill_world.hpp"

namespace roost::skills {
namespace {

using behavior::Status;

struct GetUpRuns {
  test::SkillWorld w;
  GetUp getUp;
  GetUpRuns() {
    w.stand(10);
    getUp.stoodTime = 3;  // s; SkillWorld::fall takes 1.5 s
  }
  // The leaf (re)started with the robot lying on its back: the script its first tick asks for.
  std::string start() {
    w.resetRequest();
    getUp.onEnter(w.context);
    EXPECT_EQ(getUp.tick(w.context, {}), Status::Running);
    return w.request.script;
  }
  std::string runFromTheBack() {
    w.fall(1);
    return start();
  }
  Status tick() {
    w.resetRequest();
    return getUp.tick(w.context, {});
  }
  void satUpAndFellBack() {  // the world model says upright for a moment: Success that does not last
    w.rise();
    EXPECT_EQ(tick(), Status::Success);
  }
};

// The request of the leaf's first tick after a fall (fallDirection as SkillWorld::fall), with the ball and
// other robots (standing, seen before the fall) at places given in the robot's frame.
motion::MotionRequest requestAfterFall(const Eigen::Vector2d& ball,
                                       const std::vector<Eigen::Vector2d>& robots, int fallDirection,
                                       bool shuffleFirst = false) {
  GetUpRuns r;
  r.getUp.shuffleFirst = shuffleFirst;
  r.w.setBall(ball);
  int id = 5;
  for (const auto& at : robots)
    r.w.others.push_back({"Other", id++, at});
  r.w.stand(30);  // seen
  r.w.fall(fallDirection);
  r.w.resetRequest();
  r.getUp.onEnter(r.w.context);
  EXPECT_EQ(r.getUp.tick(r.w.context, {}), Status::Running);
  return r.w.request;
}

TEST(GetUp, AfterAFailedBackRunShufflesThenPlaysTheBackScript) {
  GetUpRuns r;
  r.getUp.shuffleScript = "shuffle_back";
  EXPECT_EQ(r.runFromTheBack(), "getup_back");
  r.satUpAndFellBack();
  EXPECT_EQ(r.runFromTheBack(), "shuffle_back");
  EXPECT_EQ(r.getUp.failedBackRuns(), 1);
  r.w.fall(1);  // 1.5 s into the shuffle: still running
  EXPECT_EQ(r.tick(), Status::Running);
  EXPECT_EQ(r.w.request.script, "shuffle_back");
  r.w.fall(1);  // 3 s: past shuffleTime, still lying
  EXPECT_EQ(r.tick(), Status::Failure);
  EXPECT_EQ(r.start(), "getup_back");  // the tree restarts the leaf at once: now the rise
  EXPECT_EQ(r.getUp.failedBackRuns(), 1);
  r.satUpAndFellBack();
  EXPECT_EQ(r.runFromTheBack(), "shuffle_back");  // failed again: shuffle again
  EXPECT_EQ(r.getUp.failedBackRuns(), 2);
  r.w.fall(1);
  r.w.fall(1);
  EXPECT_EQ(r.tick(), Status::Failure);
  EXPECT_EQ(r.start(), "getup_back");
  r.w.rise();
  EXPECT_EQ(r.tick(), Status::Success);
  r.w.stand(200);  // 4 s up: the count starts from nothing
  EXPECT_EQ(r.runFromTheBack(), "getup_back");
  EXPECT_EQ(r.getUp.failedBackRuns(), 0);
}

TEST(GetUp, TheRollComesBeforeTheShuffleAndNoShuffleWithoutAScript) {
  GetUpRuns r;
  r.getUp.shuffleScript = "shuffle_back";
  r.getUp.rollScript = "roll_to_front";
  EXPECT_EQ(r.runFromTheBack(), "getup_back");
  r.satUpAndFellBack();
  EXPECT_EQ(r.runFromTheBack(), "roll_to_front");
  GetUpRuns q;  // the default: no shuffle script named
  EXPECT_EQ(q.runFromTheBack(), "getup_back");
  q.satUpAndFellBack();
  EXPECT_EQ(q.runFromTheBack(), "getup_back");
  EXPECT_EQ(q.getUp.failedBackRuns(), 1);
  q.getUp.shuffleScript = "shuffle_back";
  q.getUp.shuffleAfter = -1;  // named, but switched off
  q.satUpAndFellBack();
  EXPECT_EQ(q.runFromTheBack(), "getup_back");
}

// Session 11: with shuffle_first, the run from the back tells motion the feet are blocked
// (MotionRequest::feetBlocked) while the world model has the ball 0.1-0.6 m along the legs (lying on the
// back the egocentric x axis points to the feet; the ball seen before the fall stays known), not when the
// ball is further or aside, not from the front, and never with the option off (the default); the same for a
// robot seen standing 0.6 m along the legs (set) or 1.5 m away (not).
TEST(GetUp, ShuffleFirstTellsMotionWhenTheBallIsAtTheFeet) {
  const auto blockedWithBallAt = [](const Eigen::Vector2d& ball, bool on, int fallDirection) {
    return requestAfterFall(ball, {}, fallDirection, on).feetBlocked;
  };
  EXPECT_TRUE(blockedWithBallAt({0.35, 0.0}, true, 1));
  EXPECT_FALSE(blockedWithBallAt({0.35, 0.0}, false, 1));  // the default: off
  EXPECT_FALSE(blockedWithBallAt({1.5, 0.0}, true, 1));
  EXPECT_FALSE(blockedWithBallAt({0.35, 0.5}, true, 1));   // aside
  EXPECT_FALSE(blockedWithBallAt({0.35, 0.0}, true, -1));  // lying on the front: the front get-up
  // A robot (seen standing before the fall) 0.6 m along the legs: set; 1.5 m away: not (no ball near).
  const auto blockedWithRobotAt = [](const Eigen::Vector2d& at) {
    return requestAfterFall({3, 2}, {at}, 1, true).feetBlocked;
  };
  EXPECT_TRUE(blockedWithRobotAt({0.6, 0.0}));
  EXPECT_FALSE(blockedWithRobotAt({1.5, 0.0}));
}

// robotAtFeet is told on every run from the back (motion's holdRestWhileRobotAtFeet decides), for a robot
// seen standing at the feet only: not for the ball there, a robot further or aside, or lying on the front.
TEST(GetUp, TellsMotionOfARobotStandingAtTheFeet) {
  const auto told = [](const Eigen::Vector2d& robot, const Eigen::Vector2d& ball, int fallDirection) {
    const motion::MotionRequest request = requestAfterFall(ball, {robot}, fallDirection);
    EXPECT_FALSE(request.feetBlocked);  // shuffle_first is off
    EXPECT_EQ(request.ballAtFeet, fallDirection > 0 && ball.x() < 0.6 && std::abs(ball.y()) <= 0.2);
    return request.robotAtFeet;
  };
  EXPECT_TRUE(told({0.6, 0.0}, {3, 2}, 1));
  EXPECT_TRUE(told({0.85, -0.3}, {3, 2}, 1));
  EXPECT_FALSE(told({1.5, 0.0}, {3, 2}, 1));
  EXPECT_FALSE(told({0.6, 0.6}, {3, 2}, 1));      // aside
  EXPECT_FALSE(told({3.0, -2.0}, {0.35, 0}, 1));  // only the ball at the feet
  EXPECT_FALSE(told({0.6, 0.0}, {3, 2}, -1));     // lying on the front: the front get-up
}

// rollRight: the ball or robots beside the lying robot's left (egocentric +y lying on the back), more than
// on its right.
TEST(GetUp, AskForTheRollToTheRightWhenTheLeftSideIsBusier) {
  const auto right = [](const Eigen::Vector2d& ball, const std::vector<Eigen::Vector2d>& robots) {
    return requestAfterFall(ball, robots, 1).rollRight;
  };
  EXPECT_TRUE(right({0.3, 0.5}, {}));                           // the ball beside the left
  EXPECT_FALSE(right({0.3, -0.5}, {}));                         // beside the right
  EXPECT_FALSE(right({3, 2}, {}));                              // nothing near
  EXPECT_TRUE(right({3, 2}, {{0.6, 0.5}}));                     // a robot on the left
  EXPECT_FALSE(right({0.3, 0.5}, {{0.6, -0.5}, {0.7, -0.3}}));  // the ball left, two robots right
}

}  // namespace
}  // namespace roost::skills
