#include "roost/skills/access.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace roost::skills {

const PlayerInfo& playerOf(const behavior::Context& c) {
  static const PlayerInfo kDefaults;
  const PlayerInfo* info = c.find<const PlayerInfo>();
  return info != nullptr ? *info : kDefaults;
}

motion::WalkRequest maxWalkOf(const behavior::Context& c) {
  const PlayerInfo defaults;
  motion::WalkRequest max = playerOf(c).maxWalk;
  auto fix = [](double& v, double fallback) {
    if (!std::isfinite(v) || v <= 0) v = fallback;
  };
  fix(max.vx, defaults.maxWalk.vx);
  fix(max.vy, defaults.maxWalk.vy);
  fix(max.omega, defaults.maxWalk.omega);
  return max;
}

std::optional<double> ballAge(const world::WorldModel& world) {
  if (!world.ballLastSeen()) return std::nullopt;
  return std::max(0.0, world.time() - *world.ballLastSeen());
}

std::optional<Eigen::Vector2d> ballLocal(const world::WorldModel& world) {
  if (!world.ball().known()) return std::nullopt;
  return world.ballRelative();
}

double poseSigma(const world::WorldModel& world) {
  if (!world.self().initialized()) return std::numeric_limits<double>::infinity();
  const auto& c = world.self().covariance();
  return std::sqrt(std::max(c(0, 0), c(1, 1)));
}

double headingSigma(const world::WorldModel& world) {
  if (!world.self().initialized()) return std::numeric_limits<double>::infinity();
  return std::sqrt(std::max(world.self().covariance()(2, 2), 0.0));
}

double confidenceFromSigma(double sigma, double halfAt) {
  if (!std::isfinite(sigma)) return 0.05;
  return 1.0 / (1.0 + std::max(sigma, 0.0) / halfAt);
}

}  // namespace roost::skills
