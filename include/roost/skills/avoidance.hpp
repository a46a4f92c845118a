#pragma once
// Walking around other robots: the tangent detour. The straight way from the robot to its target is checked
// against every robot the world model tracks (teammates and opponents, as discs); when the nearest one
// that lies on the way (ahead of the robot, short of the target, closer to the line than `clearance`)
// blocks it, the robot walks instead to a waypoint beside that robot, `clearance` + `margin` from its
// centre, perpendicular to the line, on the side the line passes it (left when it is dead ahead). Walking
// to the waypoint bends the path round the obstacle; once past it the straight way is free again. One
// obstacle at a time is enough for the few robots that are ever on one short path; the waypoint is moved
// to the other side when it would lie on a second obstacle.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "roost/world/world_model.hpp"

namespace roost::skills {

struct Obstacle {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // own field frame, m
  bool teammate = false;
};

struct DetourParams {
  double clearance = 0.45;  // m between the centres that counts as a collision (two robots' radii)
  double margin = 0.15;     // m added beyond the clearance for the waypoint
};

// The point to walk to now on the way from `from` to `to`: `to` itself when nothing blocks the way.
Eigen::Vector2d detour(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                       const std::vector<Obstacle>& obstacles, const DetourParams& params = {});

// The other robots the world model knows of (news within `maxAge` s, not this agent itself).
std::vector<Obstacle> obstaclesOf(const world::WorldModel& world, double maxAge = 2.0,
                                  bool withOpponents = true);

// Of those, the robots seen lying (teammates and opponents, seen within `maxAge` s).
std::vector<Obstacle> lyingObstaclesOf(const world::WorldModel& world, double maxAge = 1.0);
// Their positions (own field frame).
std::vector<Eigen::Vector2d> lyingRobots(const world::WorldModel& world, double maxAge);

}  // namespace roost::skills
