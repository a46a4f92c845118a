#include "roost/skills/kick_off_hold.hpp"

#include "roost/skills/access.hpp"
#include "roost/skills/predicates.hpp"

namespace roost::skills {

namespace {

bool anotherPlayerAtTheBall(const world::WorldModel& world, double distance, double maxAge) {
  if (!world.ball().known()) return false;
  const Eigen::Vector2d ball = world.ball().position();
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

void KickOffHold::update(const world::WorldModel& world) {
  const auto mode = world.playMode();
  if (isOurKickOff(world)) {
    inOurKickOff_ = true;
    holding_ = false;
    const auto ball = ballLocal(world);
    nearBall_ = ball && ball->norm() <= params_.takerDistance;
    return;
  }
  if (mode == protocol::PlayMode::kPlayOn) {
    if (inOurKickOff_) {
      holding_ = nearBall_;
      since_ = world.time();
    }
    inOurKickOff_ = false;
    if (holding_ && (world.time() - since_ > params_.maxHold ||
                     anotherPlayerAtTheBall(world, params_.touchDistance, params_.maxPlayerAge)))
      holding_ = false;
    return;
  }
  inOurKickOff_ = false;
  holding_ = false;
}

}  // namespace roost::skills
