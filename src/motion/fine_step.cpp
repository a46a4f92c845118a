#include "roost/motion/fine_step.hpp"

#include <algorithm>
#include <cmath>

namespace roost::motion {

namespace {

double axis(double error, double gain, double minSpeed, double maxSpeed, double deadband) {
  if (std::abs(error) <= deadband) return 0.0;
  const double v = std::max(gain * std::abs(error), minSpeed);
  return std::copysign(std::min(v, maxSpeed), error);
}

}  // namespace

WalkRequest fineStepRequest(const Eigen::Vector2d& offset, double headingError, const FineStepParams& p) {
  WalkRequest w;
  if (!offset.allFinite() || !std::isfinite(headingError)) return w;
  w.vx = axis(offset.x(), p.gain, p.minSpeed, p.maxSpeed, p.deadband);
  w.vy = axis(offset.y(), p.gain, p.minSpeed, p.maxSpeed, p.deadband);
  w.omega = axis(headingError, p.turnGain, 0.0, p.maxOmega, p.headingDeadband);
  return w;
}

}  // namespace roost::motion
