#pragma once
// Which tree file and root behavior each player class plays, from a <player-classes> element (in
// conf/agent.xml or a file of its own; format in docs/behavior.md). Uniform numbers map to a class either
// through the agent's <players> table or through the optional `numbers` attribute here.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roost/behavior/diagnostic.hpp"

namespace roost::behavior {

struct PlayerClass {
  std::string name;
  std::string tree;  // path, resolved against the directory of the file it was read from
  std::string root;  // empty: the tree file's own root
  std::vector<int> numbers;
  int line = 0;
};

struct PlayerClasses {
  std::vector<PlayerClass> classes;
  std::string defaultClass;  // for uniform numbers no class lists; empty: none

  const PlayerClass* byName(std::string_view name) const;
  const PlayerClass* forUniform(int number) const;
};

struct PlayerClassesResult {
  std::optional<PlayerClasses> classes;
  std::vector<Diagnostic> diagnostics;
};

// Reads the first <player-classes> element of the file (anywhere in the document).
PlayerClassesResult loadPlayerClasses(const std::string& path);
PlayerClassesResult parsePlayerClasses(std::string_view xml, const std::string& sourceName,
                                       const std::string& baseDir = {});

}  // namespace roost::behavior
