#include "roost/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "drag.hpp"
#include "ode_runtime.hpp"
#include "roost/sim/field.hpp"
#include "simulation_impl.hpp"

namespace roost::sim {

using robot::BodyPartId;
using robot::JointId;

Simulation::Simulation(SimConfig config) : impl_(std::make_unique<Impl>(config)) {}
Simulation::~Simulation() = default;

const SimConfig& Simulation::config() const {
  return impl_->config;
}

AgentId Simulation::Impl::add(int robotType, std::uint32_t slot, std::uint64_t stream) {
  requireNotPrepared("adding a robot");
  const robot::BodyModel& model = robot::BodyModel::forType(robotType);
  ensureOde();
  const AgentId id = nextId++;
  auto state = std::make_unique<AgentState>(
      id, robotType, std::make_unique<NaoBody>(world, space, model, uprightPose(spawnPoint(slot), 0)),
      config.seed, stream);
  for (int k = 0; k < 3; ++k)
    state->cameraOffset[k] = state->rng.uniform(-0.005, 0.005);
  agents.push_back(std::move(state));
  ++version;
  return id;
}

AgentId Simulation::addAgent(int robotType) {
  const AgentId id = impl_->nextId;
  return impl_->add(robotType, id, id);
}

AgentId Simulation::addPlayer(int robotType, int unum, protocol::Side side, const std::string& teamName) {
  if (side == protocol::Side::kUnknown || unum < 1) {
    throw std::invalid_argument("simulation: a player needs a side and a uniform number >= 1 (got " +
                                std::to_string(unum) + ")");
  }
  const AgentId id = impl_->add(robotType, playerSlot(side, unum), playerStream(side, unum));
  setTeam(id, unum, side, teamName);
  return id;
}

void Simulation::removeAgent(AgentId id) {
  impl_->requireNotPrepared("removeAgent");
  auto& list = impl_->agents;
  const auto it = std::find_if(list.begin(), list.end(), [id](const auto& a) { return a->id == id; });
  if (it == list.end()) throw std::out_of_range("simulation: no agent with id " + std::to_string(id));
  list.erase(it);
  ++impl_->version;
  auto& contacts = impl_->robotContacts;
  contacts.erase(std::remove_if(contacts.begin(), contacts.end(),
                                [id](const RobotContact& c) { return c.a == id || c.b == id; }),
                 contacts.end());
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
  ++impl_->version;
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
  impl_->requireNotPrepared("beam");
  a.body->placeTorso(uprightPose({x, y, kBeamHeight}, rotDeg));
  a.previousTorsoVelocity.setZero();
  ++impl_->version;
  return true;
}

void Simulation::place(AgentId id, const Eigen::Vector3d& torsoPosition, double yawDeg) {
  impl_->requireNotPrepared("place");
  AgentState& a = impl_->agent(id);
  if (!torsoPosition.allFinite() || !std::isfinite(yawDeg)) {
    throw std::invalid_argument("simulation: place of agent " + std::to_string(id) + " to a non-finite pose");
  }
  a.body->placeTorso(uprightPose(torsoPosition, yawDeg));
  a.previousTorsoVelocity.setZero();
  ++impl_->version;
}

void Simulation::move(AgentId id, const Eigen::Vector3d& torsoPosition) {
  impl_->requireNotPrepared("move");
  AgentState& a = impl_->agent(id);
  if (!torsoPosition.allFinite()) {
    throw std::invalid_argument("simulation: move of agent " + std::to_string(id) + " to a non-finite place");
  }
  Eigen::Isometry3d pose = a.body->pose(BodyPartId::kTorso);
  pose.translation() = torsoPosition;
  a.body->placeTorso(pose);
  a.previousTorsoVelocity.setZero();
  ++impl_->version;
}

double Simulation::lowestPointZ(AgentId id) const {
  return impl_->agent(id).body->lowestPoint();
}

void Simulation::setPosture(AgentId id, const robot::JointArray& angles) {
  impl_->requireNotPrepared("setPosture");
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (!std::isfinite(angles[i])) {
      throw std::invalid_argument("simulation: posture of agent " + std::to_string(id) + ": " +
                                  std::string(robot::kJoints[i].perceptor) + " is not finite");
    }
  }
  impl_->agent(id).body->setPosture(angles);
  ++impl_->version;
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
  const Eigen::Vector3d head =
      a.headBeforeStep ? *a.headBeforeStep : Eigen::Vector3d(a.body->pose(BodyPartId::kHead).translation());
  impl_->said.push_back({id, a.side, a.team, message, impl_->game.gameTime, head});
  return true;
}

void Simulation::Impl::applyBallDrag() {
  addDrag(ball, physics::kBallLinearDrag, physics::kBallAngularDrag);
}

void Simulation::step() {
  Impl& s = *impl_;
  ensureOde();
  s.heard.swap(s.said);
  s.said.clear();
  if (s.prepared) {  // the overlapped step (simulation_overlap.cpp): the islands not stepped yet
    for (auto& a : s.agents)
      readyToStep(a->id);
    s.prepared = false;
    for (auto& a : s.agents)
      a->headBeforeStep.reset();
    s.batches->finish();
    for (auto& a : s.agents)
      a->body->footLoads() = {};
    s.contacts->finish();
  } else {
    for (auto& a : s.agents) {
      s.applyMotors(*a);
      a->body->applyDrag();
      a->previousTorsoVelocity = a->body->linearVelocity(BodyPartId::kTorso);
      a->body->footLoads() = {};
    }
    s.applyBallDrag();
    s.stepPhysics();
  }
  ++s.version;
  for (auto& a : s.agents) {
    auto& loads = a->body->footLoads();
    loads[0].footPose = a->body->pose(BodyPartId::kLFoot);
    loads[1].footPose = a->body->pose(BodyPartId::kRFoot);
    if (a->body->model().params().useToe) {
      loads[2].footPose = a->body->pose(BodyPartId::kLToe);
      loads[3].footPose = a->body->pose(BodyPartId::kRToe);
    }
  }
  ++s.cycle;
  if (const NaoBody* toucher = s.contacts->ballToucher()) {
    for (const auto& a : s.agents) {
      if (a->body.get() == toucher) s.lastTouch = BallTouch{a->id, a->side, s.cycle};
    }
  }
  s.robotContacts.clear();
  for (const auto& t : s.contacts->robotTouches()) {
    RobotContact c;
    c.point = Eigen::Vector3d(t.point[0], t.point[1], t.point[2]);
    for (const auto& a : s.agents) {
      if (a->body.get() == t.a) c.a = a->id;
      if (a->body.get() == t.b) c.b = a->id;
    }
    s.robotContacts.push_back(c);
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
  impl_->requireNotPrepared("stepPhysicsOnly");
  ensureOde();
  impl_->stepPhysics();
  ++impl_->version;
}

std::uint64_t Simulation::cycle() const {
  return impl_->cycle;
}
double Simulation::time() const {
  return impl_->config.startTime + static_cast<double>(impl_->cycle) * physics::kStep;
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

std::vector<std::pair<BodyPartId, BodyPartId>> Simulation::selfCollisions(AgentId id, double minDepth) const {
  ensureOde();  // dSpaceCollide needs the calling thread's ODE data
  return impl_->agent(id).body->selfCollisions(minDepth);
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
  impl_->requireNotPrepared("setBall");
  if (!position.allFinite() || !velocity.allFinite()) {
    throw std::invalid_argument("simulation: ball position or velocity is not finite");
  }
  dBodySetPosition(impl_->ball, position.x(), position.y(), position.z());
  dBodySetLinearVel(impl_->ball, velocity.x(), velocity.y(), velocity.z());
  dBodySetAngularVel(impl_->ball, 0, 0, 0);
  ++impl_->version;
}

std::optional<Simulation::BallTouch> Simulation::lastBallTouch() const {
  return impl_->lastTouch;
}

std::vector<Simulation::RobotContact> Simulation::robotContacts() const {
  return impl_->robotContacts;
}

void Simulation::freezeJoints(AgentId id, const std::vector<JointId>& joints, double seconds) {
  AgentState& a = impl_->agent(id);
  const auto until = impl_->cycle + static_cast<std::uint64_t>(std::max(0.0, seconds) / physics::kStep + 0.5);
  for (const JointId j : joints)
    a.frozenUntil[robot::index(j)] = std::max(a.frozenUntil[robot::index(j)], until);
}

bool Simulation::jointFrozen(AgentId id, JointId joint) const {
  return impl_->agent(id).frozenUntil[robot::index(joint)] > impl_->cycle;
}

GameStatus& Simulation::game() {
  return impl_->game;
}

const GameStatus& Simulation::game() const {
  return impl_->game;
}

}  // namespace roost::sim
