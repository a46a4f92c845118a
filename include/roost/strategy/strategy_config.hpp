#pragma once
// conf/strategy.xml: the game-state filter's prior, transition matrices and likelihood tables, where the
// plays are, and the fixed goalie. Format in docs/strategy.md; errors name file and line.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roost/behavior/diagnostic.hpp"
#include "roost/strategy/game_state.hpp"
#include "roost/strategy/role_match.hpp"

namespace roost::strategy {

struct StrategyConfig {
  GameStateConfig gameState = GameStateConfig::defaults();
  std::string playsDir;  // resolved against the file's directory; empty: none given
  int goalie = 1;        // uniform number of the fixed goalie (0: no fixed goalie)
  RoleHysteresis hysteresis;
};

struct StrategyConfigResult {
  std::optional<StrategyConfig> config;
  std::vector<behavior::Diagnostic> diagnostics;
};

StrategyConfigResult loadStrategyConfig(const std::string& path);
StrategyConfigResult parseStrategyConfig(std::string_view xml, const std::string& sourceName,
                                         const std::string& baseDir = {});

}  // namespace roost::strategy
