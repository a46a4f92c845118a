#pragma once
// What a run keeps: per-generation statistics, the best individual so far, and the outputs written from
// them (CSV of every generation, SVG plot of best and mean fitness).

#include <filesystem>
#include <string>
#include <vector>

#include "roost/train/fitness.hpp"
#include "roost/train/genotype.hpp"

namespace roost::train {

struct GenerationStats {
  int generation = 0;
  double best = 0;
  double mean = 0;
  double worst = 0;
  double bestProgress = 0;  // the best individual's mean progress (m, or rad for turning)
  double bestDrift = 0;
  double fallRate = 0;     // fraction of all trials of the generation that fell
  double simSeconds = 0;   // simulated, all individuals and trials
  double wallSeconds = 0;  // of the evaluation
};

struct BestIndividual {
  int generation = -1;  // -1: none yet
  Genes genes;
  Evaluation evaluation;
};

std::string csvText(const std::vector<GenerationStats>& history);
std::string svgPlot(const std::vector<GenerationStats>& history, const std::string& title);

// Writes `text` to a temporary file beside `path`, then renames it over `path` (a reader, or a run killed
// mid-write, sees the old file or the new one, never half of one). Throws std::runtime_error.
void writeFileAtomic(const std::filesystem::path& path, const std::string& text);
std::string readFile(const std::filesystem::path& path);  // throws std::runtime_error

}  // namespace roost::train
