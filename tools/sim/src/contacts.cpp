#include "contacts.hpp"

#include <algorithm>
#include <array>

#include "nao_body.hpp"
#include "roost/sim/physics.hpp"

namespace roost::sim {

Surface surfaceOf(GeomKind kind) {
  Surface s;
  switch (kind) {
    case GeomKind::kRobot:
      s.mode = dContactSoftERP | dContactSoftCFM | dContactSlip1 | dContactSlip2;
      s.softErp = physics::kRobotSoftErp;
      s.softCfm = physics::kRobotSoftCfm;
      s.slip = physics::kRobotSlip;
      break;
    case GeomKind::kGround:
      s.mode = dContactSoftERP | dContactSlip1 | dContactSlip2;
      s.softErp = physics::kGroundSoftErp;
      s.slip = physics::kGroundSlip;
      break;
    case GeomKind::kBall:
      s.mode = dContactBounce | dContactSoftERP | dContactSoftCFM | dContactSlip1 | dContactSlip2;
      s.bounce = physics::kBallBounce;
      s.bounceVel = physics::kBallBounceVel;
      s.softErp = physics::kBallSoftErp;
      s.softCfm = physics::kBallSoftCfm;
      s.slip = physics::kBallSlip;
      break;
    case GeomKind::kGoal:
      break;
  }
  return s;
}

namespace {

double mix(bool inA, double a, bool inB, double b) {
  if (inA && inB) return (a + b) / 2;
  return inA ? a : b;
}

}  // namespace

dSurfaceParameters mixSurfaces(const Surface& a, const Surface& b) {
  dSurfaceParameters s{};
  s.mode = a.mode | b.mode;
  s.mu = a.mu * 0.5 + b.mu * 0.5;  // halves first: mu may be dInfinity
  const auto has = [](const Surface& x, int flag) { return (x.mode & flag) != 0; };
  s.soft_erp = mix(has(a, dContactSoftERP), a.softErp, has(b, dContactSoftERP), b.softErp);
  s.soft_cfm = mix(has(a, dContactSoftCFM), a.softCfm, has(b, dContactSoftCFM), b.softCfm);
  s.bounce = mix(has(a, dContactBounce), a.bounce, has(b, dContactBounce), b.bounce);
  s.bounce_vel = mix(has(a, dContactBounce), a.bounceVel, has(b, dContactBounce), b.bounceVel);
  s.slip1 = s.slip2 = mix(has(a, dContactSlip1), a.slip, has(b, dContactSlip1), b.slip);
  return s;
}

ContactStep::ContactStep(dWorldID world, dSpaceID space)
    : world_(world), space_(space), group_(dJointGroupCreate(0)) {}

ContactStep::~ContactStep() {
  dJointGroupDestroy(group_);
}

void ContactStep::collide() {
  ballToucher_ = nullptr;
  robotTouches_.clear();
  bodyLinks_.clear();
  dSpaceCollide(space_, this, &ContactStep::nearCallback);
}

void ContactStep::nearCallback(void* data, dGeomID a, dGeomID b) {
  auto* self = static_cast<ContactStep*>(data);
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    // A robot's space against something else; the parts of one robot never collide with each other.
    dSpaceCollide2(a, b, data, &ContactStep::nearCallback);
    return;
  }
  self->touch(a, b);
}

void ContactStep::touch(dGeomID a, dGeomID b) {
  const auto* tagA = static_cast<const GeomTag*>(dGeomGetData(a));
  const auto* tagB = static_cast<const GeomTag*>(dGeomGetData(b));
  dBodyID bodyA = dGeomGetBody(a);
  dBodyID bodyB = dGeomGetBody(b);
  if (bodyA == nullptr && bodyB == nullptr) return;  // static against static

  std::array<dContactGeom, physics::kMaxContactsPerPair> geoms;
  const int n = dCollide(a, b, physics::kMaxContactsPerPair, geoms.data(), sizeof(dContactGeom));
  if (n <= 0) return;
  if (bodyA != nullptr && bodyB != nullptr) bodyLinks_.emplace_back(bodyA, bodyB);

  if (tagA->kind == GeomKind::kBall && tagB->kind == GeomKind::kRobot) ballToucher_ = tagB->robot;
  if (tagB->kind == GeomKind::kBall && tagA->kind == GeomKind::kRobot) ballToucher_ = tagA->robot;
  if (tagA->kind == GeomKind::kRobot && tagB->kind == GeomKind::kRobot && tagA->robot != tagB->robot) {
    const auto same = [&](const RobotTouch& t) {
      return (t.a == tagA->robot && t.b == tagB->robot) || (t.a == tagB->robot && t.b == tagA->robot);
    };
    if (std::none_of(robotTouches_.begin(), robotTouches_.end(), same)) {
      robotTouches_.push_back(
          {tagA->robot, tagB->robot, {geoms[0].pos[0], geoms[0].pos[1], geoms[0].pos[2]}});
    }
  }

  const dSurfaceParameters surface = mixSurfaces(surfaceOf(tagA->kind), surfaceOf(tagB->kind));
  const auto footIndex = [](const GeomTag* t) {
    if (t->kind != GeomKind::kRobot) return -1;
    if (t->part == robot::BodyPartId::kLFoot) return 0;
    if (t->part == robot::BodyPartId::kRFoot) return 1;
    if (t->part == robot::BodyPartId::kLToe) return 2;
    if (t->part == robot::BodyPartId::kRToe) return 3;
    return -1;
  };
  const int footA = footIndex(tagA);
  const int footB = footIndex(tagB);

  for (int i = 0; i < n; ++i) {
    dContact contact{};
    contact.surface = surface;
    contact.geom = geoms[static_cast<std::size_t>(i)];
    dJointID j = dJointCreateContact(world_, group_, &contact);
    dJointAttach(j, bodyA, bodyB);
    if (footA < 0 && footB < 0) continue;
    FootContact& fc = feet_.emplace_back();
    fc.sides[0] = {tagA->robot, footA, true};
    fc.sides[1] = {tagB->robot, footB, false};
    for (int k = 0; k < 3; ++k)
      fc.position[k] = contact.geom.pos[k];
    dJointSetFeedback(j, &fc.feedback);
  }
}

void ContactStep::finish() {
  for (FootContact& fc : feet_) {
    for (const FootSide& side : fc.sides) {
      if (side.foot < 0) continue;
      const dReal* f = side.footIsFirst ? fc.feedback.f1 : fc.feedback.f2;
      const Eigen::Vector3d force(f[0], f[1], f[2]);
      FootLoad& load = side.robot->footLoads()[static_cast<std::size_t>(side.foot)];
      const double w = force.norm();
      load.force += force;
      load.weightedPoint += w * Eigen::Vector3d(fc.position[0], fc.position[1], fc.position[2]);
      load.weight += w;
    }
  }
  feet_.clear();
  dJointGroupEmpty(group_);
}

}  // namespace roost::sim
