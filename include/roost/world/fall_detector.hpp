#pragma once
// Fall detection from the torso's up vector (the orientation filter's estimate, which follows the gyro at
// once and is not fooled by the accelerometer spikes of walking). "Falling" is an early warning when the tilt
// is large and still growing; "fallen" needs the tilt past the lying angle for a few cycles, and clears with
// hysteresis once the robot is upright again.

#include <Eigen/Core>

namespace roost::world {

enum class FallState { kUpright, kFalling, kFallen };
enum class FallDirection { kNone, kFront, kBack, kLeft, kRight };

class FallDetector {
 public:
  struct Params {
    double fallingTiltDeg = 35;  // tilt that, while still growing, means falling
    double fallingRateDegPerSec = 40;
    double fallenTiltDeg = 60;  // tilt that means lying once held for confirmCycles
    int confirmCycles = 2;
    double uprightTiltDeg = 30;  // below this for uprightCycles: standing again
    int uprightCycles = 5;
  };

  FallDetector() : FallDetector(Params{}) {}
  explicit FallDetector(Params params) : params_(params) {}

  // upInTorso: world up in the torso frame (x right, y forward, z up), unit length.
  void update(const Eigen::Vector3d& upInTorso, double dt);
  void reset();

  FallState state() const { return state_; }
  bool fallen() const { return state_ == FallState::kFallen; }
  // Which side faces the ground (while falling or fallen).
  FallDirection direction() const { return direction_; }
  double tiltDeg() const { return tiltDeg_; }

 private:
  static FallDirection directionOf(const Eigen::Vector3d& up);

  Params params_;
  FallState state_ = FallState::kUpright;
  FallDirection direction_ = FallDirection::kNone;
  double tiltDeg_ = 0;
  int overCount_ = 0, underCount_ = 0;
};

}  // namespace roost::world
