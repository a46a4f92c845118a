#include "roost/train/measure.hpp"

#include <algorithm>

#include "roost/train/worker_pool.hpp"

#include "roost/train/evaluator.hpp"

namespace roost::train {

std::vector<TrialResult> measureGait(const FitnessConfig& config, const motion::Gait& gait, int trials,
                                     unsigned threads) {
  const auto n = static_cast<std::size_t>(std::max(0, trials));
  const auto flat = runJobs(n, 6, resolveThreads(threads), [&](std::size_t i) {
    const auto r = runTrial(config, gait, i + 1, /*countSelfCollisions=*/true);
    return std::vector<double>{r.fitness,          r.progress,   r.drift,
                               r.fell ? 1.0 : 0.0, r.simSeconds, static_cast<double>(r.selfCollisionCycles)};
  });
  std::vector<TrialResult> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = {flat[i * 6],          flat[i * 6 + 1], flat[i * 6 + 2],
              flat[i * 6 + 3] != 0, flat[i * 6 + 4], static_cast<int>(flat[i * 6 + 5])};
  return out;
}

}  // namespace roost::train
