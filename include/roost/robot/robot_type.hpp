#pragma once
// The heterogeneous Nao types 0-4 of rcssserver3d (nao_hetero.rsg, naorobottypes.rb) as the few parameters
// in which they differ from type 0. Everything else about the body is the same for every type.

#include <array>
#include <cstddef>

#include "roost/robot/joints.hpp"

namespace roost::robot {

inline constexpr int kRobotTypeCount = 5;

struct RobotTypeParams {
  int type = 0;
  double hip1RelTorsoX = 0.055;           // half the hip width (type 3 wider)
  double thighRelHip2Z = -0.04;           // longer legs: thigh lower below the hip (types 1, 3)
  double ankleRelShankZ = -0.055;         // longer legs: ankle lower below the shank (types 1, 3)
  double elbowRelUpperArmY = 0.07;        // longer arms (types 1, 3)
  double lj5MaxSpeed = kDefaultMaxSpeed;  // rad/s, ankle pitch (type 2 faster)
  double lj6MaxSpeed = kDefaultMaxSpeed;  // rad/s, ankle roll (type 2 slower)
  bool useToe = false;                    // type 4: toe joints lj7
  double toeLength = 0.0;
};

inline constexpr std::array<RobotTypeParams, kRobotTypeCount> kRobotTypes{{
    {0, 0.055, -0.04, -0.055, 0.07, kDefaultMaxSpeed, kDefaultMaxSpeed, false, 0.0},
    {1, 0.055, -0.05832, -0.07332, 0.10664, kDefaultMaxSpeed, kDefaultMaxSpeed, false, 0.0},
    {2, 0.055, -0.04, -0.055, 0.07, 8.80667, 3.47234, false, 0.0},
    {3, 0.072954143, -0.067868424, -0.082868424, 0.125736848, kDefaultMaxSpeed, kDefaultMaxSpeed, false, 0.0},
    {4, 0.055, -0.04, -0.055, 0.07, kDefaultMaxSpeed, kDefaultMaxSpeed, true, 0.035517656},
}};

constexpr bool isValidRobotType(int type) {
  return type >= 0 && type < kRobotTypeCount;
}

// The parameters of a type; throws std::invalid_argument for a type outside 0-4.
const RobotTypeParams& robotType(int type);

}  // namespace roost::robot
