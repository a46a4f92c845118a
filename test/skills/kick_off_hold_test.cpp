// KickOffHold on constructed world states: who took our kick-off, and until when it keeps off the ball.
#include "roost/skills/kick_off_hold.hpp"

#include <gtest/gtest.h>

#include "skill_world.hpp"

namespace roost::skills {
namespace {

using protocol::PlayMode;

// Runs n cycles of the world and updates the hold after each.
void run(test::SkillWorld& w, KickOffHold& hold, int n) {
  for (int i = 0; i < n; ++i) {
    w.stand(1);
    hold.update(w.world);
  }
}

// Our taker (#9, we play left) 0.4 m behind the ball at the centre, the ball in view with the head straight,
// in our kick-off.
void setUpOurKickOff(test::SkillWorld& w) {
  w.place({-0.4, 0}, 0);
  w.setBall(Eigen::Vector2d(0, 0));
  w.mode = PlayMode::kKickOffLeft;
}

// 3 s of our kick-off, then the touch: PlayOn with the ball rolled to (x, 0), and 0.6 s of it.
void takeKickOff(test::SkillWorld& w, KickOffHold& hold, double x) {
  run(w, hold, 150);
  w.mode = PlayMode::kPlayOn;
  w.setBall(Eigen::Vector2d(x, 0));
  run(w, hold, 30);
}

// A kick: the ball rolls from (x, 0) along +x, 0.08 m a cycle for 10 cycles.
void rollBallAway(test::SkillWorld& w, KickOffHold& hold, double x) {
  for (int i = 1; i <= 10; ++i) {
    w.setBall(Eigen::Vector2d(x + 0.08 * i, 0));
    run(w, hold, 1);
  }
}

TEST(KickOffHold, TheTakerIsHeldOnceOurKickOffTurnsIntoPlayOn) {
  test::SkillWorld w(protocol::Side::kLeft, 9);
  KickOffHold hold;
  setUpOurKickOff(w);
  run(w, hold, 150);
  EXPECT_FALSE(hold.holding()) << "no hold before the kick-off is taken";
  // The first touch: the referee switches to PlayOn; the ball rolled a little, the taker is beside it.
  takeKickOff(w, hold, 0.3);
  EXPECT_TRUE(hold.holding());
}

TEST(KickOffHold, NobodyIsHeldAfterTheRefereesDropBall) {
  // Our kick-off untaken for 15 s: the referee drops the ball (PlayOn) while the would-be taker stands at
  // it. That was no touch of ours, so it may play the ball (session 7, AKickOffTakenFromAfarIsOneCleanTouch).
  test::SkillWorld w(protocol::Side::kLeft, 9);
  KickOffHold hold;
  setUpOurKickOff(w);
  run(w, hold, 760);  // 15.2 s
  w.mode = PlayMode::kPlayOn;
  run(w, hold, 30);
  EXPECT_FALSE(hold.holding());
}

TEST(KickOffHold, EndsWhenAnotherPlayerMovesTheBall) {
  test::SkillWorld w(protocol::Side::kLeft, 9);
  KickOffHold hold;
  setUpOurKickOff(w);
  takeKickOff(w, hold, 2);
  ASSERT_TRUE(hold.holding());
  // An opponent 1 m from the ball does not count, nor one that stands at it without touching it (session
  // 4's full matches: the hold ended so, and the taker committed the kick-off foul).
  w.others = {{"Other", 9, {3, 0}}};
  run(w, hold, 30);
  EXPECT_TRUE(hold.holding());
  w.others = {{"Other", 9, {2.15, 0.1}}};
  run(w, hold, 100);
  EXPECT_TRUE(hold.holding()) << "standing at the ball is no touch";
  // It kicks: the ball rolls away from it.
  rollBallAway(w, hold, 2);
  run(w, hold, 10);
  EXPECT_FALSE(hold.holding());
}

TEST(KickOffHold, ABallMovedWithNobodyElseAtItIsNoTouch) {
  test::SkillWorld w(protocol::Side::kLeft, 9);
  KickOffHold hold;
  setUpOurKickOff(w);
  takeKickOff(w, hold, 2);
  ASSERT_TRUE(hold.holding());
  w.others = {{"Other", 9, {3.5, 1.5}}};  // 1.5 m away
  rollBallAway(w, hold, 2);
  run(w, hold, 30);
  EXPECT_TRUE(hold.holding());
}

TEST(KickOffHold, ATeammateMovingTheBallEndsItToo) {
  test::SkillWorld w(protocol::Side::kRight, 9);
  KickOffHold hold;
  w.place({-0.4, 0}, 0);  // the ball 0.4 m ahead: in view with the head straight
  w.setBall(Eigen::Vector2d(0, 0));
  w.mode = PlayMode::kKickOffRight;  // ours: we play right
  run(w, hold, 150);
  w.mode = PlayMode::kPlayOn;
  w.setBall(Eigen::Vector2d(0.6, 0));
  run(w, hold, 30);
  ASSERT_TRUE(hold.holding());
  w.others = {{test::SkillWorld::kTeam, 10, {0.7, 0.2}}};
  for (int i = 1; i <= 10; ++i) {
    w.setBall(Eigen::Vector2d(0.6 + 0.08 * i, 0.05 * i));
    run(w, hold, 1);
  }
  run(w, hold, 10);
  EXPECT_FALSE(hold.holding());
}

TEST(KickOffHold, NobodyElseIsHeldAndTheirKickOffHoldsNobody) {
  test::SkillWorld w(protocol::Side::kLeft, 6);
  KickOffHold hold;
  w.place({-3, 0}, 0);  // a supporter 3 m from the ball
  w.setBall(Eigen::Vector2d(0, 0));
  w.mode = PlayMode::kKickOffLeft;
  run(w, hold, 150);
  w.mode = PlayMode::kPlayOn;
  run(w, hold, 30);
  EXPECT_FALSE(hold.holding());
  // Their kick-off, this agent beside the ball (it may not be; the point is only whose kick-off it is).
  KickOffHold theirs;
  w.place({-0.4, 0}, 0);  // the ball 0.4 m ahead: in view with the head straight
  w.mode = PlayMode::kKickOffRight;
  run(w, theirs, 150);
  w.mode = PlayMode::kPlayOn;
  run(w, theirs, 30);
  EXPECT_FALSE(theirs.holding());
}

TEST(KickOffHold, EndsAfterMaxHoldAndWithAnotherMode) {
  test::SkillWorld w(protocol::Side::kLeft, 9);
  KickOffHold hold({0.45, 0.4, 2.0, 0.5});  // at most 2 s
  w.place({-0.4, 0}, 0);                    // the ball 0.4 m ahead: in view with the head straight
  w.setBall(Eigen::Vector2d(0, 0));
  w.mode = PlayMode::kKickOffLeft;
  run(w, hold, 150);
  w.mode = PlayMode::kPlayOn;
  run(w, hold, 50);  // 1 s
  EXPECT_TRUE(hold.holding());
  run(w, hold, 60);  // 2.2 s
  EXPECT_FALSE(hold.holding());

  KickOffHold other;
  w.mode = PlayMode::kKickOffLeft;
  run(w, other, 30);
  w.mode = PlayMode::kPlayOn;
  run(w, other, 10);
  ASSERT_TRUE(other.holding());
  w.mode = PlayMode::kKickInRight;
  run(w, other, 5);
  EXPECT_FALSE(other.holding());
}

}  // namespace
}  // namespace roost::skills
