#pragma once
// `roost-agent --check FILE`: loads a tree file without connecting, prints it as a tree followed by its
// problems, and returns the exit status (0 when it loads without errors, 1 otherwise).

#include <ostream>
#include <string>

#include "roost/behavior/registry.hpp"

namespace roost::behavior {

int checkTreeFile(const std::string& path, const Registry& registry, std::ostream& out,
                  const std::string& root = {});

}  // namespace roost::behavior
