#pragma once
// How far the torso moves while the robot falls, lies and gets up, when no gait reports odometry and the
// camera mostly sees the sky or the grass: a foot that stays on the ground is taken as fixed, and the torso
// moves by minus the change of the torso-to-sole vector (leg forward kinematics from the joint angles, turned
// into the reference frame by the orientation filter). A fall onto the back moves the torso about 0.2-0.3 m
// backwards, which otherwise only vision could correct, and vision rarely sees a landmark from the ground.
//
// Cost: only the six hinges of each leg are chained (not the whole body), and only in the cycles whose
// result is used; a cycle whose result is not needed keeps the joint angles and the orientation, so that the
// next cycle can compute the sole it compares with. The result is bit for bit that of the whole-body
// forward kinematics every cycle (test/world/test_fall_odometry_legs.cpp).

#include <array>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "roost/robot/kinematics.hpp"
#include "roost/world/body_state.hpp"

namespace roost::world {

class FallOdometry {
 public:
  FallOdometry();

  // The torso's horizontal displacement since the previous update(), in the egocentric frame of the previous
  // cycle (x forward, y left), from the foot with the larger contact force among those touching in both
  // cycles; nullopt when no foot touched twice in a row. Call once per cycle after BodyState::update().
  // needed = false: the caller ignores the result this cycle; nullopt is returned and nothing is computed,
  // which changes nothing in the results of later cycles.
  std::optional<Eigen::Vector2d> update(const BodyState& body, bool needed = true);
  void reset();

 private:
  // Torso -> sole of a foot in the reference frame (orientation q), from the leg's hinges only: the same
  // products, in the same order, as robot::Kinematics::forward followed by Kinematics::sole.
  Eigen::Vector3d sole(std::size_t foot, const robot::JointArray& joints, const Eigen::Quaterniond& q) const;

  robot::Kinematics kinematics_;
  std::array<std::array<robot::JointId, 6>, 2> chains_{};  // hip to ankle, per foot (left, right)
  std::array<Eigen::Vector3d, 2> footPosition_;            // zero-pose foot centre, torso frame
  double halfFootHeight_ = 0;

  // The previous cycle: which feet touched, and what is needed to compute their soles.
  struct Previous {
    std::array<bool, 2> touching{false, false};
    robot::JointArray joints{};
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    std::array<std::optional<Eigen::Vector3d>, 2> sole;  // computed already (a needed cycle)
  };
  Previous previous_;
  double lastYaw_ = 0;  // OrientationFilter::frameYaw() then
};

}  // namespace roost::world
