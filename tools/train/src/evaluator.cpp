#include "roost/train/evaluator.hpp"

#include <algorithm>
#include <thread>

#include "roost/train/worker_pool.hpp"

namespace roost::train {

namespace {
constexpr std::size_t kFields = 5;
}

unsigned resolveThreads(unsigned requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

std::vector<Evaluation> evaluatePopulation(const Problem& problem, const std::vector<Genes>& population,
                                           int generation, unsigned threads, Cluster& cluster) {
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < population.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(cluster.size())) == cluster.rank()) mine.push_back(i);
  }
  const auto results = runJobs(mine.size(), kFields, resolveThreads(threads), [&](std::size_t k) {
    const auto e = problem.evaluate(population[mine[k]], generation);
    return std::vector<double>{e.fitness, e.progress, e.drift, e.falls, e.simSeconds};
  });
  std::vector<double> flat(population.size() * kFields, 0.0);
  for (std::size_t k = 0; k < mine.size(); ++k)
    std::copy_n(&results[k * kFields], kFields, &flat[mine[k] * kFields]);
  cluster.sum(flat);
  std::vector<Evaluation> out(population.size());
  for (std::size_t i = 0; i < population.size(); ++i) {
    const double* f = &flat[i * kFields];
    out[i] = {f[0], f[1], f[2], f[3], f[4]};
  }
  return out;
}

}  // namespace roost::train
