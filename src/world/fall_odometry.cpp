#include "roost/world/fall_odometry.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace roost::world {

FallOdometry::FallOdometry() : kinematics_(robot::BodyModel::forType(0)) {}

void FallOdometry::reset() {
  lastSole_ = {};
}

std::optional<Eigen::Vector2d> FallOdometry::update(const BodyState& body) {
  const robot::BodyPoses poses = kinematics_.forward(body.joints());
  const Eigen::Quaterniond& q = body.orientation().orientation();
  const std::array<const FootContact*, 2> contacts{&body.leftFoot(), &body.rightFoot()};
  const std::array<robot::Foot, 2> feet{robot::Foot::kLeft, robot::Foot::kRight};

  std::optional<Eigen::Vector3d> moved;
  double strongest = 0;
  for (std::size_t f = 0; f < 2; ++f) {
    if (!contacts[f]->touching) {
      lastSole_[f].reset();
      continue;
    }
    const Eigen::Vector3d sole = q * kinematics_.sole(poses, feet[f]).translation();
    const double force = contacts[f]->force.norm();
    if (lastSole_[f] && force > strongest) {
      strongest = force;
      moved = *lastSole_[f] - sole;  // the sole stayed, so the torso moved the other way
    }
    lastSole_[f] = sole;
  }
  const double yaw = lastYaw_;
  lastYaw_ = body.orientation().frameYaw();
  if (!moved) return std::nullopt;
  // Reference frame -> the previous cycle's level frame (x right, y forward) -> egocentric (x forward, y
  // left).
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector2d level(c * moved->x() + s * moved->y(), -s * moved->x() + c * moved->y());
  return Eigen::Vector2d(level.y(), -level.x());
}

}  // namespace roost::world
