// Cost of one fitness evaluation of roost-train: a 10 s forward trial (plus 0.5 s standing) of the hand
// gait collapsed into the 48-gene genotype, in the in-process simulation, one process. The counter
// evals_per_s is evaluations of 10 simulated seconds per wall second on one core (issue 7 asks for 5).
//   cmake --build BUILD --target bench_train && BUILD/bin/bench_train

#include <benchmark/benchmark.h>

#include <filesystem>

#include "roost/train/problem.hpp"

namespace {

using namespace roost::train;

void BM_ForwardTrial(benchmark::State& state) {
  auto config = defaultTrainConfig();
  config.genotype.freqMax = 8;
  config.init.seedGait = std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "gaits" / "omni.xml";
  const Problem problem(config);
  const auto gait = problem.gait(*problem.seedGenes());
  double simSeconds = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const auto r = runTrial(config.fitness, gait, seed++);
    simSeconds += r.simSeconds;
    benchmark::DoNotOptimize(r.fitness);
  }
  state.counters["evals_per_s"] = benchmark::Counter(simSeconds / 10.0, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ForwardTrial)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
