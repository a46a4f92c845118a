#include "roost/robot/kinematics.hpp"

namespace roost::robot {

// Every anchor and axis of the model is given in the torso frame at the zero pose, so a part's pose is the
// product of the hinge motions along its chain (torso side first) applied to its zero-pose placement.
BodyPoses Kinematics::forward(const JointArray& angles) const {
  BodyPoses poses;
  std::array<Eigen::Isometry3d, kMaxBodyPartCount> chain;  // product of hinge motions down to each part
  const auto place = [&](const BodyPart& part) {
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (part.parent) {
      motion = chain[index(*part.parent)] * hingeMotion(part.joint->id, angles[index(part.joint->id)]);
    }
    chain[index(part.id)] = motion;
    poses[part.id] = motion * Eigen::Translation3d(part.position);
  };
  for (const BodyPart& part : model_->parts())
    place(part);
  for (const BodyPart& part : model_->toes())
    place(part);
  return poses;
}

Eigen::Isometry3d Kinematics::hingeMotion(JointId id, double angle) const {
  const HingeSpec* h = model_->hinge(id);
  if (h == nullptr) return Eigen::Isometry3d::Identity();
  return Eigen::Translation3d(h->anchor) * Eigen::AngleAxisd(angle, h->axis) *
         Eigen::Translation3d(-h->anchor);
}

JointFrame Kinematics::jointFrame(const BodyPoses& poses, JointId id) const {
  const auto partId = model_->partOfJoint(id);
  if (!partId) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const BodyPart& part = model_->part(*partId);
  // The part's own pose maps zero-pose torso coordinates through its chain; the hinge fixes its anchor
  // and axis, so mapping them through the part pose is the same as through the parent's chain.
  const Eigen::Isometry3d chain = poses[part.id] * Eigen::Translation3d(-part.position);
  return {chain * part.joint->anchor, chain.linear() * part.joint->axis};
}

Eigen::Isometry3d Kinematics::sole(const BodyPoses& poses, Foot foot) const {
  const BodyPartId id = foot == Foot::kLeft ? BodyPartId::kLFoot : BodyPartId::kRFoot;
  return poses[id] * Eigen::Translation3d(0, 0, -model_->footHeight() / 2);
}

Eigen::Vector3d Kinematics::centerOfMass(const BodyPoses& poses) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const BodyPart& part : model_->parts())
    sum += part.mass * poses[part.id].translation();
  for (const BodyPart& part : model_->toes())
    sum += part.mass * poses[part.id].translation();
  return sum / model_->totalMass();
}

}  // namespace roost::robot
