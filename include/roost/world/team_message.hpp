#pragma once
// The say/hear message: the speaker's own position and the ball as it believes them, packed into 16
// characters of rcssserver3d's say alphabet (printable ASCII 0x21-0x7E without parentheses; quote and
// backslash are left out too, for other teams' parsers). Coordinates are in the team's own frame, which all
// teammates share. Layout, most significant first (103 bits, base 90):
//   tag 4 | unum 4 | x 12 | y 12 | heading 8 | pose sigma 4 | fallen 1 | ball known 1 |
//   ball x 12 | ball y 12 | ball vx 8 | ball vy 8 | ball sigma 4 | ball age 5 | checksum 8

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "roost/world/pose2.hpp"

namespace roost::world {

struct TeamMessage {
  int unum = 0;  // 1..15
  Pose2 pose;
  double poseSigma = 0;  // m
  bool fallen = false;
  struct Ball {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
    double sigma = 0;  // m
    double age = 0;    // s since the speaker last saw it
  };
  std::optional<Ball> ball;
};

inline constexpr std::size_t kTeamMessageLength = 16;

std::string encodeTeamMessage(const TeamMessage& message);

// nullopt (and the reason in *error) for anything that is not a well-formed message of ours.
std::optional<TeamMessage> decodeTeamMessage(std::string_view text, std::string* error = nullptr);

// Whether a character may appear in a say message at all (0x20-0x7E without space and parentheses).
constexpr bool isSayCharacter(char c) {
  return c > 0x20 && c < 0x7F && c != '(' && c != ')';
}

}  // namespace roost::world
