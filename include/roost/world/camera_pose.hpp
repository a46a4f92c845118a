#pragma once
// The camera in the torso frame from the two head joints, by robot::Kinematics (the head chain only: the
// product of the two hinge motions and the head's zero pose).

#include <Eigen/Geometry>

#include "roost/world/vision_geometry.hpp"

namespace roost::world {

// Camera pose in the torso frame (x right, y forward, z up) for head yaw hj1 and head pitch hj2 in radians.
Eigen::Isometry3d cameraToTorso(double headYaw, double headPitch);

// The camera in the egocentric frame: torso tilt (torso frame -> level frame with the torso's heading,
// same x-right/y-forward/z-up axes) applied to cameraToTorso, then the axes swapped to x forward, y left.
CameraPose cameraPose(const Eigen::Matrix3d& torsoTilt, double headYaw, double headPitch);

}  // namespace roost::world
