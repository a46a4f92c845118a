#pragma once
// A tree bound to its file: call reloadIfChanged() at the cycle boundary (before tick) and a saved file is
// loaded, validated and swapped in, keeping the commitment of behaviors that still exist; a file that fails
// keeps the old tree running and reports why. No logging library: reports go to an optional callback.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "roost/behavior/file_watcher.hpp"
#include "roost/behavior/loader.hpp"

namespace roost::behavior {

struct ReloadReport {
  bool attempted = false;  // the file had changed (or reload() was called)
  bool swapped = false;    // the new tree is in use
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> added, removed, changed;  // behaviors by name
  std::vector<std::string> keptCommitted;            // still committed after the swap
  std::vector<std::string> droppedCommitted;         // were committed, no longer exist
  std::string oldRoot, newRoot;

  // One paragraph for the log: "reloaded F: +2 -1 ~3 behaviors; kept committed: a, b" or the errors.
  std::string summary() const;
};

class LiveTree {
 public:
  using Logger = std::function<void(const std::string& line)>;

  // Loads `path` now; when that fails tree() is null until a reload succeeds (see lastDiagnostics()).
  LiveTree(std::string path, const Registry& registry, LoadOptions options = {}, Logger logger = {});

  // Cheap when nothing changed (one stat). Call it between ticks.
  ReloadReport reloadIfChanged();
  // Loads the file now whether or not it changed.
  ReloadReport reload();

  // Ticks the current tree; Failure when no tree could be loaded yet.
  Status tick(Context& context, double now, Trace* trace = nullptr);

  Tree* tree() { return tree_.get(); }
  const Tree* tree() const { return tree_.get(); }
  const std::string& path() const { return path_; }
  const std::vector<Diagnostic>& lastDiagnostics() const { return lastDiagnostics_; }
  void setLogger(Logger logger) { logger_ = std::move(logger); }

 private:
  std::string path_;
  const Registry* registry_;
  LoadOptions options_;
  Logger logger_;
  FileWatcher watcher_;
  std::unique_ptr<Tree> tree_;
  std::vector<Diagnostic> lastDiagnostics_;
};

}  // namespace roost::behavior
