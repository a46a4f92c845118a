#pragma once
// Leaves that need nothing but time, usable in any tree.

#include "roost/behavior/registry.hpp"

namespace roost::behavior {

// Registers "wait" (duration [s]: Running until that much time passed since it started, then Success),
// "succeed" and "fail" (finish at once).
void registerGenericLeaves(Registry& registry);

}  // namespace roost::behavior
