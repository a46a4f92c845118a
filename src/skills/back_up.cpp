#include "roost/skills/back_up.hpp"

#include <algorithm>
#include <cmath>

#include "roost/skills/access.hpp"
#include "roost/skills/attack_target.hpp"
#include "roost/skills/kick.hpp"
#include "roost/world/angles.hpp"

namespace roost::skills {

using behavior::Context;
using behavior::Goal;
using behavior::Num;

int backUpSide(double ballY, int previous, double hysteresis) {
  if (ballY > hysteresis) return -1;
  if (ballY < -hysteresis) return 1;
  if (previous != 0) return previous;
  return ballY > 0 ? -1 : 1;
}

Eigen::Vector2d backUpSpot(const world::Field& field, const Eigen::Vector2d& ball, int side,
                           const BackUpParams& p) {
  Eigen::Vector2d dir = field.ownGoal() - ball;
  if (dir.norm() < 1e-6) dir = Eigen::Vector2d(1, 0);  // the ball on the goal's centre: in front of it
  dir.normalize();
  // The rotation that moves the spot to side `side` (+1: +y) of the line.
  const double turn = world::degToRad(p.angleDeg) * (side >= 0 ? 1.0 : -1.0) * (dir.x() < 0 ? -1.0 : 1.0);
  const Eigen::Vector2d d(std::cos(turn) * dir.x() - std::sin(turn) * dir.y(),
                          std::sin(turn) * dir.x() + std::cos(turn) * dir.y());
  Eigen::Vector2d spot = ball + p.distance * d;
  const double hx = field.dims().length / 2 - 0.2, hy = field.dims().width / 2 - 0.2;
  spot.x() = std::clamp(spot.x(), -hx, hx);
  spot.y() = std::clamp(spot.y(), -hy, hy);
  return spot;
}

std::optional<WalkTarget> BackUp::target(const Context& c, const Goal&) const {
  const world::WorldModel& world = worldOf(c);
  if (!world.ball().known()) return std::nullopt;
  const Eigen::Vector2d ball = world.ball().position();
  side_ = backUpSide(ball.y(), side_);
  const Eigen::Vector2d spot = backUpSpot(world.field(), ball, side_, {distance, angleDeg});
  const Eigen::Vector2d toBall = ball - spot;
  return makeTarget(spot, toBall.norm() > 1e-6 ? std::atan2(toBall.y(), toBall.x()) : 0.0);
}

std::optional<KeepOut> BackUp::keepOut(const Context& c) const {
  const world::WorldModel& world = worldOf(c);
  if (!world.ball().known()) return std::nullopt;
  KeepOut keep;
  keep.centre = world.ball().position();
  keep.radius = std::max(0.0, distance - 0.1);
  return keep;
}

double kickValueNow(const Context& c) {
  const world::WorldModel& world = worldOf(c);
  const auto age = ballAge(world);
  const auto ball = ballLocal(world);
  if (world.fallen() || !ball || !age || *age > 1.0) return 0.0;
  return chooseKick(*ball, world.pose(), attackTarget(world.field(), world.ball().position()),
                    kickGeometry(playerOf(c).robotType))
      .value;
}

void registerBackUp(behavior::Registry& registry) {
  auto backUp = registry.leaf<BackUp>(
      "back_up",
      "the second player at the ball: distance m from it on the own goal's side, angle deg off the line to "
      "the own goal towards y = 0, facing the ball, never nearer than distance - 0.1 m");
  backUp
      .param("distance", &BackUp::distance,
             Num().def(1.1).range(0.5, 5).unit("m").help("distance of the spot from the ball"))
      .param("angle", &BackUp::angleDeg,
             Num().def(30).range(0, 90).unit("deg").help("turn off the line to the own goal, towards y = 0"));
  walkToParams(backUp, 0.2, 20);
  registry.predicate(
      "kickable_forward", [](const Context& c) { return kickValueNow(c) >= 0.8; },
      "a kick towards attackTarget has at least 0.8 capability now (kickable_cleanly without its line "
      "between the posts): the ball about 2 cm from the foot's line, the torso within about 11 deg of the "
      "line to the goal mouth");
}

}  // namespace roost::skills
