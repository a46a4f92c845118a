#include "roost/strategy/live_playbook.hpp"

#include <filesystem>

namespace roost::strategy {

LivePlaybook::LivePlaybook(std::string dir, PlayLoadOptions options, Logger logger)
    : dir_(std::move(dir)), options_(std::move(options)), logger_(std::move(logger)), dirWatcher_(dir_) {
  changed();  // takes the first snapshots
  load();
}

bool LivePlaybook::changed() {
  bool any = dirWatcher_.changed();
  std::error_code ec;
  std::map<std::string, behavior::FileWatcher> now;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    if (entry.path().extension() != ".xml") continue;
    const std::string path = entry.path().string();
    auto it = files_.find(path);
    if (it == files_.end()) {
      any = true;
      behavior::FileWatcher w(path);
      w.changed();
      now.emplace(path, std::move(w));
    } else {
      any = it->second.changed() || any;
      now.emplace(path, std::move(it->second));
    }
  }
  any = any || now.size() != files_.size();
  files_ = std::move(now);
  return any;
}

bool LivePlaybook::load() {
  PlaysResult result = loadPlayDirectory(dir_, options_);
  const bool ok = result.ok();
  diagnostics_ = std::move(result.diagnostics);
  if (!ok) {
    if (logger_)
      logger_("plays in " + dir_ + " not (re)loaded, the old ones stay:\n" + behavior::format(diagnostics_));
    return false;
  }
  plays_ = std::move(result.plays);
  if (logger_) {
    std::string names;
    for (const auto& p : plays_)
      names += (names.empty() ? "" : ", ") + p.name;
    logger_("plays loaded from " + dir_ + ": " + names);
  }
  return true;
}

bool LivePlaybook::reloadIfChanged(TeamStrategy& strategy) {
  if (!changed()) return false;
  if (!load()) return false;
  strategy.replacePlays(plays_);
  return true;
}

}  // namespace roost::strategy
