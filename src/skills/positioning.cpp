#include "roost/skills/positioning.hpp"

#include <algorithm>
#include <cmath>

#include "roost/skills/access.hpp"
#include "roost/skills/avoidance.hpp"
#include "roost/world/angles.hpp"

namespace roost::skills {

using behavior::Context;
using behavior::Goal;
using behavior::Num;

namespace {

std::optional<double> headingTowards(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  if (d.norm() < 1e-6) return std::nullopt;
  return std::atan2(d.y(), d.x());
}

}  // namespace

Eigen::Vector2d formationSpot(const Eigen::Vector2d& home, const Eigen::Vector2d& ball,
                              const FormationParams& p) {
  Eigen::Vector2d spot(home.x() + p.ballX * ball.x(), home.y() + p.ballY * ball.y());
  spot.x() = std::clamp(spot.x(), p.minX, std::max(p.minX, p.maxX));
  spot.y() = std::clamp(spot.y(), -p.maxAbsY, p.maxAbsY);
  const Eigen::Vector2d fromBall = spot - ball;
  if (p.minBallDistance > 0 && fromBall.norm() < p.minBallDistance) {
    const Eigen::Vector2d dir =
        fromBall.norm() > 1e-6 ? Eigen::Vector2d(fromBall.normalized()) : Eigen::Vector2d(-1, 0);
    spot = ball + p.minBallDistance * dir;
  }
  return spot;
}

Eigen::Vector2d nearBallSpot(const Eigen::Vector2d& ball, int side, double distance, double angleDeg,
                             const FormationParams& clamp) {
  const double a = world::degToRad(angleDeg) * (side < 0 ? -1.0 : 1.0);
  Eigen::Vector2d spot = ball + distance * Eigen::Vector2d(std::cos(a), std::sin(a));
  spot.x() = std::clamp(spot.x(), clamp.minX, std::max(clamp.minX, clamp.maxX));
  spot.y() = std::clamp(spot.y(), -clamp.maxAbsY, clamp.maxAbsY);
  return spot;
}

int nearBallSide(const Eigen::Vector2d& home, const Eigen::Vector2d& ball) {
  const double dy = home.y() - ball.y();
  if (std::abs(dy) > 0.5) return dy > 0 ? 1 : -1;
  return ball.y() > 0 ? -1 : 1;
}

Eigen::Vector2d awayFromLying(const Eigen::Vector2d& spot, const std::vector<Eigen::Vector2d>& lying,
                              double distance) {
  if (!(distance > 0)) return spot;
  std::vector<Eigen::Vector2d> near;
  for (const auto& l : lying)
    if (l.allFinite()) near.push_back(l);
  const auto clear = [&](const Eigen::Vector2d& p) {
    return std::all_of(near.begin(), near.end(),
                       [&](const Eigen::Vector2d& l) { return (p - l).norm() >= distance - 1e-9; });
  };
  if (clear(spot)) return spot;
  // The nearest point clear of every circle among the radial push out of each one and 24 points on each
  // circle (robots lying side by side leave no clear point on the line through them).
  std::optional<Eigen::Vector2d> best;
  const auto consider = [&](const Eigen::Vector2d& p) {
    if (clear(p) && (!best || (p - spot).squaredNorm() < (*best - spot).squaredNorm())) best = p;
  };
  for (const auto& l : near) {
    const Eigen::Vector2d from = spot - l;
    if (from.norm() > 1e-6) consider(l + distance * from.normalized());
    for (int k = 0; k < 24; ++k) {
      const double a = 2 * world::kPi * k / 24;
      consider(l + distance * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  if (best) return *best;
  // Hemmed in all round: out of the nearest one's circle.
  const auto nearest = std::min_element(near.begin(), near.end(), [&](const auto& a, const auto& b) {
    return (a - spot).squaredNorm() < (b - spot).squaredNorm();
  });
  const Eigen::Vector2d from = spot - *nearest;
  return *nearest +
         distance * (from.norm() > 1e-6 ? Eigen::Vector2d(from.normalized()) : Eigen::Vector2d(-1, 0));
}

Eigen::Vector2d Position::spot(const world::WorldModel& world, const Eigen::Vector2d& home) const {
  const bool known = world.ball().known();
  const Eigen::Vector2d ball = known ? world.ball().position() : Eigen::Vector2d::Zero();
  const FormationParams p = formation();
  Eigen::Vector2d spot;
  if (nearBall > 0 && known) {
    spot = nearBallSpot(ball, nearBallSide(home, ball), std::max(nearBall, minBallDistance), nearAngleDeg, p);
  } else {
    spot = formationSpot(home, ball, p);
  }
  if (lyingDistance > 0) spot = awayFromLying(spot, lyingRobots(world, 2.0), lyingDistance);
  return spot;
}

std::optional<WalkTarget> Position::target(const Context& c, const Goal&) const {
  const world::WorldModel& world = worldOf(c);
  const Eigen::Vector2d home = playerOf(c).home;
  if (!home.allFinite()) return std::nullopt;
  const Eigen::Vector2d ball = world.ball().known() ? world.ball().position() : Eigen::Vector2d::Zero();
  const Eigen::Vector2d at = spot(world, home);
  return makeTarget(at, headingTowards(at, ball).value_or(0.0));
}

std::optional<KeepOut> Position::keepOut(const Context& c) const {
  const world::WorldModel& world = worldOf(c);
  if (!(minBallDistance > 0) || !world.ball().known()) return std::nullopt;
  KeepOut keep;
  keep.centre = world.ball().position();
  keep.radius = std::max(0.0, minBallDistance - 0.1);
  return keep;
}

Eigen::Vector2d guardSpot(const world::Field& field, const Eigen::Vector2d& ball, const GuardParams& p) {
  const Eigen::Vector2d goal = field.ownGoal();
  Eigen::Vector2d dir = ball - goal;
  // A ball behind the goal line (or at the goal's centre) still gets a spot in front of the goal.
  dir.x() = std::max(dir.x(), 0.05);
  dir.normalize();
  Eigen::Vector2d spot = goal + p.depth * dir;
  spot.x() = std::clamp(spot.x(), goal.x() + 0.15, field.ownPenaltyMax().x() - 0.2);
  const double maxY = field.dims().goalWidth / 2 + p.sideMargin;
  spot.y() = std::clamp(spot.y(), -maxY, maxY);
  return spot;
}

std::optional<WalkTarget> GuardGoal::target(const Context& c, const Goal&) const {
  const world::WorldModel& world = worldOf(c);
  if (!world.ball().known()) return makeTarget(world.field().ownGoal() + Eigen::Vector2d(depth, 0), 0.0);
  const Eigen::Vector2d ball = world.ball().position();
  const Eigen::Vector2d spot = guardSpot(world.field(), ball, {depth, sideMargin});
  return makeTarget(spot, headingTowards(spot, ball).value_or(0.0));
}

void registerPositioningLeaves(behavior::Registry& registry) {
  auto position = registry.leaf<Position>(
      "position", "walks to the formation spot: PlayerInfo::home shifted with the ball, facing the ball");
  position
      .param("ball_x", &Position::ballX,
             Num().def(0.5).range(0, 1).help("fraction of the ball's x the spot follows"))
      .param("ball_y", &Position::ballY,
             Num().def(0.3).range(0, 1).help("fraction of the ball's y the spot follows"))
      .param("min_x", &Position::minX,
             Num().def(-14).range(-15, 15).unit("m").help("the spot's x is at least this"))
      .param("max_x", &Position::maxX,
             Num().def(13).range(-15, 15).unit("m").help("the spot's x is at most this"))
      .param("max_abs_y", &Position::maxAbsY,
             Num().def(9).range(0, 10).unit("m").help("the spot's |y| is at most this"))
      .param(
          "min_ball_distance", &Position::minBallDistance,
          Num().def(0).range(0, 10).unit("m").help("keep at least this far from the ball (their restarts)"))
      .param("near_ball", &Position::nearBall,
             Num().def(0).range(0, 10).unit("m").help(
                 "0: the formation spot; else a spot this far from the ball at near_angle (loose balls)"))
      .param("near_angle", &Position::nearAngleDeg,
             Num().def(60).range(0, 180).unit("deg").help(
                 "near_ball's spot: off the direction to their goal, on the side of the player's home"))
      .param(
          "lying_distance", &Position::lyingDistance,
          Num().def(0).range(0, 3).unit("m").help("0: off; else the spot keeps this far from robots lying"));
  walkToParams(position, 0.3, 20);

  auto guard = registry.leaf<GuardGoal>(
      "guard_goal", "the keeper: between the ball and the own goal, in the penalty area, facing the ball");
  guard
      .param("depth", &GuardGoal::depth,
             Num().def(0.8).range(0.1, 1.7).unit("m").help("distance from the goal centre towards the ball"))
      .param("side_margin", &GuardGoal::sideMargin,
             Num().def(0.2).range(0, 2).unit("m").help("how far beyond the posts sideways"));
  walkToParams(guard, 0.15, 15);
}

}  // namespace roost::skills
