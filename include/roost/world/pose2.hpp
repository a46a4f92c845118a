#pragma once
// A pose on the field plane: the torso's ground point and the heading of its forward axis, in the team's
// own frame (own goal at -x, heading 0 faces the opponent goal, counter-clockwise positive).

#include <cmath>

#include <Eigen/Core>

namespace roost::world {

struct Pose2 {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double heading = 0;

  // Egocentric (x forward, y left) to field coordinates, and back.
  Eigen::Vector2d toField(const Eigen::Vector2d& local) const {
    const double c = std::cos(heading), s = std::sin(heading);
    return position + Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
  }
  Eigen::Vector2d toLocal(const Eigen::Vector2d& field) const {
    const double c = std::cos(heading), s = std::sin(heading);
    const Eigen::Vector2d d = field - position;
    return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
  }
};

}  // namespace roost::world
