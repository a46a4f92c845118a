#pragma once
// How far the torso moves while the robot falls, lies and gets up, when no gait reports odometry and the
// camera mostly sees the sky or the grass: a foot that stays on the ground is taken as fixed, and the torso
// moves by minus the change of the torso-to-sole vector (leg forward kinematics from the joint angles, turned
// into the reference frame by the orientation filter). A fall onto the back moves the torso about 0.2-0.3 m
// backwards, which otherwise only vision could correct, and vision rarely sees a landmark from the ground.

#include <array>
#include <optional>

#include <Eigen/Core>

#include "roost/robot/kinematics.hpp"
#include "roost/world/body_state.hpp"

namespace roost::world {

class FallOdometry {
 public:
  FallOdometry();

  // The torso's horizontal displacement since the previous update(), in the egocentric frame of the previous
  // cycle (x forward, y left), from the foot with the larger contact force among those touching in both
  // cycles; nullopt when no foot touched twice in a row. Call once per cycle after BodyState::update().
  std::optional<Eigen::Vector2d> update(const BodyState& body);
  void reset();

 private:
  robot::Kinematics kinematics_;
  std::array<std::optional<Eigen::Vector3d>, 2> lastSole_;  // torso -> sole, reference frame
  double lastYaw_ = 0;                                      // OrientationFilter::frameYaw() then
};

}  // namespace roost::world
