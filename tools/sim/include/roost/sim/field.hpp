#pragma once
// The soccer field of rcssserver3d (naosoccersim.rb, soccer.rsg): metres, origin at the centre, left goal at
// x = -15, z up.

#include <array>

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

}  // namespace roost::sim::field
