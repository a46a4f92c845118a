#include "roost/sim/referee.hpp"

#include <algorithm>
#include <cmath>

#include "roost/sim/field.hpp"
#include "roost/sim/physics.hpp"

namespace roost::sim {

using protocol::PlayMode;
using protocol::Side;

namespace {

Side other(Side s) {
  return s == Side::kLeft ? Side::kRight : Side::kLeft;
}

}  // namespace

Referee::Referee(Simulation& sim, RefereeConfig config) : sim_(sim), config_(config) {
  modeStartCycle_ = sim_.cycle();
}

bool Referee::isRestart(PlayMode m) {
  switch (m) {
    case PlayMode::kKickOffLeft:
    case PlayMode::kKickOffRight:
    case PlayMode::kKickInLeft:
    case PlayMode::kKickInRight:
    case PlayMode::kCornerKickLeft:
    case PlayMode::kCornerKickRight:
    case PlayMode::kGoalKickLeft:
    case PlayMode::kGoalKickRight:
    case PlayMode::kFreeKickLeft:
    case PlayMode::kFreeKickRight:
    case PlayMode::kDirectFreeKickLeft:
    case PlayMode::kDirectFreeKickRight:
    case PlayMode::kOffsideLeft:
    case PlayMode::kOffsideRight:
    case PlayMode::kPassLeft:
    case PlayMode::kPassRight:
      return true;
    default:
      return false;
  }
}

void Referee::changeMode(PlayMode mode, bool goal, Side scorer) {
  GameStatus& g = sim_.game();
  g.playMode = mode;
  modeStartCycle_ = sim_.cycle();
  restartBall_ = sim_.ballPosition();
  events_.push_back({sim_.time(), g.gameTime, mode, goal, scorer, std::nullopt});
}

void Referee::kickOff(Side side) {
  if (side == Side::kUnknown) side = nextKickOff_;
  if (firstKickOff_ == Side::kUnknown) firstKickOff_ = side;
  nextKickOff_ = other(side);
  sim_.setBall({0, 0, physics::kBallRadius});
  changeMode(side == Side::kLeft ? PlayMode::kKickOffLeft : PlayMode::kKickOffRight);
}

void Referee::setPlayMode(PlayMode mode) {
  if (mode == PlayMode::kKickOffLeft || mode == PlayMode::kKickOffRight) {
    kickOff(mode == PlayMode::kKickOffLeft ? Side::kLeft : Side::kRight);
    return;
  }
  changeMode(mode);
}

std::vector<RefereeEvent> Referee::takeEvents() {
  std::vector<RefereeEvent> out;
  out.swap(events_);
  return out;
}

bool Referee::restartTaken() const {
  const auto touch = sim_.lastBallTouch();
  if (touch && touch->cycle > modeStartCycle_) return true;
  return (sim_.ballPosition() - restartBall_).head<2>().norm() > config_.kickOffMoveDistance;
}

void Referee::update() {
  GameStatus& g = sim_.game();
  const double inMode = static_cast<double>(sim_.cycle() - modeStartCycle_) * physics::kStep;

  // Halves end whatever is going on (except a pending GameOver).
  if (g.playMode != PlayMode::kGameOver && g.playMode != PlayMode::kBeforeKickOff &&
      g.gameTime >= config_.halfTime * g.half - 1e-9) {
    if (g.half >= config_.halves) {
      changeMode(PlayMode::kGameOver);
      return;
    }
    ++g.half;
    g.gameTime = config_.halfTime * (g.half - 1);
    // The team that did not kick off the first half kicks off the second.
    kickOff(firstKickOff_ == Side::kUnknown ? Side::kRight : other(firstKickOff_));
    return;
  }

  switch (g.playMode) {
    case PlayMode::kBeforeKickOff:
    case PlayMode::kGameOver:
      return;
    case PlayMode::kGoalLeft:
    case PlayMode::kGoalRight:
      if (inMode >= config_.goalPause - 1e-9) {
        kickOff(g.playMode == PlayMode::kGoalLeft ? Side::kRight : Side::kLeft);
      }
      return;
    default:
      break;
  }
  checkFallen();
  if (isRestart(g.playMode) && (restartTaken() || inMode >= config_.dropBallTime - 1e-9)) {
    changeMode(PlayMode::kPlayOn);
  }
  checkBall();
}

void Referee::checkFallen() {
  std::map<AgentId, FallTimers> next;
  for (AgentId id : sim_.agents()) {
    const AgentTruth t = sim_.truth(id);
    if (t.side == Side::kUnknown) continue;
    FallTimers timers = fall_.count(id) ? fall_[id] : FallTimers{};
    const bool standing = (t.torsoOrientation * Eigen::Vector3d::UnitZ()).z() >= config_.standingUpZ;
    const bool onGround = t.torsoPosition.z() < config_.groundTorsoZ;
    timers.notStanding = standing ? 0 : timers.notStanding + physics::kStep;
    timers.onGround = onGround ? timers.onGround + physics::kStep : 0;
    const bool goalie = t.unum == 1;
    const double notStandingMax = goalie ? config_.goalieNotStandingMaxTime : config_.notStandingMaxTime;
    const double groundMax = goalie ? config_.goalieGroundMaxTime : config_.groundMaxTime;
    if ((notStandingMax > 0 && timers.notStanding > notStandingMax + 1e-9) ||
        (groundMax > 0 && timers.onGround > groundMax + 1e-9)) {
      // Beside the touch line on its own side of the field, facing the field.
      const double y = t.side == Side::kLeft ? -field::kHalfWidth - 0.5 : field::kHalfWidth + 0.5;
      const double x = std::clamp(t.torsoPosition.x(), -field::kHalfLength, field::kHalfLength);
      sim_.place(id, {x, y, 0.4}, t.side == Side::kLeft ? 90 : -90);
      RefereeEvent e{sim_.time(), sim_.game().gameTime, sim_.game().playMode, false, Side::kUnknown, id};
      events_.push_back(e);
      timers = {};
    }
    next[id] = timers;
  }
  fall_.swap(next);
}

void Referee::checkBall() {
  GameStatus& g = sim_.game();
  const Eigen::Vector3d b = sim_.ballPosition();
  const double r = physics::kBallRadius;
  const auto touch = sim_.lastBallTouch();
  const Side lastSide = touch ? touch->side : Side::kUnknown;

  if (std::abs(b.x()) > field::kHalfLength + r) {
    const bool rightGoalLine = b.x() > 0;
    if (std::abs(b.y()) < field::kGoalWidth / 2 && b.z() < field::kGoalHeight) {
      const Side scorer = rightGoalLine ? Side::kLeft : Side::kRight;
      (scorer == Side::kLeft ? g.scoreLeft : g.scoreRight) += 1;
      changeMode(scorer == Side::kLeft ? PlayMode::kGoalLeft : PlayMode::kGoalRight, true, scorer);
      return;
    }
    // Out over the goal line: the defending team (whose goal it is) gets a goal kick if the attackers played
    // it out, otherwise the attackers get a corner.
    const Side defender = rightGoalLine ? Side::kRight : Side::kLeft;
    const double sx = rightGoalLine ? 1.0 : -1.0;
    if (lastSide == defender) {
      const Side attacker = other(defender);
      sim_.setBall({sx * field::kHalfLength, (b.y() > 0 ? 1 : -1) * field::kHalfWidth, r});
      changeMode(attacker == Side::kLeft ? PlayMode::kCornerKickLeft : PlayMode::kCornerKickRight);
    } else {
      sim_.setBall({sx * (field::kHalfLength - field::kPenaltyDepth), 0, r});
      changeMode(defender == Side::kLeft ? PlayMode::kGoalKickLeft : PlayMode::kGoalKickRight);
    }
    return;
  }
  if (std::abs(b.y()) > field::kHalfWidth + r) {
    const Side taker = lastSide == Side::kLeft ? Side::kRight : Side::kLeft;
    const double x = std::clamp(b.x(), -field::kHalfLength, field::kHalfLength);
    sim_.setBall({x, (b.y() > 0 ? 1 : -1) * field::kHalfWidth, r});
    changeMode(taker == Side::kLeft ? PlayMode::kKickInLeft : PlayMode::kKickInRight);
  }
}

}  // namespace roost::sim
