#pragma once
// Closed-loop corrections for the gait from the torso's gyroscope and accelerometer: the ankles react to
// the pitch and roll rates, the hips to the tilt the accelerometer sees, so the centre of mass is pushed
// back over the support. Signs (torso frame x right, y forward, z up): a positive gyro x is the torso
// tipping backwards, which a larger ankle pitch (shank leaning forward over the planted foot) answers; a
// positive gyro y is a roll to the right, answered by a larger ankle roll on both legs (legs lean left).
// Leaning forward makes acc y negative (-9.81 sin(lean)), answered by less hip pitch; leaning right makes
// acc x negative, answered by a negative hip roll on both legs.

#include <cstdint>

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

// Holds the torso at a given forward lean while the feet are planted (the end of a get-up, the stance it
// settles in): the torso's pitch is estimated from the gyroscope, integrated, and the accelerometer's
// gravity direction, which pulls the integral back (a complementary filter: the accelerometer alone is
// fooled by the body's own accelerations, the gyro alone drifts). The ankles then get
// `-p * (pitch - lean) + d * gyro.x` (a torso too far forward gets less ankle pitch, which tips the shanks
// and the body back over the feet; see the signs above), the hips `-hip * (pitch - lean)`.
struct StanceGains {
  double p = 0.35;  // deg of ankle pitch per deg of lean error
  double d = 0.1;   // deg of ankle pitch per deg/s of pitch rate
  // The hips get -hip * (pitch - lean): with the shipped -0.5 they flex when the torso is too far
  // forward and stretch when it is too far back (measured: this sign holds more get-ups than none or
  // the opposite one, docs/motion.md).
  double hip = -0.5;
  double max = 20;  // deg, clamp of the correction
};

class StanceBalance {
 public:
  // Every cycle, whatever runs: the estimate must be settled when a line that uses it starts.
  void update(const Eigen::Vector3d& gyroDegPerSec, const Eigen::Vector3d& acc, double dt);
  void reset();

  double pitch() const { return pitch_; }          // rad, forward lean of the torso (negative: backwards)
  double roll() const { return roll_; }            // rad, lean to the right
  double pitchRate() const { return pitchRate_; }  // rad/s, forward
  Eigen::Vector3d gyro() const { return gyro_; }   // rad/s, the last finite reading

  // The ankle pitch correction (rad) that holds `lean` (rad).
  double anklePitch(const StanceGains& g, double lean) const;
  // Adds it (and the hip's share) to both legs' pitch joints of `targets` whose bit is set in `joints`.
  void apply(const StanceGains& g, double lean, robot::JointArray& targets, std::uint32_t joints) const;

 private:
  bool initialised_ = false;
  double pitch_ = 0, roll_ = 0, pitchRate_ = 0;
  Eigen::Vector3d gyro_ = Eigen::Vector3d::Zero();
};

}  // namespace roost::motion
