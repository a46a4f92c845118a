#include "roost/agent/player.hpp"

#include "roost/motion/posture.hpp"
#include "roost/protocol/action_codec.hpp"

namespace roost::agent {

namespace {

world::WorldModelConfig worldConfig(const PlayerOptions& options) {
  world::WorldModelConfig c;
  c.teamName = options.team;
  c.unum = options.unum;
  return c;
}

bool beamAllowedIn(protocol::PlayMode mode) {
  return mode == protocol::PlayMode::kBeforeKickOff || mode == protocol::PlayMode::kGoalLeft ||
         mode == protocol::PlayMode::kGoalRight;
}

}  // namespace

Player::Player(PlayerOptions options, AgentConfig config, LogSink log)
    : options_(std::move(options)),
      config_(std::move(config)),
      player_(config_.player(options_.unum == 0 ? 1 : options_.unum)),
      robotType_(options_.robotType.value_or(player_.robotType)),
      log_(std::move(log)),
      world_(worldConfig(options_)),
      controller_(robot::jointCountForType(robotType_), config_.controllerGain),
      posture_(motion::standPosture()) {}

void Player::log(LogLevel level, const std::string& text) const {
  if (log_) log_(level, text);
}

std::string Player::greeting() const {
  protocol::Action action;
  action.scene = protocol::SceneRequest{"rsg/agent/nao/nao_hetero.rsg", robotType_};
  action.syn = options_.sync;
  std::string out;
  protocol::writeAction(action, out);
  return out;
}

bool Player::shouldBeam() const {
  const auto mode = world_.playMode();
  if (!mode || !sideKnown_ || !beamAllowedIn(*mode)) return false;
  // Once per stretch of a beam-allowing mode: again after a goal, not every cycle (a beam resets the
  // robot's velocities and drops it from 0.4 m).
  return beamedInMode_ != mode;
}

std::string Player::onMessage(std::string_view message) {
  protocol::Action action;
  action.syn = options_.sync;
  if (!initSent_) {
    action.init = protocol::InitRequest{options_.unum, options_.team};
    initSent_ = true;
  }
  std::string out;
  if (!parser_.parse(message, perception_)) {
    ++badMessages_;
    log(LogLevel::kError, "server message rejected at " + parser_.report().error->describe());
    if (action.init || action.syn) protocol::writeAction(action, out);
    return out;
  }
  for (const auto& w : parser_.report().warnings)
    log(LogLevel::kWarn, "server message: " + w.describe());
  ++cycles_;

  if (perception_.gameState && perception_.gameState->side != protocol::Side::kUnknown) sideKnown_ = true;
  const auto& report = world_.update(perception_);
  for (const auto& line : report.rejected)
    log(LogLevel::kWarn, "perception: " + line);
  if (world_.playMode() && !beamAllowedIn(*world_.playMode())) beamedInMode_.reset();

  if (shouldBeam()) {
    action.beam = protocol::BeamRequest{player_.beamX, player_.beamY, player_.beamRotDeg};
    world_.notifyBeam(player_.beamX, player_.beamY, player_.beamRotDeg);
    beamedInMode_ = world_.playMode();
    log(LogLevel::kInfo,
        "beam to (" + std::to_string(player_.beamX) + ", " + std::to_string(player_.beamY) + ")");
  }

  const auto control = controller_.step(world_.body().joints(), posture_);
  for (const auto& e : control.errors(world_.body().joints(), posture_))
    log(LogLevel::kWarn, "joint control: " + e);
  const std::size_t joints = robot::jointCountForType(robotType_);
  for (std::size_t j = 0; j < joints; ++j)
    action.jointVelocities[j] = control.velocity[j];

  if (auto error = protocol::writeAction(action, out)) {
    log(LogLevel::kError, "cannot write the action: " + *error);
    out.clear();
    if (options_.sync) out = "(syn)";
  }
  return out;
}

}  // namespace roost::agent
