#include "roost/robot/body.hpp"

#include <stdexcept>
#include <string>

namespace roost::robot {

namespace {

using Eigen::Vector3d;

constexpr std::array<std::string_view, kMaxBodyPartCount> kPartNames{
    "torso",     "neck",      "head",   "lshoulder", "lupperarm", "lelbow", "llowerarm",
    "rshoulder", "rupperarm", "relbow", "rlowerarm", "lhip1",     "lhip2",  "lthigh",
    "lshank",    "lankle",    "lfoot",  "rhip1",     "rhip2",     "rthigh", "rshank",
    "rankle",    "rfoot",     "ltoe",   "rtoe",
};

constexpr double kFootLength = 0.16, kFootMass = 0.2;

Shape box(double x, double y, double z) {
  return {ShapeKind::kBox, {x, y, z}, 0, 0};
}
Shape sphere(double r) {
  return {ShapeKind::kSphere, Vector3d::Zero(), r, 0};
}
Shape capsule(double r, double length) {
  return {ShapeKind::kCapsule, Vector3d::Zero(), r, length};
}

// Parts without a collider still need an inertia; rcssserver3d gives them a small sphere.
const Shape kMassPoint = sphere(0.01);

HingeSpec makeHinge(JointId id, const Vector3d& anchor, const RobotTypeParams& params) {
  const JointSpec& spec = joint(id);
  double speed = spec.maxSpeed;
  if (id == JointId::kLLeg5 || id == JointId::kRLeg5) speed = params.lj5MaxSpeed;
  if (id == JointId::kLLeg6 || id == JointId::kRLeg6) speed = params.lj6MaxSpeed;
  return {id, anchor, spec.axis().normalized(), spec.minAngle(), spec.maxAngle(), speed};
}

}  // namespace

BodyModel::BodyModel(const RobotTypeParams& params) : params_(params) {
  const auto& p = params;
  auto set = [this](BodyPartId id, std::optional<BodyPartId> parent, double mass, Shape shape, bool collides,
                    const Vector3d& position, std::optional<HingeSpec> joint) {
    BodyPart& part = index(id) < kBodyPartCount ? parts_[index(id)] : toes_[index(id) - kBodyPartCount];
    part = {id, kPartNames[index(id)], parent, mass, shape, collides, position, joint};
    if (joint) partOfJoint_[robot::index(joint->id)] = id;
  };
  using B = BodyPartId;
  using J = JointId;

  const Vector3d neck(0, 0, 0.09);
  const Vector3d head = neck + Vector3d(0, 0, 0.065);
  set(B::kTorso, std::nullopt, 1.2171, box(0.1, 0.1, 0.18), true, Vector3d::Zero(), std::nullopt);
  set(B::kNeck, B::kTorso, 0.05, capsule(0.015, 0.08), true, neck, makeHinge(J::kHead1, neck, p));
  set(B::kHead, B::kNeck, 0.35, sphere(0.065), true, head,
      makeHinge(J::kHead2, head + Vector3d(0, 0, -0.005), p));

  // Arms: s = -1 on the left (x points right), +1 on the right.
  struct ArmIds {
    double s;
    B shoulder, upper, elbow, lower;
    J j1, j2, j3, j4;
  };
  for (const ArmIds& a : {ArmIds{-1, B::kLShoulder, B::kLUpperArm, B::kLElbow, B::kLLowerArm, J::kLArm1,
                                 J::kLArm2, J::kLArm3, J::kLArm4},
                          ArmIds{1, B::kRShoulder, B::kRUpperArm, B::kRElbow, B::kRLowerArm, J::kRArm1,
                                 J::kRArm2, J::kRArm3, J::kRArm4}}) {
    const Vector3d shoulder(a.s * 0.098, 0, 0.075);
    const Vector3d upper = shoulder + Vector3d(a.s * 0.01, 0.02, 0);
    const Vector3d elbow = upper + Vector3d(-a.s * 0.01, p.elbowRelUpperArmY, 0.009);
    const Vector3d lower = elbow + Vector3d(0, 0.05, 0);
    set(a.shoulder, B::kTorso, 0.07, kMassPoint, false, shoulder, makeHinge(a.j1, shoulder, p));
    set(a.upper, a.shoulder, 0.15, box(0.07, 0.08, 0.06), true, upper, makeHinge(a.j2, shoulder, p));
    set(a.elbow, a.upper, 0.035, kMassPoint, false, elbow, makeHinge(a.j3, elbow, p));
    set(a.lower, a.elbow, 0.2, box(0.05, 0.11, 0.05), true, lower, makeHinge(a.j4, elbow, p));
  }

  struct LegIds {
    double s;
    B hip1, hip2, thigh, shank, ankle, foot, toe;
    J j1, j2, j3, j4, j5, j6, j7;
  };
  for (const LegIds& l :
       {LegIds{-1, B::kLHip1, B::kLHip2, B::kLThigh, B::kLShank, B::kLAnkle, B::kLFoot, B::kLToe, J::kLLeg1,
               J::kLLeg2, J::kLLeg3, J::kLLeg4, J::kLLeg5, J::kLLeg6, J::kLLeg7},
        LegIds{1, B::kRHip1, B::kRHip2, B::kRThigh, B::kRShank, B::kRAnkle, B::kRFoot, B::kRToe, J::kRLeg1,
               J::kRLeg2, J::kRLeg3, J::kRLeg4, J::kRLeg5, J::kRLeg6, J::kRLeg7}}) {
    const Vector3d hip(l.s * p.hip1RelTorsoX, -0.01, -0.115);
    const Vector3d thigh = hip + Vector3d(0, 0.01, p.thighRelHip2Z);
    const Vector3d shank = thigh + Vector3d(0, 0.005, -0.125);
    const Vector3d ankle = shank + Vector3d(0, -0.01, p.ankleRelShankZ);
    const Vector3d foot = ankle + Vector3d(0, 0.03, -0.04);
    set(l.hip1, B::kTorso, 0.09, kMassPoint, false, hip, makeHinge(l.j1, hip, p));
    set(l.hip2, l.hip1, 0.125, kMassPoint, false, hip, makeHinge(l.j2, hip, p));
    set(l.thigh, l.hip2, 0.275, box(0.07, 0.07, 0.14), true, thigh, makeHinge(l.j3, hip, p));
    set(l.shank, l.thigh, 0.225, box(0.08, 0.07, 0.11), true, shank,
        makeHinge(l.j4, shank + Vector3d(0, -0.01, 0.045), p));
    set(l.ankle, l.shank, 0.125, kMassPoint, false, ankle, makeHinge(l.j5, ankle, p));
    const HingeSpec footRoll = makeHinge(l.j6, ankle + Vector3d(0, 0, -0.005), p);
    if (!p.useToe) {
      set(l.foot, l.ankle, kFootMass, box(0.08, kFootLength, 0.02), true, foot, footRoll);
      continue;
    }
    // Type 4: the front toeLength of the foot box is the toe, on a hinge about x at the seam (at the height
    // of the foot's centre). The heel part keeps the foot's back edge; the mass is split by length.
    const double t = p.toeLength;
    const double heelMass = kFootMass * (kFootLength - t) / kFootLength;
    set(l.foot, l.ankle, heelMass, box(0.08, kFootLength - t, 0.02), true, foot + Vector3d(0, -t / 2, 0),
        footRoll);
    const Vector3d seam = foot + Vector3d(0, kFootLength / 2 - t, 0);
    set(l.toe, l.foot, kFootMass - heelMass, box(0.08, t, 0.02), true, seam + Vector3d(0, t / 2, 0),
        makeHinge(l.j7, seam, p));
  }

  for (const BodyPart& part : parts_)
    totalMass_ += part.mass;
  for (const BodyPart& part : toes())
    totalMass_ += part.mass;
}

const BodyPart& BodyModel::part(BodyPartId id) const {
  if (index(id) < kBodyPartCount) return parts_[index(id)];
  if (!params_.useToe || index(id) >= kMaxBodyPartCount)
    throw std::out_of_range("robot type " + std::to_string(params_.type) + " has no part " +
                            std::string(bodyPartName(id)));
  return toes_[index(id) - kBodyPartCount];
}

const BodyModel& BodyModel::forType(int type) {
  static const std::array<BodyModel, kRobotTypeCount> models{
      BodyModel(kRobotTypes[0]), BodyModel(kRobotTypes[1]), BodyModel(kRobotTypes[2]),
      BodyModel(kRobotTypes[3]), BodyModel(kRobotTypes[4]),
  };
  return models[static_cast<std::size_t>(robotType(type).type)];
}

std::optional<BodyPartId> BodyModel::partOfJoint(JointId id) const {
  return partOfJoint_[robot::index(id)];
}

const HingeSpec* BodyModel::hinge(JointId id) const {
  const auto part = partOfJoint(id);
  return part ? &*this->part(*part).joint : nullptr;
}

std::optional<BodyPartId> BodyModel::collisionParent(BodyPartId id) const {
  auto parent = part(id).parent;
  while (parent && !part(*parent).collides)
    parent = part(*parent).parent;
  return parent;
}

std::string_view bodyPartName(BodyPartId id) {
  return kPartNames[index(id)];
}

std::optional<BodyPartId> bodyPartByName(std::string_view name) {
  for (std::size_t i = 0; i < kPartNames.size(); ++i) {
    if (kPartNames[i] == name) return bodyPartAt(i);
  }
  return std::nullopt;
}

}  // namespace roost::robot
