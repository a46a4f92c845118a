#pragma once
// Torso orientation from the gyroscope, corrected by the accelerometer (a Mahony-style complementary filter):
// the gyro is integrated every cycle; while the accelerometer reads close to 1 g it is taken as the up
// direction and slowly pulls roll and pitch back. Yaw is only integrated (nothing observes it here): the
// self localizer owns the heading and takes just the yaw change from this filter.
//
// Frames: torso x right, y forward, z up; the reference frame has z up and is the torso frame at identity.

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace roost::world {

class OrientationFilter {
 public:
  struct Params {
    double gain = 1.0;          // accelerometer correction, 1/s (time constant about 1 s)
    double initGain = 20.0;     // while converging from a reset
    double trustBand = 0.2;     // use the accelerometer only while | |a| - g | < band * g
    double initDuration = 0.3;  // seconds of initGain after a reset
    double gravity = 9.81;
  };

  OrientationFilter() : OrientationFilter(Params{}) {}
  explicit OrientationFilter(Params params) : params_(params) {}

  void reset();
  // gyro in rad/s in the torso frame, acceleration in m/s^2 (reads +g on z when upright and still).
  void update(const std::optional<Eigen::Vector3d>& gyro, const std::optional<Eigen::Vector3d>& acceleration,
              double dt);

  const Eigen::Quaterniond& orientation() const { return q_; }  // torso -> reference
  // World up expressed in the torso frame.
  Eigen::Vector3d upInTorso() const { return q_.conjugate() * Eigen::Vector3d::UnitZ(); }
  // Angle between the torso's z axis and the vertical, radians.
  double tiltAngle() const;
  // Torso orientation with the yaw removed: torso frame -> level frame that shares the torso's heading.
  Eigen::Matrix3d tilt() const;
  // The yaw that tilt() removes (radians, counter-clockwise, in the reference frame).
  double frameYaw() const;
  // Change of frameYaw() during the last update, radians, counter-clockwise: how far the egocentric frame
  // turned, which is the heading change for the self localizer.
  double lastYawDelta() const { return lastYawDelta_; }
  bool initialized() const { return initialized_; }

 private:
  Params params_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  double sinceReset_ = 0;
  double lastYawDelta_ = 0;
  bool initialized_ = false;
};

}  // namespace roost::world
