#pragma once
// The soccer field of rcssserver3d (naosoccersim.rb, soccer.rsg): metres, origin at the centre, left goal at
// x = -15, z up.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "roost/protocol/perception.hpp"

namespace roost::sim::field {

inline constexpr double kLength = 30, kWidth = 20;
inline constexpr double kHalfLength = kLength / 2, kHalfWidth = kWidth / 2;
inline constexpr double kGoalWidth = 2.1, kGoalHeight = 0.8, kGoalDepth = 0.6, kGoalPostThickness = 0.04;
inline constexpr double kPenaltyWidth = 6.0, kPenaltyDepth = 1.8;
inline constexpr double kCenterCircleRadius = 2.0;

struct LandmarkSpec {
  protocol::Landmark id;
  Eigen::Vector3d position;
};

inline const std::array<LandmarkSpec, 8>& landmarks() {
  static const std::array<LandmarkSpec, 8> table{{
      {protocol::Landmark::kF1L, {-15, 10, 0}},
      {protocol::Landmark::kF2L, {-15, -10, 0}},
      {protocol::Landmark::kF1R, {15, 10, 0}},
      {protocol::Landmark::kF2R, {15, -10, 0}},
      {protocol::Landmark::kG1L, {-15, 1.05, 0.8}},
      {protocol::Landmark::kG2L, {-15, -1.05, 0.8}},
      {protocol::Landmark::kG1R, {15, 1.05, 0.8}},
      {protocol::Landmark::kG2R, {15, -1.05, 0.8}},
  }};
  return table;
}

struct LineSpec {
  Eigen::Vector3d a, b;  // on the ground, z = 0
};

// Side lines, goal lines, halfway line, the three lines of each penalty area, and the centre circle as 10
// chords, as rcssserver3d reports them in See.
const std::vector<LineSpec>& lines();

}  // namespace roost::sim::field
