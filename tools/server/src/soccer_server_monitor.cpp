// The monitor / trainer side of SoccerServer: trainer commands in, the scene out (docs/monitor.md).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "roost/server/soccer_server.hpp"
#include "roost/sim/physics.hpp"

namespace roost::server {

namespace {

std::string formatVector(const Eigen::Vector3d& v) {
  return fmt::format("{:.2f} {:.2f} {:.2f}", v.x(), v.y(), v.z());
}

// The direction the torso faces (its local y axis) on the field, degrees from +x.
double facingDeg(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d forward = q * Eigen::Vector3d::UnitY();
  return std::atan2(forward.y(), forward.x()) * 180.0 / M_PI;
}

}  // namespace

SoccerServer::Session* SoccerServer::findPlayer(protocol::Side side, int unum) {
  for (auto& [id, s] : sessions_) {
    if (s.stage == Stage::kPlaying && s.side == side && s.unum == unum && net_.isOpen(id)) return &s;
  }
  return nullptr;
}

SoccerServer::Session* SoccerServer::trainerTarget(net::ConnectionId monitor, const AgentRef& ref,
                                                   const char* command) {
  Session* s = nullptr;
  if (ref.named()) {
    s = findPlayer(ref.side, ref.unum);
    if (!s)
      log_->warn("monitor {}: ({} ...): no {} player #{}", monitor, command, protocol::sideName(ref.side),
                 ref.unum);
  } else if (selected_) {
    auto it = sessions_.find(*selected_);
    if (it != sessions_.end() && it->second.stage == Stage::kPlaying) s = &it->second;
  }
  if (!s && !ref.named()) log_->warn("monitor {}: ({}): no agent is selected", monitor, command);
  return s;
}

void SoccerServer::selectNext() {
  // Players in side, then uniform number order; after the last one the first again.
  std::vector<std::pair<std::pair<protocol::Side, int>, net::ConnectionId>> order;
  for (const auto& [id, s] : sessions_) {
    if (s.stage == Stage::kPlaying) order.push_back({{s.side, s.unum}, id});
  }
  std::sort(order.begin(), order.end());
  if (order.empty()) {
    selected_.reset();
    return;
  }
  auto it = std::find_if(order.begin(), order.end(),
                         [&](const auto& o) { return selected_ && o.second == *selected_; });
  selected_ =
      (it == order.end() || std::next(it) == order.end()) ? order.front().second : std::next(it)->second;
}

void SoccerServer::handleMonitorFrame(net::ConnectionId id, const std::string& payload) {
  const TrainerMessage message = parseTrainerMessage(payload);
  for (const auto& error : message.errors)
    log_->warn("monitor {}: {}", id, error);
  for (const auto& command : message.commands)
    applyTrainerCommand(id, command);
}

void SoccerServer::applyTrainerCommand(net::ConnectionId id, const TrainerCommand& command) {
  auto event = [&](std::string text) {
    log_->info("monitor {}: {}", id, text);
    pendingEvents_.push_back("trainer " + text);
  };
  if (const auto* c = std::get_if<SetPlayModeCommand>(&command)) {
    referee_.setPlayMode(c->mode);
    event(fmt::format("playMode {}", protocol::playModeName(c->mode)));
  } else if (const auto* c = std::get_if<KickOffCommand>(&command)) {
    referee_.kickOff(c->side);
    event(fmt::format("kickOff {}", protocol::sideName(c->side)));
  } else if (std::holds_alternative<DropBallCommand>(command)) {
    // As rcssserver3d's DropBall: the ball on the ground where it is (out of the penalty areas, inside the
    // field), both teams moved away from it, PlayOn.
    referee_.dropBall();
    event("dropBall at " + formatVector(sim_.ballPosition()));
  } else if (const auto* c = std::get_if<BallCommand>(&command)) {
    const Eigen::Vector3d pos = c->pos.value_or(sim_.ballPosition());
    const Eigen::Vector3d vel = c->vel.value_or(c->pos ? Eigen::Vector3d::Zero() : sim_.ballVelocity());
    sim_.setBall(pos, vel);
    event("ball pos " + formatVector(pos) + " vel " + formatVector(vel));
  } else if (const auto* c = std::get_if<AgentCommand>(&command)) {
    Session* player = findPlayer(c->side, c->unum);
    if (!player) {
      log_->warn("monitor {}: (agent ...): no {} player #{}", id, protocol::sideName(c->side), c->unum);
      return;
    }
    if (!c->pos) return;
    const auto truth = sim_.truth(*player->agent);
    const double yaw = c->yawDeg.value_or(facingDeg(truth.torsoOrientation));
    sim_.place(*player->agent, *c->pos, yaw);
    event(fmt::format("agent {} {} pos {} rot {:.1f}", protocol::sideName(c->side), c->unum,
                      formatVector(*c->pos), yaw));
  } else if (std::get_if<RequestFullStateCommand>(&command)) {
    auto it = monitors_.find(id);
    if (it != monitors_.end()) it->second.stream.requestFullState();
  } else if (std::get_if<SyncCommand>(&command)) {
    auto it = monitors_.find(id);
    if (it == monitors_.end()) return;
    if (!it->second.lockstep) log_->info("monitor {}: in lockstep with the simulation (sync mode)", id);
    it->second.lockstep = true;
    it->second.synced = true;
  } else if (std::get_if<KillSimCommand>(&command)) {
    event("killsim");
    stop();
  } else if (const auto* c = std::get_if<SelectCommand>(&command)) {
    if (c->agent.named()) {
      Session* s = trainerTarget(id, c->agent, "select");
      if (!s) return;
      selected_ = s->connection;
    } else {
      selectNext();
    }
    if (selected_) {
      const Session& s = sessions_.at(*selected_);
      event(fmt::format("select {} {}", protocol::sideName(s.side), s.unum));
    }
  } else if (const auto* c = std::get_if<KillCommand>(&command)) {
    Session* s = trainerTarget(id, c->agent, "kill");
    if (!s) return;
    event(fmt::format("kill {} {}", protocol::sideName(s->side), s->unum));
    const net::ConnectionId victim = s->connection;
    net_.close(victim, "killed by the trainer");
    dropSession(victim, "killed by the trainer");
    if (selected_ == victim) selected_.reset();
  } else if (const auto* c = std::get_if<ReposCommand>(&command)) {
    Session* s = trainerTarget(id, c->agent, "repos");
    if (!s) return;
    referee_.moveAway(*s->agent);
    event(fmt::format("repos {} {} to {}", protocol::sideName(s->side), s->unum,
                      formatVector(sim_.truth(*s->agent).torsoPosition)));
  } else if (const auto* c = std::get_if<TimeCommand>(&command)) {
    sim_.game().gameTime = c->gameTime;
    event(fmt::format("time {:.2f}", c->gameTime));
  } else if (const auto* c = std::get_if<ScoreCommand>(&command)) {
    auto& game = sim_.game();
    if (c->left) game.scoreLeft = *c->left;
    if (c->right) game.scoreRight = *c->right;
    event(fmt::format("score {} {}", game.scoreLeft, game.scoreRight));
  }
}

void SoccerServer::sendToMonitors(std::optional<net::ConnectionId> only) {
  MonitorFrame& f = monitorFrame_;
  const auto& game = sim_.game();
  f.time = sim_.time();
  f.playMode = game.playMode;
  f.half = game.half;
  f.scoreLeft = game.scoreLeft;
  f.scoreRight = game.scoreRight;
  f.teamLeft = game.teamLeft;
  f.teamRight = game.teamRight;
  f.ball = sim_.ballPosition();
  f.robots.clear();
  for (const auto& [id, s] : sessions_) {
    if (s.stage != Stage::kPlaying) continue;
    MonitorRobot r;
    r.unum = s.unum;
    r.side = s.side;
    r.robotType = s.robotType;
    for (std::size_t p = 0; p < robot::kBodyPartCount; ++p)
      r.parts[p] = sim_.partPose(*s.agent, robot::bodyPartAt(p));
    f.robots.push_back(r);
  }
  std::sort(f.robots.begin(), f.robots.end(), [](const MonitorRobot& a, const MonitorRobot& b) {
    return std::tie(a.side, a.unum) < std::tie(b.side, b.unum);
  });
  for (auto& [id, m] : monitors_) {
    if (!net_.isOpen(id) || (only && id != *only)) continue;
    outgoing_.clear();
    m.stream.write(f, outgoing_);
    net_.send(id, outgoing_);
    if (m.lockstep && options_.sync && !only) {
      m.synced = false;
      m.waitingSince = std::chrono::steady_clock::now();
    }
  }
}

bool SoccerServer::monitorsHoldTheStep() {
  bool hold = false;
  for (auto& [id, m] : monitors_) {
    if (!m.lockstep || m.synced) continue;
    if (std::chrono::steady_clock::now() - m.waitingSince > options_.syncTimeout) {
      log_->warn("monitor {}: no (syn) for {} ms in sync mode; no longer waited for", id,
                 options_.syncTimeout.count());
      m.lockstep = false;
      m.synced = true;
      continue;
    }
    hold = true;
  }
  return hold;
}

}  // namespace roost::server
