#pragma once
// Notable decisions of the skills (e.g. the dribble turning away from a standoff), for the agent's log:
// the agent binds a SkillEvents to the behavior::Context, logs its lines after each tick and clears them.

#include <string>
#include <vector>

#include "roost/behavior/context.hpp"

namespace roost::skills {

struct SkillEvents {
  std::vector<std::string> lines;
};

// Appends `line` to the bound SkillEvents; nothing when none is bound (unit tests, tools).
inline void reportEvent(behavior::Context& c, std::string line) {
  if (SkillEvents* events = c.find<SkillEvents>()) events->lines.push_back(std::move(line));
}

}  // namespace roost::skills
