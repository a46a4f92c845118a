#pragma once
// rcssserver3d's polar vision in vectors. Camera frame as the server defines it: x right, y forward, z up;
// horizontal = atan2(y, x) - 90 deg (positive to the left), vertical = 90 deg - acos(z / d) (positive up).
//
// The world model works in the egocentric frame: origin at the torso centre, x forward, y left, z up, the
// heading of the torso but without its roll and pitch. Everything seen is brought into this frame first.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "roost/protocol/perception.hpp"

namespace roost::world {

Eigen::Vector3d polarToCamera(const protocol::Polar& p);
protocol::Polar cameraToPolar(const Eigen::Vector3d& v);

// Torso frame (x right, y forward, z up) to egocentric axes (x forward, y left, z up).
inline Eigen::Matrix3d torsoAxesToEgocentric() {
  Eigen::Matrix3d m;
  m << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  return m;
}

// Where the camera is and how it is turned, in the egocentric frame.
struct CameraPose {
  Eigen::Isometry3d cameraToEgo = Eigen::Isometry3d::Identity();

  Eigen::Vector3d toEgo(const protocol::Polar& p) const { return cameraToEgo * polarToCamera(p); }
  protocol::Polar toPolar(const Eigen::Vector3d& ego) const {
    return cameraToPolar(cameraToEgo.inverse() * ego);
  }
};

// Field-of-view test for a point in the egocentric frame (rcssserver3d: +-60 deg both ways, >= 0.1 m).
bool inFieldOfView(const CameraPose& camera, const Eigen::Vector3d& ego, double halfAngleDeg = 60.0,
                   double minDistance = 0.1);

}  // namespace roost::world
