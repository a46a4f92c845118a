#include "roost/robot/body.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <tuple>

namespace roost::robot {
namespace {

TEST(BodyModel, TotalMassIsTheNaoMass) {
  for (int type = 0; type < kRobotTypeCount; ++type) {
    const BodyModel& m = BodyModel::forType(type);
    double sum = 0;
    for (const BodyPart& p : m.parts())
      sum += p.mass;
    for (const BodyPart& p : m.toes())
      sum += p.mass;
    EXPECT_NEAR(sum, 4.6071, 1e-12) << "type " << type;
    EXPECT_NEAR(m.totalMass(), 4.6071, 1e-12);
  }
}

// Type 4 splits the front toeLength off each foot as a toe on lj7 (axis x, [-1, 70] deg); the 23 common
// parts keep their ids, the other types have no toe.
TEST(BodyModel, Type4HasAToeOnEachFootAndTheOthersNone) {
  for (int type = 0; type < 4; ++type) {
    EXPECT_TRUE(BodyModel::forType(type).toes().empty()) << type;
    EXPECT_FALSE(BodyModel::forType(type).hasPart(BodyPartId::kLToe)) << type;
    EXPECT_FALSE(BodyModel::forType(type).partOfJoint(JointId::kLLeg7)) << type;
    EXPECT_THROW(BodyModel::forType(type).part(BodyPartId::kRToe), std::out_of_range);
  }
  const BodyModel& m = BodyModel::forType(4);
  ASSERT_EQ(m.toes().size(), 2u);
  EXPECT_EQ(m.jointCount(), 24u);
  const double t = m.params().toeLength;
  for (const auto& [toe, foot, j] : {std::tuple{BodyPartId::kLToe, BodyPartId::kLFoot, JointId::kLLeg7},
                                     std::tuple{BodyPartId::kRToe, BodyPartId::kRFoot, JointId::kRLeg7}}) {
    const BodyPart& p = m.part(toe);
    EXPECT_EQ(p.parent, foot);
    EXPECT_EQ(m.partOfJoint(j), toe);
    EXPECT_EQ(m.collisionParent(toe), foot);
    ASSERT_TRUE(p.joint);
    EXPECT_TRUE(p.joint->axis.isApprox(Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(radToDeg(p.joint->maxAngle), 70, 1e-9);
    EXPECT_NEAR(p.shape.size.y() + m.part(foot).shape.size.y(), 0.16, 1e-12);
    EXPECT_NEAR(p.shape.size.y(), t, 1e-12);
    // Heel part and toe together cover the type 0 foot exactly.
    const BodyPart& plain = BodyModel::forType(0).part(foot);
    EXPECT_NEAR(m.part(foot).position.y() - m.part(foot).shape.size.y() / 2,
                plain.position.y() - plain.shape.size.y() / 2, 1e-12);
    EXPECT_NEAR(p.position.y() + t / 2, plain.position.y() + plain.shape.size.y() / 2, 1e-12);
    EXPECT_EQ(bodyPartName(toe), toe == BodyPartId::kLToe ? "ltoe" : "rtoe");
  }
}

TEST(BodyModel, EveryPartButTheTorsoHasOneHingeToAnEarlierParent) {
  const BodyModel& m = BodyModel::forType(0);
  EXPECT_FALSE(m.part(BodyPartId::kTorso).parent);
  EXPECT_FALSE(m.part(BodyPartId::kTorso).joint);
  std::array<int, kMaxJointCount> uses{};
  for (std::size_t i = 1; i < kBodyPartCount; ++i) {
    const BodyPart& p = m.parts()[i];
    EXPECT_EQ(index(p.id), i);
    ASSERT_TRUE(p.parent) << p.name;
    EXPECT_LT(index(*p.parent), i) << p.name;
    ASSERT_TRUE(p.joint) << p.name;
    ++uses[index(p.joint->id)];
    EXPECT_EQ(m.partOfJoint(p.joint->id), p.id);
    EXPECT_NEAR(p.joint->axis.norm(), 1.0, 1e-12);
  }
  for (std::size_t j = 0; j < kHingeCount; ++j)
    EXPECT_EQ(uses[j], 1) << kJoints[j].perceptor;
  EXPECT_EQ(m.hinge(JointId::kLLeg7), nullptr);
}

TEST(BodyModel, TableValuesOfTypeZero) {
  const BodyModel& m = BodyModel::forType(0);
  const auto& head = m.part(BodyPartId::kHead);
  EXPECT_EQ(head.shape.kind, ShapeKind::kSphere);
  EXPECT_DOUBLE_EQ(head.shape.radius, 0.065);
  EXPECT_TRUE(head.position.isApprox(Eigen::Vector3d(0, 0, 0.155)));
  EXPECT_TRUE(head.joint->anchor.isApprox(Eigen::Vector3d(0, 0, 0.15)));

  const auto& rshoulder = m.part(BodyPartId::kRShoulder);
  EXPECT_TRUE(rshoulder.position.isApprox(Eigen::Vector3d(0.098, 0, 0.075)));
  EXPECT_FALSE(rshoulder.collides);
  const auto& rlower = m.part(BodyPartId::kRLowerArm);
  EXPECT_TRUE(rlower.position.isApprox(Eigen::Vector3d(0.098, 0.14, 0.084)));
  EXPECT_TRUE(m.part(BodyPartId::kRElbow).joint->anchor.isApprox(Eigen::Vector3d(0.098, 0.09, 0.084)));

  const auto& lfoot = m.part(BodyPartId::kLFoot);
  EXPECT_TRUE(lfoot.position.isApprox(Eigen::Vector3d(-0.055, 0.025, -0.375)));
  EXPECT_TRUE(lfoot.shape.size.isApprox(Eigen::Vector3d(0.08, 0.16, 0.02)));
  EXPECT_TRUE(lfoot.joint->anchor.isApprox(Eigen::Vector3d(-0.055, -0.005, -0.34)));
  EXPECT_TRUE(m.part(BodyPartId::kLShank).joint->anchor.isApprox(Eigen::Vector3d(-0.055, -0.005, -0.235)));
  EXPECT_TRUE(m.part(BodyPartId::kLAnkle).joint->anchor.isApprox(Eigen::Vector3d(-0.055, -0.005, -0.335)));
  EXPECT_TRUE(m.part(BodyPartId::kLThigh).joint->anchor.isApprox(Eigen::Vector3d(-0.055, -0.01, -0.115)));
  EXPECT_EQ(m.part(BodyPartId::kNeck).shape.kind, ShapeKind::kCapsule);
}

TEST(BodyModel, HipYawPitchAxesAreMirrorImages) {
  const BodyModel& m = BodyModel::forType(0);
  const Eigen::Vector3d l = m.hinge(JointId::kLLeg1)->axis;
  const Eigen::Vector3d r = m.hinge(JointId::kRLeg1)->axis;
  EXPECT_TRUE(l.isApprox(Eigen::Vector3d(-std::sqrt(0.5), 0, -std::sqrt(0.5))));
  EXPECT_TRUE(r.isApprox(Eigen::Vector3d(-std::sqrt(0.5), 0, std::sqrt(0.5))));
}

TEST(BodyModel, NeighboursAreTheCollisionParents) {
  const BodyModel& m = BodyModel::forType(0);
  EXPECT_EQ(m.collisionParent(BodyPartId::kLThigh), BodyPartId::kTorso);
  EXPECT_EQ(m.collisionParent(BodyPartId::kLShank), BodyPartId::kLThigh);
  EXPECT_EQ(m.collisionParent(BodyPartId::kRFoot), BodyPartId::kRShank);
  EXPECT_EQ(m.collisionParent(BodyPartId::kRLowerArm), BodyPartId::kRUpperArm);
  EXPECT_EQ(m.collisionParent(BodyPartId::kRUpperArm), BodyPartId::kTorso);
  EXPECT_EQ(m.collisionParent(BodyPartId::kHead), BodyPartId::kNeck);
  EXPECT_FALSE(m.collisionParent(BodyPartId::kTorso));
}

TEST(BodyModel, HeterogeneousTypes) {
  const BodyModel& t0 = BodyModel::forType(0);
  const BodyModel& t1 = BodyModel::forType(1);
  const BodyModel& t2 = BodyModel::forType(2);
  const BodyModel& t3 = BodyModel::forType(3);
  // Longer legs: the sole is lower by the extra thigh and ankle offsets.
  const double leg0 = t0.part(BodyPartId::kLFoot).position.z();
  EXPECT_NEAR(t1.part(BodyPartId::kLFoot).position.z() - leg0, -2 * 0.01832, 1e-12);
  EXPECT_GT(t1.part(BodyPartId::kLLowerArm).position.y(), t0.part(BodyPartId::kLLowerArm).position.y());
  EXPECT_NEAR(t3.part(BodyPartId::kRThigh).position.x(), 0.072954143, 1e-12);
  EXPECT_NEAR(t2.hinge(JointId::kLLeg5)->maxSpeed, 8.80667, 1e-12);
  EXPECT_NEAR(t2.hinge(JointId::kRLeg6)->maxSpeed, 3.47234, 1e-12);
  EXPECT_NEAR(t0.hinge(JointId::kRLeg6)->maxSpeed, degToRad(351.77), 1e-12);
  EXPECT_TRUE(BodyModel::forType(4).params().useToe);
  EXPECT_THROW(BodyModel::forType(5), std::invalid_argument);
  EXPECT_THROW(BodyModel::forType(-1), std::invalid_argument);
}

TEST(BodyModel, NamesRoundTrip) {
  for (std::size_t i = 0; i < kBodyPartCount; ++i) {
    EXPECT_EQ(bodyPartByName(bodyPartName(bodyPartAt(i))), bodyPartAt(i));
  }
  EXPECT_EQ(bodyPartName(BodyPartId::kLLowerArm), "llowerarm");
  EXPECT_FALSE(bodyPartByName("tail"));
}

}  // namespace
}  // namespace roost::robot
