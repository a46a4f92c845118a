#pragma once
// The kick-off rule: the player who kicks off may not touch the ball again before another player has.
// KickOffHold remembers, across cycles, whether this agent took our kick-off (it was within `takerDistance`
// of the ball when the mode turned from our KickOff to PlayOn: the referee changes the mode at the first
// touch) and holds it off the ball until another player (teammate or opponent, as the world model tracks
// them) has touched it, or `maxHold` s have passed, or the mode changes again. A touch is seen as the ball
// being moved while another player was at it: its resting point (world::BallTracker::restingPosition,
// where it will stop if nothing touches it) moved more than `restJump` within `jumpWindow` s while another
// player was within `touchDistance` of the ball and this agent was not. A player standing next to the ball
// without touching it is no touch (session 4's full matches: an opponent stood 0.2 m from the ball, the
// hold ended, the taker walked in and committed the kick-off foul).
// The agent updates it every cycle before the tree runs and hands holding() on in PlayerInfo::kickOffHold.

#include <deque>

#include <Eigen/Core>

#include "roost/world/world_model.hpp"

namespace roost::skills {

struct KickOffHoldParams {
  double takerDistance = 0.45;  // m from the ball at the mode change: I am the taker
  double touchDistance = 0.4;   // m: another player this near the ball when it was moved touched it
  double maxHold = 60.0;        // s: then play on all the same (a foul, but better than the team frozen)
  double maxPlayerAge = 0.5;    // s: only players seen or heard this recently count
  double restJump = 0.3;        // m: the ball's resting point moved this much means it was touched
  double jumpWindow = 0.5;      // s: over which the resting point is compared
  // s: PlayOn this long after our kick-off began is the referee's drop ball (roost-server and
  // rcssserver3d drop it after 15 s), not a touch: nobody is held (session 7: a taker that reached the
  // ball just as it was dropped was held off it for the whole 60 s).
  double dropAfter = 14.9;
};

class KickOffHold {
 public:
  explicit KickOffHold(KickOffHoldParams params = {}) : params_(params) {}

  void update(const world::WorldModel& world);
  bool holding() const { return holding_; }

 private:
  struct BallSample {
    double time;
    Eigen::Vector2d position, rest;
  };
  bool touchedByAnother(const world::WorldModel& world);

  KickOffHoldParams params_;
  std::deque<BallSample> recent_;  // the ball over the last jumpWindow s while holding
  bool inOurKickOff_ = false;
  bool nearBall_ = false;  // during our kick-off, at the latest cycle
  bool holding_ = false;
  double since_ = 0;
  double kickOffSince_ = 0;  // when our kick-off began
};

}  // namespace roost::skills
