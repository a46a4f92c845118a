#include "roost/world/camera_pose.hpp"

namespace roost::world {

namespace {
// PROTOCOL.md, naoneckhead.rsg: hj1 (z) at the neck centre (0, 0, 0.09); hj2 (x) at the head centre
// (0, 0, 0.155) + (0, 0, -0.005); the camera at the head centre.
const Eigen::Vector3d kNeckAnchor{0, 0, 0.09};
const Eigen::Vector3d kHeadPitchAnchor{0, 0, 0.15};
const Eigen::Vector3d kCamera{0, 0, 0.155};
}  // namespace

Eigen::Isometry3d cameraToTorso(double headYaw, double headPitch) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(kNeckAnchor);
  t.rotate(Eigen::AngleAxisd(headYaw, Eigen::Vector3d::UnitZ()));
  t.translate(kHeadPitchAnchor - kNeckAnchor);
  t.rotate(Eigen::AngleAxisd(headPitch, Eigen::Vector3d::UnitX()));
  t.translate(kCamera - kHeadPitchAnchor);
  return t;
}

CameraPose cameraPose(const Eigen::Matrix3d& torsoTilt, double headYaw, double headPitch) {
  Eigen::Isometry3d level = Eigen::Isometry3d::Identity();
  level.linear() = torsoAxesToEgocentric() * torsoTilt;
  return CameraPose{level * cameraToTorso(headYaw, headPitch)};
}

}  // namespace roost::world
