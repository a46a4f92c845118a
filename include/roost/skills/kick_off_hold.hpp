#pragma once
// The kick-off rule: the player who kicks off may not touch the ball again before another player has.
// KickOffHold remembers, across cycles, whether this agent took our kick-off (it was within `takerDistance`
// of the ball when the mode turned from our KickOff to PlayOn: the referee changes the mode at the first
// touch) and holds it off the ball until another player (teammate or opponent, as the world model tracks
// them) has come within `touchDistance` of the ball, or `maxHold` s have passed, or the mode changes again.
// The agent updates it every cycle before the tree runs and hands holding() on in PlayerInfo::kickOffHold.

#include "roost/world/world_model.hpp"

namespace roost::skills {

struct KickOffHoldParams {
  double takerDistance = 0.45;  // m from the ball at the mode change: I am the taker
  double touchDistance = 0.3;   // m: another player this near the ball has (probably) touched it
  double maxHold = 60.0;        // s: then play on all the same (a foul, but better than the team frozen)
  double maxPlayerAge = 0.5;    // s: only players seen or heard this recently count
};

class KickOffHold {
 public:
  explicit KickOffHold(KickOffHoldParams params = {}) : params_(params) {}

  void update(const world::WorldModel& world);
  bool holding() const { return holding_; }

 private:
  KickOffHoldParams params_;
  bool inOurKickOff_ = false;
  bool nearBall_ = false;  // during our kick-off, at the latest cycle
  bool holding_ = false;
  double since_ = 0;
};

}  // namespace roost::skills
