#include "roost/motion/balance.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace roost::motion {

void BalanceFeedback::update(const BalanceGains& g, const Eigen::Vector3d& gyroDegPerSec,
                             const Eigen::Vector3d& acc) {
  if (gyroDegPerSec.allFinite()) gyro_ += g.filter * (gyroDegPerSec * (robot::kPi / 180.0) - gyro_);
  if (acc.allFinite()) acc_ += g.filter * (acc - acc_);
  const double m = g.maxCorrection;
  anklePitch_ = std::clamp(g.anklePitchGyro * gyro_.x(), -m, m);
  ankleRoll_ = std::clamp(g.ankleRollGyro * gyro_.y(), -m, m);
  hipPitch_ = std::clamp(g.hipPitchAcc * acc_.y(), -m, m);
  hipRoll_ = std::clamp(g.hipRollAcc * acc_.x(), -m, m);
}

void BalanceFeedback::reset() {
  gyro_.setZero();
  acc_ = {0, 0, 9.81};
  anklePitch_ = ankleRoll_ = hipPitch_ = hipRoll_ = 0;
}

void BalanceFeedback::apply(robot::JointArray& targets, double weight) const {
  using robot::index;
  using robot::JointId;
  for (auto [hip2, hip3, ankle5, ankle6] :
       {std::array{JointId::kLLeg2, JointId::kLLeg3, JointId::kLLeg5, JointId::kLLeg6},
        std::array{JointId::kRLeg2, JointId::kRLeg3, JointId::kRLeg5, JointId::kRLeg6}}) {
    targets[index(hip2)] += weight * hipRoll_;
    targets[index(hip3)] += weight * hipPitch_;
    targets[index(ankle5)] += weight * anklePitch_;
    targets[index(ankle6)] += weight * ankleRoll_;
  }
}

namespace {
constexpr double kStanceAccWeight = 0.05;  // per update: how fast the accelerometer pulls the estimate
}  // namespace

void StanceBalance::update(const Eigen::Vector3d& gyroDegPerSec, const Eigen::Vector3d& acc, double dt) {
  if (!std::isfinite(dt) || dt < 0) dt = 0;
  if (gyroDegPerSec.allFinite()) gyro_ = gyroDegPerSec * (robot::kPi / 180.0);
  // Torso frame x right, y forward, z up: leaning forward tips the measured "up" towards -y; a positive
  // gyro x tips the torso backwards, a positive gyro y rolls it to the right.
  pitchRate_ = -gyro_.x();
  pitch_ += dt * pitchRate_;
  roll_ += dt * gyro_.y();
  if (acc.allFinite() && acc.norm() > 1.0) {
    const double pitchAcc = std::atan2(-acc.y(), acc.z());
    const double rollAcc = std::atan2(-acc.x(), acc.z());
    const double w = initialised_ ? kStanceAccWeight : 1.0;
    pitch_ += w * (pitchAcc - pitch_);
    roll_ += w * (rollAcc - roll_);
    initialised_ = true;
  }
}

void StanceBalance::reset() {
  *this = StanceBalance{};
}

double StanceBalance::anklePitch(const StanceGains& g, double lean) const {
  const double m = robot::degToRad(g.max);
  return std::clamp(-g.p * (pitch_ - lean) - g.d * pitchRate_, -m, m);
}

void StanceBalance::apply(const StanceGains& g, double lean, robot::JointArray& targets,
                          std::uint32_t joints) const {
  const double c = anklePitch(g, lean);
  const double m = robot::degToRad(g.max);
  const double h = std::clamp(-g.hip * (pitch_ - lean), -m, m);
  for (auto [hip, ankle] : {std::pair{robot::JointId::kLLeg3, robot::JointId::kLLeg5},
                            std::pair{robot::JointId::kRLeg3, robot::JointId::kRLeg5}}) {
    if (joints & (1u << robot::index(ankle))) targets[robot::index(ankle)] += c;
    if (joints & (1u << robot::index(hip))) targets[robot::index(hip)] += h;
  }
}

}  // namespace roost::motion
