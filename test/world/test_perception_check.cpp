// checkJoint and checkForce build the element's name only when something is wrong: the good values give
// nullopt, the bad ones the messages as before.
#include <gtest/gtest.h>

#include <limits>

#include "roost/world/perception_check.hpp"

namespace roost::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(PerceptionCheck, JointWithinItsStopsAndTheTolerance) {
  const PerceptionLimits limits;
  EXPECT_FALSE(checkJoint(robot::JointId::kHead1, 0, limits));
  EXPECT_FALSE(checkJoint(robot::JointId::kHead1, 130, limits));  // 120 + 10
  EXPECT_FALSE(checkJoint(robot::JointId::kHead1, -130, limits));
  EXPECT_EQ(checkJoint(robot::JointId::kHead1, 130.5, limits).value_or(""),
            "HJ hj1: angle 130.5 deg outside the joint range [-120, 120]");
  EXPECT_EQ(checkJoint(robot::JointId::kLLeg3, -kInf, limits).value_or(""),
            "HJ llj3: not a finite number (-inf)");
  EXPECT_EQ(checkJoint(robot::JointId::kHead2, std::numeric_limits<double>::quiet_NaN(), limits).value_or(""),
            "HJ hj2: not a finite number (nan)");
}

TEST(PerceptionCheck, ForceAndCentreOfPressure) {
  const PerceptionLimits limits;
  EXPECT_FALSE(checkForce({"lf", {0.02, -0.03, 0}, {1, 2, 30}}, limits));
  EXPECT_FALSE(checkForce({"rf", {0.5, 0, 0}, {0, 0, 5000}}, limits));  // both at the limit
  EXPECT_EQ(checkForce({"lf", {0.6, 0, 0}, {0, 0, 10}}, limits).value_or(""),
            "FRP lf c: magnitude 0.6 exceeds 0.5");
  EXPECT_EQ(checkForce({"rf", {0, 0, 0}, {0, 0, 6000}}, limits).value_or(""),
            "FRP rf f: magnitude 6000 exceeds 5000");
  EXPECT_EQ(checkForce({"rf", {0, kInf, 0}, {0, 0, 6000}}, limits).value_or(""),
            "FRP rf c: not finite (0 inf 0)");
}

}  // namespace
}  // namespace roost::world
