#pragma once
// Forward kinematics of the Nao on Eigen: from joint angles to the pose of every body part, the camera and
// the soles, relative to the torso (x right, y forward, z up, origin at the torso centre).

#include <array>

#include <Eigen/Geometry>

#include "roost/robot/body.hpp"
#include "roost/robot/joints.hpp"

namespace roost::robot {

enum class Foot : std::uint8_t { kLeft, kRight };

// Poses of all parts in the torso frame; the torso itself is the identity.
struct BodyPoses {
  std::array<Eigen::Isometry3d, kMaxBodyPartCount> parts;  // the toes only for type 4

  const Eigen::Isometry3d& operator[](BodyPartId id) const { return parts[index(id)]; }
  Eigen::Isometry3d& operator[](BodyPartId id) { return parts[index(id)]; }
};

// A joint's anchor and axis in the torso frame at the given pose (the axis moves with the parent part).
struct JointFrame {
  Eigen::Vector3d anchor;
  Eigen::Vector3d axis;
};

class Kinematics {
 public:
  explicit Kinematics(const BodyModel& model) : model_(&model) {}

  const BodyModel& model() const { return *model_; }

  // Angles in radians indexed by JointId; joints the type lacks are ignored. No clamping to the limits.
  BodyPoses forward(const JointArray& angles) const;

  // The rigid motion a single hinge applies to everything below it, in the torso frame at the zero pose.
  Eigen::Isometry3d hingeMotion(JointId id, double angle) const;

  JointFrame jointFrame(const BodyPoses& poses, JointId id) const;

  // The camera sits at the head centre, aligned with the head.
  static Eigen::Isometry3d camera(const BodyPoses& poses) { return poses[BodyPartId::kHead]; }

  // Centre of the sole (bottom face of the foot box), oriented like the foot.
  Eigen::Isometry3d sole(const BodyPoses& poses, Foot foot) const;

  // Centre of mass in the torso frame.
  Eigen::Vector3d centerOfMass(const BodyPoses& poses) const;

 private:
  const BodyModel* model_;
};

}  // namespace roost::robot
