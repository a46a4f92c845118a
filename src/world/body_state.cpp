#include "roost/world/body_state.hpp"

#include "roost/world/camera_pose.hpp"

namespace roost::world {

BodyState::BodyState(Params params) : params_(params), orientation_(params.orientation), fall_(params.fall) {
  updateCamera();
}

void BodyState::reset() {
  joints_.fill(0);
  orientation_.reset();
  fall_.reset();
  left_ = right_ = {};
  updateCamera();
}

void BodyState::placedUpright() {
  if (fall_.state() == FallState::kUpright) return;  // a standing robot: nothing to forget
  orientation_.reset();
  fall_.reset();
}

void BodyState::setFootContact(const protocol::ForceResistance& f) {
  FootContact* foot = f.name == "lf" ? &left_ : f.name == "rf" ? &right_ : nullptr;
  if (!foot) return;  // the toes of type 4 (lf1, rf1) are not tracked separately
  foot->centerOfPressure = f.center;
  foot->force = f.force;
  foot->touching = f.force.norm() >= params_.contactForce;
}

void BodyState::update(const std::optional<Eigen::Vector3d>& gyro,
                       const std::optional<Eigen::Vector3d>& acceleration, double dt) {
  orientation_.update(gyro, acceleration, dt);
  fall_.update(orientation_.upInTorso(), dt);
  updateCamera();
}

void BodyState::updateCamera() {
  camera_ = cameraPose(orientation_.tilt(), joint(robot::JointId::kHead1), joint(robot::JointId::kHead2));
}

}  // namespace roost::world
