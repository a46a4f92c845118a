#pragma once
// Plausibility checks for what the server sends: each returns nullopt for a usable value, or the reason it
// is not (naming the perceptor, the value and the allowed range) so the world model can report it and skip
// just that value. Bounds are generous: they catch corruption and impossible physics, not mere noise.

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "roost/protocol/perception.hpp"
#include "roost/robot/joints.hpp"

namespace roost::world {

struct PerceptionLimits {
  double maxGyroDegPerSec = 5000;
  double maxAcceleration = 500;      // m/s^2
  double jointToleranceDeg = 10;     // beyond the joint stops
  double maxForce = 5000;            // N
  double maxCenterOfPressure = 0.5;  // m from the foot centre
  double minDistance = 0.01;         // m; the server shows nothing closer than 0.1 m
  double maxDistance = 45;           // m; the field diagonal is 36 m
  double maxHorizontalDeg = 180, maxVerticalDeg = 90;
};

std::optional<std::string> checkFinite(std::string_view what, double value);
std::optional<std::string> checkVector(std::string_view what, const Eigen::Vector3d& v, double maxNorm);
// Hot path (every seen object): a cheap test first, the message only for a bad value.
inline bool polarPlausible(const protocol::Polar& p, const PerceptionLimits& limits) {
  return p.distance >= limits.minDistance && p.distance <= limits.maxDistance &&
         std::abs(p.horizontalDeg) <= limits.maxHorizontalDeg &&
         std::abs(p.verticalDeg) <= limits.maxVerticalDeg;
}
std::optional<std::string> checkPolar(std::string_view what, const protocol::Polar& p,
                                      const PerceptionLimits& limits);
std::optional<std::string> checkJoint(robot::JointId id, double degrees, const PerceptionLimits& limits);
std::optional<std::string> checkForce(const protocol::ForceResistance& f, const PerceptionLimits& limits);

}  // namespace roost::world
