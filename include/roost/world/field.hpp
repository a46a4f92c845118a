#pragma once
// The rcssserver3d soccer field (PROTOCOL.md, naosoccersim.rb) in the team's own frame: the own goal is
// always at -x. For the right team every global point (x, y) appears as (-x, -y), so landmark F1L of the left
// corner flag is at (15, -10) for a right-side agent.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "roost/protocol/perception.hpp"
#include "roost/protocol/play_mode.hpp"

namespace roost::world {

struct FieldLine {
  Eigen::Vector2d a, b;
};

struct FieldDimensions {
  double length = 30.0, width = 20.0;
  double goalWidth = 2.1, goalHeight = 0.8, goalDepth = 0.6;
  double penaltyWidth = 6.0, penaltyDepth = 1.8;
  double centreCircleRadius = 2.0;
  int centreCircleSegments = 10;  // rcssserver3d draws the circle as this many chords
  double ballRadius = 0.042;
};

class Field {
 public:
  explicit Field(protocol::Side side = protocol::Side::kLeft, FieldDimensions dims = {});

  protocol::Side side() const { return side_; }
  const FieldDimensions& dims() const { return dims_; }
  double halfLength() const { return dims_.length / 2; }
  double halfWidth() const { return dims_.width / 2; }

  // Landmark position in the own frame (goal posts at the bar height, flags on the ground).
  const Eigen::Vector3d& landmark(protocol::Landmark id) const { return landmarks_[static_cast<int>(id)]; }
  bool isGoalPost(protocol::Landmark id) const;
  bool isOwnGoalPost(protocol::Landmark id) const;

  Eigen::Vector2d ownGoal() const { return {-halfLength(), 0}; }
  Eigen::Vector2d opponentGoal() const { return {halfLength(), 0}; }
  // Own penalty area as min/max corners (the opponent's is the point reflection).
  Eigen::Vector2d ownPenaltyMin() const { return {-halfLength(), -dims_.penaltyWidth / 2}; }
  Eigen::Vector2d ownPenaltyMax() const {
    return {-halfLength() + dims_.penaltyDepth, dims_.penaltyWidth / 2};
  }

  // Straight field lines: side lines, goal lines, halfway line, penalty-area lines (the chords of the centre
  // circle are in centreCircle()).
  const std::vector<FieldLine>& lines() const { return lines_; }
  const std::vector<FieldLine>& centreCircle() const { return circle_; }

  bool contains(const Eigen::Vector2d& p, double margin = 0) const;

  // Between the own frame and rcssserver3d's global frame (left team's frame).
  Eigen::Vector2d toGlobal(const Eigen::Vector2d& own) const {
    return mirrored() ? Eigen::Vector2d(-own) : own;
  }
  Eigen::Vector2d fromGlobal(const Eigen::Vector2d& global) const { return toGlobal(global); }
  double headingToGlobal(double ownHeading) const;

 private:
  bool mirrored() const { return side_ == protocol::Side::kRight; }

  protocol::Side side_;
  FieldDimensions dims_;
  std::array<Eigen::Vector3d, 8> landmarks_;
  std::vector<FieldLine> lines_, circle_;
};

}  // namespace roost::world
