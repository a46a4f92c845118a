#include "roost/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <ode/ode.h>

#include "contacts.hpp"
#include "nao_body.hpp"
#include "ode_runtime.hpp"
#include "roost/robot/kinematics.hpp"
#include "roost/sim/field.hpp"
#include "roost/sim/physics.hpp"
#include "roost/sim/rng.hpp"
#include "roost/sim/vision.hpp"

namespace roost::sim {

using robot::BodyPartId;
using robot::JointId;

namespace {

constexpr double kBeamHeight = 0.4;      // rcssserver3d puts the torso here on a beam
constexpr double kBeamNoiseXY = 0.05;    // m, uniform
constexpr double kBeamNoiseRotDeg = 10;  // uniform
constexpr int kSpawnColumns = 15;
constexpr double kHearRange = 50;
constexpr std::size_t kMaxSayLength = 20;

struct Utterance {
  AgentId speaker;
  protocol::Side side;
  std::string team;
  std::string message;
  double gameTime;
  Eigen::Vector3d position;
};

// Torso orientation of a robot facing yawDeg in the field (0 = +x). The robot's forward is its local +y.
Eigen::Isometry3d uprightPose(const Eigen::Vector3d& position, double yawDeg) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::AngleAxisd(robot::degToRad(yawDeg - 90), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

// Spawn points off the pitch behind the -y touch line, 2 m apart, so that robots never pile up.
Eigen::Vector3d spawnPoint(AgentId id) {
  const auto slot = static_cast<int>(id % (kSpawnColumns * 4));
  return {-14.0 + 2.0 * (slot % kSpawnColumns), -11.5 - 1.5 * (slot / kSpawnColumns), kBeamHeight};
}

}  // namespace

struct AgentState {
  AgentId id;
  int robotType;
  std::unique_ptr<NaoBody> body;
  robot::JointArray targetVelocity{};
  int unum = 0;
  protocol::Side side = protocol::Side::kUnknown;
  std::string team;
  bool identityPending = false;
  Eigen::Vector3d previousTorsoVelocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d(0, 0, -physics::kGravity);  // world frame, minus gravity
  Rng rng;
  Eigen::Vector3d cameraOffset = Eigen::Vector3d::Zero();  // fixed calibration error, uniform +-0.005 m
};

struct Simulation::Impl {
  explicit Impl(const SimConfig& c) : config(c) {
    ensureOde();
    world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, physics::kGravity);
    dWorldSetCFM(world, physics::kWorldCfm);
    dWorldSetERP(world, physics::kWorldErp);
    dWorldSetContactSurfaceLayer(world, physics::kContactSurfaceLayer);
    space = dSimpleSpaceCreate(nullptr);
    dSpaceSetCleanup(space, 0);  // geoms and sub-spaces are destroyed by their owners

    ground = dCreatePlane(space, 0, 0, 1, 0);
    groundTag.kind = GeomKind::kGround;
    dGeomSetData(ground, &groundTag);

    ball = dBodyCreate(world);
    dMass m;
    dMassSetSphereTotal(&m, physics::kBallMass, physics::kBallRadius);
    dBodySetMass(ball, &m);
    dBodySetPosition(ball, 0, 0, physics::kBallRadius);
    ballGeom = dCreateSphere(space, physics::kBallRadius);
    dGeomSetBody(ballGeom, ball);
    ballTag.kind = GeomKind::kBall;
    dGeomSetData(ballGeom, &ballTag);

    addGoal(-1);
    addGoal(1);
    contacts = std::make_unique<ContactStep>(world, space);

    if (config.threads > 1) {
      threading = dThreadingAllocateMultiThreadedImplementation();
      pool = dThreadingAllocateThreadPool(config.threads, 0, dAllocateFlagBasicData, nullptr);
      dThreadingThreadPoolServeMultiThreadedImplementation(pool, threading);
      dWorldSetStepIslandsProcessingMaxThreadCount(world, config.threads);
      dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading), threading);
    }
  }

  ~Impl() {
    if (threading != nullptr) {
      dThreadingImplementationShutdownProcessing(threading);
      dThreadingFreeThreadPool(pool);
      dWorldSetStepThreadingImplementation(world, nullptr, nullptr);
      dThreadingFreeImplementation(threading);
    }
    agents.clear();
    contacts.reset();
    for (dGeomID g : goalGeoms)
      dGeomDestroy(g);
    dGeomDestroy(ballGeom);
    dGeomDestroy(ground);
    dBodyDestroy(ball);
    dSpaceDestroy(space);
    dWorldDestroy(world);
  }

  // Posts and crossbar of the goal on side sign (-1 left, +1 right), static boxes the ball bounces off.
  void addGoal(double sign) {
    const double t = field::kGoalPostThickness;
    const double x = sign * (field::kHalfLength + t / 2);
    for (double y : {-field::kGoalWidth / 2 - t / 2, field::kGoalWidth / 2 + t / 2}) {
      dGeomID post = dCreateBox(space, t, t, field::kGoalHeight + t);
      dGeomSetPosition(post, x, y, (field::kGoalHeight + t) / 2);
      goalGeoms.push_back(post);
    }
    dGeomID bar = dCreateBox(space, t, field::kGoalWidth + 2 * t, t);
    dGeomSetPosition(bar, x, 0, field::kGoalHeight + t / 2);
    goalGeoms.push_back(bar);
    goalTag.kind = GeomKind::kGoal;
    for (dGeomID g : goalGeoms)
      dGeomSetData(g, &goalTag);
  }

  std::vector<protocol::HeardMessage> hear(const AgentState& listener) const {
    std::vector<protocol::HeardMessage> out;
    bool team = false, opponent = false;
    const Eigen::Isometry3d torso = listener.body->pose(BodyPartId::kTorso);
    for (const Utterance& u : heard) {
      protocol::HeardMessage m;
      m.team = u.team;
      m.time = u.gameTime;
      m.message = u.message;
      if (u.speaker == listener.id) {
        m.self = true;
        out.push_back(m);
        continue;
      }
      const bool mate = u.side == listener.side;
      if ((mate && team) || (!mate && opponent)) continue;
      const Eigen::Vector3d rel = torso.inverse() * u.position;
      if (rel.norm() > kHearRange) continue;
      m.directionDeg = robot::radToDeg(std::atan2(rel.y(), rel.x())) - 90;
      if (m.directionDeg <= -180) m.directionDeg += 360;
      (mate ? team : opponent) = true;
      out.push_back(m);
    }
    return out;
  }

  protocol::Vision vision(AgentState& observer) {
    VisibleWorld world;
    const dReal* b = dBodyGetPosition(ball);
    world.ball = Eigen::Vector3d(b[0], b[1], b[2]);
    for (const auto& other : agents) {
      if (other->side == protocol::Side::kUnknown) continue;
      VisibleRobot r;
      r.team = other->team;
      r.unum = other->unum;
      r.self = other.get() == &observer;
      const std::pair<protocol::PlayerPart, BodyPartId> parts[] = {
          {protocol::PlayerPart::kHead, BodyPartId::kHead},
          {protocol::PlayerPart::kRLowerArm, BodyPartId::kRLowerArm},
          {protocol::PlayerPart::kLLowerArm, BodyPartId::kLLowerArm},
          {protocol::PlayerPart::kRFoot, BodyPartId::kRFoot},
          {protocol::PlayerPart::kLFoot, BodyPartId::kLFoot}};
      for (const auto& [seen, part] : parts)
        r.parts.emplace_back(seen, other->body->pose(part).translation());
      world.robots.push_back(std::move(r));
    }
    VisionParams params;
    params.noise = config.visionNoise;
    const Eigen::Vector3d error = config.visionNoise ? observer.cameraOffset : Eigen::Vector3d::Zero();
    const Eigen::Isometry3d camera = observer.body->pose(BodyPartId::kHead);
    protocol::Vision v = see(camera, error, world, params, observer.rng);
    if (config.groundTruthVision) {
      const Eigen::Isometry3d torso = observer.body->pose(BodyPartId::kTorso);
      v.myPos = torso.translation();
      const Eigen::Vector3d forward = torso.linear() * Eigen::Vector3d::UnitY();
      v.myOrienDeg = robot::radToDeg(std::atan2(forward.y(), forward.x()));
      v.ballPos = world.ball;
    }
    return v;
  }

  AgentState& agent(AgentId id) {
    for (auto& a : agents) {
      if (a->id == id) return *a;
    }
    throw std::out_of_range("simulation: no agent with id " + std::to_string(id));
  }
  const AgentState& agent(AgentId id) const { return const_cast<Impl*>(this)->agent(id); }

  SimConfig config;
  dWorldID world;
  dSpaceID space;
  dGeomID ground;
  dBodyID ball;
  dGeomID ballGeom;
  std::vector<dGeomID> goalGeoms;
  GeomTag groundTag, ballTag, goalTag;
  std::unique_ptr<ContactStep> contacts;
  dThreadingImplementationID threading = nullptr;
  dThreadingThreadPoolID pool = nullptr;
  std::vector<std::unique_ptr<AgentState>> agents;
  AgentId nextId = 0;
  std::uint64_t cycle = 0;
  GameStatus game;
  std::optional<BallTouch> lastTouch;
  std::vector<Utterance> said;   // this cycle, heard after the next step
  std::vector<Utterance> heard;  // said in the cycle before the last step
};

Simulation::Simulation(SimConfig config) : impl_(std::make_unique<Impl>(config)) {}
Simulation::~Simulation() = default;

const SimConfig& Simulation::config() const {
  return impl_->config;
}

AgentId Simulation::addAgent(int robotType) {
  const robot::BodyModel& model = robot::BodyModel::forType(robotType);
  ensureOde();
  const AgentId id = impl_->nextId++;
  auto state = std::make_unique<AgentState>(
      AgentState{id,
                 robotType,
                 std::make_unique<NaoBody>(impl_->world, impl_->space, model, uprightPose(spawnPoint(id), 0)),
                 {},
                 0,
                 protocol::Side::kUnknown,
                 "",
                 false,
                 Eigen::Vector3d::Zero(),
                 Eigen::Vector3d(0, 0, -physics::kGravity),
                 Rng(Rng::derive(impl_->config.seed, id)),
                 Eigen::Vector3d::Zero()});
  for (int k = 0; k < 3; ++k)
    state->cameraOffset[k] = state->rng.uniform(-0.005, 0.005);
  impl_->agents.push_back(std::move(state));
  return id;
}

void Simulation::removeAgent(AgentId id) {
  auto& list = impl_->agents;
  const auto it = std::find_if(list.begin(), list.end(), [id](const auto& a) { return a->id == id; });
  if (it == list.end()) throw std::out_of_range("simulation: no agent with id " + std::to_string(id));
  list.erase(it);
}

bool Simulation::hasAgent(AgentId id) const {
  return std::any_of(impl_->agents.begin(), impl_->agents.end(), [id](const auto& a) { return a->id == id; });
}

std::vector<AgentId> Simulation::agents() const {
  std::vector<AgentId> ids;
  for (const auto& a : impl_->agents)
    ids.push_back(a->id);
  return ids;
}

void Simulation::setTeam(AgentId id, int unum, protocol::Side side, const std::string& teamName) {
  AgentState& a = impl_->agent(id);
  a.unum = unum;
  a.side = side;
  a.team = teamName;
  a.identityPending = true;
  if (side == protocol::Side::kLeft && impl_->game.teamLeft.empty()) impl_->game.teamLeft = teamName;
  if (side == protocol::Side::kRight && impl_->game.teamRight.empty()) impl_->game.teamRight = teamName;
}

bool Simulation::beam(AgentId id, double x, double y, double rotDeg) {
  AgentState& a = impl_->agent(id);
  if (!impl_->game.beamAllowed() || a.side == protocol::Side::kUnknown) return false;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(rotDeg)) return false;
  x = std::clamp(x, -field::kHalfLength, 0.0);
  y = std::clamp(y, -field::kHalfWidth, field::kHalfWidth);
  if (impl_->config.beamNoise) {
    x += a.rng.uniform(-kBeamNoiseXY, kBeamNoiseXY);
    y += a.rng.uniform(-kBeamNoiseXY, kBeamNoiseXY);
    rotDeg += a.rng.uniform(-kBeamNoiseRotDeg, kBeamNoiseRotDeg);
  }
  if (a.side == protocol::Side::kRight) {
    x = -x;
    y = -y;
    rotDeg += 180;
  }
  a.body->placeTorso(uprightPose({x, y, kBeamHeight}, rotDeg));
  a.previousTorsoVelocity.setZero();
  return true;
}

void Simulation::place(AgentId id, const Eigen::Vector3d& torsoPosition, double yawDeg) {
  AgentState& a = impl_->agent(id);
  if (!torsoPosition.allFinite() || !std::isfinite(yawDeg)) {
    throw std::invalid_argument("simulation: place of agent " + std::to_string(id) + " to a non-finite pose");
  }
  a.body->placeTorso(uprightPose(torsoPosition, yawDeg));
  a.previousTorsoVelocity.setZero();
}

void Simulation::setPosture(AgentId id, const robot::JointArray& angles) {
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (!std::isfinite(angles[i])) {
      throw std::invalid_argument("simulation: posture of agent " + std::to_string(id) + ": " +
                                  std::string(robot::kJoints[i].perceptor) + " is not finite");
    }
  }
  impl_->agent(id).body->setPosture(angles);
}

void Simulation::setJointVelocity(AgentId id, JointId joint, double velocity) {
  AgentState& a = impl_->agent(id);
  const robot::HingeSpec* h = a.body->model().hinge(joint);
  if (h == nullptr || !std::isfinite(velocity)) return;
  a.targetVelocity[robot::index(joint)] = std::clamp(velocity, -h->maxSpeed, h->maxSpeed);
}

void Simulation::setJointVelocities(AgentId id, const protocol::Action& action) {
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
    if (action.jointVelocities[i]) setJointVelocity(id, robot::jointAt(i), *action.jointVelocities[i]);
  }
}

bool Simulation::validSayMessage(const std::string& message) {
  if (message.empty() || message.size() > kMaxSayLength) return false;
  return std::all_of(message.begin(), message.end(),
                     [](char c) { return c > 0x20 && c <= 0x7E && c != '(' && c != ')'; });
}

bool Simulation::say(AgentId id, const std::string& message) {
  AgentState& a = impl_->agent(id);
  if (a.side == protocol::Side::kUnknown || !validSayMessage(message)) return false;
  impl_->said.push_back(
      {id, a.side, a.team, message, impl_->game.gameTime, a.body->pose(BodyPartId::kHead).translation()});
  return true;
}

void Simulation::step() {
  Impl& s = *impl_;
  ensureOde();
  s.heard.swap(s.said);
  s.said.clear();
  for (auto& a : s.agents) {
    a->body->applyMotors(a->targetVelocity);
    a->body->applyDrag();
    a->previousTorsoVelocity = a->body->linearVelocity(BodyPartId::kTorso);
    a->body->footLoads() = {};
  }
  const dReal* v = dBodyGetLinearVel(s.ball);
  const dReal* w = dBodyGetAngularVel(s.ball);
  dBodyAddForce(s.ball, -physics::kBallLinearDrag * v[0], -physics::kBallLinearDrag * v[1],
                -physics::kBallLinearDrag * v[2]);
  dBodyAddTorque(s.ball, -physics::kBallAngularDrag * w[0], -physics::kBallAngularDrag * w[1],
                 -physics::kBallAngularDrag * w[2]);

  s.contacts->collide();
  dWorldStep(s.world, physics::kStep);
  s.contacts->finish();
  ++s.cycle;
  if (const NaoBody* toucher = s.contacts->ballToucher()) {
    for (const auto& a : s.agents) {
      if (a->body.get() == toucher) s.lastTouch = BallTouch{a->id, a->side, s.cycle};
    }
  }

  const Eigen::Vector3d gravity(0, 0, physics::kGravity);
  for (auto& a : s.agents) {
    const Eigen::Vector3d vel = a->body->linearVelocity(BodyPartId::kTorso);
    a->acceleration = (vel - a->previousTorsoVelocity) / physics::kStep - gravity;
  }
  if (s.game.playMode != protocol::PlayMode::kBeforeKickOff &&
      s.game.playMode != protocol::PlayMode::kGameOver) {
    s.game.gameTime += physics::kStep;
  }
}

void Simulation::stepPhysicsOnly() {
  ensureOde();
  impl_->contacts->collide();
  dWorldStep(impl_->world, physics::kStep);
  impl_->contacts->finish();
}

std::uint64_t Simulation::cycle() const {
  return impl_->cycle;
}
double Simulation::time() const {
  return impl_->config.startTime + static_cast<double>(impl_->cycle) * physics::kStep;
}

protocol::Perception Simulation::perceive(AgentId id) {
  Impl& s = *impl_;
  AgentState& a = s.agent(id);
  const NaoBody& body = *a.body;
  protocol::Perception p;
  p.time = time();

  protocol::GameState gs;
  if (a.identityPending) {
    gs.unum = a.unum;
    gs.side = a.side;
    a.identityPending = false;
  }
  gs.scoreLeft = s.game.scoreLeft;
  gs.scoreRight = s.game.scoreRight;
  gs.gameTime = s.game.gameTime;
  gs.playMode = s.game.playMode;
  gs.playModeName = std::string(protocol::playModeName(s.game.playMode));
  p.gameState = gs;

  const Eigen::Isometry3d torso = body.pose(BodyPartId::kTorso);
  const Eigen::Matrix3d toTorso = torso.linear().transpose();
  p.gyroDegPerSec = toTorso * body.angularVelocity(BodyPartId::kTorso) * (180.0 / robot::kPi);
  p.acceleration = toTorso * a.acceleration;

  for (const robot::BodyPart& part : body.model().parts()) {
    if (!part.joint) continue;
    p.jointAnglesDeg[robot::index(part.joint->id)] = robot::radToDeg(body.angle(part.joint->id));
  }

  const std::array<std::pair<BodyPartId, const char*>, 2> feet{
      {{BodyPartId::kLFoot, "lf"}, {BodyPartId::kRFoot, "rf"}}};
  for (std::size_t f = 0; f < feet.size(); ++f) {
    const FootLoad& load = body.footLoads()[f];
    if (load.weight <= 0) continue;
    const Eigen::Isometry3d foot = body.pose(feet[f].first);
    protocol::ForceResistance frp;
    frp.name = feet[f].second;
    frp.center = foot.inverse() * (load.weightedPoint / load.weight);
    frp.force = foot.linear().transpose() * load.force;
    p.forces.push_back(frp);
  }

  p.heard = s.hear(a);

  if (s.config.visionInterval > 0 && s.cycle % static_cast<std::uint64_t>(s.config.visionInterval) == 0) {
    p.vision = s.vision(a);
  }
  return p;
}

AgentTruth Simulation::truth(AgentId id) const {
  const AgentState& a = impl_->agent(id);
  AgentTruth t;
  t.id = a.id;
  t.robotType = a.robotType;
  t.unum = a.unum;
  t.side = a.side;
  t.team = a.team;
  const dReal* p = dBodyGetPosition(a.body->body(BodyPartId::kTorso));
  const dReal* q = dBodyGetQuaternion(a.body->body(BodyPartId::kTorso));
  t.torsoPosition = Eigen::Vector3d(p[0], p[1], p[2]);
  t.torsoOrientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return t;
}

Eigen::Isometry3d Simulation::partPose(AgentId id, BodyPartId part) const {
  return impl_->agent(id).body->pose(part);
}

robot::JointArray Simulation::jointAngles(AgentId id) const {
  const NaoBody& body = *impl_->agent(id).body;
  robot::JointArray q{};
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i)
    q[i] = body.angle(robot::jointAt(i));
  return q;
}

std::vector<std::pair<BodyPartId, BodyPartId>> Simulation::selfCollisions(AgentId id) const {
  return impl_->agent(id).body->selfCollisions();
}

Eigen::Vector3d Simulation::torsoLinearVelocity(AgentId id) const {
  return impl_->agent(id).body->linearVelocity(BodyPartId::kTorso);
}

Eigen::Vector3d Simulation::ballPosition() const {
  const dReal* p = dBodyGetPosition(impl_->ball);
  return {p[0], p[1], p[2]};
}

Eigen::Vector3d Simulation::ballVelocity() const {
  const dReal* v = dBodyGetLinearVel(impl_->ball);
  return {v[0], v[1], v[2]};
}

void Simulation::setBall(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  if (!position.allFinite() || !velocity.allFinite()) {
    throw std::invalid_argument("simulation: ball position or velocity is not finite");
  }
  dBodySetPosition(impl_->ball, position.x(), position.y(), position.z());
  dBodySetLinearVel(impl_->ball, velocity.x(), velocity.y(), velocity.z());
  dBodySetAngularVel(impl_->ball, 0, 0, 0);
}

std::optional<Simulation::BallTouch> Simulation::lastBallTouch() const {
  return impl_->lastTouch;
}

GameStatus& Simulation::game() {
  return impl_->game;
}

const GameStatus& Simulation::game() const {
  return impl_->game;
}

}  // namespace roost::sim
