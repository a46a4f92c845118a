#pragma once
// Runs a Gait over time: the walk request is clamped to the gait's speeds and rate limited, the amplitude
// envelope ramps up on start and down on stop, and a change of gait cross-fades between the two patterns.

#include <cstdint>
#include <optional>

#include "roost/motion/gait.hpp"

namespace roost::motion {

struct GaitFrame {
  robot::JointArray targets{};
  std::uint32_t owned = 0;
};

class GaitGenerator {
 public:
  enum class State : std::uint8_t { kIdle, kStarting, kWalking, kStopping };

  explicit GaitGenerator(Gait gait);

  // Switches to another gait; the targets fade from the old pattern to the new one over `blendTime` s.
  void setGait(Gait gait, double blendTime);
  const Gait& gait() const { return gait_; }

  // `walk` true: start (if idle) and follow `request`; false: slow down to 0, then ramp the amplitude down
  // and become idle. dt is the time since the last step (s, clamped to [0, 0.1]).
  const GaitFrame& step(double dt, const WalkRequest& request, bool walk);
  // Idle at once, at the rest posture (for a fall, or a script that interrupts the walk).
  void reset();

  State state() const { return state_; }
  bool idle() const { return state_ == State::kIdle; }
  double envelope() const { return envelope_; }
  double time() const { return t_; }
  // The request the pattern follows now (after clamping and rate limiting), in m/s and rad/s.
  WalkRequest currentRequest() const;
  // Fractions of the gait's full speed, each in [-1, 1]: vx, vy, omega.
  const std::array<double, 3>& fractions() const { return s_; }
  const GaitFrame& frame() const { return frame_; }

 private:
  Gait gait_;
  std::optional<Gait> previous_;
  double blend_ = 1;      // 0 = all previous gait, 1 = all current
  double blendRate_ = 0;  // per second
  State state_ = State::kIdle;
  double envelope_ = 0;
  double t_ = 0;
  std::array<double, 3> s_{};
  GaitFrame frame_;
  robot::JointArray scratch_{};
};

}  // namespace roost::motion
