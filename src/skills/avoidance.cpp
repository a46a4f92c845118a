#include "roost/skills/avoidance.hpp"

#include <cmath>
#include <limits>

namespace roost::skills {

namespace {

bool onAnObstacle(const Eigen::Vector2d& p, const std::vector<Obstacle>& obstacles, double clearance) {
  for (const auto& o : obstacles) {
    if ((o.position - p).norm() < clearance) return true;
  }
  return false;
}

}  // namespace

Eigen::Vector2d detour(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                       const std::vector<Obstacle>& obstacles, const DetourParams& params) {
  const Eigen::Vector2d way = to - from;
  const double length = way.norm();
  if (length < 1e-6 || !way.allFinite()) return to;
  const Eigen::Vector2d dir = way / length;
  const Eigen::Vector2d left(-dir.y(), dir.x());
  const Obstacle* nearest = nullptr;
  double nearestAlong = std::numeric_limits<double>::infinity();
  double nearestSide = 0;
  for (const auto& o : obstacles) {
    if (!o.position.allFinite()) continue;
    const Eigen::Vector2d rel = o.position - from;
    const double along = rel.dot(dir);
    const double side = rel.dot(left);
    // Behind the robot, or at the target itself (nothing to gain by walking round what stands there).
    if (along <= 0 || (o.position - to).norm() < params.clearance) continue;
    if (along >= length || std::abs(side) >= params.clearance) continue;
    if (along < nearestAlong) {
      nearestAlong = along;
      nearest = &o;
      nearestSide = side;
    }
  }
  if (!nearest) return to;
  // The obstacle lies left of the line (side > 0): pass it on the right, and the other way round.
  const double pass = nearestSide > 0 ? -1.0 : 1.0;
  const double offset = params.clearance + params.margin;
  Eigen::Vector2d waypoint = nearest->position + pass * offset * left;
  const Eigen::Vector2d other = nearest->position - pass * offset * left;
  if (onAnObstacle(waypoint, obstacles, params.clearance) &&
      !onAnObstacle(other, obstacles, params.clearance))
    waypoint = other;
  return waypoint;
}

std::vector<Obstacle> obstaclesOf(const world::WorldModel& world, double maxAge, bool withOpponents) {
  std::vector<Obstacle> out;
  for (const auto& p : world.players().players()) {
    if (world.time() - p.lastSeen > maxAge) continue;
    if (p.teammate && p.id == world.unum()) continue;
    if (!p.teammate && !withOpponents) continue;
    out.push_back({p.position, p.teammate});
  }
  return out;
}

std::vector<Obstacle> lyingObstaclesOf(const world::WorldModel& world, double maxAge) {
  std::vector<Obstacle> out;
  for (const auto& o : world.players().players()) {
    if (o.teammate && o.id == world.unum()) continue;
    if (o.fallen && world.time() - o.lastSeen <= maxAge) out.push_back({o.position, o.teammate});
  }
  return out;
}

std::vector<Eigen::Vector2d> lyingRobots(const world::WorldModel& world, double maxAge) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& o : lyingObstaclesOf(world, maxAge))
    out.push_back(o.position);
  return out;
}

}  // namespace roost::skills
