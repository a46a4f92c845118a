#include "roost/world/camera_pose.hpp"

#include "roost/robot/body.hpp"
#include "roost/robot/kinematics.hpp"

namespace roost::world {

Eigen::Isometry3d cameraToTorso(double headYaw, double headPitch) {
  // The neck and head are the same on every robot type; the camera sits at the head centre.
  static const robot::BodyModel& model = robot::BodyModel::forType(0);
  static const robot::Kinematics kinematics(model);
  static const Eigen::Isometry3d headAtZero =
      Eigen::Isometry3d(Eigen::Translation3d(model.part(robot::BodyPartId::kHead).position));
  return kinematics.hingeMotion(robot::JointId::kHead1, headYaw) *
         kinematics.hingeMotion(robot::JointId::kHead2, headPitch) * headAtZero;
}

CameraPose cameraPose(const Eigen::Matrix3d& torsoTilt, double headYaw, double headPitch) {
  Eigen::Isometry3d level = Eigen::Isometry3d::Identity();
  level.linear() = torsoAxesToEgocentric() * torsoTilt;
  return CameraPose{level * cameraToTorso(headYaw, headPitch)};
}

}  // namespace roost::world
