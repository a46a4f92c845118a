#include "roost/world/fall_odometry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "roost/world/angles.hpp"

namespace roost::world {
namespace {

constexpr double kDt = 0.02;

// One cycle of a body whose torso has orientation q (torso -> world) and whose feet touch as given.
void step(BodyState& body, Eigen::Quaterniond& previous, const Eigen::Quaterniond& q, bool feetTouch) {
  const Eigen::AngleAxisd d(previous.conjugate() * q);
  previous = q;
  body.clearFootContacts();
  if (feetTouch) {
    body.setFootContact({"lf", {0, 0, 0}, {0, 0, 22}});
    body.setFootContact({"rf", {0, 0, 0}, {0, 0, 23}});
  }
  body.update(Eigen::Vector3d(d.axis() * d.angle() / kDt), q.conjugate() * Eigen::Vector3d(0, 0, 9.81), kDt);
}

// Straight legs, a rigid robot tipping over its heels: the torso travels by its height above the soles.
TEST(FallOdometry, RigidFallBackwardsAboutTheSolesMovesTheTorsoBackByItsHeight) {
  BodyState body;
  FallOdometry odometry;
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (int i = 0; i < 30; ++i) {
    step(body, previous, Eigen::Quaterniond::Identity(), true);
    const auto d = odometry.update(body);
    if (i > 0) {
      ASSERT_TRUE(d);
      EXPECT_LT(d->norm(), 1e-9) << "standing still moves nothing";
    }
  }
  // Height of the torso centre above the soles with straight legs, from the model.
  const robot::Kinematics kinematics(robot::BodyModel::forType(0));
  const auto poses = kinematics.forward(body.joints());
  const Eigen::Vector3d sole = kinematics.sole(poses, robot::Foot::kLeft).translation();
  const double height = -sole.z();
  ASSERT_GT(height, 0.3);

  Eigen::Vector2d total = Eigen::Vector2d::Zero();
  for (int i = 1; i <= 25; ++i) {
    step(body, previous, Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2 * i / 25, Eigen::Vector3d::UnitX())),
         true);
    if (const auto d = odometry.update(body)) total += *d;
  }
  // Lying on the back: the torso is `height` behind where it stood (egocentric x is forward), less the
  // sole centre's own forward offset.
  EXPECT_NEAR(total.x(), -(height - sole.y()), 0.02);
  EXPECT_NEAR(total.y(), 0, 0.02);
}

TEST(FallOdometry, NothingWithoutAFootOnTheGroundTwiceInARow) {
  BodyState body;
  FallOdometry odometry;
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  step(body, previous, Eigen::Quaterniond::Identity(), false);
  EXPECT_FALSE(odometry.update(body));
  step(body, previous, Eigen::Quaterniond::Identity(), true);
  EXPECT_FALSE(odometry.update(body));  // first contact: nothing to compare with
  step(body, previous, Eigen::Quaterniond::Identity(), true);
  EXPECT_TRUE(odometry.update(body));
  step(body, previous, Eigen::Quaterniond::Identity(), false);
  EXPECT_FALSE(odometry.update(body));
}

}  // namespace
}  // namespace roost::world
