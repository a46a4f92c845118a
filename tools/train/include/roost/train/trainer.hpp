#pragma once
// The run loop: evaluate a generation, record it, breed the next, checkpoint; resume from the checkpoint.
// Files in the output folder (rank 0 only): checkpoint.json, generations.csv, fitness.svg and
// <gait_name>.xml, the best gait so far in the conf/gaits format, all rewritten atomically each generation.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

#include "roost/train/checkpoint.hpp"
#include "roost/train/cluster.hpp"
#include "roost/train/problem.hpp"

namespace roost::train {

struct RunOptions {
  std::filesystem::path outDir;
  unsigned threads = 0;              // per rank; 0 = every hardware thread
  bool resume = false;               // continue from outDir/checkpoint.json when it exists
  int stopAfter = 0;                 // > 0: return after this many generations (as if killed), for tests
  double timeLimit = 0;              // > 0: wall seconds; no generation is started that would end after it
  std::ostream* progress = nullptr;  // one line per generation, and the summary
};

struct RunResult {
  Checkpoint state;        // after the last generation run
  int generationsRun = 0;  // in this call
  double simSeconds = 0;   // in this call, all ranks
  double wallSeconds = 0;  // in this call
  double cpuSeconds = 0;   // in this call: user + system of every rank and its worker processes
  unsigned workers = 0;    // ranks x threads
  // Evaluations of 10 simulated seconds per wall second per worker, in this call.
  double throughputPerWorker() const;
  // Evaluations of 10 simulated seconds per CPU second (what a core gives when nothing else runs).
  double throughputPerCpuSecond() const;
};

std::string fingerprint(const TrainConfig& config);

RunResult runTraining(const Problem& problem, const RunOptions& options, Cluster& cluster);

}  // namespace roost::train
