#pragma once
// Pose from two or more identified landmarks alone: a closed-form 2-D alignment of the seen and the known
// positions, refined by a few Gauss-Newton steps on range and bearing, with the covariance of that fit.
// Used to (re-)initialise the Kalman filter and as the naive localizer.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "roost/world/field.hpp"
#include "roost/world/pose2.hpp"
#include "roost/world/sightings.hpp"

namespace roost::world {

struct PoseEstimate {
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  int landmarks = 0;
};

// nullopt with fewer than two distinct landmarks or when they are too close together to fix a heading.
std::optional<PoseEstimate> triangulate(const std::vector<LandmarkSighting>& sightings, const Field& field,
                                        const MeasurementNoise& noise = {});

}  // namespace roost::world
