#pragma once
// Registers every soccer leaf and predicate of the skills module (docs/skills.md) with a behavior
// registry. Each tick the caller binds into the behavior::Context:
//   const world::WorldModel   (read)
//   motion::MotionRequest     (written by the leaves; reset it to a default stand request before the tick)
//   const skills::PlayerInfo  (read; optional: the defaults of PlayerInfo are used when nothing is bound)

#include "roost/behavior/registry.hpp"

namespace roost::skills {

// Leaves: stand, get_up, walk, walk_to, turn_to, go_to_ball, go_home, kick, track_ball, look_around.
// Predicates: fallen, ball_seen_recently, play_on, before_kick_off, our_kick_off, ball_near, localized.
// Throws std::invalid_argument when one of these names is already registered.
void registerSkills(behavior::Registry& registry);

}  // namespace roost::skills
