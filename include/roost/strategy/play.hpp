#pragma once
// A play as written in conf/plays/*.xml (format: docs/strategy.md): an attribute (the game state it is
// for), an applicability condition, a score, a timeout, and a finite state machine whose states each carry
// a role-match item (which roles, their targets and tasks, how they are matched to robots) and switch
// conditions to other states.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "roost/strategy/condition.hpp"
#include "roost/strategy/game_state.hpp"
#include "roost/strategy/situation.hpp"

namespace roost::strategy {

enum class MatchMode { kNoMatch, kMatchOnce, kMatchAlways };
std::string_view matchModeName(MatchMode m);

// A formation point: absolute on the field, relative to the ball, or x relative to the ball and y absolute;
// then clamped to [minX, maxX] x [minY, maxY] (default: the field).
struct Target {
  enum class Relative { kField, kBall, kBallX };
  Relative relative = Relative::kField;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  double minX = -15, maxX = 15, minY = -10, maxY = 10;
};
// Where the target is now; with the ball unknown, the ball counts as being on the centre spot.
Eigen::Vector2d resolveTarget(const Target& target, const Situation& situation);

struct RoleSpec {
  std::string name;  // unique in the play state
  std::string task;  // the player class (behavior tree) the role's robot plays
  Target target;
  int line = 0;
};

// Roles of one priority; lower numbers are served first.
struct RoleGroup {
  int priority = 1;
  std::vector<RoleSpec> roles;
};

struct RoleMatchItem {
  MatchMode mode = MatchMode::kMatchAlways;
  std::vector<RoleGroup> groups;  // sorted by priority (stable: equal priorities stay in file order)
  RoleSpec goalie{"goalie", "keeper", {Target::Relative::kField, {-14, 0}}, 0};
  // Every role in the order they are served; with fewer robots than roles the last ones are dropped.
  std::vector<const RoleSpec*> orderedRoles() const;
};

struct SwitchRule {
  std::string to;    // a state of the play, or "succeed" / "fail" to end the play
  Condition when;    // empty: always
  double after = 0;  // s the state must have run before the rule may fire
  int line = 0;
};

struct PlayState {
  std::string name;
  RoleMatchItem match;
  std::vector<SwitchRule> switches;  // the first rule that fires wins
  int line = 0;
};

struct Play {
  std::string name;
  std::string file;
  GameState attribute = GameState::kStalemate;
  Condition applicable;  // to be chosen; empty: always
  // The running play ends when this holds; without it, when `applicable` no longer holds.
  std::optional<Condition> abort;
  double score = 1;
  double timeout = 30;            // s; the play ends when it has run this long
  std::vector<PlayState> states;  // the first is the initial state

  const PlayState* state(std::string_view name) const;
};

}  // namespace roost::strategy
