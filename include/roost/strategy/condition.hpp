#pragma once
// Conditions in plays: expressions over the strategy's named predicates (and, or, not, parentheses, true,
// false: the behavior engine's expression language), evaluated on the facts of one cycle.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "roost/behavior/registry.hpp"
#include "roost/strategy/game_state.hpp"
#include "roost/strategy/situation.hpp"

namespace roost::strategy {

// What predicates read in one cycle.
struct Facts {
  const Situation* situation = nullptr;
  Observation observation;  // of the situation, with the filter's thresholds
  GameState state = GameState::kStalemate;
  double stateTime = 0;  // s the current play state has run
  double playTime = 0;   // s the current play has run
};

// Every strategy predicate: the own play modes (play_on, our_kick_off, their_corner, ...; see ownModeName),
// set_piece, ours_set_piece, theirs_set_piece, ball_known, ball_in_own_half, ball_in_opponent_half,
// ball_in_own_third, ball_in_opponent_third, ball_near_own_goal, ball_left, ball_right, we_are_closer,
// they_are_closer, our_possession, their_possession, state_attack, state_stalemate, state_defense.
// Built once, never changed afterwards.
const behavior::Registry& strategyPredicates();

class Condition {
 public:
  Condition();
  ~Condition();
  Condition(Condition&&) noexcept;
  Condition& operator=(Condition&&) noexcept;
  Condition(const Condition&);
  Condition& operator=(const Condition&);

  // nullopt and `error` (with the column) when the text does not parse or names an unknown predicate.
  static std::optional<Condition> parse(std::string_view text, std::string& error);

  bool empty() const;
  const std::string& text() const;
  // An empty condition is true.
  bool eval(const Facts& facts) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roost::strategy
