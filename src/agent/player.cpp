#include "roost/agent/player.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <utility>

#include "roost/agent/leaves.hpp"
#include "roost/behavior/player_classes.hpp"
#include "roost/protocol/action_codec.hpp"
#include "roost/skills/walk_control.hpp"

namespace roost::agent {

namespace {

world::WorldModelConfig worldConfig(const PlayerOptions& options) {
  world::WorldModelConfig c;
  c.teamName = options.team;
  c.unum = options.unum;
  return c;
}

constexpr double kCycleSeconds = 0.02;
// A beam of a lying robot waits until its joints are this close to the stand posture (rad), at most so long
// (s): from lying the posture is reached in ~0.4 s.
constexpr double kBeamPostureTolerance = 5.0 * std::numbers::pi / 180.0;
constexpr double kBeamPostureWait = 1.5;

bool beamAllowedIn(protocol::PlayMode mode) {
  return mode == protocol::PlayMode::kBeforeKickOff || mode == protocol::PlayMode::kGoalLeft ||
         mode == protocol::PlayMode::kGoalRight;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines)
    out += (out.empty() ? "" : "; ") + l;
  return out;
}

}  // namespace

Player::Player(PlayerOptions options, AgentConfig config, LogSink log)
    : options_(std::move(options)),
      config_(std::move(config)),
      player_(config_.player(options_.unum == 0 ? 1 : options_.unum)),
      robotType_(options_.robotType.value_or(player_.robotType)),
      log_(std::move(log)),
      world_(worldConfig(options_)),
      motion_(makeMotionSystem()) {
  info_.unum = player_.unum;
  info_.playerClass = player_.playerClass;
  info_.home = {player_.beamX, player_.beamY};
  info_.robotType = robotType_;
  // The skills saturate at the loaded gait's full-amplitude request (conf/gaits/omni.xml: 0.3 m/s, 0.16 m/s,
  // 0.9 rad/s). Until session 7 they kept PlayerInfo's default, the gait's <speed> of session 1 (0.24 rad/s),
  // so every turn ran at a quarter of what the re-tuned gait does (47 deg/s in place, docs/motion.md).
  info_.maxWalk = motion_.gait().gait().maxSpeed;
  registerAgentBehaviors(registry_);
  loadTree();
  context_.bind(std::as_const(world_)).bind(request_).bind(std::as_const(info_)).bind(events_);
  if (!options_.beliefLog.empty()) beliefLog_ = std::make_unique<BeliefLog>(options_.beliefLog);
}

void Player::log(LogLevel level, const std::string& text) const {
  if (log_) log_(level, text);
}

motion::MotionSystem Player::makeMotionSystem() {
  motion::MotionConfig mc;
  mc.jointCount = robot::jointCountForType(robotType_);
  mc.robotType = robotType_;  // plays NAME_typeT.mot for this body where the team ships one
  mc.gain = config_.controllerGain;
  if (!config_.getUpFront.empty()) mc.getUpFront = config_.getUpFront;
  if (!config_.getUpBack.empty()) mc.getUpBack = config_.getUpBack;
  if (config_.holdRestWhileRobotAtFeet) mc.holdRestWhileRobotAtFeet = *config_.holdRestWhileRobotAtFeet;
  if (config_.rollFirstIfRobotAtFeet) mc.rollFirstIfRobotAtFeet = *config_.rollFirstIfRobotAtFeet;
  if (config_.rollFirstIfBallAtFeet) mc.rollFirstIfBallAtFeet = *config_.rollFirstIfBallAtFeet;
  if (config_.rollFirstFromBack) mc.rollFirstFromBack = *config_.rollFirstFromBack;
  if (config_.rollAfterFailedBack) mc.rollAfterFailedBack = *config_.rollAfterFailedBack;
  std::vector<std::string> errors;
  auto system = motion::MotionSystem::fromConf(config_.confDir, mc, errors);
  for (const auto& e : errors)
    log(LogLevel::kWarn, "motion: " + e);
  return system;
}

void Player::loadTree() {
  if (config_.sourceFile.empty()) return;
  const auto classes = behavior::loadPlayerClasses(config_.sourceFile);
  for (const auto& d : classes.diagnostics)
    log(LogLevel::kWarn, d.str());
  if (!classes.classes) return;
  if (!config_.strategyFile.empty()) {
    strategy_ = TeamStrategyHook::create(
        config_.strategyFile, *classes.classes, registry_,
        [this](bool warn, const std::string& line) { log(warn ? LogLevel::kWarn : LogLevel::kInfo, line); });
  }
  const behavior::PlayerClass* cls = classes.classes->byName(player_.playerClass);
  if (!cls) cls = classes.classes->forUniform(player_.unum);
  if (!cls) {
    log(LogLevel::kWarn, "no behavior tree for player class '" + player_.playerClass + "': standing only");
    return;
  }
  tree_.emplace(cls->tree, registry_, behavior::LoadOptions{cls->root},
                [this](const std::string& line) { log(LogLevel::kInfo, line); });
  if (!tree_->tree()) {
    log(LogLevel::kError,
        "behavior tree " + cls->tree + " did not load: " + behavior::format(tree_->lastDiagnostics()));
  } else {
    log(LogLevel::kInfo, "playing " + cls->name + " from " + cls->tree);
  }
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
  if (!mode || !world_.sideKnown() || !beamAllowedIn(*mode)) return false;
  // Once per stretch of a beam-allowing mode: again after a goal, not every cycle (a beam resets the
  // robot's velocities and drops it from 0.4 m).
  return beamedInMode_ != mode;
}

bool Player::mySayTurn() const {
  // Teammates take turns, one per cycle, since the server delivers at most one teammate's message a cycle.
  const int unum = world_.unum();
  if (unum < 1 || !world_.sideKnown()) return false;
  const auto cycle = static_cast<long long>(std::llround(world_.time() / kCycleSeconds));
  return cycle % 11 == unum - 1;
}

void Player::think() {
  request_ = motion::MotionRequest{};
  behavior::LiveTree* tree = tree_ ? &*tree_ : nullptr;
  // With a team strategy the role's task tree plays, PlayerInfo carrying the role's target as home.
  if (strategy_) {
    if (behavior::LiveTree* role = strategy_->think(world_, info_)) tree = role;
  }
  trace_.clear();
  if (!tree) return;
  tree->reloadIfChanged();  // logs what changed, or why the new file was refused
  if (!tree->tree()) return;
  // The belief log records the active path, so the tick is traced for it too.
  tree->tick(context_, world_.time(), options_.trace || beliefLog_ ? &trace_ : nullptr);
  for (const auto& line : events_.lines)
    log(LogLevel::kInfo, line);
  events_.lines.clear();
  if (request_.kind == motion::MotionRequest::Kind::kWalk)
    request_.walk = skills::limitTurnWhileStepping(request_.walk, info_.maxWalk);
  if (options_.trace) {
    log(LogLevel::kDebug, "tree: " + trace_.compact());
    if (const auto changes = trace_.changes(); !changes.empty()) log(LogLevel::kInfo, "tree: " + changes);
  }
}

std::vector<std::string> Player::activeBehaviorPath() const {
  std::vector<std::string> path;
  for (const auto& e : trace_.entries)
    if (e.kind == behavior::TraceEntry::Kind::Node) path.push_back(e.name);
  return path;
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

  if (pendingOdometry_) world_.addOdometry(*pendingOdometry_);
  pendingOdometry_.reset();
  const auto& report = world_.update(perception_);
  if (!report.rejected.empty()) log(LogLevel::kWarn, "perception: " + joined(report.rejected));
  if (world_.playMode() && !beamAllowedIn(*world_.playMode())) beamedInMode_.reset();

  const bool beamDue = shouldBeam();
  if (!beamDue) {
    beamWaitSince_.reset();
  } else if (!beamWaitSince_ && (world_.fallen() || motion_.gettingUp())) {
    // The server puts a beamed robot upright with its joints as they are: from a get-up's squat or a
    // lying pose it falls straight away. The stand posture first (bounded: a joint may be held).
    beamWaitSince_ = world_.time();
  }
  const bool beamReady =
      !beamWaitSince_ ||
      motion::MotionSystem::standPostureError(world_.body().joints()) <= kBeamPostureTolerance ||
      world_.time() - *beamWaitSince_ >= kBeamPostureWait;
  if (beamDue && beamReady) {
    beamWaitSince_.reset();
    action.beam = protocol::BeamRequest{player_.beamX, player_.beamY, player_.beamRotDeg};
    world_.notifyBeam(player_.beamX, player_.beamY, player_.beamRotDeg);
    motion_.placedUpright();
    beamedInMode_ = world_.playMode();
    log(LogLevel::kInfo,
        "beam to (" + std::to_string(player_.beamX) + ", " + std::to_string(player_.beamY) + ")");
  }

  kickOffHold_.update(world_);
  info_.kickOffHold = kickOffHold_.holding();
  think();
  if (beamWaitSince_) {
    request_ = motion::MotionRequest{};
    request_.kind = motion::MotionRequest::Kind::kPosture;
    request_.posture = "stand";
    request_.interrupt = true;
  }
  motion_.holdForBeam(beamWaitSince_.has_value());
  if (beliefLog_) beliefLog_->write(world_, activeBehaviorPath());

  motion::MotionInput input;
  input.time = world_.time();
  input.angles = world_.body().joints();
  input.gyroDegPerSec = world_.gyroDegPerSec();
  input.acc = world_.acceleration();
  const auto& motion = motion_.step(input, request_);
  if (!motion.error.empty()) log(LogLevel::kWarn, "motion: " + motion.error);
  if (!motion_.gait().idle()) {
    // What the gait believes it walks during the coming cycle, for the localizer's prediction.
    const auto walk = motion_.gait().currentRequest();
    world::Odometry odometry;
    odometry.delta = {walk.vx * kCycleSeconds, walk.vy * kCycleSeconds, walk.omega * kCycleSeconds};
    pendingOdometry_ = odometry;
  }
  if (mySayTurn()) {
    const std::string message = world_.sayMessage();
    if (!protocol::sayMessageError(message)) action.say = message;
  }
  const std::size_t joints = robot::jointCountForType(robotType_);
  for (std::size_t j = 0; j < joints; ++j)
    action.jointVelocities[j] = motion.velocity[j];

  if (auto error = protocol::writeAction(action, out)) {
    log(LogLevel::kError, "cannot write the action: " + *error);
    out.clear();
    if (options_.sync) out = "(syn)";
  }
  return out;
}

}  // namespace roost::agent
