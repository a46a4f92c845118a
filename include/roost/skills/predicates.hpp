#pragma once
// The soccer predicates for `when`, `while` and `goal` expressions, and the world queries behind them.

#include "roost/behavior/registry.hpp"
#include "roost/world/world_model.hpp"

namespace roost::skills {

bool ballSeenWithin(const world::WorldModel& world, double seconds);
bool isPlayOn(const world::WorldModel& world);
bool isBeforeKickOff(const world::WorldModel& world);
bool isOurKickOff(const world::WorldModel& world);
bool ballWithin(const world::WorldModel& world, double distance);
bool isLocalized(const world::WorldModel& world, double sigma, double headingSigmaDeg);

// fallen; ball_seen_recently (goal arg seconds, default 2); play_on; before_kick_off; our_kick_off;
// ball_near (goal arg distance, default 0.3 m); localized (goal args sigma, default 0.3 m, and
// heading_sigma, default 10 deg).
void registerPredicates(behavior::Registry& registry);

}  // namespace roost::skills
