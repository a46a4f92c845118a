#include "roost/server/soccer_server.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <tuple>

#include "roost/server/scene.hpp"

namespace roost::server {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kCycle = std::chrono::milliseconds(20);

std::shared_ptr<spdlog::logger> serverLogger() {
  if (auto existing = spdlog::get("roost-server")) return existing;
  auto logger = spdlog::stderr_color_mt("roost-server");
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  return logger;
}

sim::SimConfig simConfig(const ServerOptions& options) {
  sim::SimConfig config;
  config.seed = options.seed;
  config.visionNoise = options.visionNoise;
  config.groundTruthVision = options.groundTruth;
  config.threads = options.threads;
  config.adaptiveThreads = options.adaptiveThreads;
  return config;
}

sim::RefereeConfig refereeConfig(const ServerOptions& options) {
  sim::RefereeConfig config;
  config.halfTime = options.halfTime;
  config.seed = options.seed;
  return config;
}

net::ServerOptions netOptions(const ServerOptions& options) {
  net::ServerOptions n;
  n.maxFrameSize = options.maxFrameSize;
  return n;
}

}  // namespace

SoccerServer::SoccerServer(ServerOptions options)
    : options_(std::move(options)),
      log_(serverLogger()),
      net_(netOptions(options_)),
      sim_(simConfig(options_)),
      referee_(sim_, refereeConfig(options_)) {
  auto listener = net_.listen(options_.host, options_.port);
  if (!listener) throw std::runtime_error("cannot listen for agents: " + listener.error());
  if (options_.monitorPort) {
    auto monitors = net_.listen(options_.host, *options_.monitorPort);
    if (!monitors) throw std::runtime_error("cannot listen for monitors: " + monitors.error());
    monitorListener_ = *monitors;
  }
  if (!options_.logFile.empty()) gameLog_.open(options_.logFile);
  lastStep_ = Clock::now();
}

SoccerServer::~SoccerServer() = default;

std::uint16_t SoccerServer::port() const {
  return net_.port(0);
}

std::uint16_t SoccerServer::monitorPort() const {
  return monitorListener_ ? net_.port(*monitorListener_) : 0;
}

std::string SoccerServer::describe(const Session& s) const {
  std::string text = "agent " + std::to_string(s.connection) + " (" + s.peer;
  if (s.stage == Stage::kJoining || s.stage == Stage::kPlaying)
    text += ", " + s.team + " #" + std::to_string(s.unum);
  return text + ")";
}

void SoccerServer::refuse(Session& session, const std::string& reason) {
  log_->warn("{} refused: {}", describe(session), reason);
  net_.close(session.connection, reason);
}

void SoccerServer::dropSession(net::ConnectionId id, const std::string& reason) {
  auto it = sessions_.find(id);
  if (it == sessions_.end()) return;
  Session& s = it->second;
  log_->info("{} left: {}", describe(s), reason);
  if (s.agent && sim_.stepPrepared())
    deferredRemovals_.push_back(*s.agent);  // its island may be stepping: out after the step
  else if (s.agent)
    sim_.removeAgent(*s.agent);
  if (s.agent && s.stage == Stage::kPlaying) {
    pendingEvents_.push_back("leave " + std::string(protocol::sideName(s.side)) + " " +
                             std::to_string(s.unum));
  }
  sessions_.erase(it);
}

void SoccerServer::handleScene(Session& s, const protocol::SceneRequest& scene) {
  if (s.stage != Stage::kAwaitScene) {
    log_->warn("{}: a second (scene) is ignored", describe(s));
    return;
  }
  const auto type = robotTypeForScene(scene);
  if (const auto* reason = std::get_if<std::string>(&type)) {
    refuse(s, *reason);
    return;
  }
  s.robotType = std::get<int>(type);
  s.stage = Stage::kAwaitInit;
  log_->info("{}: robot type {} asked for", describe(s), s.robotType);
}

void SoccerServer::handleInit(Session& s, const protocol::InitRequest& init) {
  if (s.stage == Stage::kAwaitScene) {
    refuse(s, "(init) before (scene)");
    return;
  }
  if (s.stage == Stage::kJoining || s.stage == Stage::kPlaying) {
    log_->warn("{}: a second (init) is ignored", describe(s));
    return;
  }
  if (init.teamName.empty()) {
    refuse(s, "(init) without a team name");
    return;
  }
  auto& game = sim_.game();
  protocol::Side side = protocol::Side::kUnknown;
  if (game.teamLeft.empty() || game.teamLeft == init.teamName) {
    side = protocol::Side::kLeft;
    game.teamLeft = init.teamName;
  } else if (game.teamRight.empty() || game.teamRight == init.teamName) {
    side = protocol::Side::kRight;
    game.teamRight = init.teamName;
  } else {
    refuse(s, "two teams are playing already (" + game.teamLeft + ", " + game.teamRight + "); '" +
                  init.teamName + "' is a third");
    return;
  }
  std::vector<int> taken;
  for (const auto& [id, other] : sessions_) {
    if ((other.stage == Stage::kJoining || other.stage == Stage::kPlaying) && other.side == side)
      taken.push_back(other.unum);
  }
  if (static_cast<int>(taken.size()) >= options_.maxPlayersPerTeam) {
    refuse(s, "team '" + init.teamName + "' already has " + std::to_string(taken.size()) + " players");
    return;
  }
  int unum = init.unum;
  if (unum == 0) {
    unum = 1;
    while (std::find(taken.begin(), taken.end(), unum) != taken.end())
      ++unum;
  } else if (unum < 0 || unum > options_.maxPlayersPerTeam) {
    refuse(s, "uniform number " + std::to_string(unum) + " is outside 1-" +
                  std::to_string(options_.maxPlayersPerTeam));
    return;
  } else if (std::find(taken.begin(), taken.end(), unum) != taken.end()) {
    refuse(s, "team '" + init.teamName + "' already has a player #" + std::to_string(unum));
    return;
  }
  s.unum = unum;
  s.side = side;
  s.team = init.teamName;
  s.stage = Stage::kJoining;
  log_->info("{} joined the {} team", describe(s), protocol::sideName(side));
  // On stdout too, so that launch scripts and tests can wait for a player to be in the match.
  fmt::print(stdout, "roost-server: {} #{} joined the {} team\n", init.teamName, unum,
             protocol::sideName(side));
  std::fflush(stdout);
}

void SoccerServer::handleFrame(Session& s, const std::string& payload) {
  s.lastHeard = Clock::now();
  if (!actionParser_.parse(payload, action_)) {
    refuse(s, "malformed message: " + actionParser_.report().error->describe());
    return;
  }
  for (const auto& w : actionParser_.report().warnings)
    log_->warn("{}: {}", describe(s), w.describe());
  if (s.stage == Stage::kAwaitScene && !action_.scene) {
    std::string reason =
        "the first message must be (scene rsg/agent/nao/nao.rsg) or (scene ...nao_hetero.rsg N)";
    if (!actionParser_.report().warnings.empty())
      reason += "; " + actionParser_.report().warnings.front().describe();
    refuse(s, reason);
    return;
  }
  if (action_.scene) handleScene(s, *action_.scene);
  if (!net_.isOpen(s.connection)) return;
  if (action_.init) handleInit(s, *action_.init);
  if (!net_.isOpen(s.connection)) return;
  if (s.agent) {
    applyAction(s, action_);
  } else {  // kept until the robot is in the world
    for (std::size_t j = 0; j < action_.jointVelocities.size(); ++j)
      if (action_.jointVelocities[j]) s.pending.jointVelocities[j] = action_.jointVelocities[j];
    if (s.stage == Stage::kJoining) {
      if (action_.beam) s.pending.beam = action_.beam;
      if (action_.say) s.pending.say = action_.say;
    }
  }
  if (action_.syn) s.synced = true;
  // Its joint velocities are final: its island may be stepped once its other robots' agents are ready.
  if (action_.syn && s.agent && s.perceived) sim_.readyToStep(*s.agent);
  // Answered at once, also when (init) came in the same frame (the robot enters only at the next step).
  if (action_.scene && !s.agent) sendWithoutBody(s);
}

void SoccerServer::applyAction(Session& s, const protocol::Action& action) {
  sim_.setJointVelocities(*s.agent, action);
  if (action.say) s.say = *action.say;  // said in (side, unum) order just before the step
  if (!action.beam || s.stage != Stage::kPlaying) return;
  const auto& b = *action.beam;
  if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.rotDeg)) {
    log_->warn("{}: beam with a non-finite value ignored", describe(s));
  } else if (!sim_.beam(*s.agent, b.x, b.y, b.rotDeg) && s.beamRefusedInMode != referee_.modeStartCycle()) {
    // Ignored, as rcssserver3d does; logged once per play mode and agent (league agents beam every cycle).
    s.beamRefusedInMode = referee_.modeStartCycle();
    const std::string text = fmt::format("beam refused {} {} in {}", protocol::sideName(s.side), s.unum,
                                         protocol::playModeName(sim_.game().playMode));
    log_->info("{}: {}", describe(s), text);
    beamEvents_.push_back(text);
  }
}

void SoccerServer::sendWithoutBody(Session& s) {
  outgoing_.clear();
  if (auto error = protocol::writePerception(sim_.perceiveWithoutBody(s.robotType), outgoing_)) {
    log_->error("{}: cannot write the perception: {}", describe(s), *error);
    return;
  }
  net_.send(s.connection, outgoing_);
}

std::vector<SoccerServer::Session*> SoccerServer::inPlayerOrder(Stage stage) {
  std::vector<Session*> out;
  for (auto& [id, s] : sessions_)
    if (s.stage == stage && net_.isOpen(id)) out.push_back(&s);
  std::sort(out.begin(), out.end(), [](const Session* a, const Session* b) {
    return std::tie(a->side, a->unum) < std::tie(b->side, b->unum);
  });
  return out;
}

void SoccerServer::enterJoiningRobots() {
  std::vector<std::string> joins;
  for (Session* s : inPlayerOrder(Stage::kJoining)) {
    s->agent = sim_.addPlayer(s->robotType, s->unum, s->side, s->team);
    s->stage = Stage::kPlaying;
    joins.push_back("join " + std::string(protocol::sideName(s->side)) + " " + std::to_string(s->unum) + " " +
                    s->team + " type " + std::to_string(s->robotType));
    applyAction(*s, s->pending);
    s->pending = {};
  }
  pendingEvents_.insert(pendingEvents_.begin(), joins.begin(), joins.end());
}

void SoccerServer::sayInOrder() {
  for (Session* s : inPlayerOrder(Stage::kPlaying)) {
    if (s->say) sim_.say(*s->agent, *s->say);  // heard by everyone in range after the step
    s->say.reset();
  }
}

void SoccerServer::handleNetwork(std::chrono::milliseconds timeout) {
  const PhaseTimes::Phase caller = phases_.enter(PhaseTimes::kWait);
  const net::PollEvents& events = net_.poll(timeout);
  phases_.enter(PhaseTimes::kParse);
  for (const net::ConnectionId id : events.accepted) {
    if (monitorListener_ && net_.listenerOf(id) == *monitorListener_) {
      monitors_[id].peer = net_.peer(id);
      log_->info("monitor {} ({}) connected", id, monitors_[id].peer);
      if (sim_.stepPrepared())
        deferredMonitorScenes_.push_back(id);  // the world is being stepped: after the step
      else
        sendToMonitors(id);  // the header and the whole scene at once, as rcssserver3d does
      continue;
    }
    Session s;
    s.connection = id;
    s.peer = net_.peer(id);
    s.lastHeard = Clock::now();
    sessions_[id] = s;
    log_->info("{} connected", describe(s));
  }
  for (const net::IncomingFrame& frame : events.frames) {
    if (monitors_.count(frame.id)) {  // a trainer's last commands count even when it closed right after
      if (sim_.stepPrepared())
        deferredMonitorFrames_.emplace_back(frame.id, frame.payload);
      else
        handleMonitorFrame(frame.id, frame.payload);
      continue;
    }
    auto it = sessions_.find(frame.id);
    if (it != sessions_.end() && net_.isOpen(frame.id)) handleFrame(it->second, frame.payload);
  }
  for (const net::ClosedConnection& closed : events.closed) {
    if (monitors_.erase(closed.id)) {
      log_->info("monitor {} left: {}", closed.id, closed.reason);
      continue;
    }
    dropSession(closed.id, closed.reason);
  }
  for (const std::string& error : events.errors)
    log_->error("{}", error);
  phases_.enter(caller);
}

bool SoccerServer::everyAgentSynced() const {
  bool any = false;
  for (const auto& [id, s] : sessions_) {
    if (s.stage == Stage::kAwaitScene) continue;
    any = true;
    // An agent's (init) comes before the next step, so the cycle a robot enters in does not depend on
    // how long its process took to answer.
    if (s.stage == Stage::kAwaitInit || !s.synced) return false;
  }
  return any;
}

void SoccerServer::dropSilentAgents() {
  const auto now = Clock::now();
  std::vector<net::ConnectionId> silent;
  for (const auto& [id, s] : sessions_) {
    if (s.stage != Stage::kAwaitScene && (s.stage == Stage::kAwaitInit || !s.synced) &&
        now - std::max(lastStep_, s.lastHeard) > options_.syncTimeout)
      silent.push_back(id);
  }
  for (const auto id : silent) {
    refuse(sessions_.at(id),
           std::string(sessions_.at(id).stage == Stage::kAwaitInit ? "no (init)" : "no (syn)") + " for " +
               std::to_string(options_.syncTimeout.count()) + " ms in sync mode");
  }
}

void SoccerServer::stepAndSend() {
  // A robot whose (init) came while the step was prepared enters at the next one.
  if (options_.phaseTimes && !phases_.enabled()) {
    phases_.enable();
    phasesFromCycle_ = sim_.cycle();
  }
  phases_.enter(PhaseTimes::kJoin);
  const bool prepared = sim_.stepPrepared();
  if (!prepared) enterJoiningRobots();
  sayInOrder();
  phases_.enter(PhaseTimes::kStep);
  const auto stepStart = Clock::now();
  sim_.step();
  stepSeconds_ += std::chrono::duration<double>(Clock::now() - stepStart).count();
  if (prepared) {
    ++overlappedSteps_;
    overlapBatches_ += static_cast<std::uint64_t>(sim_.lastStepBatches());
  }
  runDeferred();
  phases_.enter(PhaseTimes::kReferee);
  referee_.update();
  if (options_.kickOffAfter && sim_.game().playMode == protocol::PlayMode::kBeforeKickOff &&
      referee_.modeTime() >= *options_.kickOffAfter - 1e-9) {
    referee_.kickOff(protocol::Side::kUnknown);
  }
  if (options_.quitAfterGameOver && sim_.game().playMode == protocol::PlayMode::kGameOver &&
      referee_.modeTime() >= *options_.quitAfterGameOver - 1e-9) {
    gameOverQuit_ = true;
  }
  for (const auto& e : referee_.takeEvents()) {
    std::string text = e.describe();
    log_->info("{}", text);
    pendingEvents_.push_back(std::move(text));
  }
  lastStep_ = Clock::now();
  // The log and the monitors read the world, so they come before the islands may be stepped.
  phases_.enter(PhaseTimes::kRecord);
  recordCycle();
  phases_.enter(PhaseTimes::kMonitors);
  if (!monitors_.empty() &&
      sim_.cycle() % static_cast<std::uint64_t>(std::max(1, options_.monitorInterval)) == 0)
    sendToMonitors();
  phases_.enter(PhaseTimes::kPrepare);
  prepareNextStep();
  phases_.enter(PhaseTimes::kOther);
  const bool overlap = sim_.stepPrepared();
  std::vector<net::ConnectionId> order;
  for (auto& [id, s] : sessions_) {
    s.synced = false;
    s.perceived = false;
    order.push_back(id);
  }
  for (const net::ConnectionId id : order) {
    auto it = sessions_.find(id);
    if (it == sessions_.end() || !net_.isOpen(id)) continue;
    Session& s = it->second;
    if (s.stage == Stage::kAwaitInit) sendWithoutBody(s);  // real-time mode: until its (init) comes
    if (!s.agent) continue;
    phases_.enter(PhaseTimes::kPerceive);
    const protocol::Perception perception = sim_.perceive(*s.agent);
    s.perceived = true;
    phases_.enter(PhaseTimes::kWrite);
    outgoing_.clear();
    if (auto error = protocol::writePerception(perception, outgoing_)) {
      log_->error("{}: cannot write the perception: {}", describe(s), *error);
      continue;
    }
    phases_.enter(PhaseTimes::kSend);
    net_.send(id, outgoing_);
    // The agents that have answered already: their islands are stepped while the rest are sent.
    if (overlap) handleNetwork(std::chrono::milliseconds(0));
    phases_.enter(PhaseTimes::kOther);
  }
  phases_.enter(PhaseTimes::kOther);
  if (!overlap) return;
  for (auto& [id, s] : sessions_)  // a (syn) that came before its perception (handleFrame waits for it)
    if (s.synced && s.agent) sim_.readyToStep(*s.agent);
}

void SoccerServer::prepareNextStep() {
  if (!options_.sync || !options_.overlapStep || stopTimeReached() || sim_.game().beamAllowed()) return;
  bool anyRobot = false;
  for (const auto& [id, s] : sessions_) {
    if (s.stage == Stage::kAwaitInit || s.stage == Stage::kJoining) return;
    anyRobot = anyRobot || s.stage == Stage::kPlaying;
  }
  for (const auto& [id, m] : monitors_)
    if (m.lockstep) return;
  if (anyRobot) sim_.prepareStep();
}

void SoccerServer::runDeferred() {
  for (const sim::AgentId agent : deferredRemovals_)
    sim_.removeAgent(agent);
  deferredRemovals_.clear();
  const auto scenes = std::move(deferredMonitorScenes_);
  deferredMonitorScenes_.clear();
  for (const net::ConnectionId id : scenes)
    if (monitors_.count(id)) sendToMonitors(id);
  const auto frames = std::move(deferredMonitorFrames_);
  deferredMonitorFrames_.clear();
  for (const auto& [id, payload] : frames)
    handleMonitorFrame(id, payload);
}

void SoccerServer::recordCycle() {
  const auto& game = sim_.game();
  LoggedCycle cycle;
  cycle.time = sim_.time();
  cycle.gameTime = game.gameTime;
  cycle.mode = std::string(protocol::playModeName(game.playMode));
  cycle.score = {game.scoreLeft, game.scoreRight};
  const auto ball = sim_.ballPosition();
  cycle.ball = {ball.x(), ball.y(), ball.z()};
  for (const auto& [id, s] : sessions_) {
    if (s.stage != Stage::kPlaying) continue;
    const auto truth = sim_.truth(*s.agent);
    LoggedAgent a;
    a.team = std::string(protocol::sideName(s.side));
    a.teamName = s.team;
    a.unum = s.unum;
    a.robotType = s.robotType;
    a.pos = {truth.torsoPosition.x(), truth.torsoPosition.y(), truth.torsoPosition.z()};
    const auto& q = truth.torsoOrientation;
    a.quat = {q.w(), q.x(), q.y(), q.z()};
    // Fallen: the torso's up axis leans more than 60 degrees from vertical.
    a.fallen = (q * Eigen::Vector3d::UnitZ()).z() < 0.5;
    summary_.recordPlayer(a);
    if (gameLog_.isOpen() && options_.logJoints) {
      const auto angles = sim_.jointAngles(*s.agent);
      const std::size_t n = robot::jointCountForType(s.robotType);
      for (std::size_t j = 0; j < n; ++j) {
        a.jointsDeg.emplace_back(std::string(robot::kJoints[j].perceptor), robot::radToDeg(angles[j]));
      }
    }
    cycle.agents.push_back(std::move(a));
  }
  // Same order every run: by side, then uniform number (connection ids depend on accept timing).
  std::sort(cycle.agents.begin(), cycle.agents.end(), [](const LoggedAgent& x, const LoggedAgent& y) {
    return std::tie(x.team, x.unum) < std::tie(y.team, y.unum);
  });
  cycle.events = std::move(pendingEvents_);
  pendingEvents_.clear();
  // Agents' frames of one cycle arrive in any order: their events in a fixed one.
  std::sort(beamEvents_.begin(), beamEvents_.end());
  cycle.events.insert(cycle.events.end(), beamEvents_.begin(), beamEvents_.end());
  beamEvents_.clear();
  summary_.recordCycle(cycle);
  if (gameLog_.isOpen()) gameLog_.write(cycle);
}

bool SoccerServer::stopTimeReached() const {
  return gameOverQuit_ ||
         (options_.stopAfter && sim_.time() - sim_.config().startTime >= *options_.stopAfter - 1e-9);
}

bool SoccerServer::anyAgent() const {
  return std::any_of(sessions_.begin(), sessions_.end(),
                     [](const auto& s) { return s.second.stage != Stage::kAwaitScene; });
}

int SoccerServer::playersJoined() const {
  return static_cast<int>(std::count_if(sessions_.begin(), sessions_.end(), [](const auto& s) {
    return s.second.stage == Stage::kJoining || s.second.stage == Stage::kPlaying;
  }));
}

int SoccerServer::run() {
  log_->info("listening for agents on port {} ({} mode)", port(), options_.sync ? "sync" : "real-time");
  const auto started = Clock::now();
  auto nextCycle = started + kCycle;
  bool hadRobot = false;
  while (!stopRequested_.load() && !stopTimeReached()) {
    hadRobot = hadRobot || anyAgent();
    // Sync mode without robots: wait for the first one (up to --sync-wait), else step in real time.
    const bool lockstep =
        options_.sync && (anyAgent() || (!hadRobot && Clock::now() - started < options_.syncWait));
    // Nothing is stepped until every player is in: agents that sent (scene) have had their first
    // perception without a step, so the join phase takes no cycle, however long the processes take.
    const bool awaitingPlayers = options_.sync && options_.waitForPlayers > 0 &&
                                 playersJoined() < options_.waitForPlayers &&
                                 Clock::now() - started < options_.syncWait;
    if (awaitingPlayers) {
      handleNetwork(std::chrono::milliseconds(20));
      lastStep_ = Clock::now();  // the sync timeout counts from when the match starts stepping
      nextCycle = Clock::now() + kCycle;
    } else if (lockstep) {
      const bool ready = everyAgentSynced() && !monitorsHoldTheStep();
      handleNetwork(ready ? std::chrono::milliseconds(0) : std::chrono::milliseconds(20));
      if (everyAgentSynced() && !monitorsHoldTheStep()) {
        stepAndSend();
      } else {
        dropSilentAgents();
      }
      nextCycle = Clock::now() + kCycle;
    } else {
      const auto now = Clock::now();
      if (now >= nextCycle) {
        stepAndSend();
        nextCycle += kCycle;
        // A server that lags drops time rather than catching up, as rcssserver3d does.
        if (Clock::now() > nextCycle) nextCycle = Clock::now() + kCycle;
        continue;
      }
      handleNetwork(std::chrono::duration_cast<std::chrono::milliseconds>(nextCycle - now) +
                    std::chrono::milliseconds(1));
    }
  }
  log_->info("stopping at simulation time {:.2f} ({})", sim_.time() - sim_.config().startTime,
             stopRequested_.load() ? "signal"
             : gameOverQuit_       ? "--quit-after-game-over reached"
                                   : "--stop-after reached");
  // The step's wall time after the last (syn): what the overlap takes off the cycle.
  log_->info(
      "{} of {} steps overlapped with the agents, {:.2f} island batches each; {:.2f} ms a step after "
      "the last (syn)",
      overlappedSteps_, sim_.cycle(),
      overlappedSteps_ == 0 ? 0.0 : static_cast<double>(overlapBatches_) / overlappedSteps_,
      sim_.cycle() == 0 ? 0.0 : 1000 * stepSeconds_ / static_cast<double>(sim_.cycle()));
  if (phases_.enabled()) log_->info("phase times: {}", phases_.report(sim_.cycle() - phasesFromCycle_));
  gameLog_.flush();
  gameLog_.close();
  if (options_.printSummary) {
    std::fputs(summary_.format().c_str(), stdout);
    std::fflush(stdout);
  }
  net_.flush(std::chrono::milliseconds(500));
  net_.closeAll("server shutting down");
  net_.poll(std::chrono::milliseconds(0));
  return 0;
}

}  // namespace roost::server
