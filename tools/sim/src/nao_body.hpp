#pragma once
// One Nao in the ODE world: a body per part of the robot model, colliders in a space of its own (inner
// collisions off, as rcssserver3d's agent space), a hinge with motor and stops per joint.

#include <array>
#include <optional>
#include <utility>
#include <vector>

#include <ode/ode.h>
#include <Eigen/Geometry>

#include "geom_tag.hpp"
#include "roost/robot/body.hpp"
#include "roost/robot/joints.hpp"

namespace roost::sim {

// Force on one foot summed over its contacts in the last step (world frame) and the force-weighted
// contact point, as rcssserver3d's ForceResistancePerceptor sums them, with the foot's pose at the end of
// that step: the FRP is reported in that frame, so a robot the referee moves after the step still gets a
// point on its sole.
struct FootLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d weightedPoint = Eigen::Vector3d::Zero();
  double weight = 0;
  Eigen::Isometry3d footPose = Eigen::Isometry3d::Identity();
};

class NaoBody {
 public:
  NaoBody(dWorldID world, dSpaceID parentSpace, const robot::BodyModel& model,
          const Eigen::Isometry3d& torsoPose);
  ~NaoBody();
  NaoBody(const NaoBody&) = delete;
  NaoBody& operator=(const NaoBody&) = delete;

  const robot::BodyModel& model() const { return *model_; }
  dBodyID body(robot::BodyPartId id) const { return bodies_[robot::index(id)]; }
  dSpaceID space() const { return space_; }

  Eigen::Isometry3d pose(robot::BodyPartId id) const;
  Eigen::Vector3d linearVelocity(robot::BodyPartId id) const;
  Eigen::Vector3d angularVelocity(robot::BodyPartId id) const;
  double angle(robot::JointId id) const;  // radians; 0 for a joint the type lacks

  // Moves the robot rigidly so that the torso has the given pose; velocities are reset.
  void placeTorso(const Eigen::Isometry3d& torsoPose);
  // Puts every part where forward kinematics puts it for these angles, around the current torso pose.
  void setPosture(const robot::JointArray& angles);

  // Sets each hinge motor to its target velocity (clamped before), or to 0 where the joint is at or past
  // the limit it would move further into.
  void applyMotors(const robot::JointArray& velocities);
  void applyDrag();

  // Pairs of this robot's parts that touch although they are not neighbours (rcssserver3d's self-collision
  // foul). The physics ignores them: a robot's parts pass through each other.
  // minDepth: only pairs whose colliders overlap at least this deep (ODE's contact depth) count.
  std::vector<std::pair<robot::BodyPartId, robot::BodyPartId>> selfCollisions(double minDepth = 0) const;
  // The height of the robot's lowest point (the bottom of its colliders' bounding boxes), field frame.
  double lowestPoint() const;

  // Left foot, right foot, then the toes of type 4 (lf, rf, lf1, rf1).
  std::array<FootLoad, 4>& footLoads() { return footLoads_; }
  const std::array<FootLoad, 4>& footLoads() const { return footLoads_; }
  // Every part of this robot's type: the 23 every type has, then the toes of type 4.
  const std::vector<const robot::BodyPart*>& allParts() const { return allParts_; }

 private:
  const robot::BodyModel* model_;
  dSpaceID space_;
  std::vector<const robot::BodyPart*> allParts_;            // parts() then toes()
  std::array<dBodyID, robot::kMaxBodyPartCount> bodies_{};  // null for a part the type lacks
  std::array<dGeomID, robot::kMaxBodyPartCount> geoms_{};
  std::array<GeomTag, robot::kMaxBodyPartCount> tags_{};
  std::array<dJointID, robot::kMaxJointCount> joints_{};
  std::array<FootLoad, 4> footLoads_{};
};

// Conversions between ODE and Eigen.
Eigen::Isometry3d bodyPose(dBodyID body);
void setBodyPose(dBodyID body, const Eigen::Isometry3d& pose);

}  // namespace roost::sim
