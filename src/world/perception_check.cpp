#include "roost/world/perception_check.hpp"

#include <cmath>
#include <sstream>

namespace roost::world {

namespace {
std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

std::optional<std::string> checkFinite(std::string_view what, double value) {
  if (std::isfinite(value)) return std::nullopt;
  return std::string(what) + ": not a finite number (" + str(value) + ")";
}

std::optional<std::string> checkVector(std::string_view what, const Eigen::Vector3d& v, double maxNorm) {
  if (!v.allFinite()) {
    return std::string(what) + ": not finite (" + str(v.x()) + " " + str(v.y()) + " " + str(v.z()) + ")";
  }
  if (v.norm() > maxNorm) {
    return std::string(what) + ": magnitude " + str(v.norm()) + " exceeds " + str(maxNorm);
  }
  return std::nullopt;
}

std::optional<std::string> checkPolar(std::string_view what, const protocol::Polar& p,
                                      const PerceptionLimits& limits) {
  if (!std::isfinite(p.distance) || !std::isfinite(p.horizontalDeg) || !std::isfinite(p.verticalDeg)) {
    return std::string(what) + ": (pol " + str(p.distance) + " " + str(p.horizontalDeg) + " " +
           str(p.verticalDeg) + ") is not finite";
  }
  if (p.distance < limits.minDistance || p.distance > limits.maxDistance) {
    return std::string(what) + ": distance " + str(p.distance) + " m outside [" + str(limits.minDistance) +
           ", " + str(limits.maxDistance) + "]";
  }
  if (std::abs(p.horizontalDeg) > limits.maxHorizontalDeg ||
      std::abs(p.verticalDeg) > limits.maxVerticalDeg) {
    return std::string(what) + ": angles (" + str(p.horizontalDeg) + ", " + str(p.verticalDeg) +
           ") deg out of range";
  }
  return std::nullopt;
}

// The element's name ("HJ llj3", "FRP lf c") is built only for a message: these run for every joint and
// foot of every cycle.
std::optional<std::string> checkJoint(robot::JointId id, double degrees, const PerceptionLimits& limits) {
  const auto& spec = robot::joint(id);
  if (std::isfinite(degrees) && degrees >= spec.minDeg - limits.jointToleranceDeg &&
      degrees <= spec.maxDeg + limits.jointToleranceDeg) {
    return std::nullopt;
  }
  const std::string what = "HJ " + std::string(spec.perceptor);
  if (auto bad = checkFinite(what, degrees)) return bad;
  return what + ": angle " + str(degrees) + " deg outside the joint range [" + str(spec.minDeg) + ", " +
         str(spec.maxDeg) + "]";
}

std::optional<std::string> checkForce(const protocol::ForceResistance& f, const PerceptionLimits& limits) {
  if (f.center.allFinite() && f.center.norm() <= limits.maxCenterOfPressure && f.force.allFinite() &&
      f.force.norm() <= limits.maxForce) {
    return std::nullopt;
  }
  const std::string what = "FRP " + f.name;
  if (auto bad = checkVector(what + " c", f.center, limits.maxCenterOfPressure)) return bad;
  if (auto bad = checkVector(what + " f", f.force, limits.maxForce)) return bad;
  return std::nullopt;
}

}  // namespace roost::world
