#pragma once
// The plays of a directory, reloaded when a file in it changes, is added or removed (like behavior's
// LiveTree): call reloadIfChanged() at the cycle boundary. A set of files that fails to load is reported
// with file and line and the plays in use stay; the files are tried again when they change again.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "roost/behavior/file_watcher.hpp"
#include "roost/strategy/play_loader.hpp"
#include "roost/strategy/team_strategy.hpp"

namespace roost::strategy {

class LivePlaybook {
 public:
  using Logger = std::function<void(const std::string& line)>;

  // Loads the directory now; plays() is empty when that fails (see lastDiagnostics()).
  explicit LivePlaybook(std::string dir, PlayLoadOptions options = {}, Logger logger = {});

  // True when a file changed and the new plays loaded; they are handed to `strategy` (which keeps the
  // running play and state when they still exist). Costs one stat per file when nothing changed.
  bool reloadIfChanged(TeamStrategy& strategy);

  const std::vector<Play>& plays() const { return plays_; }
  const std::vector<behavior::Diagnostic>& lastDiagnostics() const { return diagnostics_; }
  const std::string& dir() const { return dir_; }

 private:
  bool changed();
  bool load();

  std::string dir_;
  PlayLoadOptions options_;
  Logger logger_;
  behavior::FileWatcher dirWatcher_;
  std::map<std::string, behavior::FileWatcher> files_;
  std::vector<Play> plays_;
  std::vector<behavior::Diagnostic> diagnostics_;
};

}  // namespace roost::strategy
