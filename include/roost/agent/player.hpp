#pragma once
// One player's thinking for one cycle, without any I/O: a server message in, the reply out. The Agent
// wraps it with the socket; tests drive it directly with recorded or simulated messages.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roost/agent/belief_log.hpp"
#include "roost/agent/config.hpp"
#include "roost/agent/team_strategy.hpp"
#include "roost/behavior/live_tree.hpp"
#include "roost/behavior/registry.hpp"
#include "roost/behavior/trace.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/protocol/action.hpp"
#include "roost/protocol/perception_codec.hpp"
#include "roost/skills/events.hpp"
#include "roost/skills/kick_off_hold.hpp"
#include "roost/skills/player_info.hpp"
#include "roost/world/world_model.hpp"

namespace roost::agent {

struct PlayerOptions {
  std::string team = "Roost";
  int unum = 0;                  // 0: the server assigns one
  bool sync = false;             // append (syn) to every message
  std::optional<int> robotType;  // overrides conf/agent.xml
  bool trace = false;            // log every tick's behavior trace (debug level)
  std::string beliefLog;         // write the world model's belief here every cycle (docs/agent-log.md)
};

// Where a log line comes from and how bad it is; the Agent sends these to spdlog.
enum class LogLevel { kDebug, kInfo, kWarn, kError };
using LogSink = std::function<void(LogLevel, const std::string&)>;

class Player {
 public:
  Player(PlayerOptions options, AgentConfig config, LogSink log = {});

  // The first message to the server: (scene ...), with (syn) in sync mode.
  std::string greeting() const;
  // Reads one server message and returns the reply. A message that does not parse is logged with its
  // byte offset and answered with (syn) alone in sync mode (joint velocities persist on the server), or
  // with nothing otherwise.
  std::string onMessage(std::string_view message);

  const world::WorldModel& world() const { return world_; }
  const PlayerConfig& playerConfig() const { return player_; }
  // The behavior tree this player runs (nullptr: none configured, or it failed to load).
  const behavior::LiveTree* tree() const { return tree_ ? &*tree_ : nullptr; }
  const motion::MotionRequest& motionRequest() const { return request_; }
  const motion::MotionSystem& motion() const { return motion_; }
  int robotType() const { return robotType_; }
  std::uint64_t cyclesSeen() const { return cycles_; }
  std::uint64_t badMessages() const { return badMessages_; }

 private:
  bool shouldBeam() const;
  void log(LogLevel level, const std::string& text) const;
  void loadTree();
  motion::MotionSystem makeMotionSystem();
  void think();
  // The behaviors that ran in this cycle's tick, in pre-order (root first); empty when the tick was untraced.
  std::vector<std::string> activeBehaviorPath() const;
  bool mySayTurn() const;

  PlayerOptions options_;
  AgentConfig config_;
  PlayerConfig player_;
  int robotType_ = 0;
  LogSink log_;
  protocol::PerceptionParser parser_;
  protocol::Perception perception_;
  world::WorldModel world_;
  skills::PlayerInfo info_;
  skills::KickOffHold kickOffHold_;
  behavior::Registry registry_;
  std::optional<behavior::LiveTree> tree_;
  behavior::Context context_;
  behavior::Trace trace_;
  motion::MotionSystem motion_;
  motion::MotionRequest request_;
  skills::SkillEvents events_;
  std::optional<world::Odometry> pendingOdometry_;
  bool initSent_ = false;
  std::optional<protocol::PlayMode> beamedInMode_;
  // Since when a beam waits for a lying robot's joints to reach the stand posture (server time).
  std::optional<double> beamWaitSince_;
  std::uint64_t cycles_ = 0;
  std::uint64_t badMessages_ = 0;
  std::unique_ptr<BeliefLog> beliefLog_;
  std::unique_ptr<TeamStrategyHook> strategy_;  // only when conf/agent.xml has <strategy>
};

}  // namespace roost::agent
