#include "roost/skills/kick_off_hold.hpp"

#include "roost/skills/access.hpp"
#include "roost/skills/predicates.hpp"

namespace roost::skills {

namespace {

bool anotherPlayerNear(const world::WorldModel& world, const Eigen::Vector2d& ball, double distance,
                       double maxAge) {
  for (const bool mates : {true, false}) {
    for (const auto& p : mates ? world.players().teammates() : world.players().opponents()) {
      if (mates && p.id == world.unum()) continue;
      if (world.time() - p.lastSeen > maxAge) continue;
      if ((p.position - ball).norm() <= distance) return true;
    }
  }
  return false;
}

}  // namespace

bool KickOffHold::touchedByAnother(const world::WorldModel& world) {
  if (!world.ball().known()) return false;
  const double now = world.time();
  recent_.push_back({now, world.ball().position(), world.ball().restingPosition()});
  while (now - recent_.front().time > params_.jumpWindow)
    recent_.pop_front();
  if ((recent_.back().rest - recent_.front().rest).norm() <= params_.restJump) return false;
  // Somebody else was at the ball somewhere along the window, and this agent was not at it now.
  const auto own = ballLocal(world);
  if (own && own->norm() <= params_.touchDistance) return false;
  for (const auto& s : recent_) {
    if (anotherPlayerNear(world, s.position, params_.touchDistance, params_.maxPlayerAge)) return true;
  }
  return false;
}

void KickOffHold::update(const world::WorldModel& world) {
  const auto mode = world.playMode();
  if (isOurKickOff(world)) {
    if (!inOurKickOff_) kickOffSince_ = world.time();
    inOurKickOff_ = true;
    holding_ = false;
    const auto ball = ballLocal(world);
    nearBall_ = ball && ball->norm() <= params_.takerDistance;
    return;
  }
  if (mode == protocol::PlayMode::kPlayOn) {
    if (inOurKickOff_) {
      // PlayOn after the referee's drop (nobody touched the ball in time) has no taker to hold.
      holding_ = nearBall_ && world.time() - kickOffSince_ < params_.dropAfter;
      since_ = world.time();
      recent_.clear();
    }
    inOurKickOff_ = false;
    if (holding_ && (world.time() - since_ > params_.maxHold || touchedByAnother(world))) holding_ = false;
    return;
  }
  inOurKickOff_ = false;
  holding_ = false;
}

}  // namespace roost::skills
