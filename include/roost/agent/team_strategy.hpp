#pragma once
// The agent's side of the team strategy (docs/strategy.md): when conf/agent.xml has <strategy file="...">,
// the Player asks this each cycle which role it plays, and runs the tree of that role's task (a player
// class) with PlayerInfo::home set to the role's target, instead of its own class's tree.
//
// Agreement: the decision is taken from a SharedBoard fed only with our team's say messages (own one
// included), so every agent of the team computes the same play and roles; nobody broadcasts them.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "roost/behavior/live_tree.hpp"
#include "roost/behavior/player_classes.hpp"
#include "roost/behavior/registry.hpp"
#include "roost/skills/player_info.hpp"
#include "roost/strategy/live_playbook.hpp"
#include "roost/strategy/shared_board.hpp"
#include "roost/strategy/team_strategy.hpp"
#include "roost/world/world_model.hpp"

namespace roost::agent {

class TeamStrategyHook {
 public:
  using Logger = std::function<void(bool warning, const std::string& line)>;

  // Loads the strategy file and its plays (tasks must be classes of `classes`). nullptr, after logging
  // why, when the strategy file does not load.
  static std::unique_ptr<TeamStrategyHook> create(const std::string& strategyFile,
                                                  const behavior::PlayerClasses& classes,
                                                  const behavior::Registry& registry, Logger logger);

  // One cycle, after world.update(): puts the team's messages the world heard on the board, steps the
  // strategy, and returns the tree
  // of this player's role with `info` updated (class = task, home = target), or nullptr when the player
  // has no role (no play applies, or the role's tree did not load): then `info` is the player's own again
  // and it plays its own class.
  behavior::LiveTree* think(const world::WorldModel& world, skills::PlayerInfo& info);

  const strategy::TeamStrategy& strategy() const { return *strategy_; }

 private:
  TeamStrategyHook(strategy::StrategyConfig config, const behavior::PlayerClasses& classes,
                   const behavior::Registry& registry, Logger logger);
  behavior::LiveTree* treeFor(const std::string& task);

  behavior::PlayerClasses classes_;
  const behavior::Registry* registry_;
  Logger logger_;
  strategy::SharedBoard board_;
  std::unique_ptr<strategy::LivePlaybook> playbook_;
  std::unique_ptr<strategy::TeamStrategy> strategy_;
  std::map<std::string, std::unique_ptr<behavior::LiveTree>> trees_;  // by task, loaded when first needed
  std::string lastRole_;
  bool roleLogged_ = false;
  std::optional<strategy::GameState> lastState_;
  std::optional<skills::PlayerInfo> own_;  // the player's own class and home, for cycles without a role
};

}  // namespace roost::agent
