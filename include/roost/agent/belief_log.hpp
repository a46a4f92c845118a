#pragma once
// The agent's belief, one JSON object per cycle (JSON Lines, docs/agent-log.md), in field coordinates as the
// game log uses them, so that tools can set it beside the ground truth of roost-server.

#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "roost/world/world_model.hpp"

namespace roost::agent {

// One line (without the newline) describing what `world` believes now, with the behavior tree's active path
// (root first) when one is given.
std::string beliefLine(const world::WorldModel& world, const std::vector<std::string>& behaviorPath = {});

class BeliefLog {
 public:
  // Throws std::runtime_error naming the file when it cannot be opened for writing.
  explicit BeliefLog(const std::string& path);

  // Appends beliefLine(world, behaviorPath) and a newline, flushed so that a killed agent leaves whole lines.
  void write(const world::WorldModel& world, const std::vector<std::string>& behaviorPath = {});
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace roost::agent
