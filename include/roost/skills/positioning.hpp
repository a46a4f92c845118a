#pragma once
// Off-the-ball placement: a formation spot that follows the ball, kept a minimum distance from the ball
// (the opponent's restarts), and the keeper's spot between the ball and the own goal.

#include <optional>
#include <vector>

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

// Where a loose ball is won (session 10): `distance` m from the ball, `angleDeg` off the direction to the
// opponent goal's side (+x of the own frame; 0 = straight ahead of the ball, 90 = beside it, 180 = behind
// it) on the side `side` (+1: +y, -1: -y), clamped to [minX, maxX] x [-maxAbsY, maxAbsY].
Eigen::Vector2d nearBallSpot(const Eigen::Vector2d& ball, int side, double distance, double angleDeg,
                             const FormationParams& clamp);

// The side of the ball a supporter at home takes: the side its home lies on, towards the field's long
// axis when the home is level with the ball (within 0.5 m).
int nearBallSide(const Eigen::Vector2d& home, const Eigen::Vector2d& ball);

// `spot` pushed radially out of the circle of `distance` round each of `lying` (robots on the ground: the
// legs reach ~0.5 m from the torso, and a robot getting up needs room), the nearest first; `spot` itself
// when none is that near or distance is 0.
Eigen::Vector2d awayFromLying(const Eigen::Vector2d& spot, const std::vector<Eigen::Vector2d>& lying,
                              double distance);

// position: walk_to the formation spot of PlayerInfo::home and the ball estimate, facing the ball; without
// a ball estimate the spot of a ball at the centre spot. Success at the spot (then the agent stands).
// With near_ball > 0 and a ball estimate the spot is nearBallSpot instead (near_angle, the side of
// nearBallSide, the same clamp and min_ball_distance); with lying_distance > 0 the spot keeps that far
// from every robot seen lying within 2 s (awayFromLying). Both 0 by default: the formation spot as before.
class Position : public WalkToBase {
 public:
  Position() {
    tolerance = 0.3;
    headingToleranceDeg = 20;
  }
  double ballX = 0.5, ballY = 0.3, minX = -14, maxX = 13, maxAbsY = 9, minBallDistance = 0;
  double nearBall = 0, nearAngleDeg = 60, lyingDistance = 0;
  FormationParams formation() const { return {ballX, ballY, minX, maxX, maxAbsY, minBallDistance}; }
  // The spot for this world (home: PlayerInfo::home).
  Eigen::Vector2d spot(const world::WorldModel& world, const Eigen::Vector2d& home) const;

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
