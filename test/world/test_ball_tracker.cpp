#include "roost/world/ball_tracker.hpp"

#include <random>

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace roost::world {
namespace {

TEST(BallTracker, RollingBallWithDragFollowsTheClosedForm) {
  BallTracker::Params params;
  params.drag = 0.8;
  BallTracker ball(params);
  ball.reset({1, 2}, Eigen::Matrix2d::Identity() * 1e-4);
  const Eigen::Vector2d v0(3, -1);
  // Feed the trajectory for one second so the filter learns the velocity, then predict without vision.
  const double k = params.drag;
  auto truth = [&](double t) {
    return Eigen::Vector2d(Eigen::Vector2d(1, 2) + v0 * (1 - std::exp(-k * t)) / k);
  };
  for (int i = 1; i <= 50; ++i) {
    ball.predict(0.02);
    ball.update(truth(i * 0.02), Eigen::Matrix2d::Identity() * 1e-6);
  }
  const Eigen::Vector2d vAt1 = v0 * std::exp(-k * 1.0);
  EXPECT_LT((ball.velocity() - vAt1).norm(), 0.02);
  for (int i = 51; i <= 150; ++i)
    ball.predict(0.02);
  EXPECT_LT((ball.position() - truth(3.0)).norm(), 0.01);
  EXPECT_LT((ball.velocity() - v0 * std::exp(-k * 3.0)).norm(), 0.01);
  // Where it comes to rest: x0 + v0 / k.
  for (int i = 0; i < 5000; ++i)
    ball.predict(0.02);
  EXPECT_LT((ball.position() - (Eigen::Vector2d(1, 2) + v0 / k)).norm(), 0.02);
}

TEST(BallTracker, UncertaintyGrowsWhileUnseen) {
  BallTracker ball;
  ball.reset({0, 0}, Eigen::Matrix2d::Identity() * 0.01);
  double previous = ball.positionCovariance().trace();
  for (int i = 0; i < 100; ++i) {
    ball.predict(0.02);
    const double now = ball.positionCovariance().trace();
    EXPECT_GT(now, previous);
    previous = now;
  }
}

TEST(BallTracker, StationaryBallConvergesWithCovarianceRoverN) {
  BallTracker::Params params;
  params.accelerationNoise = 0;  // a ball that really does not move
  params.initialVelocitySigma = 1e-6;
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0, 1);
  const Eigen::Vector2d truth(4, -3);
  const double sigma = 0.1;
  constexpr int kN = 100, kRuns = 200;
  double nees = 0;
  for (int run = 0; run < kRuns; ++run) {
    BallTracker ball(params);
    for (int i = 0; i < kN; ++i) {
      ball.predict(0.06);
      ball.update(truth + sigma * Eigen::Vector2d(g(rng), g(rng)),
                  Eigen::Matrix2d::Identity() * sigma * sigma);
    }
    if (run == 0) {
      EXPECT_NEAR(ball.positionCovariance()(0, 0), sigma * sigma / kN, 0.02 * sigma * sigma / kN);
      EXPECT_NEAR(ball.positionCovariance()(0, 1), 0, 1e-9);
    }
    const Eigen::Vector2d e = ball.position() - truth;
    nees += e.dot(ball.positionCovariance().inverse() * e);
  }
  EXPECT_NEAR(nees / kRuns, 2.0, 0.35);
}

TEST(BallTracker, TracksAKickedBallFromNoisySightings) {
  BallTracker ball;
  std::mt19937 rng(8);
  std::normal_distribution<double> g(0, 0.05);
  const double k = ball.params().drag;
  ball.reset({0, 0}, Eigen::Matrix2d::Identity() * 0.0025);
  for (int i = 0; i < 30; ++i) {
    ball.predict(0.02);
    if (i % 3 == 0) ball.update(Eigen::Vector2d(g(rng), g(rng)), Eigen::Matrix2d::Identity() * 0.0025);
  }
  // Kicked at 4 m/s along +x at t = 0; seen every third cycle with 5 cm noise.
  auto truth = [&](double t) { return Eigen::Vector2d(4 * (1 - std::exp(-k * t)) / k, 0); };
  for (int i = 1; i <= 150; ++i) {
    ball.predict(0.02);
    if (i % 3 == 0) {
      ball.update(truth(i * 0.02) + Eigen::Vector2d(g(rng), g(rng)), Eigen::Matrix2d::Identity() * 0.0025);
    }
  }
  EXPECT_LT((ball.position() - truth(3.0)).norm(), 0.1);
  EXPECT_NEAR(ball.velocity().x(), 4 * std::exp(-k * 3.0), 0.3);
}

TEST(BallTracker, FirstSightingInitialises) {
  BallTracker ball;
  EXPECT_FALSE(ball.known());
  EXPECT_TRUE(ball.update({2, 1}, Eigen::Matrix2d::Identity() * 0.01));
  EXPECT_TRUE(ball.known());
  EXPECT_EQ(ball.position(), Eigen::Vector2d(2, 1));
  EXPECT_EQ(ball.velocity(), Eigen::Vector2d::Zero());
}

TEST(BallTracker, SingleOutlierIsGatedButAPersistentJumpResets) {
  BallTracker ball;
  ball.reset({0, 0}, Eigen::Matrix2d::Identity() * 0.001);
  EXPECT_FALSE(ball.update({5, 5}, Eigen::Matrix2d::Identity() * 0.001));
  EXPECT_LT(ball.position().norm(), 1e-9);
  EXPECT_TRUE(ball.update({5, 5}, Eigen::Matrix2d::Identity() * 0.001));
  EXPECT_EQ(ball.position(), Eigen::Vector2d(5, 5));
}

}  // namespace
}  // namespace roost::world
