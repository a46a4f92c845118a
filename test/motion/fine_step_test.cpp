#include "roost/motion/fine_step.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace roost::motion {
namespace {

TEST(FineStep, RequestIsProportionalToTheOffsetInEveryDirection) {
  const FineStepParams p;
  const auto ahead = fineStepRequest({0.05, 0}, 0);
  EXPECT_NEAR(ahead.vx, p.gain * 0.05, 1e-12);
  EXPECT_EQ(ahead.vy, 0);
  EXPECT_EQ(ahead.omega, 0);
  const auto behindRight = fineStepRequest({-0.04, -0.03}, 0);
  EXPECT_NEAR(behindRight.vx, -p.gain * 0.04, 1e-12);
  EXPECT_NEAR(behindRight.vy, -p.gain * 0.03, 1e-12);
  const auto half = fineStepRequest({0.025, 0}, 0);
  EXPECT_NEAR(half.vx * 2, ahead.vx, 1e-12);
}

TEST(FineStep, ClampsEachAxisAndTheTurn) {
  FineStepParams p;
  p.maxSpeed = 0.08;
  p.maxOmega = 0.4;
  const auto far = fineStepRequest({1.0, -2.0}, 3.0, p);
  EXPECT_DOUBLE_EQ(far.vx, 0.08);
  EXPECT_DOUBLE_EQ(far.vy, -0.08);
  EXPECT_DOUBLE_EQ(far.omega, 0.4);
  EXPECT_DOUBLE_EQ(fineStepRequest({0, 0}, -3.0, p).omega, -0.4);
}

TEST(FineStep, DeadbandAndMinimumSpeed) {
  FineStepParams p;
  p.deadband = 0.01;
  p.minSpeed = 0.03;
  p.headingDeadband = 0.05;
  const auto inside = fineStepRequest({0.009, -0.009}, 0.04, p);
  EXPECT_EQ(inside.vx, 0);
  EXPECT_EQ(inside.vy, 0);
  EXPECT_EQ(inside.omega, 0);
  const auto justOutside = fineStepRequest({0.012, -0.012}, 0, p);
  EXPECT_DOUBLE_EQ(justOutside.vx, 0.03);
  EXPECT_DOUBLE_EQ(justOutside.vy, -0.03);
  EXPECT_NEAR(fineStepRequest({0.2, 0}, 0.1, p).omega, p.turnGain * 0.1, 1e-12);
}

TEST(FineStep, NotFiniteInputGivesAZeroRequest) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& w : {fineStepRequest({nan, 0.05}, 0), fineStepRequest({0.05, inf}, 0),
                        fineStepRequest({0.05, 0.05}, nan)}) {
    EXPECT_EQ(w.vx, 0);
    EXPECT_EQ(w.vy, 0);
    EXPECT_EQ(w.omega, 0);
  }
}

}  // namespace
}  // namespace roost::motion
