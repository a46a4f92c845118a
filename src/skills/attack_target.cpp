#include "roost/skills/attack_target.hpp"

#include <algorithm>
#include <cmath>

#include "roost/world/angles.hpp"

namespace roost::skills {

Eigen::Vector2d attackTarget(const world::Field& field, const Eigen::Vector2d& ball,
                             const AttackTargetParams& p) {
  const Eigen::Vector2d goal = field.opponentGoal();
  const double inner = std::max(0.0, field.dims().goalWidth / 2 - p.postMargin);
  if (!ball.allFinite()) return goal;
  const double y = std::clamp(ball.y(), -inner, inner);
  const Eigen::Vector2d in(goal.x() + p.depth, y);
  const Eigen::Vector2d line = in - ball;
  const double angle = std::atan2(std::abs(line.y()), line.x());
  if (angle <= world::degToRad(p.maxAngleDeg)) return in;
  return {goal.x() - p.cutBack, y};
}

}  // namespace roost::skills
