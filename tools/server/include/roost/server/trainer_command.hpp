#pragma once
// rcssserver3d's trainer commands, as monitors send them on the monitor port (docs/monitor.md):
//   (playMode MODE) (kickOff Left|Right|None) (dropBall) (ball (pos X Y Z) (vel X Y Z))
//   (agent (unum N) (team Left|Right) (pos X Y Z) (move X Y Z ROT)) (reqfullstate) (killsim)
//   (select) (select (unum N) (team Left|Right)) (kill) (kill (unum N) (team T)) (repos) (repos (unum N)
//   (team T)) (time T) or (time (now T)) (score (left L) (right R)) or (score L R)
// Several may come in one message. Unknown or malformed commands are reported with their byte offset and
// skipped; the others in the message still count.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "roost/protocol/play_mode.hpp"

namespace roost::server {

struct SetPlayModeCommand {
  protocol::PlayMode mode;
};
struct KickOffCommand {
  protocol::Side side;  // kUnknown: the referee picks
};
struct DropBallCommand {};
struct BallCommand {
  std::optional<Eigen::Vector3d> pos, vel;
};
struct AgentCommand {
  int unum = 0;
  protocol::Side side = protocol::Side::kUnknown;
  std::optional<Eigen::Vector3d> pos;  // torso centre, field coordinates
  std::optional<double> yawDeg;        // from (move X Y Z ROT): the direction it faces, 0 = +x
};
struct RequestFullStateCommand {};
struct KillSimCommand {};
// (syn): a Roost extension for trainers in sync mode (docs/monitor.md): from the first one on, the server
// steps past each frame it sends this monitor only after the monitor's next (syn).
struct SyncCommand {};
// An agent named by (unum N) (team T); without them, the selected agent (select alone: the next one).
struct AgentRef {
  int unum = 0;  // 0: not named
  protocol::Side side = protocol::Side::kUnknown;
  bool named() const { return unum > 0; }
};
struct SelectCommand {
  AgentRef agent;
};
struct KillCommand {  // the agent is disconnected and its robot removed
  AgentRef agent;
};
struct ReposCommand {  // moved away from where it stands, towards its own goal, as the referee clears
  AgentRef agent;
};
struct TimeCommand {  // sets the game time
  double gameTime = 0;
};
struct ScoreCommand {
  std::optional<int> left, right;
};

using TrainerCommand = std::variant<SetPlayModeCommand, KickOffCommand, DropBallCommand, BallCommand,
                                    AgentCommand, RequestFullStateCommand, KillSimCommand, SelectCommand,
                                    KillCommand, ReposCommand, TimeCommand, ScoreCommand, SyncCommand>;

struct TrainerMessage {
  std::vector<TrainerCommand> commands;
  std::vector<std::string> errors;  // "byte 12: (playMode Foo): unknown play mode 'Foo'"
};

TrainerMessage parseTrainerMessage(std::string_view payload);

}  // namespace roost::server
