#pragma once
// The state of a run after a generation: the population still to evaluate (generation `next`), the
// history and the best so far. Doubles are written so that they read back bit for bit, so a resumed run
// continues exactly as the uninterrupted one would have.

#include <filesystem>
#include <string>
#include <vector>

#include "roost/train/history.hpp"

namespace roost::train {

struct Checkpoint {
  std::string fingerprint;  // the settings that must match to resume (gene count, population, seed, task)
  int next = 0;             // the generation `population` is
  std::vector<Genes> population;
  std::vector<GenerationStats> history;
  BestIndividual best;
  double totalSimSeconds = 0;
  double totalWallSeconds = 0;
};

std::string checkpointText(const Checkpoint& c);
// Throws std::runtime_error naming `source` for malformed or truncated text.
Checkpoint parseCheckpoint(const std::string& text, const std::string& source);

void saveCheckpoint(const std::filesystem::path& path, const Checkpoint& c);  // atomic
Checkpoint loadCheckpoint(const std::filesystem::path& path);

}  // namespace roost::train
