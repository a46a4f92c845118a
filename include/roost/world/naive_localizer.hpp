#pragma once
// The baseline to compare the Kalman filter with: the pose is the latest triangulation, nothing else (no
// motion model, no lines, no memory beyond holding the last fix).

#include <optional>
#include <vector>

#include "roost/world/field.hpp"
#include "roost/world/triangulation.hpp"

namespace roost::world {

class NaiveLocalizer {
 public:
  // True when this frame produced a new fix.
  bool update(const std::vector<LandmarkSighting>& landmarks, const Field& field,
              const MeasurementNoise& noise = {});
  // A triangulation computed elsewhere for this frame (nullopt: no fix this frame, the old one stays).
  bool set(const std::optional<PoseEstimate>& fix) {
    if (fix) estimate_ = fix;
    return fix.has_value();
  }
  void reset() { estimate_.reset(); }
  const std::optional<PoseEstimate>& estimate() const { return estimate_; }

 private:
  std::optional<PoseEstimate> estimate_;
};

}  // namespace roost::world
