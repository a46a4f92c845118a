#pragma once
// Ball tracking: a linear Kalman filter over position and velocity on the field plane (team's own frame) with
// rolling drag: between observations the velocity decays as exp(-drag t), so a ball rolling at v0 stops
// after v0 / drag metres. Process noise is white acceleration; a kick shows as an innovation far outside the
// gate, after which the velocity uncertainty is reopened instead of the measurement being dropped.

#include <Eigen/Core>

#include "roost/world/pose2.hpp"

namespace roost::world {

class BallTracker {
 public:
  struct Params {
    // Fitted to roost-server's rolling ball (roost-ball-drag-fit, docs/world.md): 1.06 /s. It is what the
    // rcssserver3d ball parameters give for a ball that rolls without slipping: (linear drag 0.01 +
    // angular drag 0.00005 / r^2) / (7/5 m) = 1.05 /s with r 0.042 m, m 0.026 kg.
    double drag = 1.06;                 // 1/s
    double accelerationNoise = 0.6;     // m/s^2 (white, continuous)
    double gate = 13.8;                 // chi-square 2 dof
    int gateMissesBeforeReset = 2;      // consecutive gated-out sightings that mean the ball was kicked
    double initialVelocitySigma = 2.0;  // m/s
    double maxSpeed = 20;               // m/s: estimates are clamped to it
  };

  BallTracker() : BallTracker(Params{}) {}
  explicit BallTracker(Params params) : params_(params) {}

  void reset(const Eigen::Vector2d& position, const Eigen::Matrix2d& positionCovariance);
  void predict(double dt);
  // A position measurement in the field frame. Returns false if it was gated out.
  bool update(const Eigen::Vector2d& position, const Eigen::Matrix2d& covariance);
  // Negative information: the ball should have been in view but was not seen.
  void inflatePosition(double variance);
  // The robot's own pose estimate jumped from `from` to `to` (the localizer restarted after a kidnap), and
  // what the filter holds was seen relative to the robot: the ball keeps its place relative to the robot,
  // its velocity turns with it, and extraPositionCovariance (the new pose's uncertainty) is added.
  void moveWithPose(const Pose2& from, const Pose2& to, const Eigen::Matrix2d& extraPositionCovariance);
  void forget() { known_ = false; }

  bool known() const { return known_; }
  Eigen::Vector2d position() const { return x_.head<2>(); }
  Eigen::Vector2d velocity() const { return x_.tail<2>(); }
  const Eigen::Vector4d& state() const { return x_; }
  const Eigen::Matrix4d& covariance() const { return p_; }
  Eigen::Matrix2d positionCovariance() const { return p_.topLeftCorner<2, 2>(); }
  // Where the ball will stop if nothing touches it.
  Eigen::Vector2d restingPosition() const;
  const Params& params() const { return params_; }

 private:
  Params params_;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Identity() * 100;
  bool known_ = false;
  int gateMisses_ = 0;
};

}  // namespace roost::world
