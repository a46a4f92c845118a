#include "roost/motion/posture.hpp"

#include <tuple>

namespace roost::motion {

namespace {

using robot::degToRad;
using robot::index;
using robot::JointArray;
using robot::JointId;

JointArray legsBent(double hipPitchDeg) {
  JointArray a{};
  // Arms down and a little forward: aj1 = -90 would point the arm straight down, where the lower arms
  // touch the thighs (a self-collision foul in rcssserver3d, seen in roost-server's simulation); -80 with
  // aj2 abducting 15 deg (left +, right -) keeps them clear of the thighs and the torso.
  a[index(JointId::kLArm1)] = degToRad(-80);
  a[index(JointId::kRArm1)] = degToRad(-80);
  a[index(JointId::kLArm2)] = degToRad(15);
  a[index(JointId::kRArm2)] = degToRad(-15);
  // hip + knee + ankle pitch = 0 keeps the foot parallel to the torso.
  for (auto [hip, knee, ankle] : {std::tuple{JointId::kLLeg3, JointId::kLLeg4, JointId::kLLeg5},
                                  std::tuple{JointId::kRLeg3, JointId::kRLeg4, JointId::kRLeg5}}) {
    a[index(hip)] = degToRad(hipPitchDeg);
    a[index(knee)] = degToRad(-2 * hipPitchDeg);
    a[index(ankle)] = degToRad(hipPitchDeg);
  }
  return a;
}

}  // namespace

const JointArray& standPosture() {
  static const JointArray kStand = legsBent(25);
  return kStand;
}

const JointArray& walkReadyPosture() {
  static const JointArray kReady = legsBent(35);
  return kReady;
}

const JointArray& zeroPosture() {
  static const JointArray kZero{};
  return kZero;
}

std::optional<JointArray> postureByName(std::string_view name) {
  if (name == "stand") return standPosture();
  if (name == "walk_ready") return walkReadyPosture();
  if (name == "zero") return zeroPosture();
  return std::nullopt;
}

std::vector<std::string_view> postureNames() {
  return {"stand", "walk_ready", "zero"};
}

}  // namespace roost::motion
