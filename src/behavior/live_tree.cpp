#include "roost/behavior/live_tree.hpp"

#include <algorithm>
#include <set>

namespace roost::behavior {
namespace {

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string ReloadReport::summary() const {
  if (!attempted) return {};
  if (!swapped) {
    std::string out = "behavior file not reloaded, the old tree keeps running:\n" + format(diagnostics);
    if (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
  }
  std::string out = "behavior tree reloaded: root " + newRoot;
  if (oldRoot != newRoot && !oldRoot.empty()) out += " (was " + oldRoot + ")";
  out += "; " + std::to_string(added.size()) + " added, " + std::to_string(removed.size()) + " removed, " +
         std::to_string(changed.size()) + " changed";
  if (!added.empty()) out += "; added: " + list(added);
  if (!removed.empty()) out += "; removed: " + list(removed);
  if (!changed.empty()) out += "; changed: " + list(changed);
  if (!keptCommitted.empty()) out += "; still committed: " + list(keptCommitted);
  if (!droppedCommitted.empty()) out += "; commitment dropped (behavior gone): " + list(droppedCommitted);
  for (const Diagnostic& d : diagnostics)
    out.append("\n").append(d.str());
  return out;
}

LiveTree::LiveTree(std::string path, const Registry& registry, LoadOptions options, Logger logger)
    : path_(std::move(path)),
      registry_(&registry),
      options_(std::move(options)),
      logger_(std::move(logger)),
      watcher_(path_) {
  LoadResult result = loadTreeFile(path_, *registry_, options_);
  lastDiagnostics_ = result.diagnostics;
  tree_ = std::move(result.tree);
  if (logger_) {
    if (tree_) {
      logger_("behavior tree loaded from " + path_ + ": root " + tree_->rootName() + ", " +
              std::to_string(tree_->nodeCount()) + " behaviors");
    } else {
      logger_("behavior tree " + path_ + " failed to load:\n" + format(lastDiagnostics_));
    }
  }
}

ReloadReport LiveTree::reloadIfChanged() {
  if (!watcher_.changed()) return {};
  return reload();
}

ReloadReport LiveTree::reload() {
  ReloadReport report;
  report.attempted = true;
  LoadResult result = loadTreeFile(path_, *registry_, options_);
  report.diagnostics = result.diagnostics;
  lastDiagnostics_ = result.diagnostics;
  if (!result.ok()) {
    if (logger_) logger_(report.summary());
    return report;
  }
  std::unique_ptr<Tree> next = std::move(result.tree);
  report.swapped = true;
  report.newRoot = next->rootName();
  if (tree_) {
    report.oldRoot = tree_->rootName();
    const std::vector<std::string> before = tree_->names();
    const std::vector<std::string> after = next->names();
    const std::set<std::string> beforeSet(before.begin(), before.end());
    const std::set<std::string> afterSet(after.begin(), after.end());
    for (const std::string& n : after) {
      if (beforeSet.count(n) == 0) {
        report.added.push_back(n);
      } else if (tree_->signature(n) != next->signature(n)) {
        report.changed.push_back(n);
      }
    }
    for (const std::string& n : before) {
      if (afterSet.count(n) == 0) report.removed.push_back(n);
    }
    report.keptCommitted = next->carryStateFrom(*tree_);
    for (const std::string& n : tree_->committedNames()) {
      if (std::find(report.keptCommitted.begin(), report.keptCommitted.end(), n) ==
          report.keptCommitted.end()) {
        report.droppedCommitted.push_back(n);
      }
    }
  } else {
    report.added = next->names();
  }
  tree_ = std::move(next);
  if (logger_) logger_(report.summary());
  return report;
}

Status LiveTree::tick(Context& context, double now, Trace* trace) {
  if (!tree_) return Status::Failure;
  return tree_->tick(context, now, trace);
}

}  // namespace roost::behavior
