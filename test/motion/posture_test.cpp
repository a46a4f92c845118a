#include "roost/motion/posture.hpp"

#include <tuple>

#include <gtest/gtest.h>

namespace roost::motion {
namespace {

using robot::index;
using robot::JointId;

TEST(Posture, EveryPostureInsideJointLimits) {
  for (auto name : postureNames()) {
    const auto p = postureByName(name);
    ASSERT_TRUE(p.has_value()) << name;
    for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
      EXPECT_GE((*p)[i], robot::kJoints[i].minAngle()) << name << " " << robot::kJoints[i].perceptor;
      EXPECT_LE((*p)[i], robot::kJoints[i].maxAngle()) << name << " " << robot::kJoints[i].perceptor;
    }
  }
  EXPECT_FALSE(postureByName("nope").has_value());
}

TEST(Posture, StandIsSymmetricAndFeetLevel) {
  const auto& s = standPosture();
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
    const auto id = robot::jointAt(i);
    EXPECT_NEAR(s[index(robot::mirrorJoint(id))], robot::mirrorSign(id) * s[i], 1e-12)
        << robot::kJoints[i].perceptor;
  }
  for (auto [hip, knee, ankle] : {std::tuple{JointId::kLLeg3, JointId::kLLeg4, JointId::kLLeg5},
                                  std::tuple{JointId::kRLeg3, JointId::kRLeg4, JointId::kRLeg5}}) {
    EXPECT_NEAR(s[index(hip)] + s[index(knee)] + s[index(ankle)], 0.0, 1e-12);
    EXPECT_LT(s[index(knee)], 0.0);
  }
}

}  // namespace
}  // namespace roost::motion
