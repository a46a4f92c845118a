#include "roost/world/ball_tracker.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace roost::world {

void BallTracker::reset(const Eigen::Vector2d& position, const Eigen::Matrix2d& positionCovariance) {
  x_ << position, 0, 0;
  p_.setZero();
  p_.topLeftCorner<2, 2>() = positionCovariance;
  const double v = params_.initialVelocitySigma;
  p_(2, 2) = p_(3, 3) = v * v;
  known_ = true;
  gateMisses_ = 0;
}

void BallTracker::predict(double dt) {
  if (!known_ || !(dt > 0)) return;
  const double k = params_.drag;
  const double decay = std::exp(-k * dt);
  const double travel = k > 1e-9 ? (1 - decay) / k : dt;  // integral of exp(-k t) over dt
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = travel;
  f(2, 2) = f(3, 3) = decay;
  x_ = f * x_;
  const double q = params_.accelerationNoise * params_.accelerationNoise;
  Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
  const double a = q * dt * dt * dt / 3, b = q * dt * dt / 2, c = q * dt;
  noise(0, 0) = noise(1, 1) = a;
  noise(0, 2) = noise(2, 0) = noise(1, 3) = noise(3, 1) = b;
  noise(2, 2) = noise(3, 3) = c;
  p_ = f * p_ * f.transpose() + noise;
  const double speed = x_.tail<2>().norm();
  if (speed > params_.maxSpeed) x_.tail<2>() *= params_.maxSpeed / speed;
}

bool BallTracker::update(const Eigen::Vector2d& position, const Eigen::Matrix2d& covariance) {
  if (!known_) {
    reset(position, covariance);
    return true;
  }
  const Eigen::Vector2d residual = position - x_.head<2>();
  Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + covariance;
  if (residual.dot(s.ldlt().solve(residual)) > params_.gate) {
    if (++gateMisses_ < params_.gateMissesBeforeReset) return false;
    // Persistently somewhere else: kicked or mis-tracked. Keep the velocity guess but reopen it.
    const Eigen::Vector2d velocity = x_.tail<2>();
    reset(position, covariance);
    x_.tail<2>() = velocity;
    return true;
  }
  gateMisses_ = 0;
  const Eigen::Matrix<double, 4, 2> k = p_.leftCols<2>() * s.inverse();
  x_ += k * residual;
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, 0) = h(1, 1) = 1;
  const Eigen::Matrix4d ikh = Eigen::Matrix4d::Identity() - k * h;
  p_ = ikh * p_ * ikh.transpose() + k * covariance * k.transpose();
  return true;
}

void BallTracker::inflatePosition(double variance) {
  p_(0, 0) += variance;
  p_(1, 1) += variance;
}

void BallTracker::moveWithPose(const Pose2& from, const Pose2& to,
                               const Eigen::Matrix2d& extraPositionCovariance) {
  if (!known_) return;
  const double turn = to.heading - from.heading;
  const double c = std::cos(turn), s = std::sin(turn);
  Eigen::Matrix4d r = Eigen::Matrix4d::Zero();
  r.topLeftCorner<2, 2>() << c, -s, s, c;
  r.bottomRightCorner<2, 2>() = r.topLeftCorner<2, 2>();
  const Eigen::Vector2d position = to.toField(from.toLocal(x_.head<2>()));
  x_ = r * x_;
  x_.head<2>() = position;
  p_ = r * p_ * r.transpose();
  p_.topLeftCorner<2, 2>() += extraPositionCovariance;
  gateMisses_ = 0;
}

Eigen::Vector2d BallTracker::restingPosition() const {
  if (params_.drag <= 1e-9) return position();
  return position() + velocity() / params_.drag;
}

}  // namespace roost::world
