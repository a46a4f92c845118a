#include "roost/world/fall_odometry.hpp"

#include <cmath>

namespace roost::world {

namespace {
constexpr std::array<robot::BodyPartId, 2> kFeet{robot::BodyPartId::kLFoot, robot::BodyPartId::kRFoot};
}

FallOdometry::FallOdometry() : kinematics_(robot::BodyModel::forType(0)) {
  const robot::BodyModel& model = kinematics_.model();
  for (std::size_t f = 0; f < 2; ++f) {
    // The foot's ancestors up to the torso: six hinged parts, listed torso side first.
    std::size_t n = chains_[f].size();
    for (const robot::BodyPart* part = &model.part(kFeet[f]); part->parent; part = &model.part(*part->parent))
      chains_[f][--n] = part->joint->id;
    footPosition_[f] = model.part(kFeet[f]).position;
  }
  halfFootHeight_ = model.footHeight() / 2;
}

void FallOdometry::reset() {
  previous_ = {};
}

Eigen::Vector3d FallOdometry::sole(std::size_t foot, const robot::JointArray& joints,
                                   const Eigen::Quaterniond& q) const {
  // As Kinematics::forward: the torso's chain is the identity, each child's the parent's times its hinge.
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  for (const robot::JointId id : chains_[foot])
    motion = motion * kinematics_.hingeMotion(id, joints[robot::index(id)]);
  const Eigen::Isometry3d pose = motion * Eigen::Translation3d(footPosition_[foot]);
  const Eigen::Isometry3d sole = pose * Eigen::Translation3d(0, 0, -halfFootHeight_);
  return q * sole.translation();
}

std::optional<Eigen::Vector2d> FallOdometry::update(const BodyState& body, bool needed) {
  const Eigen::Quaterniond& q = body.orientation().orientation();
  const std::array<const FootContact*, 2> contacts{&body.leftFoot(), &body.rightFoot()};
  const double yaw = lastYaw_;
  lastYaw_ = body.orientation().frameYaw();

  Previous current;
  current.joints = body.joints();
  current.orientation = q;
  std::optional<Eigen::Vector3d> moved;
  double strongest = 0;
  for (std::size_t f = 0; f < 2; ++f) {
    current.touching[f] = contacts[f]->touching;
    if (!needed || !current.touching[f]) continue;
    const Eigen::Vector3d sole = this->sole(f, current.joints, q);
    current.sole[f] = sole;
    const double force = contacts[f]->force.norm();
    if (previous_.touching[f] && force > strongest) {
      strongest = force;
      const Eigen::Vector3d last =
          previous_.sole[f] ? *previous_.sole[f] : this->sole(f, previous_.joints, previous_.orientation);
      moved = last - sole;  // the sole stayed, so the torso moved the other way
    }
  }
  previous_ = current;
  if (!moved) return std::nullopt;
  // Reference frame -> the previous cycle's level frame (x right, y forward) -> egocentric (x forward, y
  // left).
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector2d level(c * moved->x() + s * moved->y(), -s * moved->x() + c * moved->y());
  return Eigen::Vector2d(level.y(), -level.x());
}

}  // namespace roost::world
