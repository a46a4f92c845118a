#include "roost/motion/joint_controller.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace roost::motion {
namespace {

using robot::index;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(JointController, ProportionalLawInsideLimits) {
  JointController c(robot::kHingeCount, 5.0);
  JointArray angles{}, targets{};
  angles[index(JointId::kLLeg3)] = 0.2;
  targets[index(JointId::kLLeg3)] = 0.3;
  const auto out = c.step(angles, targets);
  EXPECT_TRUE(out.ok());
  EXPECT_NEAR(out.velocity[index(JointId::kLLeg3)], 5.0 * 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(out.velocity[index(JointId::kRLeg3)], 0.0);
}

TEST(JointController, PerJointGain) {
  JointController c;
  c.setGain(JointId::kHead1, 2.0);
  JointArray angles{}, targets{};
  targets[index(JointId::kHead1)] = 0.5;
  targets[index(JointId::kHead2)] = 0.5;
  const auto out = c.step(angles, targets);
  EXPECT_NEAR(out.velocity[index(JointId::kHead1)], 1.0, 1e-12);
  EXPECT_NEAR(out.velocity[index(JointId::kHead2)], JointController::kDefaultGain * 0.5, 1e-12);
}

TEST(JointController, TargetOutsideLimitsIsClamped) {
  JointController c(robot::kHingeCount, 1.0);
  JointArray angles{}, targets{};
  // Knee stops at [-130, 1] deg: a target of +30 deg is clamped to +1 deg.
  targets[index(JointId::kLLeg4)] = robot::degToRad(30);
  const auto out = c.step(angles, targets);
  EXPECT_NEAR(out.velocity[index(JointId::kLLeg4)], robot::degToRad(1), 1e-12);
  EXPECT_DOUBLE_EQ(JointController::clampToLimits(JointId::kHead2, 2.0), robot::degToRad(45));
  EXPECT_DOUBLE_EQ(JointController::clampToLimits(JointId::kHead2, -2.0), robot::degToRad(-45));
}

TEST(JointController, VelocityClippedToServerSpeed) {
  JointController c(robot::kHingeCount, 1000.0);
  JointArray angles{}, targets{};
  targets[index(JointId::kHead1)] = 1.0;
  targets[index(JointId::kHead2)] = -0.5;
  const auto out = c.step(angles, targets);
  EXPECT_DOUBLE_EQ(out.velocity[index(JointId::kHead1)], robot::joint(JointId::kHead1).maxSpeed);
  EXPECT_DOUBLE_EQ(out.velocity[index(JointId::kHead2)], -robot::joint(JointId::kHead2).maxSpeed);
}

TEST(JointController, PerJointMaxSpeedNeverAboveServerLimit) {
  JointController c(robot::kHingeCount, 1000.0);
  c.setMaxSpeed(JointId::kHead1, 1.5);
  c.setMaxSpeed(JointId::kHead2, 100.0);
  EXPECT_DOUBLE_EQ(c.maxSpeed(JointId::kHead1), 1.5);
  EXPECT_DOUBLE_EQ(c.maxSpeed(JointId::kHead2), robot::kDefaultMaxSpeed);
  JointArray angles{}, targets{};
  targets[index(JointId::kHead1)] = 1.0;
  EXPECT_DOUBLE_EQ(c.step(angles, targets).velocity[index(JointId::kHead1)], 1.5);
}

TEST(JointController, PerCycleSpeedCaps) {
  JointController c(robot::kHingeCount, 100.0);
  JointArray angles{}, targets{}, caps{};
  targets[index(JointId::kLArm1)] = 1.0;
  targets[index(JointId::kRArm1)] = 1.0;
  caps[index(JointId::kLArm1)] = 0.5;
  caps[index(JointId::kRArm1)] = kNaN;  // no extra cap
  const auto out = c.step(angles, targets, caps);
  EXPECT_DOUBLE_EQ(out.velocity[index(JointId::kLArm1)], 0.5);
  EXPECT_DOUBLE_EQ(out.velocity[index(JointId::kRArm1)], robot::kDefaultMaxSpeed);
}

TEST(JointController, NaNRejectedWithZeroVelocityAndReported) {
  JointController c;
  JointArray angles{}, targets{};
  targets.fill(0.1);
  targets[index(JointId::kLLeg3)] = kNaN;
  angles[index(JointId::kRLeg5)] = std::numeric_limits<double>::infinity();
  const auto out = c.step(angles, targets);
  EXPECT_FALSE(out.ok());
  EXPECT_TRUE(out.isRejected(JointId::kLLeg3));
  EXPECT_TRUE(out.isRejected(JointId::kRLeg5));
  EXPECT_FALSE(out.isRejected(JointId::kLLeg4));
  EXPECT_DOUBLE_EQ(out.velocity[index(JointId::kLLeg3)], 0.0);
  EXPECT_DOUBLE_EQ(out.velocity[index(JointId::kRLeg5)], 0.0);
  EXPECT_NE(out.velocity[index(JointId::kLLeg4)], 0.0);
  const auto errors = out.errors(angles, targets);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "llj3: target is NaN");
  EXPECT_EQ(errors[1], "rlj5: measured angle is +inf");
}

TEST(JointController, JointsBeyondCountGetZero) {
  JointController c(robot::kHingeCount);
  JointArray angles{}, targets{};
  targets[index(JointId::kLLeg7)] = 0.5;
  EXPECT_DOUBLE_EQ(c.step(angles, targets).velocity[index(JointId::kLLeg7)], 0.0);
  JointController toes(robot::jointCountForType(4));
  EXPECT_GT(toes.step(angles, targets).velocity[index(JointId::kLLeg7)], 0.0);
}

TEST(JointController, BadGainsThrow) {
  JointController c;
  EXPECT_THROW(c.setGain(JointId::kHead1, kNaN), std::invalid_argument);
  EXPECT_THROW(c.setGain(JointId::kHead1, -1.0), std::invalid_argument);
  EXPECT_THROW(c.setMaxSpeed(JointId::kHead1, 0.0), std::invalid_argument);
  EXPECT_THROW(JointController(22, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(JointController, ConvergesOnASimulatedJoint) {
  // Joint integrates the commanded velocity one cycle late, as the server does.
  JointController c;
  JointArray angles{}, targets{}, pending{};
  targets[index(JointId::kLLeg3)] = 1.0;
  for (int cycle = 0; cycle < 200; ++cycle) {
    for (std::size_t i = 0; i < angles.size(); ++i)
      angles[i] += pending[i] * 0.02;
    pending = c.step(angles, targets).velocity;
  }
  EXPECT_NEAR(angles[index(JointId::kLLeg3)], 1.0, 1e-3);
}

}  // namespace
}  // namespace roost::motion
