#pragma once
// What the strategy layer decides from: one snapshot of the game in the team's own frame (own goal at -x).
// The agent fills it from information every teammate shares (strategy/shared_board.hpp), so that every
// agent that sees the same snapshot decides the same; tests and the game-log replay fill it directly.

#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "roost/protocol/play_mode.hpp"

namespace roost::strategy {

struct TeamRobot {
  int unum = 0;  // 1..11
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool fallen = false;
};

struct BallInfo {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

struct Situation {
  double time = 0;  // s, server time (the same for every agent)
  protocol::PlayMode mode = protocol::PlayMode::kBeforeKickOff;
  protocol::Side side = protocol::Side::kLeft;
  std::optional<BallInfo> ball;      // nullopt: nobody knows where the ball is
  std::vector<TeamRobot> teammates;  // ours, self included, sorted by unum
  std::vector<Eigen::Vector2d> opponents;
  double fieldHalfLength = 15, fieldHalfWidth = 10;
};

// Play modes seen from our side: "KickIn_Left" is ours when we play on the left.
enum class OwnMode {
  kBeforeKickOff,
  kPlayOn,
  kGameOver,
  kGoal,
  kOurKickOff,
  kTheirKickOff,
  kOurKickIn,
  kTheirKickIn,
  kOurCorner,
  kTheirCorner,
  kOurGoalKick,
  kTheirGoalKick,
  kOurFreeKick,
  kTheirFreeKick,
};

OwnMode ownMode(protocol::PlayMode mode, protocol::Side side);
std::string_view ownModeName(OwnMode mode);

}  // namespace roost::strategy
