#pragma once
// rcssserver3d's play modes and team sides, with their names on the wire.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace roost::protocol {

enum class PlayMode : std::uint8_t {
  kBeforeKickOff, kKickOffLeft, kKickOffRight, kPlayOn,
  kKickInLeft, kKickInRight, kCornerKickLeft, kCornerKickRight,
  kGoalKickLeft, kGoalKickRight, kOffsideLeft, kOffsideRight,
  kGameOver, kGoalLeft, kGoalRight,
  kFreeKickLeft, kFreeKickRight, kDirectFreeKickLeft, kDirectFreeKickRight,
  kPassLeft, kPassRight,
};

// In rcssserver3d's own order (the index is what the monitor protocol sends).
inline constexpr std::array<std::string_view, 21> kPlayModeNames{
    "BeforeKickOff", "KickOff_Left", "KickOff_Right", "PlayOn",
    "KickIn_Left", "KickIn_Right", "corner_kick_left", "corner_kick_right",
    "goal_kick_left", "goal_kick_right", "offside_left", "offside_right",
    "GameOver", "Goal_Left", "Goal_Right",
    "free_kick_left", "free_kick_right", "direct_free_kick_left", "direct_free_kick_right",
    "pass_left", "pass_right",
};

constexpr std::string_view playModeName(PlayMode m) { return kPlayModeNames[static_cast<std::size_t>(m)]; }

constexpr std::optional<PlayMode> playModeFromName(std::string_view name) {
  for (std::size_t i = 0; i < kPlayModeNames.size(); ++i) {
    if (kPlayModeNames[i] == name) return static_cast<PlayMode>(i);
  }
  return std::nullopt;
}

enum class Side : std::uint8_t { kUnknown, kLeft, kRight };

constexpr std::string_view sideName(Side s) {
  return s == Side::kLeft ? "left" : s == Side::kRight ? "right" : "unknown";
}

}  // namespace roost::protocol
