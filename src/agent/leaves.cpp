#include "roost/agent/leaves.hpp"

#include "roost/behavior/generic_leaves.hpp"
#include "roost/skills/register.hpp"

namespace roost::agent {

void registerAgentBehaviors(behavior::Registry& registry) {
  behavior::registerGenericLeaves(registry);
  skills::registerSkills(registry);
}

}  // namespace roost::agent
