// roost-train: evolves sinusoidal gaits with the BATS genetic algorithm in the in-process simulation,
// on local threads or as an MPI job (mpirun -np K roost-train ...). docs/train.md.
//
//   roost-train --config conf/train.xml --out /tmp/run [--resume] [--threads N] [--generations N] ...
//   roost-train measure --gait conf/gaits/evolved.xml [--trials 20] [--task forward] [--duration 10]

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>

#include "roost/motion/gait_loader.hpp"
#include "roost/train/cluster.hpp"
#include "roost/train/measure.hpp"
#include "roost/train/trainer.hpp"

namespace {

using namespace roost::train;

int measure(const TrainConfig& config, const std::string& gaitPath, int trials, unsigned threads) {
  const auto gait = roost::motion::loadGaitFile(gaitPath);
  const auto results = measureGait(config.fitness, gait, trials, threads);
  const double secs = config.fitness.duration;
  const char* unit = config.fitness.task == Task::kTurning ? "rad/s" : "m/s";
  int falls = 0;
  double sum = 0, lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    const double speed = r.progress / secs;
    std::cout << fmt::format(
        "trial {:>2} (seed {:>2}): {:.3f} {}  drift {:.3f}  self-collision cycles {:>3}  {}\n", i + 1, i + 1,
        speed, unit, r.drift, r.selfCollisionCycles, r.fell ? "FELL" : "up");
    falls += r.fell ? 1 : 0;
    sum += speed;
    lo = std::min(lo, speed);
    hi = std::max(hi, speed);
  }
  std::cout << fmt::format("{}: {} trials of {} s {}: mean {:.3f} {} (min {:.3f}, max {:.3f}), {} fell\n",
                           gaitPath, results.size(), secs, taskName(config.fitness.task),
                           sum / std::max<std::size_t>(1, results.size()), unit, lo, hi, falls);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"roost-train: evolve sinusoidal gaits (BATS genetic algorithm) in the in-process simulation"};
  std::string configPath;
  std::string outDir = "train-out";
  unsigned threads = 0;
  bool resume = false, useMpi = false, quiet = false;
  int generations = 0, population = 0, trialsOverride = 0;
  long long seed = -1;
  double durationOverride = 0;
  app.add_option("--config", configPath, "settings file (conf/train.xml); defaults without it");
  app.add_option("--out", outDir, "folder for checkpoint.json, generations.csv, fitness.svg and the gait");
  app.add_option("--workers,-j", threads,
                 "worker processes per rank, one simulation each (0 = all cores; under MPI default 1)");
  app.add_flag("--resume", resume, "continue from OUT/checkpoint.json when it exists");
  app.add_flag("--mpi", useMpi, "run as an MPI job (automatic under mpirun)");
  app.add_flag("--quiet", quiet, "no progress lines");
  double timeLimit = 0;
  app.add_option("--time-limit", timeLimit, "wall seconds: start no generation that would end later")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--generations", generations, "override <ga generations>")->check(CLI::PositiveNumber);
  app.add_option("--population", population, "override <ga population>")->check(CLI::Range(2, 100000));
  app.add_option("--seed", seed, "override <ga seed>")->check(CLI::NonNegativeNumber);
  app.add_option("--trials", trialsOverride, "override <fitness trials>")->check(CLI::PositiveNumber);
  app.add_option("--duration", durationOverride, "override <fitness duration> (s)")
      ->check(CLI::PositiveNumber);

  auto* measureCmd = app.add_subcommand("measure", "trials of a gait file with seeds 1..N");
  std::string gaitPath;
  int measureTrials = 20;
  std::string task;
  measureCmd->add_option("--gait", gaitPath, "the gait file (conf/gaits/*.xml)")->required();
  measureCmd->add_option("--trials", measureTrials, "number of trials")->check(CLI::PositiveNumber);
  measureCmd->add_option("--task", task, "forward, sideways, turning, curve or kick (default: the config's)");
  measureCmd->add_option("--workers,-j", threads, "worker processes (0 = all cores)");
  measureCmd->add_option("--duration", durationOverride, "seconds per trial")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  try {
    TrainConfig config = configPath.empty() ? defaultTrainConfig() : loadTrainConfig(configPath);
    if (generations > 0) config.ga.generations = generations;
    if (population > 0) config.ga.population = population;
    if (config.ga.elitism >= config.ga.population) config.ga.elitism = config.ga.population - 1;
    if (seed >= 0) config.ga.seed = static_cast<std::uint64_t>(seed);
    if (trialsOverride > 0) config.fitness.trials = trialsOverride;
    if (durationOverride > 0) config.fitness.duration = durationOverride;

    if (*measureCmd) {
      if (!task.empty()) {
        bool found = false;
        for (Task t : {Task::kForward, Task::kSideways, Task::kTurning, Task::kCurve, Task::kKick}) {
          if (task == taskName(t)) {
            config.fitness.task = t;
            found = true;
          }
        }
        if (!found) throw std::runtime_error("--task: unknown task '" + task + "'");
      }
      return measure(config, gaitPath, measureTrials, threads);
    }

    std::unique_ptr<Cluster> cluster;
    if (useMpi || launchedByMpi()) {
      cluster = makeMpiCluster(&argc, &argv);
      if (threads == 0) threads = 1;
    } else {
      cluster = std::make_unique<Cluster>();
    }
    const Problem problem(config);
    RunOptions options;
    options.outDir = outDir;
    options.threads = threads;
    options.resume = resume;
    options.timeLimit = timeLimit;
    options.progress = quiet ? nullptr : &std::cout;
    const auto result = runTraining(problem, options, *cluster);
    if (cluster->rank() == 0 && !quiet) {
      std::cout << fmt::format("best gait: {}/{}.xml (fitness {:.4f})\n", outDir, config.output.gaitName,
                               result.state.best.evaluation.fitness);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "roost-train: " << e.what() << "\n";
    return 1;
  }
}
