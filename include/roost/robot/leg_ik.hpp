#pragma once
// Leg inverse kinematics on Eigen: the six leg angles (lj1 hip yaw-pitch, lj2 hip roll, lj3 hip pitch,
// lj4 knee, lj5 ankle pitch, lj6 ankle roll) that put a sole at a pose relative to the torso. It inverts
// this module's own forward kinematics (Kinematics::sole), including the Nao's coupled hip yaw-pitch joint
// (an axis at 45 deg between x and z) and the small offsets of the knee and ankle anchors, by damped
// least squares (Levenberg-Marquardt) from an analytic first guess, inside the joint stops.

#include <array>

#include <Eigen/Geometry>

#include "roost/robot/body.hpp"
#include "roost/robot/joints.hpp"
#include "roost/robot/kinematics.hpp"

namespace roost::robot {

using LegAngles = std::array<double, 6>;  // lj1..lj6 of one leg, rad

struct LegIkResult {
  LegAngles angles{};
  bool reached = false;         // within the tolerances below
  double positionError = 0;     // m, |target - FK(angles)|
  double orientationError = 0;  // rad
  int iterations = 0;
};

class LegIk {
 public:
  static constexpr double kPositionTolerance = 1e-4;     // m
  static constexpr double kOrientationTolerance = 1e-3;  // rad

  explicit LegIk(const BodyModel& model);

  // `sole` as Kinematics::sole gives it (centre of the sole, foot orientation, torso frame). When the pose
  // is out of reach the result is the closest pose found inside the stops, with reached = false.
  // `seed` (e.g. last cycle's angles) speeds the search up and picks the nearby solution.
  LegIkResult solve(Foot foot, const Eigen::Isometry3d& sole, const LegAngles* seed = nullptr) const;

  // The sole pose for the given leg angles (the leg part of Kinematics::forward + sole, much cheaper).
  Eigen::Isometry3d sole(Foot foot, const LegAngles& angles) const;

  static std::array<JointId, 6> legJoints(Foot foot);
  static LegAngles fromJoints(Foot foot, const JointArray& angles);
  static void toJoints(Foot foot, const LegAngles& leg, JointArray& angles);

 private:
  struct Chain {
    std::array<Eigen::Vector3d, 6> anchor;
    std::array<Eigen::Vector3d, 6> axis;
    std::array<double, 6> lo, hi;
    Eigen::Vector3d soleAtZero;  // sole centre at the zero pose
  };

  LegIkResult refine(const Chain& c, const Eigen::Isometry3d& target, LegAngles q) const;
  // lj1 given; lj2-lj6 from the hip-ankle geometry (ignoring the small anchor offsets).
  LegAngles guess(const Chain& c, double hipYawPitch, const Eigen::Isometry3d& target) const;

  std::array<Chain, 2> chains_;
};

}  // namespace roost::robot
