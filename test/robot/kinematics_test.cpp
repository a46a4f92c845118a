#include "roost/robot/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace roost::robot {
namespace {

using Eigen::Vector3d;

JointArray zeros() {
  return JointArray{};
}

class KinematicsTest : public ::testing::Test {
 protected:
  const BodyModel& model = BodyModel::forType(0);
  Kinematics fk{model};
};

TEST_F(KinematicsTest, ZeroPoseIsTheModelPlacement) {
  const BodyPoses poses = fk.forward(zeros());
  for (const BodyPart& p : model.parts()) {
    EXPECT_TRUE(poses[p.id].translation().isApprox(p.position, 1e-12) || p.position.isZero()) << p.name;
    EXPECT_TRUE(poses[p.id].linear().isIdentity(1e-12)) << p.name;
  }
}

TEST_F(KinematicsTest, TorsoCentreToSoleIs0385) {
  const BodyPoses poses = fk.forward(zeros());
  for (Foot f : {Foot::kLeft, Foot::kRight}) {
    EXPECT_NEAR(fk.sole(poses, f).translation().z(), -0.385, 1e-12);
  }
  EXPECT_NEAR(fk.sole(poses, Foot::kLeft).translation().x(), -0.055, 1e-12);
  EXPECT_NEAR(fk.sole(poses, Foot::kRight).translation().x(), 0.055, 1e-12);
  EXPECT_NEAR(fk.sole(poses, Foot::kRight).translation().y(), 0.025, 1e-12);
  EXPECT_TRUE(Kinematics::camera(poses).translation().isApprox(Vector3d(0, 0, 0.155)));
}

TEST_F(KinematicsTest, KneeBentMovesTheFootAboutTheKneeAnchor) {
  JointArray q = zeros();
  const double theta = degToRad(-60);
  q[index(JointId::kRLeg4)] = theta;
  const BodyPoses poses = fk.forward(q);
  // Knee anchor (0.055, -0.005, -0.235); foot centre at (0.055, 0.025, -0.375) at the zero pose: relative
  // (0, 0.03, -0.14), turned about +x by theta.
  const double y = 0.03 * std::cos(theta) + 0.14 * std::sin(theta);
  const double z = 0.03 * std::sin(theta) - 0.14 * std::cos(theta);
  const Vector3d expected(0.055, -0.005 + y, -0.235 + z);
  EXPECT_TRUE(poses[BodyPartId::kRFoot].translation().isApprox(expected, 1e-12))
      << poses[BodyPartId::kRFoot].translation().transpose();
  // With the knee bent backwards, the foot goes behind and up.
  EXPECT_LT(poses[BodyPartId::kRFoot].translation().y(), 0.025);
  EXPECT_GT(poses[BodyPartId::kRFoot].translation().z(), -0.375);
  // The left leg did not move.
  EXPECT_TRUE(poses[BodyPartId::kLFoot].translation().isApprox(model.part(BodyPartId::kLFoot).position));
}

TEST_F(KinematicsTest, CrouchKeepsTheFootFlatAndLowersTheTorso) {
  JointArray q = zeros();
  for (JointId j : {JointId::kLLeg3, JointId::kRLeg3, JointId::kLLeg5, JointId::kRLeg5})
    q[index(j)] = degToRad(20);
  for (JointId j : {JointId::kLLeg4, JointId::kRLeg4})
    q[index(j)] = degToRad(-40);
  const BodyPoses poses = fk.forward(q);
  const Eigen::Isometry3d sole = fk.sole(poses, Foot::kLeft);
  EXPECT_TRUE(sole.linear().isIdentity(1e-12));
  // Hip to knee is 0.12 long (hip at z -0.115, knee anchor at -0.235), knee to ankle joint 0.1 long; both
  // legs tilt by 20 degrees: the soles rise by (0.12 + 0.1) (1 - cos 20deg), ignoring the small y offsets.
  const Vector3d hip(-0.055, -0.01, -0.115);
  const Vector3d knee = hip + Vector3d(0, 0.005 * std::cos(degToRad(20)) + 0.12 * std::sin(degToRad(20)),
                                       0.005 * std::sin(degToRad(20)) - 0.12 * std::cos(degToRad(20)));
  EXPECT_TRUE(fk.jointFrame(poses, JointId::kLLeg4).anchor.isApprox(knee, 1e-12));
  EXPECT_GT(sole.translation().z(), -0.385);
  EXPECT_LT(sole.translation().z(), -0.385 + 0.22 * (1 - std::cos(degToRad(20))) + 0.01);
}

TEST_F(KinematicsTest, HipPitchPositiveSwingsTheLegForward) {
  JointArray q = zeros();
  q[index(JointId::kLLeg3)] = degToRad(90);
  const BodyPoses poses = fk.forward(q);
  // Hip at (-0.055, -0.01, -0.115); the foot centre (0, 0.035, -0.26) from it turns to point forward.
  const Vector3d expected(-0.055, -0.01 + 0.26, -0.115 + 0.035);
  EXPECT_TRUE(poses[BodyPartId::kLFoot].translation().isApprox(expected, 1e-12));
}

TEST_F(KinematicsTest, LeftAndRightAreMirrorImages) {
  // A random posture of the left side mirrored onto the right side gives the mirrored poses (x -> -x).
  JointArray q = zeros();
  const double values[] = {0.3, -0.2, 0.7, -0.9, 0.4, 0.1};
  for (int i = 0; i < 6; ++i) {
    const JointId l = jointAt(index(JointId::kLLeg1) + i);
    q[index(l)] = values[i];
    q[index(mirrorJoint(l))] = mirrorSign(l) * values[i];
  }
  const double arm[] = {-1.0, 0.5, 0.3, -0.6};
  for (int i = 0; i < 4; ++i) {
    const JointId l = jointAt(index(JointId::kLArm1) + i);
    q[index(l)] = arm[i];
    q[index(mirrorJoint(l))] = mirrorSign(l) * arm[i];
  }
  const BodyPoses poses = fk.forward(q);
  const Eigen::Matrix3d mirror = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const std::pair<BodyPartId, BodyPartId> pairs[] = {{BodyPartId::kLFoot, BodyPartId::kRFoot},
                                                     {BodyPartId::kLShank, BodyPartId::kRShank},
                                                     {BodyPartId::kLLowerArm, BodyPartId::kRLowerArm},
                                                     {BodyPartId::kLUpperArm, BodyPartId::kRUpperArm}};
  for (auto [l, r] : pairs) {
    EXPECT_TRUE((mirror * poses[l].translation()).isApprox(poses[r].translation(), 1e-12)) << bodyPartName(l);
    EXPECT_TRUE((mirror * poses[l].linear() * mirror).isApprox(poses[r].linear(), 1e-12)) << bodyPartName(l);
  }
}

TEST_F(KinematicsTest, JointAxesTurnTheChildByTheRightHandRule) {
  // Turning the head left (hj1 > 0) moves the camera's forward axis towards -x.
  JointArray q = zeros();
  q[index(JointId::kHead1)] = degToRad(30);
  Eigen::Isometry3d cam = Kinematics::camera(fk.forward(q));
  EXPECT_LT((cam.linear() * Vector3d::UnitY()).x(), -0.4);
  // hj2 > 0 tilts the head up.
  q = zeros();
  q[index(JointId::kHead2)] = degToRad(30);
  cam = Kinematics::camera(fk.forward(q));
  EXPECT_GT((cam.linear() * Vector3d::UnitY()).z(), 0.4);
  // aj1 = -90 degrees lowers the arm along the body.
  q = zeros();
  q[index(JointId::kLArm1)] = degToRad(-90);
  const BodyPoses poses = fk.forward(q);
  EXPECT_LT(poses[BodyPartId::kLLowerArm].translation().z(), 0);
  EXPECT_NEAR(poses[BodyPartId::kLLowerArm].translation().y(), 0.084 - 0.075, 1e-12);
  // Every joint frame at the zero pose is the model's anchor and axis.
  const BodyPoses zero = fk.forward(zeros());
  for (std::size_t j = 0; j < kHingeCount; ++j) {
    const JointFrame f = fk.jointFrame(zero, jointAt(j));
    EXPECT_TRUE(f.anchor.isApprox(model.hinge(jointAt(j))->anchor, 1e-12));
    EXPECT_TRUE(f.axis.isApprox(joint(jointAt(j)).axis().normalized(), 1e-12));
  }
}

TEST_F(KinematicsTest, CentreOfMass) {
  const BodyPoses zero = fk.forward(zeros());
  const Vector3d com = fk.centerOfMass(zero);
  EXPECT_NEAR(com.x(), 0, 1e-12);  // symmetric
  // Arms forward shift it forward; compute by hand from the table masses.
  double y = 0, z = 0;
  for (const BodyPart& p : model.parts()) {
    y += p.mass * p.position.y();
    z += p.mass * p.position.z();
  }
  EXPECT_NEAR(com.y(), y / 4.6071, 1e-12);
  EXPECT_NEAR(com.z(), z / 4.6071, 1e-12);
  EXPECT_GT(com.y(), 0);
  // Lowering both arms moves it back and down.
  JointArray q = zeros();
  q[index(JointId::kLArm1)] = q[index(JointId::kRArm1)] = degToRad(-90);
  const Vector3d lowered = fk.centerOfMass(fk.forward(q));
  EXPECT_LT(lowered.y(), com.y());
  EXPECT_LT(lowered.z(), com.z());
}

TEST_F(KinematicsTest, LongerLegsOfType1) {
  Kinematics fk1(BodyModel::forType(1));
  EXPECT_NEAR(fk1.sole(fk1.forward(zeros()), Foot::kLeft).translation().z(), -0.385 - 2 * 0.01832, 1e-12);
}

}  // namespace
}  // namespace roost::robot
