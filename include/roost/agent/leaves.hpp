#pragma once
// Every leaf type and predicate that roost-agent's behavior trees may name.

#include "roost/behavior/registry.hpp"

namespace roost::agent {

void registerAgentBehaviors(behavior::Registry& registry);

}  // namespace roost::agent
