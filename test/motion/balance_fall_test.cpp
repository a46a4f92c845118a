#include <cmath>

#include <gtest/gtest.h>

#include "roost/motion/balance.hpp"
#include "roost/motion/fall_detector.hpp"

namespace roost::motion {
namespace {

using robot::degToRad;
using robot::index;
using robot::JointId;

BalanceGains gains() {
  BalanceGains g;
  g.enabled = true;
  g.anklePitchGyro = 0.1;
  g.ankleRollGyro = 0.2;
  g.hipPitchAcc = degToRad(1);
  g.hipRollAcc = degToRad(2);
  g.maxCorrection = degToRad(5);
  g.filter = 1;
  return g;
}

TEST(Balance, CorrectionsFollowTheGainsAndAreClamped) {
  BalanceFeedback b;
  b.update(gains(), {10, -5, 0}, {0.5, -1.0, 9.81});
  EXPECT_NEAR(b.anklePitch(), 0.1 * degToRad(10), 1e-12);
  EXPECT_NEAR(b.ankleRoll(), 0.2 * degToRad(-5), 1e-12);
  EXPECT_NEAR(b.hipPitch(), degToRad(1) * -1.0, 1e-12);
  EXPECT_NEAR(b.hipRoll(), degToRad(2) * 0.5, 1e-12);
  b.update(gains(), {1000, 0, 0}, {0, 0, 9.81});
  EXPECT_NEAR(b.anklePitch(), degToRad(5), 1e-12);
  robot::JointArray t{};
  b.apply(t, 0.5);
  EXPECT_NEAR(t[index(JointId::kLLeg5)], 0.5 * degToRad(5), 1e-12);
  EXPECT_NEAR(t[index(JointId::kRLeg5)], 0.5 * degToRad(5), 1e-12);
  EXPECT_DOUBLE_EQ(t[index(JointId::kLArm1)], 0.0);
}

TEST(Balance, FilterAndNaN) {
  auto g = gains();
  g.filter = 0.5;
  BalanceFeedback b;
  b.update(g, {10, 0, 0}, {0, 0, 9.81});
  EXPECT_NEAR(b.anklePitch(), 0.1 * degToRad(5), 1e-12);
  b.update(g, {std::nan(""), 0, 0}, {std::nan(""), 0, 0});
  EXPECT_NEAR(b.anklePitch(), 0.1 * degToRad(5), 1e-12);
  b.reset();
  EXPECT_DOUBLE_EQ(b.anklePitch(), 0.0);
}

// The torso 10 deg forward (gravity's "up" tipped towards -y) reads as a forward lean at once; held
// against a lean of 0, the ankles get less pitch (the shanks tip back) and the hips, with a negative hip
// gain (the shipped sign), more flexion; the gyro's pitch rate adds damping; NaN readings are ignored.
TEST(StanceBalance, LeanEstimateAndCorrectionSigns) {
  StanceBalance s;
  const double lean = degToRad(10);
  const Eigen::Vector3d acc(0, -9.81 * std::sin(lean), 9.81 * std::cos(lean));
  s.update({0, 0, 0}, acc, 0.02);
  EXPECT_NEAR(s.pitch(), lean, 1e-9);
  EXPECT_NEAR(s.roll(), 0, 1e-9);
  StanceGains g;
  g.p = 0.5;
  g.d = 0.1;
  g.hip = -0.5;
  g.max = 20;
  EXPECT_NEAR(s.anklePitch(g, 0), -0.5 * lean, 1e-9);
  EXPECT_NEAR(s.anklePitch(g, lean), 0, 1e-9);
  robot::JointArray t{};
  s.apply(g, 0, t, 1u << index(JointId::kLLeg5) | 1u << index(JointId::kLLeg3));
  EXPECT_NEAR(t[index(JointId::kLLeg5)], -0.5 * lean, 1e-9);
  EXPECT_NEAR(t[index(JointId::kLLeg3)], 0.5 * lean, 1e-9);
  EXPECT_DOUBLE_EQ(t[index(JointId::kRLeg5)], 0.0);  // not in the mask
  // Tipping backwards at 50 deg/s (gyro x > 0): the integrated lean drops and the rate term adds pitch.
  s.update({50, 0, 0}, {std::nan(""), 0, 0}, 0.1);
  EXPECT_NEAR(s.pitch(), lean - degToRad(5), 1e-9);
  EXPECT_NEAR(s.pitchRate(), -degToRad(50), 1e-9);
  EXPECT_NEAR(s.anklePitch(g, 0), -0.5 * (lean - degToRad(5)) + 0.1 * degToRad(50), 1e-9);
  g.max = 1;
  s.update({-1000, 0, 0}, acc, 0.02);
  EXPECT_NEAR(s.anklePitch(g, 0), -degToRad(1), 1e-12);
}

TEST(FallDetector, UprightTiltedLying) {
  FallDetector f(1.0, 0.3);
  EXPECT_EQ(f.update({0, 0, 9.81}, 0.02), BodyState::kUpright);
  EXPECT_EQ(f.update({0, 9.81 * std::sin(0.8), 9.81 * std::cos(0.8)}, 0.02), BodyState::kTilted);
  for (int i = 0; i < 14; ++i)
    EXPECT_EQ(f.update({0, -9.81, 0}, 0.02), BodyState::kTilted);
  EXPECT_EQ(f.update({0, -9.81, 0}, 0.02), BodyState::kLyingFront);
  EXPECT_TRUE(f.fallen());
  f.reset();
  for (int i = 0; i < 20; ++i)
    f.update({0.5, 9.81, 0.3}, 0.02);
  EXPECT_EQ(f.state(), BodyState::kLyingBack);
  f.update({std::nan(""), 0, 0}, 0.02);  // ignored
  EXPECT_EQ(f.state(), BodyState::kLyingBack);
  f.update({0, 0, 0}, 0.02);  // free fall: no direction, ignored
  EXPECT_EQ(f.state(), BodyState::kLyingBack);
}

}  // namespace
}  // namespace roost::motion
