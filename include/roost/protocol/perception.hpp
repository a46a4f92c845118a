#pragma once
// What the server tells an agent in one message, as plain values in the protocol's own units
// (degrees, deg/s, m/s^2, metres, newtons). The world model is the only reader of this on the agent side;
// the simulator fills it on the server side. Every perceptor is optional: a message carries what it carries.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "roost/protocol/play_mode.hpp"
#include "roost/robot/joints.hpp"

namespace roost::protocol {

struct GameState {
  std::optional<int> unum;  // only in the first GS after init
  Side side = Side::kUnknown;  // likewise (team left|right)
  std::optional<int> scoreLeft, scoreRight;
  std::optional<double> gameTime;  // (t ...)
  std::optional<PlayMode> playMode;
  std::string playModeName;  // as received, also for modes this build does not know
};

// (pol DIST HORIZ VERT): metres and degrees in the camera frame.
struct Polar {
  double distance = 0, horizontalDeg = 0, verticalDeg = 0;
};

enum class Landmark : std::uint8_t { kF1L, kF2L, kF1R, kF2R, kG1L, kG2L, kG1R, kG2R };
inline constexpr std::array<std::string_view, 8> kLandmarkNames{"F1L", "F2L", "F1R", "F2R",
                                                                 "G1L", "G2L", "G1R", "G2R"};

struct SeenLandmark {
  Landmark id;
  Polar pos;
};

struct SeenLine {
  Polar begin, end;
};

enum class PlayerPart : std::uint8_t { kHead, kRLowerArm, kLLowerArm, kRFoot, kLFoot };
inline constexpr std::array<std::string_view, 5> kPlayerPartNames{"head", "rlowerarm", "llowerarm", "rfoot",
                                                                  "lfoot"};

struct SeenPlayerPart {
  PlayerPart part;
  Polar pos;
};

struct SeenPlayer {
  std::string team;
  int id = 0;
  std::vector<SeenPlayerPart> parts;
};

struct Vision {
  std::vector<SeenLandmark> landmarks;
  std::optional<Polar> ball;
  std::vector<SeenLine> lines;
  std::vector<SeenPlayer> players;
  // Ground-truth extras, off in competition.
  std::optional<Eigen::Vector3d> myPos;
  std::optional<double> myOrienDeg;
  std::optional<Eigen::Vector3d> ballPos;
};

struct HeardMessage {
  std::string team;
  double time = 0;
  bool self = false;          // (hear TEAM T self MSG)
  double directionDeg = 0;    // horizontal direction to the speaker when not self
  std::string message;
};

// (FRP (n lf) (c X Y Z) (f X Y Z)): only present while the foot touches something.
struct ForceResistance {
  std::string name;  // lf, rf, lf1, rf1
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};

struct Perception {
  std::optional<double> time;  // (time (now T))
  std::optional<GameState> gameState;
  std::optional<Eigen::Vector3d> gyroDegPerSec;  // (GYR (n torso) (rt X Y Z))
  std::optional<Eigen::Vector3d> acceleration;   // (ACC (n torso) (a X Y Z))
  std::array<std::optional<double>, robot::kMaxJointCount> jointAnglesDeg{};  // (HJ (n NAME) (ax DEG))
  std::vector<ForceResistance> forces;
  std::optional<Vision> vision;  // (See ...), every third cycle
  std::vector<HeardMessage> heard;
};

}  // namespace roost::protocol
