#include "roost/world/orientation_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace roost::world {

void OrientationFilter::reset() {
  q_.setIdentity();
  sinceReset_ = 0;
  lastYawDelta_ = 0;
  initialized_ = false;
}

void OrientationFilter::update(const std::optional<Eigen::Vector3d>& gyro,
                               const std::optional<Eigen::Vector3d>& acceleration, double dt) {
  lastYawDelta_ = 0;
  if (!(dt > 0)) return;
  Eigen::Vector3d omega = gyro.value_or(Eigen::Vector3d::Zero());

  if (acceleration) {
    const double norm = acceleration->norm();
    if (std::abs(norm - params_.gravity) < params_.trustBand * params_.gravity) {
      const Eigen::Vector3d measuredUp = *acceleration / norm;
      if (!initialized_) {
        // First trustworthy reading: take roll and pitch from it directly.
        q_ = Eigen::Quaterniond::FromTwoVectors(measuredUp, Eigen::Vector3d::UnitZ());
        initialized_ = true;
      }
      const double gain = sinceReset_ < params_.initDuration ? params_.initGain : params_.gain;
      omega += gain * measuredUp.cross(upInTorso());
    }
  }

  const Eigen::Vector3d angle = omega * dt;
  const double magnitude = angle.norm();
  const double yawBefore = frameYaw();
  if (magnitude > 1e-12) q_ = q_ * Eigen::Quaterniond(Eigen::AngleAxisd(magnitude, angle / magnitude));
  q_.normalize();
  sinceReset_ += dt;

  // The change of the yaw that tilt() removes, not the gyro's rotation about the vertical: the egocentric
  // frame turns by exactly this, also when tilt() switches from the forward axis to the head axis as the
  // robot falls on its front or back (a jump of up to 180 degrees that the gyro never sees).
  lastYawDelta_ = std::remainder(frameYaw() - yawBefore, 2 * std::numbers::pi);
}

double OrientationFilter::tiltAngle() const {
  return std::acos(std::clamp(upInTorso().z(), -1.0, 1.0));
}

double OrientationFilter::frameYaw() const {
  const Eigen::Matrix3d r = q_.toRotationMatrix();
  // Heading of the torso: its forward (y) axis projected on the ground; when that is nearly vertical (lying
  // on the front or back) the head direction (z) stands in for it.
  Eigen::Vector3d forward = r.col(1);
  if (forward.head<2>().norm() < 0.3) forward = forward.z() < 0 ? r.col(2) : Eigen::Vector3d(-r.col(2));
  return std::atan2(-forward.x(), forward.y());
}

Eigen::Matrix3d OrientationFilter::tilt() const {
  return Eigen::AngleAxisd(-frameYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix() * q_.toRotationMatrix();
}

}  // namespace roost::world
