#pragma once
// A sinusoidal gait (conf/gaits/*.xml): per joint, target = sum_k A_k sin(w_k t + theta_k) + C_k, summed
// over a step-in-place base pattern and request-driven patterns whose weights come from the walk request.
// The schema is in docs/motion.md.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "roost/robot/joints.hpp"

namespace roost::motion {

// Walk request in the robot's frame: vx forward (m/s), vy to the left (m/s), omega counter-clockwise
// (rad/s, positive turns left).
struct WalkRequest {
  double vx = 0;
  double vy = 0;
  double omega = 0;
};

struct GaitTerm {
  double amplitude = 0;  // rad
  double omega = 0;      // rad/s
  double phase = 0;      // rad
  double offset = 0;     // rad
};

struct GaitJointPattern {
  robot::JointId joint;
  std::vector<GaitTerm> terms;
};

// What weights a pattern: 1 (base), or one of the request's components as a fraction s in [-1, 1] of the
// gait's full-amplitude speed.
enum class GaitInput : std::uint8_t { kBase, kVx, kVy, kOmega };
inline constexpr std::size_t kGaitInputCount = 4;

// How s becomes the weight: s, max(s, 0), max(-s, 0) or |s|. All are continuous in s; the one-sided forms
// serve joints that move one way only (the hip yaw-pitch joints turn the feet outwards only).
enum class GaitScale : std::uint8_t { kSigned, kPositive, kNegative, kAbs };

struct GaitPattern {
  GaitInput input = GaitInput::kBase;
  GaitScale scale = GaitScale::kSigned;
  std::vector<GaitJointPattern> joints;
  int sourceLine = 0;
};

// Gyroscope / accelerometer feedback added to the gait's targets (see balance.hpp).
struct BalanceGains {
  bool enabled = false;
  double anklePitchGyro = 0;  // rad per (rad/s) of torso pitch rate
  double ankleRollGyro = 0;   // rad per (rad/s) of torso roll rate
  double hipPitchAcc = 0;     // rad per (m/s^2) of forward acceleration
  double hipRollAcc = 0;      // rad per (m/s^2) of sideways acceleration
  double maxCorrection = 0;   // rad, per joint
  double filter = 1;          // low-pass factor per cycle in (0, 1]; 1 = no filtering
};

struct Gait {
  std::string name;
  std::string source;
  double frequency = 2.0;  // Hz, of the full left-right cycle
  double ramp = 0.5;       // s for the amplitude to grow from 0 to full on start (and back on stop)
  WalkRequest maxSpeed{0.3, 0.15, 0.9};  // the request at full amplitude
  WalkRequest maxRate{0.6, 0.4, 2.0};    // the largest change of the request per second
  robot::JointArray rest{};              // targets at zero amplitude (a named posture)
  std::string restPosture = "walk_ready";
  std::uint32_t owned = 0;      // bit i = some pattern drives joint i
  std::uint32_t baseOwned = 0;  // bit i = the base pattern drives joint i (else its base is rest)
  std::vector<GaitPattern> patterns;
  BalanceGains balance;
};

// Weights of the four inputs (base = 1) for request fractions s = (sx, sy, somega), each in [-1, 1].
using GaitWeights = std::array<double, kGaitInputCount>;

double gaitWeight(GaitScale scale, double s);

// The CPG, for every owned joint: base = sum_k (A sin(w t + theta) + C) over the base pattern (or rest when
// the base pattern lacks the joint), plus weight * sum_k (...) over each request pattern; the target is
// rest + envelope * (that - rest). Joints no pattern drives get gait.rest. `s` holds the request fractions
// for vx, vy, omega.
void evaluateGait(const Gait& gait, double t, const std::array<double, 3>& s, double envelope,
                  robot::JointArray& targets);

}  // namespace roost::motion
