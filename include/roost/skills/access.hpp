#pragma once
// What the skills read and write through the behavior::Context, and small world queries they share.

#include <optional>

#include <Eigen/Core>

#include "roost/behavior/context.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/skills/player_info.hpp"
#include "roost/world/world_model.hpp"

namespace roost::skills {

// Throw std::logic_error (from Context::get) when the agent did not bind them.
inline const world::WorldModel& worldOf(const behavior::Context& c) {
  return c.get<const world::WorldModel>();
}
inline motion::MotionRequest& requestOf(behavior::Context& c) {
  return c.get<motion::MotionRequest>();
}
// The bound PlayerInfo, or PlayerInfo's defaults when none is bound.
const PlayerInfo& playerOf(const behavior::Context& c);
// PlayerInfo::maxWalk with every component that is not a finite positive number replaced by the default.
motion::WalkRequest maxWalkOf(const behavior::Context& c);

// Seconds since the ball was last seen directly; nullopt when it never was.
std::optional<double> ballAge(const world::WorldModel& world);
// The ball filter's position in the egocentric ground frame (x forward, y left), when the filter knows it.
std::optional<Eigen::Vector2d> ballLocal(const world::WorldModel& world);
// Larger standard deviation of the pose's position (m); infinite before the localizer is initialized.
double poseSigma(const world::WorldModel& world);
// Heading standard deviation (rad); infinite before the localizer is initialized.
double headingSigma(const world::WorldModel& world);
// A confidence in (0, 1] from a position sigma: 1 for a sure estimate, 0.5 at `halfAt` metres.
double confidenceFromSigma(double sigma, double halfAt);

}  // namespace roost::skills
