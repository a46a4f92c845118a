#pragma once
// Off-the-ball placement: a formation spot that follows the ball, kept a minimum distance from the ball
// (the opponent's restarts), and the keeper's spot between the ball and the own goal.

#include <optional>

#include <Eigen/Core>

#include "roost/behavior/registry.hpp"
#include "roost/skills/walk_leaves.hpp"

namespace roost::skills {

struct FormationParams {
  double ballX = 0.5;  // how much of the ball's x the spot follows
  double ballY = 0.3;  // how much of the ball's y
  double minX = -14, maxX = 13;
  double maxAbsY = 9;
  double minBallDistance = 0;  // m: the spot is pushed out of this circle round the ball
};

// home + (ballX * ball.x, ballY * ball.y), clamped to [minX, maxX] x [-maxAbsY, maxAbsY], then pushed
// radially out of the circle of minBallDistance round the ball (towards the own goal when it is on the
// ball). The own field frame throughout.
Eigen::Vector2d formationSpot(const Eigen::Vector2d& home, const Eigen::Vector2d& ball,
                              const FormationParams& p);

// position: walk_to the formation spot of PlayerInfo::home and the ball estimate, facing the ball; without
// a ball estimate the spot of a ball at the centre spot. Success at the spot (then the agent stands).
class Position : public WalkToBase {
 public:
  Position() {
    tolerance = 0.3;
    headingToleranceDeg = 20;
  }
  double ballX = 0.5, ballY = 0.3, minX = -14, maxX = 13, maxAbsY = 9, minBallDistance = 0;
  FormationParams formation() const { return {ballX, ballY, minX, maxX, maxAbsY, minBallDistance}; }

 protected:
  std::optional<WalkTarget> target(const behavior::Context& c, const behavior::Goal& g) const override;
  // With min_ball_distance: the ball's disc of that radius less the margin the spot keeps (0.3 m).
  std::optional<KeepOut> keepOut(const behavior::Context& c) const override;
};

struct GuardParams {
  double depth = 0.8;       // m in front of the goal line, on the line from the goal centre to the ball
  double sideMargin = 0.2;  // m the spot may lie beyond the goal posts sideways
};

// The keeper's spot: `depth` m from the own goal's centre towards the ball, kept in front of the goal line
// and inside the penalty area, no further sideways than the posts plus sideMargin.
Eigen::Vector2d guardSpot(const world::Field& field, const Eigen::Vector2d& ball, const GuardParams& p);

// guard_goal: walk_to guardSpot, facing the ball (the opponent goal without a ball estimate).
class GuardGoal : public WalkToBase {
 public:
  GuardGoal() {
    tolerance = 0.15;
    headingToleranceDeg = 15;
  }
  double depth = 0.8, sideMargin = 0.2;

 protected:
  std::optional<WalkTarget> target(const behavior::Context& c, const behavior::Goal& g) const override;
};

void registerPositioningLeaves(behavior::Registry& registry);

}  // namespace roost::skills
