#include "roost/motion/gait_generator.hpp"

#include <algorithm>
#include <cmath>

namespace roost::motion {

namespace {

// The request is only followed once the amplitude is full, and the amplitude only falls once the request
// has slowed to this fraction of full speed: a start and a stop are made in place.
constexpr double kStopFraction = 0.05;

double smoothstep(double e) {
  return e * e * (3 - 2 * e);
}

double finiteOr0(double v) {
  return std::isfinite(v) ? v : 0.0;
}

}  // namespace

GaitGenerator::GaitGenerator(Gait gait) : gait_(std::move(gait)) {
  frame_.targets = gait_.rest;
  frame_.owned = gait_.owned;
}

void GaitGenerator::setGait(Gait gait, double blendTime) {
  if (state_ == State::kIdle || !(blendTime > 0)) {
    gait_ = std::move(gait);
    previous_.reset();
    blend_ = 1;
    return;
  }
  previous_ = std::move(gait_);
  gait_ = std::move(gait);
  blend_ = 0;
  blendRate_ = 1.0 / blendTime;
}

void GaitGenerator::reset() {
  state_ = State::kIdle;
  envelope_ = 0;
  t_ = 0;
  s_ = {};
  previous_.reset();
  blend_ = 1;
  frame_.targets = gait_.rest;
  frame_.owned = gait_.owned;
}

WalkRequest GaitGenerator::currentRequest() const {
  return {s_[0] * gait_.maxSpeed.vx, s_[1] * gait_.maxSpeed.vy, s_[2] * gait_.maxSpeed.omega};
}

const GaitFrame& GaitGenerator::step(double dt, const WalkRequest& request, bool walk) {
  dt = std::clamp(finiteOr0(dt), 0.0, 0.1);
  const double rampRate = gait_.ramp > 0 ? 1.0 / gait_.ramp : 1e9;

  if (walk && (state_ == State::kIdle || state_ == State::kStopping)) {
    if (state_ == State::kIdle) t_ = 0;
    state_ = State::kStarting;
  } else if (!walk && (state_ == State::kStarting || state_ == State::kWalking)) {
    state_ = State::kStopping;
  }

  // Request fractions: clamped, then rate limited towards the goal.
  const std::array<double, 3> maxSpeed{gait_.maxSpeed.vx, gait_.maxSpeed.vy, gait_.maxSpeed.omega};
  const std::array<double, 3> maxRate{gait_.maxRate.vx, gait_.maxRate.vy, gait_.maxRate.omega};
  const std::array<double, 3> wanted{finiteOr0(request.vx), finiteOr0(request.vy), finiteOr0(request.omega)};
  const bool follow = state_ == State::kWalking;
  bool slow = true;
  for (int i = 0; i < 3; ++i) {
    const double goal = follow ? std::clamp(wanted[i] / maxSpeed[i], -1.0, 1.0) : 0.0;
    const double step = maxRate[i] / maxSpeed[i] * dt;
    s_[i] += std::clamp(goal - s_[i], -step, step);
    slow = slow && std::abs(s_[i]) <= kStopFraction;
  }

  switch (state_) {
    case State::kStarting:
      envelope_ = std::min(1.0, envelope_ + rampRate * dt);
      if (envelope_ >= 1.0) state_ = State::kWalking;
      break;
    case State::kStopping:
      if (slow) envelope_ = std::max(0.0, envelope_ - rampRate * dt);
      if (envelope_ <= 0.0 && slow) {
        state_ = State::kIdle;
        s_ = {};
      }
      break;
    case State::kWalking:
    case State::kIdle:
      break;
  }
  if (state_ != State::kIdle) t_ += dt;

  const double e = smoothstep(envelope_);
  evaluateGait(gait_, t_, s_, e, frame_.targets);
  frame_.owned = gait_.owned;
  if (previous_) {
    blend_ = std::min(1.0, blend_ + blendRate_ * dt);
    evaluateGait(*previous_, t_, s_, e, scratch_);
    const double b = smoothstep(blend_);
    for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
      frame_.targets[i] = b * frame_.targets[i] + (1 - b) * scratch_[i];
    }
    frame_.owned |= previous_->owned;
    if (blend_ >= 1.0) previous_.reset();
  }
  return frame_;
}

}  // namespace roost::motion
