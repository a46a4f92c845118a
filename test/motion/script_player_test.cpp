#include "roost/motion/script_player.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "roost/motion/joint_controller.hpp"

namespace roost::motion {
namespace {

using robot::degToRad;
using robot::index;
using robot::JointId;

constexpr double kDt = 0.02;

MotionScript parse(const char* text) {
  return parseScript(text, "p.mot", "p");
}

TEST(ScriptPlayer, WaitEndsALineWhoseTargetsAreNotReached) {
  ScriptPlayer player;
  const auto script = parse("llj3=50 wait=0.1\nllj3=20 wait=0.1\n");
  robot::JointArray angles{};  // the joint never moves
  player.start(script, 10.0, angles);
  EXPECT_TRUE(player.running());
  EXPECT_EQ(player.lineIndex(), 0u);
  EXPECT_NEAR(player.frame().targets[index(JointId::kLLeg3)], degToRad(50), 1e-12);
  player.step(10.08, angles);
  EXPECT_EQ(player.lineIndex(), 0u);
  player.step(10.1, angles);
  EXPECT_EQ(player.lineIndex(), 1u);
  EXPECT_NEAR(player.frame().targets[index(JointId::kLLeg3)], degToRad(20), 1e-12);
  player.step(10.18, angles);
  EXPECT_TRUE(player.running());
  player.step(10.2, angles);
  EXPECT_FALSE(player.running());
  EXPECT_TRUE(player.finished());
  // The last targets are held after the end.
  EXPECT_NEAR(player.frame().targets[index(JointId::kLLeg3)], degToRad(20), 1e-12);
}

TEST(ScriptPlayer, ReachedTargetsEndTheLineEarlyButNotBeforeMin) {
  ScriptPlayer player;
  const auto script = parse("llj3=10 tol=1 wait=5 min=0.3\nllj4=-10 wait=5\n");
  robot::JointArray angles{};
  player.start(script, 0.0, angles);
  angles[index(JointId::kLLeg3)] = degToRad(9.5);  // within tolerance
  player.step(0.1, angles);
  EXPECT_EQ(player.lineIndex(), 0u);  // min time not over
  player.step(0.3, angles);
  EXPECT_EQ(player.lineIndex(), 1u);
}

TEST(ScriptPlayer, UnreachableTargetOutsideNothingClampedIsReachedAtTheStop) {
  // A target within the parser's limits is compared after clamping, so a joint resting at its stop counts.
  ScriptPlayer player;
  const auto script = parse("llj4=1 tol=0.5 wait=5\nllj4=-10\n");
  robot::JointArray angles{};
  angles[index(JointId::kLLeg4)] = degToRad(1);
  player.start(script, 0.0, angles);
  player.step(0.02, angles);
  EXPECT_EQ(player.lineIndex(), 1u);
}

TEST(ScriptPlayer, OwnsOnlyJointsItSetAndHoldsOthersAtStartAngles) {
  ScriptPlayer player;
  const auto script = parse("llj3=10 wait=0.1\nrlj3=10@60 wait=0.1\n");
  robot::JointArray angles{};
  angles[index(JointId::kRLeg3)] = 0.3;
  player.start(script, 0.0, angles);
  const auto& f = player.frame();
  EXPECT_EQ(f.owned, 1u << index(JointId::kLLeg3));
  EXPECT_DOUBLE_EQ(f.targets[index(JointId::kRLeg3)], 0.3);
  player.step(0.1, angles);
  EXPECT_EQ(f.owned, (1u << index(JointId::kLLeg3)) | (1u << index(JointId::kRLeg3)));
  EXPECT_NEAR(f.speedCaps[index(JointId::kRLeg3)], degToRad(60), 1e-12);
}

TEST(ScriptPlayer, MirroredStart) {
  ScriptPlayer player;
  robot::JointArray angles{};
  player.start(parse("llj2=12 wait=1\n"), 0.0, angles, true);
  EXPECT_EQ(player.frame().owned, 1u << index(JointId::kRLeg2));
  EXPECT_NEAR(player.frame().targets[index(JointId::kRLeg2)], degToRad(-12), 1e-12);
}

// A start at a later line skips the lines before it: their joints are not owned, the line's are; a first
// line past the end starts the last line.
TEST(ScriptPlayer, StartsAtAGivenLine) {
  ScriptPlayer player;
  const auto script = parse("llj3=10 wait=0.1\nrlj3=20 wait=0.1\nllj4=-30 wait=0.1\n");
  robot::JointArray angles{};
  player.start(script, 0.0, angles, false, 1);
  EXPECT_TRUE(player.running());
  EXPECT_EQ(player.lineIndex(), 1u);
  EXPECT_EQ(player.frame().owned, 1u << index(JointId::kRLeg3));
  EXPECT_NEAR(player.frame().targets[index(JointId::kRLeg3)], degToRad(20), 1e-12);
  player.step(0.1, angles);
  EXPECT_EQ(player.lineIndex(), 2u);
  player.step(0.2, angles);
  EXPECT_TRUE(player.finished());
  player.start(script, 1.0, angles, false, 7);
  EXPECT_EQ(player.lineIndex(), 2u);
  EXPECT_EQ(player.frame().owned, 1u << index(JointId::kLLeg4));
}

TEST(ScriptPlayer, NaNAngleNeverCountsAsReached) {
  ScriptPlayer player;
  robot::JointArray angles{};
  player.start(parse("llj3=0 wait=0.2\nllj3=5\n"), 0.0, angles);
  angles[index(JointId::kLLeg3)] = std::numeric_limits<double>::quiet_NaN();
  player.step(0.1, angles);
  EXPECT_EQ(player.lineIndex(), 0u);
  player.step(0.2, angles);
  EXPECT_EQ(player.lineIndex(), 1u);
}

TEST(ScriptPlayer, RunsToTheEndOnASimulatedPlant) {
  // Joints follow the controller one cycle late; a three-line script with reachable targets finishes
  // well before the sum of its waits.
  ScriptPlayer player;
  JointController controller;
  const auto script =
      parse("lj3=30 lj4=-60 lj5=30 wait=3\nlj3=10 lj4=-20 lj5=10 wait=3\nposture=stand wait=3\n");
  robot::JointArray angles{}, pending{};
  double t = 0;
  player.start(script, t, angles);
  int cycles = 0;
  while (player.running() && cycles < 1000) {
    t += kDt;
    for (std::size_t i = 0; i < angles.size(); ++i)
      angles[i] += pending[i] * kDt;
    const auto& f = player.step(t, angles);
    pending = controller.step(angles, f.targets, f.speedCaps).velocity;
    ++cycles;
  }
  EXPECT_TRUE(player.finished());
  EXPECT_LT(t, 9.0);
  EXPECT_NEAR(angles[index(JointId::kLLeg4)], degToRad(-50), kDefaultScriptTolerance);
}

}  // namespace
}  // namespace roost::motion
