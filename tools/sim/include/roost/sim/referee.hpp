#pragma once
// The referee: play modes and their transitions as rcssserver3d 0.7's SoccerRuleAspect runs them, with
// naosoccersim.rb's parameters.
// - Kick-off: ball at the centre; the opponents are kept in their own half and out of the centre circle,
//   the kicking-off team in its own half (or inside the circle); the first touch starts PlayOn. The
//   kick-off rule: a goal straight from the kick-off taker's kick, or the taker touching the ball again
//   before anyone else, gives the kick-off to the other team.
// - Goals (the pause after them, then the other team kicks off); ball out over a touch line (kick-in) or a
//   goal line (corner or goal kick, by who touched it last). Restarts wait kickInPause seconds (paused,
//   the ball held), then keep the opponents freeKickDistance away (out of the penalty area at a goal kick)
//   and turn into PlayOn at the first touch (a goal kick once the ball leaves the penalty area), or the
//   ball is dropped after dropBallTime.
// - BeforeKickOff: ball at the centre, each team kept in its own half.
// - Two halves (sides are not swapped, as naosoccersim.rb sets it): the first ends in BeforeKickOff, the
//   second half's kick-off goes to the team that did not kick off the first; the second ends in GameOver.
// - Fouls (FoulJudge) while play runs: the player is repositioned beside the field. Self-collisions
//   freeze the colliding limbs' joints for selfCollisionFrozenTime.
// Every change is an event (takeEvents) for the game log.
//
// Drive it with update() after every Simulation::step(); it changes sim.game() and moves the ball and
// the players.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "roost/protocol/play_mode.hpp"
#include "roost/sim/foul_judge.hpp"
#include "roost/sim/rng.hpp"
#include "roost/sim/simulation.hpp"

namespace roost::sim {

struct RefereeConfig {
  double halfTime = 300;  // s of game time per half
  int halves = 2;
  double goalPause = 3;               // s in Goal_Left/Right before the kick-off
  double kickInPause = 1;             // s a kick-in, corner, goal or free kick waits before it may be taken
  double dropBallTime = 15;           // s a restart may wait before the ball is dropped
  double freeKickDistance = 2.0;      // m opponents keep from the ball at restarts (the centre circle)
  double freeKickMoveDistance = 2.2;  // m (plus up to 2 m at random) a player is moved when too close
  double goalKickDistance = 1.0;      // m of the goal kick spot from the goal line
  double kickOffTouchTime = 0.1;      // s: touches of the kick-off taker within this count as one kick
  bool foulOnSelfCollision = true;
  double selfCollisionFrozenTime = 1.0, selfCollisionThawTime = 2.0;  // s
  // m: a self-collision counts only when two parts overlap at least this deep (naosoccersim.rb's
  // SelfCollisionsTolerance); a light touch, e.g. an arm against the body while getting up, is no foul.
  double selfCollisionTolerance = 0.04;
  FoulRules fouls;
  std::uint64_t seed = 1;  // the random move distances
};

struct RefereeEvent {
  double time = 0;  // simulation time
  double gameTime = 0;
  protocol::PlayMode playMode = protocol::PlayMode::kBeforeKickOff;  // the play mode after the event
  bool modeChange = false;
  bool goal = false;
  protocol::Side scoringSide = protocol::Side::kUnknown;  // for goals
  // A foul: the player, and what rcssserver3d calls it ("charging", "touching", "crowding",
  // "illegal_defence", "incapable", "kick_off", "self_collision").
  std::optional<AgentId> repositioned;  // the player was moved beside the field
  std::optional<AgentId> offender;
  protocol::Side offenderSide = protocol::Side::kUnknown;
  int offenderUnum = 0;
  std::string foul;
  // The game log's text of it: "mode PlayOn", "goal left at 12.34", "foul left 5 incapable".
  std::string describe() const;
};

class Referee {
 public:
  explicit Referee(Simulation& sim, RefereeConfig config = {});

  // (kickOff Left|Right|None): ball to the centre, KickOff_Left/Right. kUnknown: left for the first
  // kick-off of the match, then the team that did not kick off the first half.
  void kickOff(protocol::Side side);
  // (playMode NAME): sets the mode as a trainer asks, no checks.
  void setPlayMode(protocol::PlayMode mode);
  // (dropBall): the ball on the ground where it is (out of the penalty areas, inside the field), both
  // teams moved freeKickDistance away, PlayOn.
  void dropBall();

  // (repos): the player moved away from where it stands, freeKickMoveDistance plus up to 2 m towards its
  // own goal (sideways near the goal line), as rcssserver3d's ClearSelectedPlayers.
  void moveAway(AgentId id);

  // Call once after each Simulation::step().
  void update();

  // Play-mode changes, goals and fouls since the last call.
  std::vector<RefereeEvent> takeEvents();

  const RefereeConfig& config() const { return config_; }
  // Seconds in the current play mode.
  double modeTime() const;
  std::uint64_t modeStartCycle() const { return modeStartCycle_; }
  // rcssserver3d's "paused": BeforeKickOff, Goal, GameOver and the first kickInPause of a restart. No
  // fouls are judged then.
  bool paused() const;

 private:
  void changeMode(protocol::PlayMode mode, bool goal = false,
                  protocol::Side scorer = protocol::Side::kUnknown);
  void foulEvent(AgentId id, const std::string& type, bool repositioned);
  void moveBall(const Eigen::Vector3d& position);
  void movePlayer(AgentId id, const Eigen::Vector3d& position);
  bool checkHalfTime();
  bool checkGoal();
  bool checkBallLeftField();
  bool checkKickOffTakerFoul();
  void punishKickOffFoul(AgentId taker);
  bool wasLastKickFromKickOff() const;
  void updateKickOff(protocol::Side side);
  void updateRestart(protocol::Side side);
  // rcssserver3d's ClearPlayers: players of `side` within radius of pos are moved back towards their own
  // goal (or sideways near the goal line).
  void clearAround(const Eigen::Vector2d& pos, double radius, protocol::Side side);
  void moveAwayFrom(AgentId id, const Eigen::Vector2d& pos);
  // Players of `side` inside the box [min, max] are moved out of it towards their own goal.
  void clearBox(const Eigen::Vector2d& min, const Eigen::Vector2d& max, protocol::Side side);
  void clearBeforeKickOff(protocol::Side kicker);
  void judgeFouls();
  // Where a fouling player goes beside the field (rcssserver3d's spot, or the next free one).
  Eigen::Vector2d outsideSpot(AgentId id, protocol::Side side, int unum, double ballY) const;
  void judgeSelfCollisions();
  std::optional<Simulation::BallTouch> touchSinceModeStart(double after = 0) const;

  Simulation& sim_;
  RefereeConfig config_;
  Rng rng_;
  FoulJudge judge_;
  std::uint64_t modeStartCycle_ = 0;
  Eigen::Vector3d restartBall_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lastValidBall_ = Eigen::Vector3d::Zero();
  protocol::Side firstKickOff_ = protocol::Side::kUnknown;
  std::optional<AgentId> kickOffTaker_;
  std::uint64_t kickOffTouchCycle_ = 0;
  bool checkKickOffTaker_ = false;
  std::map<AgentId, std::uint64_t> selfCollisionCooldown_;  // cycle until which no new penalty
  std::vector<RefereeEvent> events_;
};

}  // namespace roost::sim
