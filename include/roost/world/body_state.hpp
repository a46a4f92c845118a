#pragma once
// The agent's own body each cycle: joint angles, torso orientation, the camera pose, foot contacts, falls.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "roost/protocol/perception.hpp"
#include "roost/robot/joints.hpp"
#include "roost/world/fall_detector.hpp"
#include "roost/world/orientation_filter.hpp"
#include "roost/world/vision_geometry.hpp"

namespace roost::world {

struct FootContact {
  bool touching = false;
  Eigen::Vector3d centerOfPressure = Eigen::Vector3d::Zero();  // foot frame, m
  Eigen::Vector3d force = Eigen::Vector3d::Zero();             // N
};

class BodyState {
 public:
  struct Params {
    OrientationFilter::Params orientation;
    FallDetector::Params fall;
    double contactForce = 1.0;  // N: below this an FRP reading is not a contact
  };

  BodyState() : BodyState(Params{}) {}
  explicit BodyState(Params params);

  // Inputs already checked by the world model: gyro in rad/s, joints in radians (missing keep their value).
  void setJointAngle(robot::JointId id, double radians) { joints_[robot::index(id)] = radians; }
  void clearFootContacts() { left_ = right_ = {}; }
  void setFootContact(const protocol::ForceResistance& force);
  void update(const std::optional<Eigen::Vector3d>& gyro, const std::optional<Eigen::Vector3d>& acceleration,
              double dt);
  void reset();
  // A beam puts the robot upright (joint angles kept): the orientation and the fall state start again from
  // upright, so a robot beamed while lying is not believed lying for the time the filters take (a robot
  // held upright keeps its state).
  void placedUpright();

  const robot::JointArray& joints() const { return joints_; }
  double joint(robot::JointId id) const { return joints_[robot::index(id)]; }
  const OrientationFilter& orientation() const { return orientation_; }
  const FallDetector& fall() const { return fall_; }
  const CameraPose& camera() const { return camera_; }
  const FootContact& leftFoot() const { return left_; }
  const FootContact& rightFoot() const { return right_; }
  bool anyFootContact() const { return left_.touching || right_.touching; }

 private:
  void updateCamera();

  Params params_;
  robot::JointArray joints_{};
  OrientationFilter orientation_;
  FallDetector fall_;
  CameraPose camera_;
  FootContact left_, right_;
};

}  // namespace roost::world
