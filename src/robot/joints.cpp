#include "roost/robot/joints.hpp"

namespace roost::robot {

std::optional<JointId> jointByPerceptor(std::string_view name) {
  for (const auto& j : kJoints) {
    if (j.perceptor == name) return j.id;
  }
  return std::nullopt;
}

std::optional<JointId> jointByEffector(std::string_view name) {
  for (const auto& j : kJoints) {
    if (j.effector == name) return j.id;
  }
  return std::nullopt;
}

JointId mirrorJoint(JointId id) {
  const auto i = index(id);
  if (i >= index(JointId::kLArm1) && i <= index(JointId::kLArm4)) return jointAt(i + 4);
  if (i >= index(JointId::kRArm1) && i <= index(JointId::kRArm4)) return jointAt(i - 4);
  if (i >= index(JointId::kLLeg1) && i <= index(JointId::kLLeg6)) return jointAt(i + 6);
  if (i >= index(JointId::kRLeg1) && i <= index(JointId::kRLeg6)) return jointAt(i - 6);
  if (id == JointId::kLLeg7) return JointId::kRLeg7;
  if (id == JointId::kRLeg7) return JointId::kLLeg7;
  return id;
}

double mirrorSign(JointId id) {
  // Joints about the forward (y) or vertical (z) axis turn the other way on the other side; pitch joints
  // (about x) keep their sign. The hip yaw-pitch axes are mirror images, so the same angle mirrors.
  switch (id) {
    case JointId::kHead1:
    case JointId::kLArm2: case JointId::kLArm3: case JointId::kLArm4:
    case JointId::kRArm2: case JointId::kRArm3: case JointId::kRArm4:
    case JointId::kLLeg2: case JointId::kLLeg6:
    case JointId::kRLeg2: case JointId::kRLeg6:
      return -1.0;
    default:
      return 1.0;
  }
}

}  // namespace roost::robot
