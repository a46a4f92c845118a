#pragma once
// Trials of a finished gait file (the one the agent would load) with simulator seeds 1..trials, run in
// parallel: how fast it walks the task and how often it falls.

#include <vector>

#include "roost/motion/gait.hpp"
#include "roost/train/fitness.hpp"

namespace roost::train {

std::vector<TrialResult> measureGait(const FitnessConfig& config, const motion::Gait& gait, int trials,
                                     unsigned threads);

}  // namespace roost::train
