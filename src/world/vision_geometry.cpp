#include "roost/world/vision_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "roost/world/angles.hpp"

namespace roost::world {

Eigen::Vector3d polarToCamera(const protocol::Polar& p) {
  const double h = degToRad(p.horizontalDeg), v = degToRad(p.verticalDeg);
  const double horizontal = p.distance * std::cos(v);
  return {-horizontal * std::sin(h), horizontal * std::cos(h), p.distance * std::sin(v)};
}

protocol::Polar cameraToPolar(const Eigen::Vector3d& v) {
  protocol::Polar p;
  p.distance = v.norm();
  if (p.distance <= 0) return p;
  p.horizontalDeg = radToDeg(normalizeAngle(std::atan2(v.y(), v.x()) - kPi / 2));
  p.verticalDeg = 90.0 - radToDeg(std::acos(std::clamp(v.z() / p.distance, -1.0, 1.0)));
  return p;
}

bool inFieldOfView(const CameraPose& camera, const Eigen::Vector3d& ego, double halfAngleDeg,
                   double minDistance) {
  const protocol::Polar p = camera.toPolar(ego);
  return p.distance >= minDistance && std::abs(p.horizontalDeg) <= halfAngleDeg &&
         std::abs(p.verticalDeg) <= halfAngleDeg;
}

}  // namespace roost::world
