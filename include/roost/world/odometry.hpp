#pragma once
// Odometry: how far the torso moved since the previous report, as the motion layer believes it (a gait knows
// its step lengths). The motion layer hands one to WorldModel::addOdometry() per cycle (or less often;
// reports add up). Without odometry the world model still turns the heading with the gyro and adds process
// noise.

#include <Eigen/Core>

namespace roost::world {

struct Odometry {
  // Forward (m), left (m) and turn (rad, counter-clockwise), in the egocentric frame at the start of the
  // motion. The world model prefers the gyro's measured turn and uses this one only in cycles without a gyro
  // reading.
  Eigen::Vector3d delta = Eigen::Vector3d::Zero();
  // Its uncertainty; left at zero, the localizer uses its own proportional noise model.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

// Composes two consecutive motions (b after a, b given in the frame reached after a); covariances add
// after rotating b's into a's frame (first order).
Odometry compose(const Odometry& a, const Odometry& b);

}  // namespace roost::world
