#pragma once
// Fine positioning: the walk request that closes a small remaining offset (the last 5-20 cm to a kick
// spot) and comes to rest on it. A skill calls it each cycle with the offset of the goal point in the
// robot frame (from the world model) and stops walking (stand posture) once the offset is within its
// tolerance; docs/motion.md "Fine positioning" gives the measured accuracy.

#include <Eigen/Core>

#include "roost/motion/gait.hpp"

namespace roost::motion {

struct FineStepParams {
  double gain = 1.0;              // 1/s: request = gain * offset ...
  double minSpeed = 0.0;          // m/s: ... but at least this fast while the offset is above `deadband`
  double maxSpeed = 0.1;          // m/s per axis
  double deadband = 0.01;         // m: no translation request below this offset (per axis)
  double turnGain = 1.5;          // 1/s on the heading error (rad)
  double maxOmega = 0.5;          // rad/s
  double headingDeadband = 0.05;  // rad
};

// offset: goal position minus robot position in the robot frame (x forward, y left), metres;
// headingError: goal heading minus robot heading (rad, normalised to (-pi, pi]). NaN gives a zero request.
WalkRequest fineStepRequest(const Eigen::Vector2d& offset, double headingError,
                            const FineStepParams& params = {});

}  // namespace roost::motion
