#pragma once
// Loads plays from conf/plays/*.xml (one <play> per file; format in docs/strategy.md). Every problem is a
// Diagnostic with file and line; a file with an error gives no play.

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "roost/behavior/diagnostic.hpp"
#include "roost/strategy/play.hpp"

namespace roost::strategy {

struct PlayLoadOptions {
  // The tasks a role may name (player classes of the agent); empty: any name is accepted.
  std::set<std::string, std::less<>> tasks;
};

struct PlayResult {
  std::optional<Play> play;
  std::vector<behavior::Diagnostic> diagnostics;
};

PlayResult parsePlay(std::string_view xml, const std::string& sourceName,
                     const PlayLoadOptions& options = {});
PlayResult loadPlayFile(const std::string& path, const PlayLoadOptions& options = {});

struct PlaysResult {
  std::vector<Play> plays;  // only when no file had an error
  std::vector<behavior::Diagnostic> diagnostics;
  bool ok() const { return !behavior::hasErrors(diagnostics); }
};

// Every *.xml of the directory, in file-name order; play names must be unique across the files.
PlaysResult loadPlayDirectory(const std::string& dir, const PlayLoadOptions& options = {});

}  // namespace roost::strategy
