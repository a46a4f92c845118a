#include "roost/skills/predicates.hpp"

#include "roost/skills/access.hpp"
#include "roost/world/angles.hpp"

namespace roost::skills {

using behavior::Context;
using behavior::Goal;
using protocol::PlayMode;
using protocol::Side;

bool ballSeenWithin(const world::WorldModel& world, double seconds) {
  const auto age = ballAge(world);
  return age && *age <= seconds;
}

bool isPlayOn(const world::WorldModel& world) {
  return world.playMode() == PlayMode::kPlayOn;
}

bool isBeforeKickOff(const world::WorldModel& world) {
  return world.playMode() == PlayMode::kBeforeKickOff;
}

bool isOurKickOff(const world::WorldModel& world) {
  const auto mode = world.playMode();
  return (mode == PlayMode::kKickOffLeft && world.side() == Side::kLeft) ||
         (mode == PlayMode::kKickOffRight && world.side() == Side::kRight);
}

bool ballWithin(const world::WorldModel& world, double distance) {
  const auto ball = ballLocal(world);
  return ball && ball->norm() <= distance;
}

bool isLocalized(const world::WorldModel& world, double sigma, double headingSigmaDeg) {
  return poseSigma(world) <= sigma && headingSigma(world) <= world::degToRad(headingSigmaDeg);
}

void registerPredicates(behavior::Registry& registry) {
  registry.predicate(
      "fallen", [](const Context& c) { return worldOf(c).fallen(); },
      "the world model's fall detector says the robot is lying");
  registry.predicate(
      "ball_seen_recently",
      [](const Context& c, const Goal& g) { return ballSeenWithin(worldOf(c), g.arg("seconds", 2.0)); },
      "the ball was seen within goal arg seconds (default 2 s)");
  registry.predicate(
      "play_on", [](const Context& c) { return isPlayOn(worldOf(c)); }, "play mode PlayOn");
  registry.predicate(
      "before_kick_off", [](const Context& c) { return isBeforeKickOff(worldOf(c)); },
      "play mode BeforeKickOff");
  registry.predicate(
      "our_kick_off", [](const Context& c) { return isOurKickOff(worldOf(c)); },
      "play mode KickOff of our side");
  registry.predicate(
      "ball_near",
      [](const Context& c, const Goal& g) { return ballWithin(worldOf(c), g.arg("distance", 0.3)); },
      "the ball estimate is within goal arg distance (default 0.3 m) of the torso");
  registry.predicate(
      "localized",
      [](const Context& c, const Goal& g) {
        return isLocalized(worldOf(c), g.arg("sigma", 0.3), g.arg("heading_sigma", 10.0));
      },
      "pose sigma below goal arg sigma (default 0.3 m) and heading sigma below heading_sigma (10 deg)");
}

}  // namespace roost::skills
