#pragma once
// Evaluates a population: this rank's share of the individuals on `threads` threads (one simulation
// each), then the results are combined across the cluster's ranks.

#include <vector>

#include "roost/train/cluster.hpp"
#include "roost/train/problem.hpp"

namespace roost::train {

// threads 0 = every hardware thread.
std::vector<Evaluation> evaluatePopulation(const Problem& problem, const std::vector<Genes>& population,
                                           int generation, unsigned threads, Cluster& cluster);

unsigned resolveThreads(unsigned requested);

}  // namespace roost::train
