#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "roost/sim/vision.hpp"
#include "simulation_impl.hpp"

namespace roost::sim {

using robot::BodyPartId;

std::vector<protocol::HeardMessage> Simulation::Impl::hear(const AgentState& listener) const {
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

void Simulation::Impl::gatherVisible() {
  if (visibleVersion == version) return;
  VisibleWorld& world = visible;
  world.robots.clear();
  visibleIds.clear();
  const dReal* b = dBodyGetPosition(ball);
  world.ball = Eigen::Vector3d(b[0], b[1], b[2]);
  for (const auto& other : agents) {
    if (other->side == protocol::Side::kUnknown) continue;
    VisibleRobot r;
    r.team = other->team;
    r.unum = other->unum;
    const std::pair<protocol::PlayerPart, BodyPartId> parts[] = {
        {protocol::PlayerPart::kHead, BodyPartId::kHead},
        {protocol::PlayerPart::kRLowerArm, BodyPartId::kRLowerArm},
        {protocol::PlayerPart::kLLowerArm, BodyPartId::kLLowerArm},
        {protocol::PlayerPart::kRFoot, BodyPartId::kRFoot},
        {protocol::PlayerPart::kLFoot, BodyPartId::kLFoot}};
    for (const auto& [seen, part] : parts)
      r.parts.emplace_back(seen, other->body->pose(part).translation());
    world.robots.push_back(std::move(r));
    visibleIds.push_back(other->id);
  }
  visibleVersion = version;
}

protocol::Vision Simulation::Impl::vision(AgentState& observer) {
  gatherVisible();
  VisibleWorld& world = visible;
  for (std::size_t i = 0; i < world.robots.size(); ++i)
    world.robots[i].self = visibleIds[i] == observer.id;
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

namespace {

protocol::GameState gameState(const GameStatus& game) {
  protocol::GameState gs;
  gs.scoreLeft = game.scoreLeft;
  gs.scoreRight = game.scoreRight;
  gs.gameTime = game.gameTime;
  gs.playMode = game.playMode;
  gs.playModeName = std::string(protocol::playModeName(game.playMode));
  return gs;
}

}  // namespace

protocol::Perception Simulation::perceiveWithoutBody(int robotType) const {
  if (robotType < 0 || robotType > 4) {
    throw std::invalid_argument("simulation: robot type " + std::to_string(robotType) + " is outside 0-4");
  }
  protocol::Perception p;
  p.time = time();
  p.gameState = gameState(impl_->game);
  p.gyroDegPerSec = Eigen::Vector3d::Zero();
  p.acceleration = Eigen::Vector3d(0, 0, -physics::kGravity);
  for (std::size_t j = 0; j < robot::jointCountForType(robotType); ++j)
    p.jointAnglesDeg[j] = 0.0;
  return p;
}

protocol::Perception Simulation::perceive(AgentId id) {
  Impl& s = *impl_;
  AgentState& a = s.agent(id);
  if (s.prepared && a.readyToStep)
    throw std::logic_error("simulation: perceive of agent " + std::to_string(id) +
                           " after readyToStep: its island may have been stepped");
  const NaoBody& body = *a.body;
  protocol::Perception p;
  p.time = time();

  protocol::GameState gs = gameState(s.game);
  if (a.identityPending) {
    gs.unum = a.unum;
    gs.side = a.side;
    a.identityPending = false;
  }
  p.gameState = gs;

  const Eigen::Isometry3d torso = body.pose(BodyPartId::kTorso);
  const Eigen::Matrix3d toTorso = torso.linear().transpose();
  p.gyroDegPerSec = toTorso * body.angularVelocity(BodyPartId::kTorso) * (180.0 / robot::kPi);
  p.acceleration = toTorso * a.acceleration;

  for (const robot::BodyPart* partPtr : body.allParts()) {
    const robot::BodyPart& part = *partPtr;
    if (!part.joint) continue;
    p.jointAnglesDeg[robot::index(part.joint->id)] = robot::radToDeg(body.angle(part.joint->id));
  }

  const std::array<const char*, 4> footNames{"lf", "rf", "lf1", "rf1"};  // the order of footLoads()
  for (std::size_t f = 0; f < footNames.size(); ++f) {
    const FootLoad& load = body.footLoads()[f];
    if (load.weight <= 0) continue;
    const Eigen::Isometry3d& foot = load.footPose;
    protocol::ForceResistance frp;
    frp.name = footNames[f];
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

}  // namespace roost::sim
