#include "roost/sim/referee.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "roost/sim/field.hpp"
#include "roost/sim/physics.hpp"

namespace roost::sim {

using protocol::PlayMode;
using protocol::Side;

namespace {

// Half the width of a robot's bounding rectangle on the ground, around the torso centre: rcssserver3d tests
// the agent's bounding box against the areas it clears.
constexpr double kRobotHalfExtent = 0.1;
// A robot placed beside the field: its lowest point this high above the ground, and this far (torso to
// torso) from any other robot, so that two lying robots do not overlap.
constexpr double kPlacementClearance = 0.01;
constexpr double kOutsideSpotClearance = 0.9;
constexpr double kPenaltyHalfWidth = 3.0;  // (PenaltyWidth 3.9 + GoalWidth 2.1) / 2
constexpr double kBig = 10;                // the halves reach this far beyond the lines

Side other(Side s) {
  return s == Side::kLeft ? Side::kRight : Side::kLeft;
}

std::uint64_t cyclesOf(double seconds) {
  return static_cast<std::uint64_t>(std::max(0.0, seconds) / physics::kStep + 0.5);
}

bool isRestart(PlayMode m) {
  switch (m) {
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

Side restartSide(PlayMode m) {
  switch (m) {
    case PlayMode::kKickInLeft:
    case PlayMode::kCornerKickLeft:
    case PlayMode::kGoalKickLeft:
    case PlayMode::kFreeKickLeft:
    case PlayMode::kDirectFreeKickLeft:
    case PlayMode::kOffsideLeft:
    case PlayMode::kPassLeft:
    case PlayMode::kKickOffLeft:
      return Side::kLeft;
    default:
      return Side::kRight;
  }
}

// The joints of the limb a part belongs to: they freeze after a self-collision.
std::vector<robot::JointId> limbJoints(robot::BodyPartId part) {
  using robot::BodyPartId;
  using robot::JointId;
  const auto p = static_cast<int>(part);
  if (part == BodyPartId::kNeck || part == BodyPartId::kHead) return {JointId::kHead1, JointId::kHead2};
  if (p >= static_cast<int>(BodyPartId::kLShoulder) && p <= static_cast<int>(BodyPartId::kLLowerArm))
    return {JointId::kLArm1, JointId::kLArm2, JointId::kLArm3, JointId::kLArm4};
  if (p >= static_cast<int>(BodyPartId::kRShoulder) && p <= static_cast<int>(BodyPartId::kRLowerArm))
    return {JointId::kRArm1, JointId::kRArm2, JointId::kRArm3, JointId::kRArm4};
  if ((p >= static_cast<int>(BodyPartId::kLHip1) && p <= static_cast<int>(BodyPartId::kLFoot)) ||
      part == BodyPartId::kLToe)
    return {JointId::kLLeg1, JointId::kLLeg2, JointId::kLLeg3, JointId::kLLeg4,
            JointId::kLLeg5, JointId::kLLeg6, JointId::kLLeg7};
  if ((p >= static_cast<int>(BodyPartId::kRHip1) && p <= static_cast<int>(BodyPartId::kRFoot)) ||
      part == BodyPartId::kRToe)
    return {JointId::kRLeg1, JointId::kRLeg2, JointId::kRLeg3, JointId::kRLeg4,
            JointId::kRLeg5, JointId::kRLeg6, JointId::kRLeg7};
  return {};  // the torso
}

}  // namespace

std::string RefereeEvent::describe() const {
  if (goal) {
    char t[32];
    std::snprintf(t, sizeof t, "%.2f", gameTime);
    return "goal " + std::string(protocol::sideName(scoringSide)) + " at " + t;
  }
  if (!foul.empty()) {
    return "foul " + std::string(protocol::sideName(offenderSide)) + " " + std::to_string(offenderUnum) +
           " " + foul + (repositioned ? " (repositioned)" : "");
  }
  return "mode " + std::string(protocol::playModeName(playMode));
}

Referee::Referee(Simulation& sim, RefereeConfig config)
    : sim_(sim), config_(config), rng_(Rng::derive(config.seed, 0x5EFEu)), judge_(config.fouls) {
  modeStartCycle_ = sim_.cycle();
  lastValidBall_ = sim_.ballPosition();
}

double Referee::modeTime() const {
  return static_cast<double>(sim_.cycle() - modeStartCycle_) * physics::kStep;
}

bool Referee::paused() const {
  const PlayMode m = sim_.game().playMode;
  if (m == PlayMode::kBeforeKickOff || m == PlayMode::kGoalLeft || m == PlayMode::kGoalRight ||
      m == PlayMode::kGameOver)
    return true;
  return isRestart(m) && modeTime() < config_.kickInPause - 1e-9;
}

void Referee::changeMode(PlayMode mode, bool goal, Side scorer) {
  GameStatus& g = sim_.game();
  g.playMode = mode;
  modeStartCycle_ = sim_.cycle();
  restartBall_ = sim_.ballPosition();
  RefereeEvent e;
  e.time = sim_.time();
  e.gameTime = g.gameTime;
  e.playMode = mode;
  e.modeChange = true;
  e.goal = goal;
  e.scoringSide = scorer;
  events_.push_back(e);
}

void Referee::foulEvent(AgentId id, const std::string& type, bool repositioned) {
  const AgentTruth t = sim_.truth(id);
  RefereeEvent e;
  e.time = sim_.time();
  e.gameTime = sim_.game().gameTime;
  e.playMode = sim_.game().playMode;
  e.offender = id;
  e.offenderSide = t.side;
  e.offenderUnum = t.unum;
  e.foul = type;
  if (repositioned) e.repositioned = id;
  events_.push_back(e);
}

void Referee::moveBall(const Eigen::Vector3d& position) {
  sim_.setBall(position);
}

void Referee::movePlayer(AgentId id, const Eigen::Vector3d& position) {
  sim_.move(id, position);
  judge_.moved(id);
}

void Referee::kickOff(Side side) {
  const GameStatus& g = sim_.game();
  if (side == Side::kUnknown) {
    // The second half goes to the team that did not kick off the first.
    side = (g.half >= 2 && firstKickOff_ != Side::kUnknown) ? other(firstKickOff_) : Side::kLeft;
  }
  if (g.half == 1 && firstKickOff_ == Side::kUnknown) firstKickOff_ = side;
  moveBall({0, 0, physics::kBallRadius});
  kickOffTaker_.reset();
  checkKickOffTaker_ = false;
  changeMode(side == Side::kLeft ? PlayMode::kKickOffLeft : PlayMode::kKickOffRight);
}

void Referee::setPlayMode(PlayMode mode) {
  if (mode == PlayMode::kKickOffLeft || mode == PlayMode::kKickOffRight) {
    kickOff(mode == PlayMode::kKickOffLeft ? Side::kLeft : Side::kRight);
    return;
  }
  changeMode(mode);
}

void Referee::dropBall() {
  Eigen::Vector3d pos = sim_.ballPosition();
  const double front = field::kHalfLength - field::kPenaltyDepth;
  if (std::abs(pos.y()) <= kPenaltyHalfWidth && std::abs(pos.x()) >= front) {
    pos.x() = pos.x() < 0 ? -front : front;  // never inside a penalty area
    pos.y() = pos.y() < 0 ? -kPenaltyHalfWidth : kPenaltyHalfWidth;
  }
  pos.x() = std::clamp(pos.x(), -field::kHalfLength, field::kHalfLength);
  const double maxY = field::kHalfWidth - physics::kBallRadius;
  pos.y() = std::clamp(pos.y(), -maxY, maxY);
  pos.z() = physics::kBallRadius;
  moveBall(pos);
  clearAround(pos.head<2>(), config_.freeKickDistance, Side::kLeft);
  clearAround(pos.head<2>(), config_.freeKickDistance, Side::kRight);
  changeMode(PlayMode::kPlayOn);
}

std::vector<RefereeEvent> Referee::takeEvents() {
  std::vector<RefereeEvent> out;
  out.swap(events_);
  return out;
}

std::optional<Simulation::BallTouch> Referee::touchSinceModeStart(double after) const {
  const auto touch = sim_.lastBallTouch();
  if (touch && touch->cycle > modeStartCycle_ + cyclesOf(after)) return touch;
  return std::nullopt;
}

void Referee::moveAwayFrom(AgentId id, const Eigen::Vector2d& pos) {
  const AgentTruth t = sim_.truth(id);
  const double dist = rng_.uniform(config_.freeKickMoveDistance, config_.freeKickMoveDistance + 2.0);
  Eigen::Vector3d p = t.torsoPosition;
  const double sign = t.side == Side::kLeft ? -1 : 1;  // towards the own goal
  if (std::abs(pos.x() + sign * dist) > field::kHalfLength) {
    p.y() = pos.y() < 0 ? pos.y() + dist : pos.y() - dist;
  } else {
    p.x() = pos.x() + sign * dist;
  }
  movePlayer(id, p);
}

void Referee::moveAway(AgentId id) {
  moveAwayFrom(id, sim_.truth(id).torsoPosition.head<2>());
}

void Referee::clearAround(const Eigen::Vector2d& pos, double radius, Side side) {
  for (const AgentId id : sim_.agents()) {
    const AgentTruth t = sim_.truth(id);
    if (t.side != side) continue;
    if ((t.torsoPosition.head<2>() - pos).norm() >= radius + kRobotHalfExtent) continue;
    moveAwayFrom(id, pos);
  }
}

void Referee::clearBox(const Eigen::Vector2d& min, const Eigen::Vector2d& max, Side side) {
  const double d = config_.freeKickMoveDistance;
  for (const AgentId id : sim_.agents()) {
    const AgentTruth t = sim_.truth(id);
    if (t.side != side) continue;
    const Eigen::Vector2d p = t.torsoPosition.head<2>();
    if ((p.array() + kRobotHalfExtent < min.array()).any() ||
        (p.array() - kRobotHalfExtent > max.array()).any())
      continue;
    Eigen::Vector3d to = t.torsoPosition;
    to.x() = side == Side::kLeft ? min.x() - rng_.uniform(d, 2 * d) : max.x() + rng_.uniform(d, 2 * d);
    movePlayer(id, to);
  }
}

void Referee::clearBeforeKickOff(Side kicker) {
  const Side opp = other(kicker);
  const Eigen::Vector2d leftMin(-field::kHalfLength - kBig, -field::kHalfWidth - kBig);
  const Eigen::Vector2d leftMax(0, field::kHalfWidth + kBig);
  const Eigen::Vector2d rightMin(0, -field::kHalfWidth - kBig);
  const Eigen::Vector2d rightMax(field::kHalfLength + kBig, field::kHalfWidth + kBig);
  // The other team: out of the kicking-off team's half and out of the centre circle.
  if (opp == Side::kRight) {
    clearBox(leftMin, leftMax, opp);
  } else {
    clearBox(rightMin, rightMax, opp);
  }
  clearAround(Eigen::Vector2d::Zero(), config_.freeKickDistance, opp);
  // The kicking-off team: in its own half, or wholly inside the centre circle.
  const double r2 = config_.freeKickDistance * config_.freeKickDistance;
  const double d = config_.freeKickMoveDistance;
  for (const AgentId id : sim_.agents()) {
    const AgentTruth t = sim_.truth(id);
    if (t.side != kicker) continue;
    const Eigen::Vector2d p = t.torsoPosition.head<2>();
    const bool inOtherHalf =
        kicker == Side::kLeft ? p.x() + kRobotHalfExtent > 0 : p.x() - kRobotHalfExtent < 0;
    if (!inOtherHalf) continue;
    const double farX = std::abs(p.x()) + kRobotHalfExtent, farY = std::abs(p.y()) + kRobotHalfExtent;
    if (farX * farX + farY * farY < r2) continue;
    Eigen::Vector3d to = t.torsoPosition;
    to.x() = kicker == Side::kLeft ? -rng_.uniform(d, 2 * d) : rng_.uniform(d, 2 * d);
    movePlayer(id, to);
  }
}

bool Referee::wasLastKickFromKickOff() const {
  const auto touch = sim_.lastBallTouch();
  return kickOffTaker_ && touch && touch->agent == *kickOffTaker_ &&
         static_cast<double>(touch->cycle - kickOffTouchCycle_) * physics::kStep < config_.kickOffTouchTime;
}

void Referee::punishKickOffFoul(AgentId taker) {
  const Side opp = other(sim_.truth(taker).side);
  foulEvent(taker, "kick_off", false);
  clearBeforeKickOff(opp);
  kickOff(opp);
}

bool Referee::checkKickOffTakerFoul() {
  if (!checkKickOffTaker_) return false;
  if (wasLastKickFromKickOff()) return false;
  checkKickOffTaker_ = false;
  const auto touch = sim_.lastBallTouch();
  if (kickOffTaker_ && touch && touch->agent == *kickOffTaker_ && sim_.hasAgent(*kickOffTaker_)) {
    punishKickOffFoul(*kickOffTaker_);
    return true;
  }
  return false;
}

bool Referee::checkHalfTime() {
  GameStatus& g = sim_.game();
  if (g.playMode == PlayMode::kGameOver || g.gameTime < config_.halfTime * g.half - 1e-9) return false;
  if (g.half >= config_.halves) {
    changeMode(PlayMode::kGameOver);
    return true;
  }
  // Half time: BeforeKickOff until someone kicks off the next half; sides stay (naosoccersim.rb).
  g.gameTime = config_.halfTime * g.half;
  ++g.half;
  moveBall({0, 0, physics::kBallRadius});
  changeMode(PlayMode::kBeforeKickOff);
  return true;
}

void Referee::update() {
  GameStatus& g = sim_.game();
  const Eigen::Vector3d ball = sim_.ballPosition();
  if (std::abs(ball.x()) <= field::kHalfLength && std::abs(ball.y()) <= field::kHalfWidth)
    lastValidBall_ = ball;

  if (!checkHalfTime()) {
    switch (g.playMode) {
      case PlayMode::kBeforeKickOff:
        if (!sim_.agents().empty()) {
          moveBall({0, 0, physics::kBallRadius});
          // Robots still at their spawn points beside the field (before their first beam) are left
          // alone: moving them could pile them up (rcssserver3d spawns everyone at one point instead).
          const double w = field::kHalfWidth + 1;
          clearBox({0, -w}, {field::kHalfLength + kBig, w}, Side::kLeft);
          clearBox({-field::kHalfLength - kBig, -w}, {0, w}, Side::kRight);
        }
        break;
      case PlayMode::kGameOver:
        break;
      case PlayMode::kGoalLeft:
      case PlayMode::kGoalRight: {
        const Side next = g.playMode == PlayMode::kGoalLeft ? Side::kRight : Side::kLeft;
        clearBeforeKickOff(next);
        if (modeTime() >= config_.goalPause - 1e-9) kickOff(next);
        break;
      }
      case PlayMode::kKickOffLeft:
      case PlayMode::kKickOffRight:
        updateKickOff(restartSide(g.playMode));
        break;
      case PlayMode::kPlayOn:
        if (!checkGoal() && !checkBallLeftField()) checkKickOffTakerFoul();
        break;
      default:
        if (isRestart(g.playMode)) updateRestart(restartSide(g.playMode));
        break;
    }
  }
  if (paused()) {
    judge_.reset();
  } else {
    judgeFouls();
    if (config_.foulOnSelfCollision) judgeSelfCollisions();
  }
}

void Referee::updateKickOff(Side side) {
  clearBeforeKickOff(side);
  if (config_.dropBallTime > 0 && modeTime() > config_.dropBallTime + 1e-9) {
    dropBall();
    return;
  }
  if (const auto touch = touchSinceModeStart()) {
    kickOffTaker_ = touch->agent;
    kickOffTouchCycle_ = touch->cycle;
    checkKickOffTaker_ = true;
    changeMode(PlayMode::kPlayOn);
  }
}

void Referee::updateRestart(Side side) {
  const PlayMode m = sim_.game().playMode;
  const bool goalKick = m == PlayMode::kGoalKickLeft || m == PlayMode::kGoalKickRight;
  const auto touch = touchSinceModeStart(config_.kickInPause);
  if (modeTime() < config_.kickInPause - 1e-9) {
    moveBall(restartBall_);  // held where the restart is taken
    return;
  }
  const Side opp = other(side);
  if (goalKick) {
    const double front = field::kHalfLength - field::kPenaltyDepth;
    if (side == Side::kLeft) {
      clearBox({-field::kHalfLength, -kPenaltyHalfWidth}, {-front, kPenaltyHalfWidth}, opp);
    } else {
      clearBox({front, -kPenaltyHalfWidth}, {field::kHalfLength, kPenaltyHalfWidth}, opp);
    }
  } else {
    clearAround(restartBall_.head<2>(), config_.freeKickDistance, opp);
  }
  if (config_.dropBallTime > 0 && modeTime() > config_.dropBallTime + 1e-9) {
    moveBall(restartBall_);
    dropBall();
    return;
  }
  if (!touch) {
    moveBall(restartBall_);
    return;
  }
  if (goalKick) {
    // Play goes on once the ball has left the penalty area.
    const Eigen::Vector3d b = sim_.ballPosition();
    const double front = field::kHalfLength - field::kPenaltyDepth;
    const bool inside = std::abs(b.y()) <= kPenaltyHalfWidth &&
                        (side == Side::kLeft ? b.x() <= -front : b.x() >= front) &&
                        std::abs(b.x()) <= field::kHalfLength;
    if (inside) return;
  }
  changeMode(PlayMode::kPlayOn);
}

bool Referee::checkGoal() {
  GameStatus& g = sim_.game();
  const Eigen::Vector3d b = sim_.ballPosition();
  if (std::abs(b.x()) <= field::kHalfLength + physics::kBallRadius) return false;
  if (std::abs(b.y()) >= field::kGoalWidth / 2 || b.z() >= field::kGoalHeight) return false;
  // No goal straight from the kick-off: the other team kicks off instead.
  if (wasLastKickFromKickOff() && sim_.hasAgent(*kickOffTaker_)) {
    checkKickOffTaker_ = false;
    punishKickOffFoul(*kickOffTaker_);
    return true;
  }
  const Side scorer = b.x() > 0 ? Side::kLeft : Side::kRight;
  (scorer == Side::kLeft ? g.scoreLeft : g.scoreRight) += 1;
  checkKickOffTaker_ = false;
  changeMode(scorer == Side::kLeft ? PlayMode::kGoalLeft : PlayMode::kGoalRight, true, scorer);
  return true;
}

bool Referee::checkBallLeftField() {
  const Eigen::Vector3d b = sim_.ballPosition();
  const double r = physics::kBallRadius;
  const bool outX = std::abs(b.x()) > field::kHalfLength + r;
  const bool outY = std::abs(b.y()) > field::kHalfWidth + r;
  if (!outX && !outY) return false;
  const auto touch = sim_.lastBallTouch();
  const Side lastSide = touch ? touch->side : Side::kUnknown;
  checkKickOffTaker_ = false;
  if (outX) {
    // Over a goal line: the defenders (whose goal line it is) take a goal kick if the attackers played it
    // out (or nobody touched it), otherwise the attackers take a corner.
    const bool rightGoalLine = b.x() > 0;
    const Side defender = rightGoalLine ? Side::kRight : Side::kLeft;
    const double sx = rightGoalLine ? 1.0 : -1.0;
    if (lastSide == defender) {
      const Side attacker = other(defender);
      // rcssserver3d's corner spot ("temp value for RoboCup 2012"), halfway between goal post and corner.
      const double cornerY = (field::kWidth + field::kGoalWidth) / 4.0 - r;
      moveBall({sx * (field::kHalfLength - r), (b.y() > 0 ? 1 : -1) * cornerY, r});
      changeMode(attacker == Side::kLeft ? PlayMode::kCornerKickLeft : PlayMode::kCornerKickRight);
    } else {
      moveBall({sx * (field::kHalfLength - config_.goalKickDistance), 0, r});
      changeMode(defender == Side::kLeft ? PlayMode::kGoalKickLeft : PlayMode::kGoalKickRight);
    }
    return true;
  }
  const Side taker = lastSide == Side::kLeft ? Side::kRight : Side::kLeft;
  const double x = std::clamp(lastValidBall_.x(), -field::kHalfLength, field::kHalfLength);
  moveBall({x, (b.y() > 0 ? 1 : -1) * (field::kHalfWidth - r), r});
  changeMode(taker == Side::kLeft ? PlayMode::kKickInLeft : PlayMode::kKickInRight);
  return true;
}

void Referee::judgeFouls() {
  FoulSituation s;
  s.mode = sim_.game().playMode;
  s.ball = sim_.ballPosition();
  const auto touch = sim_.lastBallTouch();
  for (const AgentId id : sim_.agents()) {
    const AgentTruth t = sim_.truth(id);
    if (t.side == Side::kUnknown) continue;
    PlayerSample p;
    p.id = id;
    p.side = t.side;
    p.unum = t.unum;
    p.position = t.torsoPosition;
    p.velocity = sim_.torsoLinearVelocity(id);
    p.touchingBall = touch && touch->agent == id && touch->cycle == sim_.cycle();
    s.players.push_back(p);
  }
  for (const auto& c : sim_.robotContacts())
    s.touching.push_back({c.a, c.b, c.point});
  for (const Foul& f : judge_.judge(s)) {
    const Eigen::Vector2d spot = outsideSpot(f.id, f.side, f.unum, s.ball.y());
    // Orientation and joint angles kept (rcssserver3d's MoveAgent), lowered or raised so that the lowest
    // point is just above the ground: neither dropped nor sunk into it.
    const Eigen::Vector3d now = sim_.truth(f.id).torsoPosition;
    const double z = now.z() - sim_.lowestPointZ(f.id) + kPlacementClearance;
    movePlayer(f.id, {spot.x(), spot.y(), z});
    foulEvent(f.id, std::string(foulName(f.type)), true);
  }
}

Eigen::Vector2d Referee::outsideSpot(AgentId id, Side side, int unum, double ballY) const {
  // rcssserver3d's RepositionOutsidePos: beside the touch line away from the ball, x spread by unum
  // (-0.6 (7 - unum) for the left team, +0.6 (7 - unum) for the right).
  const double xFactor = side == Side::kLeft ? -0.6 : 0.6;
  const double ySign = ballY < 0 ? 1.0 : -1.0;
  const Eigen::Vector2d nominal(xFactor * (7 - unum), ySign * (field::kHalfWidth + 0.5));
  // rcssserver3d puts left #u and right #(14 - u) on the same spot, and a player sent out twice lands on
  // whoever lies there: robots placed into each other are pushed apart violently or stay locked together.
  // So the first spot without another robot within kOutsideSpotClearance, going along the line away from
  // the centre (the team's side), then in rows further out.
  const double away = side == Side::kLeft ? -1.0 : 1.0;
  for (int row = 0; row < 4; ++row) {
    for (int k = 0; k < 48; ++k) {
      const Eigen::Vector2d spot(nominal.x() + away * 0.6 * k, nominal.y() + ySign * 0.9 * row);
      if (std::abs(spot.x()) > field::kHalfLength) break;
      bool free = true;
      for (const AgentId other : sim_.agents()) {
        if (other == id) continue;
        if ((sim_.truth(other).torsoPosition.head<2>() - spot).norm() < kOutsideSpotClearance) {
          free = false;
          break;
        }
      }
      if (free) return spot;
    }
  }
  return nominal;
}

void Referee::judgeSelfCollisions() {
  const std::uint64_t now = sim_.cycle();
  for (const AgentId id : sim_.agents()) {
    const AgentTruth t = sim_.truth(id);
    if (t.side == Side::kUnknown) continue;
    auto cooldown = selfCollisionCooldown_.find(id);
    if (cooldown != selfCollisionCooldown_.end() && now < cooldown->second) continue;
    const auto pairs = sim_.selfCollisions(id, config_.selfCollisionTolerance);
    if (pairs.empty()) continue;
    std::vector<robot::JointId> joints;
    for (const auto& [a, b] : pairs) {
      for (const auto part : {a, b}) {
        for (const auto j : limbJoints(part)) {
          if (std::find(joints.begin(), joints.end(), j) == joints.end()) joints.push_back(j);
        }
      }
    }
    sim_.freezeJoints(id, joints, config_.selfCollisionFrozenTime);
    selfCollisionCooldown_[id] =
        now + cyclesOf(config_.selfCollisionFrozenTime + config_.selfCollisionThawTime);
    foulEvent(id, "self_collision", false);
  }
}

}  // namespace roost::sim
