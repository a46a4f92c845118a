#pragma once
// Seen things after vision_geometry turned them into the egocentric frame (x forward, y left, z up, origin at
// the torso centre), and the noise model the filters use for them.

#include <algorithm>

#include <Eigen/Core>

#include "roost/protocol/perception.hpp"

namespace roost::world {

struct LandmarkSighting {
  protocol::Landmark id;
  Eigen::Vector3d ego;  // egocentric vector to the landmark
};

struct LineSighting {
  Eigen::Vector2d begin, end;  // egocentric ground points of the visible part of a field line
};

// Noise of a range/bearing measurement on the ground plane. rcssserver3d's own noise is tiny (distance
// 0.1 % of d, angles ~0.15 deg); what dominates is the per-agent camera calibration offset (+-5 mm) and the
// error of the estimated torso tilt, hence the absolute and relative terms.
struct MeasurementNoise {
  double rangeAbs = 0.01;     // m
  double rangeRel = 0.004;    // fraction of the distance
  double bearing = 0.006;     // rad (~0.34 deg)
  double lateralAbs = 0.008;  // m, adds lateralAbs / range to the bearing sigma

  double rangeSigma(double range) const { return rangeAbs + rangeRel * range; }
  double bearingSigma(double range) const { return bearing + lateralAbs / std::max(range, 0.1); }
};

}  // namespace roost::world
