#include "roost/motion/balance.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace roost::motion
