#pragma once
// The referee: play modes and their transitions as rcssserver3d's SoccerRuleAspect runs them (a first part of
// issue 3): kick-off, goals and the pause after them, ball out over a touch line (kick-in) or a goal line
// (corner or goal kick, by who touched it last), restarts that turn into PlayOn once the ball is played or
// after the drop-ball time, two halves, game over. Fouls, fallen players and beam positions are not judged
// yet.
//
// Drive it with update() after every Simulation::step(); it changes sim.game() and places the ball.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "roost/protocol/play_mode.hpp"
#include "roost/sim/simulation.hpp"

namespace roost::sim {

struct RefereeConfig {
  double halfTime = 300;  // s of game time per half
  int halves = 2;
  double goalPause = 3;              // s in Goal_Left/Right before the kick-off
  double dropBallTime = 15;          // s a restart may wait before play goes on regardless
  double kickOffMoveDistance = 0.1;  // m the ball must move (or be touched) for a restart to count as taken
  // Players unable to play (naosoccersim.rb): not standing longer than notStandingMaxTime, or with the torso
  // on the ground longer than groundMaxTime (the goalie, unum 1, gets the longer times) are repositioned
  // upright beside the field next to where they lay. Set a time to 0 to switch the rule off.
  double notStandingMaxTime = 30, goalieNotStandingMaxTime = 60;
  double groundMaxTime = 15, goalieGroundMaxTime = 30;
  double standingUpZ = 0.7;   // the torso's z axis at least this far up counts as standing
  double groundTorsoZ = 0.2;  // m; a torso centre lower than this lies on the ground
};

struct RefereeEvent {
  double time = 0;  // simulation time
  double gameTime = 0;
  protocol::PlayMode playMode = protocol::PlayMode::kBeforeKickOff;  // the new play mode
  bool goal = false;
  protocol::Side scoringSide = protocol::Side::kUnknown;  // for goals
  std::optional<AgentId> repositioned;                    // a player removed for being unable to play
};

class Referee {
 public:
  explicit Referee(Simulation& sim, RefereeConfig config = {});

  // (kickOff Left|Right): ball to the centre, KickOff_Left/Right. Side kUnknown picks left in the first
  // half's first kick-off, then alternates.
  void kickOff(protocol::Side side);
  // (playMode NAME): sets the mode as a trainer asks, no checks.
  void setPlayMode(protocol::PlayMode mode);

  // Call once after each Simulation::step().
  void update();

  // Play-mode changes and goals since the last call.
  std::vector<RefereeEvent> takeEvents();

  const RefereeConfig& config() const { return config_; }

 private:
  void changeMode(protocol::PlayMode mode, bool goal = false,
                  protocol::Side scorer = protocol::Side::kUnknown);
  void checkBall();
  void checkFallen();
  bool restartTaken() const;
  static bool isRestart(protocol::PlayMode mode);

  Simulation& sim_;
  RefereeConfig config_;
  std::uint64_t modeStartCycle_ = 0;
  Eigen::Vector3d restartBall_ = Eigen::Vector3d::Zero();
  protocol::Side firstKickOff_ = protocol::Side::kUnknown;
  protocol::Side nextKickOff_ = protocol::Side::kLeft;
  std::vector<RefereeEvent> events_;
  struct FallTimers {
    double notStanding = 0, onGround = 0;
  };
  std::map<AgentId, FallTimers> fall_;
};

}  // namespace roost::sim
