#pragma once
// The automatic referee's positional fouls as rcssserver3d 0.7's SoccerRuleAspect judges them (AnalyseFouls,
// AnalyseTouchGroups, AnalyseChargingFouls, with naosoccersim.rb's parameters): crowding the ball,
// too many defenders in the own penalty area, players unable to play (lying or sitting too long), touch
// groups of more than two robots, and charging an opponent. A player with a foul is repositioned beside the
// field by the caller (rcssserver3d's FoulHoldTime is 0: at once).
//
// Pure logic on a snapshot per cycle, so the rules can be tested on constructed situations; the Referee
// feeds it from the Simulation. Feed it only cycles of running play; call reset() on paused ones.

#include <cstdint>
#include <deque>
#include <map>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "roost/protocol/play_mode.hpp"

namespace roost::sim {

using AgentId = std::uint32_t;

enum class FoulType : std::uint8_t { kCrowding, kTouching, kIllegalDefence, kIncapable, kCharging };
// "crowding", "touching", "illegal_defence", "incapable", "charging" (rcssserver3d's EFoulType names).
std::string_view foulName(FoulType type);

struct FoulRules {
  // Crowding: when an opponent is within minOppDistance of the ball, a team's second closest player may
  // not be within min2PlDistance of it, nor the third closest within min3PlDistance (goalies exempt).
  double minOppDistance = 0.8, min2PlDistance = 0.4, min3PlDistance = 1.0;
  int maxPlayersInsideOwnArea = 3;  // besides the goalie
  int maxTouchGroupSize = 2;
  // Unable to play: torso centre below 0.25 m (not standing) or 0.15 m (on the ground) inside the field.
  double notStandingMaxTime = 30, goalieNotStandingMaxTime = 60;
  double groundMaxTime = 15, goalieGroundMaxTime = 30;
  bool useCharging = true;
  double chargingMinSpeed = 0.4;           // m/s, averaged torso speed
  double chargingMinBallSpeedAngle = 30;   // deg
  double chargingMinDeltaDist = 0.2;       // m
  double chargingMinDeltaAng = 15;         // deg
  double chargingImmunityTime = 1;         // s after touching the ball
  double chargingMaxBallDist = 10;         // m: closer to the ball, heading for it is no charge
  double chargingCollisionMinTime = 0.2;   // s of charging contact before it is called
  double chargingMinCollisionSpeed = 0.2;  // m/s towards the collision point
};

struct PlayerSample {
  AgentId id = 0;
  protocol::Side side = protocol::Side::kUnknown;
  int unum = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // torso centre, field coordinates
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // torso
  bool touchingBall = false;                           // in this cycle's contacts
};

struct RobotTouchSample {
  AgentId a = 0, b = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // a contact point between the two
};

struct FoulSituation {
  protocol::PlayMode mode = protocol::PlayMode::kPlayOn;
  Eigen::Vector3d ball = Eigen::Vector3d::Zero();
  std::vector<PlayerSample> players;
  std::vector<RobotTouchSample> touching;
};

struct Foul {
  AgentId id = 0;
  protocol::Side side = protocol::Side::kUnknown;
  int unum = 0;
  FoulType type = FoulType::kIncapable;
};

class FoulJudge {
 public:
  explicit FoulJudge(FoulRules rules = {}) : rules_(rules) {}

  // One cycle of running play. Returns the players who committed a foul in it, in side then unum order.
  std::vector<Foul> judge(const FoulSituation& situation);
  // A paused cycle: every counter starts over (rcssserver3d's ResetFoulCounter).
  void reset();
  // The referee moved this player (a foul, a restart clearing): its counters start over and charging is
  // not judged for a second.
  void moved(AgentId id);

  const FoulRules& rules() const { return rules_; }

 private:
  struct Counters {
    int ground = 0, notStanding = 0, standing = 250;
    bool insideArea = false, wasInsideArea = false;
    int sinceBallTouch = 0, chargingTime = 0, sinceMoved = 50;
    std::deque<Eigen::Vector2d> velocities;
    std::size_t groupSize = 1;  // of the previous cycle
    bool fouled = false;
    FoulType type = FoulType::kIncapable;
  };
  Counters fresh() const;
  void chargingFouls(const FoulSituation& s, const std::vector<std::vector<std::size_t>>& groups);
  void positionalFouls(const FoulSituation& s);
  void touchGroupFouls(const FoulSituation& s, std::vector<std::vector<std::size_t>>& groups);
  void foul(AgentId id, FoulType type);

  FoulRules rules_;
  std::map<AgentId, Counters> counters_;
  // Per cycle, by index into the situation's players.
  std::vector<int> ballRank_, goalRank_;
  std::vector<double> ballDist_;
  std::map<protocol::Side, double> closestToBall_;
  std::map<protocol::Side, int> insideArea_;
};

}  // namespace roost::sim
