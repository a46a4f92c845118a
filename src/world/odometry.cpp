#include "roost/world/odometry.hpp"

#include <cmath>

namespace roost::world {

Odometry compose(const Odometry& a, const Odometry& b) {
  const double c = std::cos(a.delta.z()), s = std::sin(a.delta.z());
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  rot.topLeftCorner<2, 2>() << c, -s, s, c;
  Odometry out;
  out.delta = a.delta + rot * b.delta;
  out.covariance = a.covariance + rot * b.covariance * rot.transpose();
  return out;
}

}  // namespace roost::world
