#pragma once
// conf/agent.xml: what each player of a team is (robot type, class, home position for the beam) and the
// agent-wide settings. Schema: docs/config.md. Every error names the file and the line.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace roost::agent {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PlayerConfig {
  int unum = 0;
  int robotType = 0;                                   // 0-4, nao_hetero.rsg types
  std::string playerClass;                             // keeper, defender, midfielder, attacker ...
  double beamX = -1.0, beamY = 0.0, beamRotDeg = 0.0;  // own team frame, own goal at -x
};

struct AgentConfig {
  std::string sourceFile;
  std::string confDir;          // the folder of sourceFile: motions/ and gaits/ are read from here
  double controllerGain = 8.0;  // gamma of v = gamma * (target - angle), 1/s
  std::map<int, PlayerConfig> players;
  std::string strategyFile;  // <strategy file="...">, resolved; empty: no team strategy (docs/strategy.md)
  // <get-up front="..." back="...">: the scripts motion's automatic get-up plays (motion::MotionConfig's
  // getUpFront / getUpBack; a NAME_typeT variant still wins for its body type); empty: motion's defaults.
  std::string getUpFront, getUpBack;
  // <get-up hold_for_robot_at_feet="S">: motion::MotionConfig::holdRestWhileRobotAtFeet; unset: motion's.
  std::optional<double> holdRestWhileRobotAtFeet;
  // <get-up roll_if_robot_at_feet="true|false">: motion::MotionConfig::rollFirstIfRobotAtFeet; unset:
  // motion's.
  std::optional<bool> rollFirstIfRobotAtFeet;
  // <get-up roll_if_ball_at_feet="true|false">: motion::MotionConfig::rollFirstIfBallAtFeet; unset: motion's.
  std::optional<bool> rollFirstIfBallAtFeet;
  // <get-up roll_always="true|false">: motion::MotionConfig::rollFirstFromBack; unset: motion's.
  std::optional<bool> rollFirstFromBack;
  // <get-up roll_after_failed="N">: motion::MotionConfig::rollAfterFailedBack (-1: never); unset: motion's.
  std::optional<int> rollAfterFailedBack;

  // The player entry for a uniform number; a default player (type 0, beamed apart on the own half) when the
  // file has none for it.
  PlayerConfig player(int unum) const;
};

// Reads and validates an agent configuration file. Throws ConfigError("FILE:LINE: what") on any problem.
AgentConfig loadAgentConfig(const std::string& path);

}  // namespace roost::agent
