#include "roost/agent/leaves.hpp"

#include "roost/behavior/generic_leaves.hpp"

namespace roost::agent {

void registerAgentBehaviors(behavior::Registry& registry) {
  behavior::registerGenericLeaves(registry);
}

}  // namespace roost::agent
