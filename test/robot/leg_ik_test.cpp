#include "roost/robot/leg_ik.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace roost::robot {
namespace {

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

TEST(LegIk, LegForwardKinematicsMatchesTheFullModel) {
  const auto& model = BodyModel::forType(0);
  const Kinematics k(model);
  const LegIk ik(model);
  std::mt19937 rng(7);
  for (int n = 0; n < 200; ++n) {
    JointArray q{};
    for (Foot foot : {Foot::kLeft, Foot::kRight}) {
      for (JointId id : LegIk::legJoints(foot)) {
        std::uniform_real_distribution<double> u(joint(id).minAngle(), joint(id).maxAngle());
        q[index(id)] = u(rng);
      }
    }
    const auto poses = k.forward(q);
    for (Foot foot : {Foot::kLeft, Foot::kRight}) {
      const auto full = k.sole(poses, foot);
      const auto leg = ik.sole(foot, LegIk::fromJoints(foot, q));
      ASSERT_LT((full.translation() - leg.translation()).norm(), 1e-12);
      ASSERT_LT(angleBetween(full.linear(), leg.linear()), 1e-9);
    }
  }
}

// FK(IK(pose)) within 1 mm and 0.5 deg for poses sampled across the reachable workspace: every pose is
// made by the forward kinematics of random angles inside the stops, and IK starts without a seed.
TEST(LegIk, RoundTripAcrossTheReachableWorkspace) {
  for (int type : {0, 1, 3}) {
    const auto& model = BodyModel::forType(type);
    const Kinematics k(model);
    const LegIk ik(model);
    std::mt19937 rng(1234 + type);
    int worstIterations = 0;
    for (int n = 0; n < 2000; ++n) {
      JointArray q{};
      const Foot foot = n % 2 ? Foot::kLeft : Foot::kRight;
      for (JointId id : LegIk::legJoints(foot)) {
        std::uniform_real_distribution<double> u(joint(id).minAngle(), joint(id).maxAngle());
        q[index(id)] = u(rng);
      }
      const auto target = k.sole(k.forward(q), foot);
      const auto r = ik.solve(foot, target);
      JointArray solved{};
      LegIk::toJoints(foot, r.angles, solved);
      const auto back = k.sole(k.forward(solved), foot);
      ASSERT_LT((back.translation() - target.translation()).norm(), 1e-3)
          << "type " << type << " sample " << n << " q " << radToDeg(q[index(LegIk::legJoints(foot)[0])])
          << " " << radToDeg(q[index(LegIk::legJoints(foot)[1])]) << " "
          << radToDeg(q[index(LegIk::legJoints(foot)[2])]) << " "
          << radToDeg(q[index(LegIk::legJoints(foot)[3])]) << " "
          << radToDeg(q[index(LegIk::legJoints(foot)[4])]) << " "
          << radToDeg(q[index(LegIk::legJoints(foot)[5])]) << " got " << radToDeg(r.angles[0]) << " "
          << radToDeg(r.angles[1]) << " " << radToDeg(r.angles[2]) << " " << radToDeg(r.angles[3]) << " "
          << radToDeg(r.angles[4]) << " " << radToDeg(r.angles[5]) << " it " << r.iterations;
      ASSERT_LT(angleBetween(back.linear(), target.linear()), degToRad(0.5))
          << "type " << type << " sample " << n;
      EXPECT_TRUE(r.reached);
      for (std::size_t i = 0; i < 6; ++i) {
        const auto& spec = joint(LegIk::legJoints(foot)[i]);
        ASSERT_GE(r.angles[i], spec.minAngle() - 1e-12);
        ASSERT_LE(r.angles[i], spec.maxAngle() + 1e-12);
      }
      worstIterations = std::max(worstIterations, r.iterations);
    }
    EXPECT_LE(worstIterations, 60);
  }
}

TEST(LegIk, WalkingPosesAreSolvedFromTheGuessAlone) {
  const auto& model = BodyModel::forType(0);
  const LegIk ik(model);
  // The sole 4 cm forward, 3 cm up, turned 10 deg outwards (left foot: counter-clockwise).
  const Eigen::Isometry3d target =
      Eigen::Translation3d(-0.06, 0.06, -0.30) * Eigen::AngleAxisd(degToRad(10), Eigen::Vector3d::UnitZ());
  const auto r = ik.solve(Foot::kLeft, target);
  EXPECT_TRUE(r.reached);
  EXPECT_LT(r.angles[0], 0.0);  // the hip yaw-pitch opens the foot
  EXPECT_LT(r.angles[3], 0.0);  // the knee bends
  const auto back = ik.sole(Foot::kLeft, r.angles);
  EXPECT_LT((back.translation() - target.translation()).norm(), 1e-4);
  // A seed close to the answer converges in a few iterations.
  const auto again = ik.solve(Foot::kLeft, target, &r.angles);
  EXPECT_TRUE(again.reached);
  EXPECT_LE(again.iterations, 2);
}

TEST(LegIk, UnreachableAndNaNPosesAreReported) {
  const auto& model = BodyModel::forType(0);
  const LegIk ik(model);
  const Eigen::Isometry3d far(Eigen::Translation3d(-0.055, 0.0, -0.6));  // longer than the leg
  const auto r = ik.solve(Foot::kLeft, far);
  EXPECT_FALSE(r.reached);
  EXPECT_GT(r.positionError, 0.1);
  for (double a : r.angles)
    EXPECT_TRUE(std::isfinite(a));
  // Turning the left foot inwards needs lj1 > 1 deg: out of the stops.
  const Eigen::Isometry3d inward =
      Eigen::Translation3d(-0.055, 0.03, -0.34) * Eigen::AngleAxisd(degToRad(-30), Eigen::Vector3d::UnitZ());
  EXPECT_FALSE(ik.solve(Foot::kLeft, inward).reached);
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  const auto n = ik.solve(Foot::kRight, bad);
  EXPECT_FALSE(n.reached);
  for (double a : n.angles)
    EXPECT_TRUE(std::isfinite(a));
}

TEST(LegIk, JointArrayHelpersRoundTrip) {
  JointArray q{};
  const LegAngles leg{-0.1, 0.2, 0.3, -0.4, 0.5, -0.05};
  LegIk::toJoints(Foot::kRight, leg, q);
  EXPECT_DOUBLE_EQ(q[index(JointId::kRLeg4)], -0.4);
  EXPECT_DOUBLE_EQ(q[index(JointId::kLLeg4)], 0.0);
  EXPECT_EQ(LegIk::fromJoints(Foot::kRight, q), leg);
}

}  // namespace
}  // namespace roost::robot
