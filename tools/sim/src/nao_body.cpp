#include "nao_body.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "drag.hpp"
#include "roost/robot/kinematics.hpp"
#include "roost/sim/physics.hpp"

namespace roost::sim {

using robot::BodyPart;
using robot::BodyPartId;
using robot::JointId;

Eigen::Isometry3d bodyPose(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  const dReal* r = dBodyGetRotation(body);  // 3x4, row major
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d rot;
  rot << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  pose.linear() = rot;
  pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return pose;
}

void setBodyPose(dBodyID body, const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& m = pose.linear();
  dMatrix3 r = {m(0, 0), m(0, 1), m(0, 2), 0, m(1, 0), m(1, 1), m(1, 2), 0, m(2, 0), m(2, 1), m(2, 2), 0};
  dBodySetRotation(body, r);
  const Eigen::Vector3d t = pose.translation();
  dBodySetPosition(body, t.x(), t.y(), t.z());
}

NaoBody::NaoBody(dWorldID world, dSpaceID parentSpace, const robot::BodyModel& model,
                 const Eigen::Isometry3d& torsoPose)
    : model_(&model), space_(dSimpleSpaceCreate(parentSpace)) {
  for (const BodyPart& part : model.parts())
    allParts_.push_back(&part);
  for (const BodyPart& part : model.toes())
    allParts_.push_back(&part);
  // Build at the zero pose around the origin, so that every hinge's zero angle is the model's zero pose,
  // then move the whole robot into place.
  for (const BodyPart* partPtr : allParts_) {
    const BodyPart& part = *partPtr;
    dBodyID b = dBodyCreate(world);
    dMass mass;
    switch (part.shape.kind) {
      case robot::ShapeKind::kBox:
        dMassSetBoxTotal(&mass, part.mass, part.shape.size.x(), part.shape.size.y(), part.shape.size.z());
        break;
      case robot::ShapeKind::kSphere:
        dMassSetSphereTotal(&mass, part.mass, part.shape.radius);
        break;
      case robot::ShapeKind::kCapsule:
        dMassSetCapsuleTotal(&mass, part.mass, 3, part.shape.radius, part.shape.length);
        break;
    }
    dBodySetMass(b, &mass);
    dBodySetPosition(b, part.position.x(), part.position.y(), part.position.z());
    bodies_[robot::index(part.id)] = b;

    if (part.collides) {
      dGeomID g = nullptr;
      switch (part.shape.kind) {
        case robot::ShapeKind::kBox:
          g = dCreateBox(space_, part.shape.size.x(), part.shape.size.y(), part.shape.size.z());
          break;
        case robot::ShapeKind::kSphere:
          g = dCreateSphere(space_, part.shape.radius);
          break;
        case robot::ShapeKind::kCapsule:
          g = dCreateCapsule(space_, part.shape.radius, part.shape.length);
          break;
      }
      dGeomSetBody(g, b);
      GeomTag& tag = tags_[robot::index(part.id)];
      tag = {GeomKind::kRobot, this, part.id};
      dGeomSetData(g, &tag);
      geoms_[robot::index(part.id)] = g;
    }
  }

  for (const BodyPart* partPtr : allParts_) {
    const BodyPart& part = *partPtr;
    if (!part.joint) continue;
    const robot::HingeSpec& h = *part.joint;
    dJointID j = dJointCreateHinge(world, nullptr);
    // The child is the first body: ODE's hinge angle then grows as the child turns about the axis.
    dJointAttach(j, body(part.id), body(*part.parent));
    dJointSetHingeAnchor(j, h.anchor.x(), h.anchor.y(), h.anchor.z());
    dJointSetHingeAxis(j, h.axis.x(), h.axis.y(), h.axis.z());
    dJointSetHingeParam(j, dParamLoStop, h.minAngle);
    dJointSetHingeParam(j, dParamHiStop, h.maxAngle);
    dJointSetHingeParam(j, dParamFMax, physics::kMotorMaxForce);
    dJointSetHingeParam(j, dParamVel, 0);
    dJointSetHingeParam(j, dParamCFM, physics::kJointCfm);
    dJointSetHingeParam(j, dParamStopCFM, physics::kStopCfm);
    dJointSetHingeParam(j, dParamStopERP, physics::kStopErp);
    dJointSetHingeParam(j, dParamFudgeFactor, physics::kFudgeFactor);
    dJointSetHingeParam(j, dParamBounce, physics::kStopBounce);
    joints_[robot::index(h.id)] = j;
  }
  placeTorso(torsoPose);
}

NaoBody::~NaoBody() {
  for (dJointID j : joints_) {
    if (j != nullptr) dJointDestroy(j);
  }
  for (dGeomID g : geoms_) {
    if (g != nullptr) dGeomDestroy(g);
  }
  for (dBodyID b : bodies_) {
    if (b != nullptr) dBodyDestroy(b);
  }
  dSpaceDestroy(space_);
}

Eigen::Isometry3d NaoBody::pose(BodyPartId id) const {
  if (body(id) == nullptr) {
    throw std::out_of_range("simulation: robot type " + std::to_string(model_->type()) + " has no part " +
                            std::string(robot::bodyPartName(id)));
  }
  return bodyPose(body(id));
}

Eigen::Vector3d NaoBody::linearVelocity(BodyPartId id) const {
  const dReal* v = dBodyGetLinearVel(body(id));
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d NaoBody::angularVelocity(BodyPartId id) const {
  const dReal* v = dBodyGetAngularVel(body(id));
  return {v[0], v[1], v[2]};
}

double NaoBody::angle(JointId id) const {
  dJointID j = joints_[robot::index(id)];
  return j == nullptr ? 0.0 : dJointGetHingeAngle(j);
}

void NaoBody::placeTorso(const Eigen::Isometry3d& torsoPose) {
  const Eigen::Isometry3d toTorso = pose(BodyPartId::kTorso).inverse();
  std::array<Eigen::Isometry3d, robot::kMaxBodyPartCount> relative;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i] != nullptr) relative[i] = toTorso * bodyPose(bodies_[i]);
  }
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i] == nullptr) continue;
    setBodyPose(bodies_[i], torsoPose * relative[i]);
    dBodySetLinearVel(bodies_[i], 0, 0, 0);
    dBodySetAngularVel(bodies_[i], 0, 0, 0);
  }
}

void NaoBody::setPosture(const robot::JointArray& angles) {
  robot::JointArray clamped = angles;
  for (const BodyPart* partPtr : allParts_) {
    const BodyPart& part = *partPtr;
    if (!part.joint) continue;
    double& a = clamped[robot::index(part.joint->id)];
    a = std::clamp(a, part.joint->minAngle, part.joint->maxAngle);
  }
  const robot::BodyPoses poses = robot::Kinematics(*model_).forward(clamped);
  const Eigen::Isometry3d torso = pose(BodyPartId::kTorso);
  for (const BodyPart* partPtr : allParts_) {
    const BodyPart& part = *partPtr;
    dBodyID b = body(part.id);
    setBodyPose(b, torso * poses[part.id]);
    dBodySetLinearVel(b, 0, 0, 0);
    dBodySetAngularVel(b, 0, 0, 0);
  }
}

void NaoBody::applyMotors(const robot::JointArray& velocities) {
  for (const BodyPart* partPtr : allParts_) {
    const BodyPart& part = *partPtr;
    if (!part.joint) continue;
    const robot::HingeSpec& h = *part.joint;
    dJointID j = joints_[robot::index(h.id)];
    double v = velocities[robot::index(h.id)];
    const double a = dJointGetHingeAngle(j);
    if ((v > 0 && a >= h.maxAngle) || (v < 0 && a <= h.minAngle)) v = 0;
    dJointSetHingeParam(j, dParamVel, v);
  }
}

namespace {

struct SelfCollisionQuery {
  const robot::BodyModel* model;
  double minDepth;
  std::vector<std::pair<BodyPartId, BodyPartId>> pairs;
};

bool neighbours(const robot::BodyModel& model, BodyPartId a, BodyPartId b) {
  if (model.collisionParent(a) == b || model.collisionParent(b) == a) return true;
  // The head sits on the torso with only the thin neck between them.
  const auto headTorso = [](BodyPartId x, BodyPartId y) {
    return x == BodyPartId::kHead && y == BodyPartId::kTorso;
  };
  return headTorso(a, b) || headTorso(b, a);
}

void selfCollisionCallback(void* data, dGeomID a, dGeomID b) {
  auto* query = static_cast<SelfCollisionQuery*>(data);
  const auto* ta = static_cast<const GeomTag*>(dGeomGetData(a));
  const auto* tb = static_cast<const GeomTag*>(dGeomGetData(b));
  if (neighbours(*query->model, ta->part, tb->part)) return;
  std::array<dContactGeom, 4> contacts;
  const int n = dCollide(a, b, static_cast<int>(contacts.size()), contacts.data(), sizeof(dContactGeom));
  double depth = -1;
  for (int i = 0; i < n; ++i)
    depth = std::max(depth, static_cast<double>(contacts[static_cast<std::size_t>(i)].depth));
  if (n > 0 && depth >= query->minDepth) {
    query->pairs.emplace_back(std::min(ta->part, tb->part), std::max(ta->part, tb->part));
  }
}

}  // namespace

std::vector<std::pair<BodyPartId, BodyPartId>> NaoBody::selfCollisions(double minDepth) const {
  SelfCollisionQuery query{model_, minDepth, {}};
  dSpaceCollide(space_, &query, &selfCollisionCallback);
  std::sort(query.pairs.begin(), query.pairs.end());
  return query.pairs;
}

double NaoBody::lowestPoint() const {
  double lowest = std::numeric_limits<double>::infinity();
  for (dGeomID g : geoms_) {
    if (g == nullptr) continue;
    dReal aabb[6];
    dGeomGetAABB(g, aabb);
    lowest = std::min(lowest, static_cast<double>(aabb[4]));
  }
  return lowest;
}

void NaoBody::applyDrag() {
  for (dBodyID b : bodies_) {
    if (b == nullptr) continue;
    addDrag(b, physics::kRobotLinearDrag, physics::kRobotAngularDrag);
  }
}

}  // namespace roost::sim
