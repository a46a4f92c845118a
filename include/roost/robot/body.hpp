#pragma once
// The Nao's body parts as rcssserver3d builds them (nao_hetero.rsg, naoarm.rsg, naoleg.rsg,
// naoneckhead.rsg): mass, collider, position at the zero pose, and the hinge that connects each part to
// its parent. One model per robot type; the agent's kinematics and the simulator's ODE bodies both come
// from it.
//
// Every vector here is in the torso frame (x right, y forward, z up, origin at the torso centre) with all
// joints at 0, the pose in which the Nao stands straight with its arms pointing forward.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include <Eigen/Core>

#include "roost/robot/joints.hpp"
#include "roost/robot/robot_type.hpp"

namespace roost::robot {

// Every part except the torso hangs off exactly one hinge; the order is parent before child.
enum class BodyPartId : std::uint8_t {
  kTorso,
  kNeck,
  kHead,
  kLShoulder,
  kLUpperArm,
  kLElbow,
  kLLowerArm,
  kRShoulder,
  kRUpperArm,
  kRElbow,
  kRLowerArm,
  kLHip1,
  kLHip2,
  kLThigh,
  kLShank,
  kLAnkle,
  kLFoot,
  kRHip1,
  kRHip2,
  kRThigh,
  kRShank,
  kRAnkle,
  kRFoot,
  kLToe,  // type 4 only: the front of the foot, on the toe joint lj7
  kRToe,
};

inline constexpr std::size_t kBodyPartCount = 23;     // the parts every type has (torso to rfoot)
inline constexpr std::size_t kMaxBodyPartCount = 25;  // with the toes of type 4

constexpr std::size_t index(BodyPartId id) {
  return static_cast<std::size_t>(id);
}
constexpr BodyPartId bodyPartAt(std::size_t i) {
  return static_cast<BodyPartId>(i);
}

enum class ShapeKind : std::uint8_t { kBox, kSphere, kCapsule };

// Box: full extents in size (x, y, z). Sphere: radius. Capsule: radius and cylinder length along local z.
struct Shape {
  ShapeKind kind = ShapeKind::kSphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double radius = 0;
  double length = 0;
};

struct HingeSpec {
  JointId id;
  Eigen::Vector3d anchor;     // torso frame, zero pose
  Eigen::Vector3d axis;       // unit, torso frame, zero pose; a positive angle turns the child about it
  double minAngle, maxAngle;  // rad
  double maxSpeed;            // rad/s
};

struct BodyPart {
  BodyPartId id;
  std::string_view name;             // rcssserver3d's node name, e.g. "lthigh"
  std::optional<BodyPartId> parent;  // none for the torso
  double mass;                       // kg
  Shape shape;                       // for the mass distribution; also the collider when collides
  bool collides;                     // shoulders, elbows, hips and ankles have mass but no collider
  Eigen::Vector3d position;          // centre, torso frame, zero pose
  std::optional<HingeSpec> joint;    // the hinge to the parent; none for the torso
};

class BodyModel {
 public:
  // The body of robot type 0-4; throws std::invalid_argument for another type.
  static const BodyModel& forType(int type);

  int type() const { return params_.type; }
  const RobotTypeParams& params() const { return params_; }
  // The parts every type has; the toes of type 4 come separately, so that code written for 23 parts keeps
  // working unchanged for every type.
  const std::array<BodyPart, kBodyPartCount>& parts() const { return parts_; }
  // The toe parts (kLToe, kRToe) of type 4, after their feet; empty for the other types.
  std::span<const BodyPart> toes() const { return {toes_.data(), params_.useToe ? toes_.size() : 0}; }
  bool hasPart(BodyPartId id) const { return index(id) < kBodyPartCount || params_.useToe; }
  // A part of this type (std::out_of_range for a toe of a type without toes).
  const BodyPart& part(BodyPartId id) const;

  // The part a joint moves, and the hinge itself; nullopt for a joint this type lacks (the toes).
  std::optional<BodyPartId> partOfJoint(JointId id) const;
  const HingeSpec* hinge(JointId id) const;

  // The nearest ancestor that has a collider: the parts that are neighbours and never collide.
  std::optional<BodyPartId> collisionParent(BodyPartId id) const;

  double totalMass() const { return totalMass_; }
  std::size_t jointCount() const { return jointCountForType(params_.type); }

  // The soles are half the foot box height below the foot centres.
  double footHeight() const { return part(BodyPartId::kLFoot).shape.size.z(); }

 private:
  explicit BodyModel(const RobotTypeParams& params);

  RobotTypeParams params_;
  std::array<BodyPart, kBodyPartCount> parts_;
  std::array<BodyPart, 2> toes_{};
  std::array<std::optional<BodyPartId>, kMaxJointCount> partOfJoint_{};
  double totalMass_ = 0;
};

// rcssserver3d's name of a part ("torso", "lupperarm", ...) and its lookup.
std::string_view bodyPartName(BodyPartId id);
std::optional<BodyPartId> bodyPartByName(std::string_view name);

}  // namespace roost::robot
