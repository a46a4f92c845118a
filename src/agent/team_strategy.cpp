#include "roost/agent/team_strategy.hpp"

#include <fmt/format.h>

namespace roost::agent {

std::unique_ptr<TeamStrategyHook> TeamStrategyHook::create(const std::string& strategyFile,
                                                           const behavior::PlayerClasses& classes,
                                                           const behavior::Registry& registry,
                                                           Logger logger) {
  auto loaded = strategy::loadStrategyConfig(strategyFile);
  for (const auto& d : loaded.diagnostics)
    logger(true, d.str());
  if (!loaded.config) {
    logger(true, "strategy " + strategyFile + " did not load: playing the player classes' trees");
    return nullptr;
  }
  return std::unique_ptr<TeamStrategyHook>(
      new TeamStrategyHook(std::move(*loaded.config), classes, registry, std::move(logger)));
}

TeamStrategyHook::TeamStrategyHook(strategy::StrategyConfig config, const behavior::PlayerClasses& classes,
                                   const behavior::Registry& registry, Logger logger)
    : classes_(classes), registry_(&registry), logger_(std::move(logger)) {
  strategy::PlayLoadOptions options;
  for (const auto& c : classes_.classes)
    options.tasks.insert(c.name);
  playbook_ = std::make_unique<strategy::LivePlaybook>(
      config.playsDir, options, [this](const std::string& line) { logger_(false, line); });
  strategy_ = std::make_unique<strategy::TeamStrategy>(std::move(config), playbook_->plays());
}

behavior::LiveTree* TeamStrategyHook::treeFor(const std::string& task) {
  auto it = trees_.find(task);
  if (it == trees_.end()) {
    const behavior::PlayerClass* cls = classes_.byName(task);
    std::unique_ptr<behavior::LiveTree> tree;
    if (cls) {
      tree = std::make_unique<behavior::LiveTree>(cls->tree, *registry_, behavior::LoadOptions{cls->root},
                                                  [this](const std::string& line) { logger_(false, line); });
      if (!tree->tree())
        logger_(true, "task " + task + ": tree " + cls->tree +
                          " did not load: " + behavior::format(tree->lastDiagnostics()));
    }
    it = trees_.emplace(task, std::move(tree)).first;
  }
  if (!it->second) return nullptr;
  it->second->reloadIfChanged();
  return it->second->tree() ? it->second.get() : nullptr;
}

behavior::LiveTree* TeamStrategyHook::think(const world::WorldModel& world, skills::PlayerInfo& info) {
  if (!own_) own_ = info;
  info.playerClass = own_->playerClass;
  info.home = own_->home;
  for (const auto& heard : world.teamMessages())
    board_.hear(heard.message, heard.time);
  playbook_->reloadIfChanged(*strategy_);
  const auto mode = world.playMode().value_or(protocol::PlayMode::kBeforeKickOff);
  const auto& decision = strategy_->step(board_.situation(world.time(), mode, world.side()));
  // Each line carries the server time, which every agent shares, so that the logs of a match can be put
  // side by side (docs/strategy.md, the matches).
  const std::string at = "strategy: at " + fmt::format("{:.2f}", world.time()) + " s: ";
  if (decision.state != lastState_) {
    logger_(false, at + "game state " + std::string(strategy::gameStateName(decision.state)));
    lastState_ = decision.state;
  }
  for (const auto& note : decision.notes)
    logger_(false, at + note);
  const strategy::RoleEntry* role = strategy_->roleOf(world.unum());
  const std::string roleName = role ? role->role : "";
  if (!roleLogged_ || roleName != lastRole_) {
    logger_(false, at + "role " + (role ? roleName + " (" + role->task + ")" : std::string("none")));
    lastRole_ = roleName;
    roleLogged_ = true;
  }
  if (!role) return nullptr;
  behavior::LiveTree* tree = treeFor(role->task);
  if (!tree) return nullptr;
  info.playerClass = role->task;
  info.home = role->target;
  return tree;
}

}  // namespace roost::agent
