#include "roost/world/body_state.hpp"

#include <random>

#include <gtest/gtest.h>

#include "roost/world/angles.hpp"

namespace roost::world {
namespace {

constexpr double kDt = 0.02;
const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// Gyro and accelerometer readings of a torso moving from orientation a to b in one cycle (both torso ->
// world).
struct Imu {
  Eigen::Vector3d gyro, acc;
};
Imu imuBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
               const Eigen::Vector3d& linearAcc = {0, 0, 0}) {
  const Eigen::AngleAxisd step(a.conjugate() * b);
  Imu imu;
  imu.gyro = step.axis() * step.angle() / kDt;
  imu.acc = b.conjugate() * (Eigen::Vector3d(0, 0, 9.81) + linearAcc);
  return imu;
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

TEST(OrientationFilter, StaticTiltConvergesFromTheAccelerometer) {
  OrientationFilter f;
  const Eigen::Quaterniond truth(Eigen::AngleAxisd(degToRad(20), Eigen::Vector3d(1, 1, 0).normalized()));
  const Eigen::Vector3d acc = truth.conjugate() * Eigen::Vector3d(0, 0, 9.81);
  for (int i = 0; i < 50; ++i)
    f.update(Eigen::Vector3d::Zero(), acc, kDt);
  EXPECT_LT(radToDeg(angleBetween(f.upInTorso(), truth.conjugate() * kUp)), 0.1);
  EXPECT_NEAR(radToDeg(f.tiltAngle()), 20, 0.1);
}

TEST(OrientationFilter, IgnoresAnAccelerometerFarFromOneG) {
  OrientationFilter f;
  for (int i = 0; i < 20; ++i)
    f.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), kDt);
  // A 3 g shove sideways: not gravity, must not tilt the estimate.
  for (int i = 0; i < 5; ++i)
    f.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(25, 0, 9.81), kDt);
  EXPECT_LT(radToDeg(f.tiltAngle()), 0.01);
}

TEST(OrientationFilter, IntegratesTheGyroAndReportsTheYawChange) {
  OrientationFilter f;
  for (int i = 0; i < 20; ++i)
    f.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), kDt);
  double yaw = 0;
  for (int i = 0; i < 50; ++i) {
    f.update(Eigen::Vector3d(0, 0, degToRad(90)), Eigen::Vector3d(0, 0, 9.81), kDt);
    yaw += f.lastYawDelta();
  }
  EXPECT_NEAR(radToDeg(yaw), 90, 1e-6);
  EXPECT_LT(radToDeg(f.tiltAngle()), 1e-6);
  // Yaw is removed from tilt(): still the identity.
  EXPECT_TRUE(f.tilt().isApprox(Eigen::Matrix3d::Identity(), 1e-9));
}

// Walking: roll and pitch sway with heel-strike spikes and noise on the accelerometer, a slow turn.
TEST(BodyState, WalkingNeverLooksLikeAFall) {
  BodyState body;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0, 1.5);
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  double maxTiltError = 0, sumSquared = 0;
  int samples = 0;
  for (int i = 0; i < 1000; ++i) {
    const double t = i * kDt;
    const double roll = degToRad(7) * std::sin(2 * kPi * 1.8 * t);
    const double pitch = degToRad(4) + degToRad(5) * std::sin(2 * kPi * 3.6 * t);
    const Eigen::Quaterniond q = Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY());
    Eigen::Vector3d linear(noise(rng), noise(rng), noise(rng));
    if (i % 14 == 0) linear.z() += 12;  // heel strike
    const Imu imu = imuBetween(previous, q, linear);
    previous = q;
    body.update(imu.gyro, imu.acc, kDt);
    EXPECT_EQ(body.fall().state(), FallState::kUpright) << "at t=" << t;
    if (t > 3) {  // after the start-up transient
      const double e = angleBetween(body.orientation().upInTorso(), q.conjugate() * kUp);
      maxTiltError = std::max(maxTiltError, e);
      sumSquared += e * e;
      ++samples;
    }
  }
  // Accelerometer noise of 1.5 m/s^2 per axis is ~9 deg per reading on each tilt axis; a correction gain of
  // 1/s averages over ~50 readings: RMS about 9 * sqrt(2) * sqrt(0.02 / 2) = 1.25 deg.
  EXPECT_LT(radToDeg(std::sqrt(sumSquared / samples)), 1.5);
  EXPECT_LT(radToDeg(maxTiltError), 4.0);
}

struct FallCase {
  Eigen::Vector3d axis;  // torso-frame axis the fall rotates about
  FallDirection expected;
};

class Falls : public ::testing::TestWithParam<FallCase> {};

TEST_P(Falls, DetectedWithinThreeCyclesWithTheRightDirection) {
  const FallCase c = GetParam();
  BodyState body;
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (int i = 0; i < 50; ++i)
    body.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), kDt);
  ASSERT_EQ(body.fall().state(), FallState::kUpright);

  // Inverted pendulum from 3 deg: phi'' = g / l sin(phi), l = 0.4 m, until the torso hits the ground.
  double phi = degToRad(3), rate = 0;
  int crossed = -1, detected = -1, warned = -1;
  for (int i = 0; i < 200; ++i) {
    if (phi < kPi / 2) {
      rate += 9.81 / 0.4 * std::sin(phi) * kDt;
      phi = std::min(phi + rate * kDt, kPi / 2);
    }
    const Eigen::Quaterniond q(Eigen::AngleAxisd(phi, c.axis));
    const Imu imu =
        imuBetween(previous, q, phi < kPi / 2 ? Eigen::Vector3d(0, 0, -4) : Eigen::Vector3d::Zero());
    previous = q;
    body.update(imu.gyro, imu.acc, kDt);
    if (crossed < 0 && phi > degToRad(60)) crossed = i;
    if (warned < 0 && body.fall().state() == FallState::kFalling) warned = i;
    if (detected < 0 && body.fall().fallen()) detected = i;
  }
  ASSERT_GE(crossed, 0);
  ASSERT_GE(detected, 0) << "fall never detected";
  EXPECT_LE(detected - crossed, 3);
  ASSERT_GE(warned, 0);
  EXPECT_LT(warned, crossed);  // the warning comes before the robot is down
  EXPECT_EQ(body.fall().direction(), c.expected);
  EXPECT_TRUE(body.fall().fallen());

  // Getting up over a second clears it.
  for (int i = 0; i <= 50; ++i) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(kPi / 2 * (1 - i / 50.0), c.axis));
    const Imu imu = imuBetween(previous, q);
    previous = q;
    body.update(imu.gyro, imu.acc, kDt);
  }
  for (int i = 0; i < 10; ++i)
    body.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), kDt);
  EXPECT_EQ(body.fall().state(), FallState::kUpright);
  EXPECT_EQ(body.fall().direction(), FallDirection::kNone);
}

INSTANTIATE_TEST_SUITE_P(AllDirections, Falls,
                         ::testing::Values(FallCase{-Eigen::Vector3d::UnitX(), FallDirection::kFront},
                                           FallCase{Eigen::Vector3d::UnitX(), FallDirection::kBack},
                                           FallCase{-Eigen::Vector3d::UnitY(), FallDirection::kLeft},
                                           FallCase{Eigen::Vector3d::UnitY(), FallDirection::kRight}));

TEST(BodyState, FootContactsFromForceResistance) {
  BodyState body;
  body.setFootContact({"lf", {0.01, 0.02, -0.01}, {0, 0, 22.5}});
  body.setFootContact({"rf", {0, 0, 0}, {0, 0, 0.2}});  // a touch below the threshold
  EXPECT_TRUE(body.leftFoot().touching);
  EXPECT_FALSE(body.rightFoot().touching);
  EXPECT_NEAR(body.leftFoot().force.z(), 22.5, 1e-12);
  EXPECT_TRUE(body.anyFootContact());
  body.clearFootContacts();
  EXPECT_FALSE(body.anyFootContact());
}

TEST(BodyState, CameraFollowsTheHeadJoints) {
  BodyState body;
  body.setJointAngle(robot::JointId::kHead1, degToRad(45));
  body.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), kDt);
  // A point 45 deg to the left at camera height appears straight ahead.
  const Eigen::Vector3d p(3, 3, body.camera().cameraToEgo.translation().z());
  EXPECT_NEAR(body.camera().toPolar(p).horizontalDeg, 0, 1e-6);
}

}  // namespace
}  // namespace roost::world
