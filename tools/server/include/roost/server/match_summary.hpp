#pragma once
// What happened in a match, gathered cycle by cycle from what the game log records, and printed when
// the server stops: the final score, and per player how long it played, its falls and where it ended.

#include <array>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "roost/server/game_log.hpp"

namespace roost::server {

class MatchSummary {
 public:
  void recordPlayer(const LoggedAgent& agent);
  void recordCycle(const LoggedCycle& cycle);
  std::string format() const;

  struct Player {
    std::string teamName;
    int robotType = 0;
    int cycles = 0;
    int falls = 0;  // transitions from upright to fallen
    bool fallen = false;
    double lowestTorso = 1e9;
    std::array<double, 3> lastPos{};
  };
  // By (side, unum).
  const std::map<std::tuple<std::string, int>, Player>& players() const { return players_; }

 private:
  std::map<std::tuple<std::string, int>, Player> players_;
  std::string teamLeft_, teamRight_;
  std::string mode_;
  std::vector<std::string> goals_;  // "goal left at 123.40"
  double time_ = 0, gameTime_ = 0, firstTime_ = -1;
  std::array<int, 2> score_{};
};

}  // namespace roost::server
