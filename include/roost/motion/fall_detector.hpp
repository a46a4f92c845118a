#pragma once
// Whether the robot is up, from the accelerometer alone: at rest it reads the "up" direction times 9.81 in
// the torso frame, so lying face down reads about (0, -9.81, 0) and lying on the back (0, +9.81, 0).

#include <cstdint>

#include <Eigen/Core>

namespace roost::motion {

enum class BodyState : std::uint8_t { kUpright, kTilted, kLyingFront, kLyingBack };

class FallDetector {
 public:
  // filter: low-pass factor per update in (0, 1]; lyingTime: s the robot must lie before it counts.
  explicit FallDetector(double filter = 0.2, double lyingTime = 0.3)
      : filter_(filter), lyingTime_(lyingTime) {}

  BodyState update(const Eigen::Vector3d& acc, double dt);
  void reset();

  BodyState state() const { return state_; }
  bool fallen() const { return state_ == BodyState::kLyingFront || state_ == BodyState::kLyingBack; }
  // The filtered up direction in the torso frame (unit length).
  Eigen::Vector3d up() const { return up_; }
  // How long the up direction has been more than ~70 deg from vertical (lying or not yet counted so), s.
  double lyingFor() const { return lyingFor_; }

 private:
  double filter_;
  double lyingTime_;
  Eigen::Vector3d up_{0, 0, 1};
  double lyingFor_ = 0;
  BodyState state_ = BodyState::kUpright;
};

}  // namespace roost::motion
