#pragma once
// The Nao's hinge joints as rcssserver3d 0.7.3 models them (nao.rsg, naoarm.rsg, naoleg.rsg,
// naoneckhead.rsg): the one table that the agent, the server and the trainer all use.
//
// Frames: x right, y forward, z up (rcssserver3d's robot-local convention). Angles in the protocol are
// degrees; everything in this table is in radians except where the name says Deg.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include <Eigen/Core>

namespace roost::robot {

// Order: head, left arm, right arm, left leg, right leg, then the toes of robot type 4.
enum class JointId : std::uint8_t {
  kHead1, kHead2,
  kLArm1, kLArm2, kLArm3, kLArm4,
  kRArm1, kRArm2, kRArm3, kRArm4,
  kLLeg1, kLLeg2, kLLeg3, kLLeg4, kLLeg5, kLLeg6,
  kRLeg1, kRLeg2, kRLeg3, kRLeg4, kRLeg5, kRLeg6,
  kLLeg7, kRLeg7,
};

inline constexpr std::size_t kHingeCount = 22;     // every robot type
inline constexpr std::size_t kMaxJointCount = 24;  // type 4 adds the toes

constexpr std::size_t index(JointId id) { return static_cast<std::size_t>(id); }
constexpr JointId jointAt(std::size_t i) { return static_cast<JointId>(i); }

inline constexpr double kPi = 3.14159265358979323846;
constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

// 351.77 deg/s, the hinge speed limit of every joint unless a robot type says otherwise.
inline constexpr double kDefaultMaxSpeed = degToRad(351.77);

struct JointSpec {
  JointId id;
  std::string_view perceptor;  // name in (HJ (n ...)), e.g. "llj3"
  std::string_view effector;   // name of the velocity effector, e.g. "lle3"
  double axisX, axisY, axisZ;  // rotation axis in the torso frame at the zero pose
  double minDeg, maxDeg;       // joint stops
  double maxSpeed;             // rad/s

  Eigen::Vector3d axis() const { return {axisX, axisY, axisZ}; }
  double minAngle() const { return degToRad(minDeg); }
  double maxAngle() const { return degToRad(maxDeg); }
};

inline constexpr double kS = 0.70710678118654752440;  // sqrt(1/2), the hip yaw-pitch axes

inline constexpr std::array<JointSpec, kMaxJointCount> kJoints{{
    {JointId::kHead1, "hj1", "he1", 0, 0, 1, -120, 120, kDefaultMaxSpeed},
    {JointId::kHead2, "hj2", "he2", 1, 0, 0, -45, 45, kDefaultMaxSpeed},
    {JointId::kLArm1, "laj1", "lae1", 1, 0, 0, -120, 120, kDefaultMaxSpeed},
    {JointId::kLArm2, "laj2", "lae2", 0, 0, 1, -1, 95, kDefaultMaxSpeed},
    {JointId::kLArm3, "laj3", "lae3", 0, 1, 0, -120, 120, kDefaultMaxSpeed},
    {JointId::kLArm4, "laj4", "lae4", 0, 0, 1, -90, 1, kDefaultMaxSpeed},
    {JointId::kRArm1, "raj1", "rae1", 1, 0, 0, -120, 120, kDefaultMaxSpeed},
    {JointId::kRArm2, "raj2", "rae2", 0, 0, 1, -95, 1, kDefaultMaxSpeed},
    {JointId::kRArm3, "raj3", "rae3", 0, 1, 0, -120, 120, kDefaultMaxSpeed},
    {JointId::kRArm4, "raj4", "rae4", 0, 0, 1, -1, 90, kDefaultMaxSpeed},
    {JointId::kLLeg1, "llj1", "lle1", -kS, 0, -kS, -90, 1, kDefaultMaxSpeed},
    {JointId::kLLeg2, "llj2", "lle2", 0, 1, 0, -25, 45, kDefaultMaxSpeed},
    {JointId::kLLeg3, "llj3", "lle3", 1, 0, 0, -25, 100, kDefaultMaxSpeed},
    {JointId::kLLeg4, "llj4", "lle4", 1, 0, 0, -130, 1, kDefaultMaxSpeed},
    {JointId::kLLeg5, "llj5", "lle5", 1, 0, 0, -45, 75, kDefaultMaxSpeed},
    {JointId::kLLeg6, "llj6", "lle6", 0, 1, 0, -45, 25, kDefaultMaxSpeed},
    {JointId::kRLeg1, "rlj1", "rle1", -kS, 0, kS, -90, 1, kDefaultMaxSpeed},
    {JointId::kRLeg2, "rlj2", "rle2", 0, 1, 0, -45, 25, kDefaultMaxSpeed},
    {JointId::kRLeg3, "rlj3", "rle3", 1, 0, 0, -25, 100, kDefaultMaxSpeed},
    {JointId::kRLeg4, "rlj4", "rle4", 1, 0, 0, -130, 1, kDefaultMaxSpeed},
    {JointId::kRLeg5, "rlj5", "rle5", 1, 0, 0, -45, 75, kDefaultMaxSpeed},
    {JointId::kRLeg6, "rlj6", "rle6", 0, 1, 0, -25, 45, kDefaultMaxSpeed},
    {JointId::kLLeg7, "llj7", "lle7", 1, 0, 0, -1, 70, kDefaultMaxSpeed},
    {JointId::kRLeg7, "rlj7", "rle7", 1, 0, 0, -1, 70, kDefaultMaxSpeed},
}};

constexpr const JointSpec& joint(JointId id) { return kJoints[index(id)]; }

// Lookups by protocol name; nullopt for a name that is not a Nao joint.
std::optional<JointId> jointByPerceptor(std::string_view name);
std::optional<JointId> jointByEffector(std::string_view name);

// The left/right counterpart of a joint (a head joint is its own mirror), and the sign by which an angle
// is multiplied when a left-side posture is mirrored onto the right side.
JointId mirrorJoint(JointId id);
double mirrorSign(JointId id);

// Number of hinges a robot type has (22, or 24 for type 4).
constexpr std::size_t jointCountForType(int robotType) { return robotType == 4 ? kMaxJointCount : kHingeCount; }

// Joint angles or velocities indexed by JointId, in radians (or rad/s).
using JointArray = std::array<double, kMaxJointCount>;

}  // namespace roost::robot
