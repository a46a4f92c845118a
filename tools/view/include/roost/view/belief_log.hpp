#pragma once
// Reads the agents' belief logs (docs/agent-log.md) for the viewer's overlay.

#include <cstddef>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "roost/view/game_log.hpp"

namespace roost::view {

struct Belief {
  long centis = 0;  // t in hundredths of a second, as the game log's t
  bool hasPose = false;
  double x = 0, y = 0, headingDeg = 0;
  double sdX = 0, sdY = 0, sdHeadingDeg = 0;
  bool hasBall = false;
  double ballX = 0, ballY = 0;
  double ballSeenAge = -1;  // s; negative: never seen
  bool fallen = false;
  std::string behavior;  // the active behavior path, when the log has one ("behavior": string or array)
};

struct BeliefTrack {
  std::string source;
  std::string side;  // the side and unum of the file's last line that names them
  int unum = 0;
  std::vector<Belief> beliefs;
  std::optional<LogError> error;  // the first bad line; the lines before it are kept
};

BeliefTrack readBeliefLog(std::istream& in, const std::string& source);

// Every *.jsonl file in `dir`, sorted by name. Throws std::runtime_error when dir is not a readable folder.
std::vector<BeliefTrack> readBeliefDir(const std::filesystem::path& dir);

}  // namespace roost::view
