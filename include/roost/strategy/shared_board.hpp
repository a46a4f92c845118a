#pragma once
// What the whole team knows alike: the latest say message of every teammate (the speaker's own message
// included, which the server returns to it as "hear ... self"). Every agent hears the same messages in the
// same cycle, so a situation built only from this board is the same on every agent, and so is every
// decision TeamStrategy takes from it. This is how the team agrees on roles: no one broadcasts an
// assignment; each computes it from the same input with deterministic tie-breaking.
//
// The say message carries no opponents, so a board situation has none: the game-state filter then sees
// possession only as "ours" or "none" and never which team is closer (those features stay unobserved).

#include <array>
#include <optional>

#include "roost/protocol/play_mode.hpp"
#include "roost/strategy/situation.hpp"
#include "roost/world/team_message.hpp"

namespace roost::strategy {

class SharedBoard {
 public:
  struct Params {
    double maxAge = 3.0;      // s after which a silent teammate counts as absent
    double maxBallAge = 5.0;  // s after which a ball nobody has seen again counts as unknown
  };

  SharedBoard() : SharedBoard(Params{}) {}
  explicit SharedBoard(Params params) : params_(params) {}

  // A decoded message of our team, heard in the cycle at server time `time`.
  void hear(const world::TeamMessage& message, double time);
  void clear();

  // The situation at server time `now`: teammates heard within maxAge (at the position they said), and the
  // most recently seen ball any of them reported, carried forward by its velocity.
  Situation situation(double now, protocol::PlayMode mode, protocol::Side side) const;

 private:
  struct Entry {
    world::TeamMessage message;
    double heard = 0;
  };
  Params params_;
  std::array<std::optional<Entry>, 12> entries_;  // by uniform number 1..11
};

}  // namespace roost::strategy
