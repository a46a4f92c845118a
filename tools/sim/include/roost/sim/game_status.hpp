#pragma once
// The game state the simulation reports in GS. A referee (issue 3) drives it; until then a user sets it.

#include <string>

#include "roost/protocol/play_mode.hpp"

namespace roost::sim {

struct GameStatus {
  protocol::PlayMode playMode = protocol::PlayMode::kBeforeKickOff;
  double gameTime = 0;  // stands still in BeforeKickOff
  int scoreLeft = 0, scoreRight = 0;
  std::string teamLeft, teamRight;
  int half = 1;  // 1 or 2

  bool beamAllowed() const {
    return playMode == protocol::PlayMode::kBeforeKickOff || playMode == protocol::PlayMode::kGoalLeft ||
           playMode == protocol::PlayMode::kGoalRight;
  }
};

}  // namespace roost::sim
