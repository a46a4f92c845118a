#pragma once
// The team's decision for one cycle: evaluate the game state (Bayes filter), keep or choose a play from the
// playbook, run the play's state machine (timeout, switch conditions) and match roles to robots. It is a
// deterministic function of the sequence of situations it is given, so every agent that feeds it the same
// shared situations (strategy/shared_board.hpp) reaches the same play, state and roles.

#include <optional>
#include <string>
#include <vector>

#include "roost/strategy/condition.hpp"
#include "roost/strategy/game_state.hpp"
#include "roost/strategy/play.hpp"
#include "roost/strategy/role_match.hpp"
#include "roost/strategy/strategy_config.hpp"

namespace roost::strategy {

// How the last play ended.
enum class PlayEnd { kNone, kSucceeded, kFailed, kTimedOut, kAborted, kRemoved };
std::string_view playEndName(PlayEnd e);

struct Decision {
  GameState state = GameState::kStalemate;
  const Play* play = nullptr;  // nullptr: no play applies; nobody has a role
  const PlayState* playState = nullptr;
  RoleAssignment roles;
  std::vector<std::string> notes;  // what changed this cycle ("chose play X", "X: a -> b", "X ended: ...")
};

// Chooses among the applicable plays: those whose attribute is the evaluated state first, then the highest
// score, then the first name; `exclude` (the play that just ended) only when something else applies.
const Play* choosePlay(const std::vector<Play>& plays, const Facts& facts, const Play* exclude = nullptr);

class TeamStrategy {
 public:
  TeamStrategy(StrategyConfig config, std::vector<Play> plays);
  TeamStrategy(const TeamStrategy&) = delete;  // the decision points into plays_
  TeamStrategy& operator=(const TeamStrategy&) = delete;

  const Decision& step(const Situation& situation);

  // New plays (a reload): the running play and state go on when they still exist by name.
  void replacePlays(std::vector<Play> plays);
  const std::vector<Play>& plays() const { return plays_; }

  const Decision& decision() const { return decision_; }
  const RoleEntry* roleOf(int unum) const { return decision_.roles.of(unum); }
  const GameStateFilter& filter() const { return filter_; }
  const StrategyConfig& config() const { return config_; }
  PlayEnd lastEnd() const { return lastEnd_; }

 private:
  void endPlay(PlayEnd why, double now);
  void startPlay(const Play* play, double now);
  void enterState(const PlayState* state, double now, bool freshMatch);
  void matchRoles(const Situation& situation);

  StrategyConfig config_;
  std::vector<Play> plays_;
  GameStateFilter filter_;
  RoleMatcher matcher_;
  Decision decision_;
  Facts facts_;
  double playStart_ = 0, stateStart_ = 0;
  bool matchPending_ = false;  // the state was just entered: Match Once and No Match act now
  double resyncSlot_ = -1;     // floor(time / resync period) of the last match
  PlayEnd lastEnd_ = PlayEnd::kNone;
};

}  // namespace roost::strategy
