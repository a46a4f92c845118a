#pragma once
// Closed-loop corrections for the gait from the torso's gyroscope and accelerometer: the ankles react to
// the pitch and roll rates, the hips to the tilt the accelerometer sees, so the centre of mass is pushed
// back over the support. Signs (torso frame x right, y forward, z up): a positive gyro x is the torso
// tipping backwards, which a larger ankle pitch (shank leaning forward over the planted foot) answers; a
// positive gyro y is a roll to the right, answered by a larger ankle roll on both legs (legs lean left).
// Leaning forward makes acc y negative (-9.81 sin(lean)), answered by less hip pitch; leaning right makes
// acc x negative, answered by a negative hip roll on both legs.

#include <Eigen/Core>

#include "roost/motion/gait.hpp"
#include "roost/robot/joints.hpp"

namespace roost::motion {

class BalanceFeedback {
 public:
  // Filters the readings (gyro in deg/s as the GYR perceptor reports, acc in m/s^2) and computes the
  // corrections; non-finite readings are ignored (the filter keeps its last value).
  void update(const BalanceGains& gains, const Eigen::Vector3d& gyroDegPerSec, const Eigen::Vector3d& acc);
  void reset();

  // Adds the corrections, scaled by `weight` (the gait's envelope), to the leg joints of `targets`.
  void apply(robot::JointArray& targets, double weight) const;

  double anklePitch() const { return anklePitch_; }
  double ankleRoll() const { return ankleRoll_; }
  double hipPitch() const { return hipPitch_; }
  double hipRoll() const { return hipRoll_; }

 private:
  Eigen::Vector3d gyro_ = Eigen::Vector3d::Zero();  // rad/s, filtered
  Eigen::Vector3d acc_{0, 0, 9.81};                 // m/s^2, filtered
  double anklePitch_ = 0, ankleRoll_ = 0, hipPitch_ = 0, hipRoll_ = 0;
};

}  // namespace roost::motion
