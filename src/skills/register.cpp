#include "roost/skills/register.hpp"

#include "roost/skills/back_up.hpp"
#include "roost/skills/dribble.hpp"
#include "roost/skills/dribble_shot.hpp"
#include "roost/skills/head_leaves.hpp"
#include "roost/skills/kick.hpp"
#include "roost/skills/positioning.hpp"
#include "roost/skills/posture_leaves.hpp"
#include "roost/skills/predicates.hpp"
#include "roost/skills/team_predicates.hpp"
#include "roost/skills/walk_leaves.hpp"

namespace roost::skills {

void registerSkills(behavior::Registry& registry) {
  registerPostureLeaves(registry);
  registerWalkLeaves(registry);
  registerKick(registry);
  registerHeadLeaves(registry);
  registerPredicates(registry);
  registerDribble(registry);
  registerDribbleShot(registry);
  registerPositioningLeaves(registry);
  registerTeamPredicates(registry);
  registerBackUp(registry);
}

}  // namespace roost::skills
