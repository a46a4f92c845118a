#include "roost/train/trainer.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "roost/train/evaluator.hpp"
#include "roost/train/ga.hpp"

namespace roost::train {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto total = static_cast<long>(std::lround(s));
  return total >= 3600 ? fmt::format("{}h{:02}m", total / 3600, total / 60 % 60)
                       : fmt::format("{}m{:02}s", total / 60, total % 60);
}

double cpuSeconds() {
  double total = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    if (getrusage(who, &u) != 0) continue;
    total += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
             static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
  }
  return total;
}

void writeOutputs(const Problem& problem, const std::filesystem::path& dir, const Checkpoint& c) {
  const auto& cfg = problem.config();
  saveCheckpoint(dir / "checkpoint.json", c);
  writeFileAtomic(dir / "generations.csv", csvText(c.history));
  writeFileAtomic(dir / "fitness.svg",
                  svgPlot(c.history, fmt::format("roost-train: {} fitness per generation (population {})",
                                                 taskName(cfg.fitness.task), cfg.ga.population)));
  if (c.best.generation >= 0) {
    const auto& e = c.best.evaluation;
    const std::string comment = fmt::format(
        "  {}: evolved by roost-train (docs/train.md), task {}, seed {}, best of generation {}.\n"
        "  During evolution: fitness {:.4f}, progress {:.4f} over {} s, drift {:.4f}, falls {} of {} "
        "trials.\n"
        "  <speed> is the nominal full request the fitness asked for, not a measured speed.",
        cfg.output.gaitName, taskName(cfg.fitness.task), cfg.ga.seed, c.best.generation, e.fitness,
        e.progress, cfg.fitness.duration, e.drift, e.falls, cfg.fitness.trials);
    writeFileAtomic(dir / (cfg.output.gaitName + ".xml"), problem.gaitText(c.best.genes, comment));
  }
}

}  // namespace

double RunResult::throughputPerCpuSecond() const {
  return cpuSeconds > 0 ? simSeconds / 10.0 / cpuSeconds : 0;
}

double RunResult::throughputPerWorker() const {
  if (wallSeconds <= 0 || workers == 0) return 0;
  return simSeconds / 10.0 / wallSeconds / workers;
}

std::string fingerprint(const TrainConfig& c) {
  return fmt::format("genes={} terms={} symmetric={} population={} seed={} task={} trials={} duration={}",
                     GeneLayout(c.genotype).size(), c.genotype.terms, c.genotype.symmetric, c.ga.population,
                     c.ga.seed, taskName(c.fitness.task), c.fitness.trials, c.fitness.duration);
}

RunResult runTraining(const Problem& problem, const RunOptions& options, Cluster& cluster) {
  const auto& cfg = problem.config();
  const bool writer = cluster.rank() == 0;
  const auto checkpointPath = options.outDir / "checkpoint.json";
  if (writer) std::filesystem::create_directories(options.outDir);

  RunResult result;
  Checkpoint& state = result.state;
  if (options.resume && std::filesystem::exists(checkpointPath)) {
    state = loadCheckpoint(checkpointPath);
    if (state.fingerprint != fingerprint(cfg)) {
      throw std::runtime_error(checkpointPath.string() + ": made with other settings (" + state.fingerprint +
                               "), not " + fingerprint(cfg));
    }
    if (options.progress && writer) {
      *options.progress << fmt::format("resuming at generation {} from {}\n", state.next,
                                       checkpointPath.string());
    }
  } else {
    state.fingerprint = fingerprint(cfg);
    state.population = initialPopulation(cfg.ga, problem.layout(), problem.seedGenes(), cfg.init.sigma);
  }

  const unsigned threads = resolveThreads(options.threads);
  result.workers = threads * static_cast<unsigned>(cluster.size());
  const auto runStart = std::chrono::steady_clock::now();
  const double cpuStart = cpuSeconds();
  while (state.next < cfg.ga.generations) {
    const int g = state.next;
    const auto t0 = std::chrono::steady_clock::now();
    const auto evals = evaluatePopulation(problem, state.population, g, options.threads, cluster);
    const double wall = secondsSince(t0);

    std::vector<double> fitness(evals.size());
    std::transform(evals.begin(), evals.end(), fitness.begin(),
                   [](const Evaluation& e) { return e.fitness; });
    const auto order = ranking(fitness);
    GenerationStats s;
    s.generation = g;
    s.best = fitness[order.front()];
    s.worst = fitness[order.back()];
    s.mean = std::accumulate(fitness.begin(), fitness.end(), 0.0) / static_cast<double>(fitness.size());
    s.bestProgress = evals[order.front()].progress;
    s.bestDrift = evals[order.front()].drift;
    double falls = 0;
    for (const auto& e : evals) {
      falls += e.falls;
      s.simSeconds += e.simSeconds;
    }
    s.fallRate = falls / static_cast<double>(evals.size() * static_cast<std::size_t>(cfg.fitness.trials));
    s.wallSeconds = wall;
    state.history.push_back(s);
    if (state.best.generation < 0 || s.best > state.best.evaluation.fitness) {
      state.best = {g, state.population[order.front()], evals[order.front()]};
    }
    state.population = nextGeneration(state.population, fitness, cfg.ga, problem.layout(), g + 1);
    state.next = g + 1;
    state.totalSimSeconds += s.simSeconds;
    state.totalWallSeconds += wall;
    result.simSeconds += s.simSeconds;
    ++result.generationsRun;
    if (writer) writeOutputs(problem, options.outDir, state);
    cluster.barrier();

    result.wallSeconds = secondsSince(runStart);
    if (options.progress && writer) {
      const double perGen = result.wallSeconds / result.generationsRun;
      *options.progress << fmt::format(
          "gen {:>4}/{}  best {:8.4f}  mean {:8.4f}  best ever {:8.4f} (gen {})  progress {:.3f}  falls "
          "{:4.1f}%  "
          "{:.1f} evals/s  left {}\n",
          g + 1, cfg.ga.generations, s.best, s.mean, state.best.evaluation.fitness, state.best.generation,
          s.bestProgress, 100 * s.fallRate,
          static_cast<double>(evals.size() * static_cast<std::size_t>(cfg.fitness.trials)) /
              std::max(wall, 1e-9),
          duration(perGen * (cfg.ga.generations - state.next)));
      options.progress->flush();
    }
    if (options.stopAfter > 0 && result.generationsRun >= options.stopAfter) break;
    // Every rank decides on rank 0's clock, so all stop after the same generation.
    std::vector<double> elapsed{writer ? result.wallSeconds : 0.0};
    cluster.sum(elapsed);
    const double perGeneration = elapsed.front() / result.generationsRun;
    if (options.timeLimit > 0 && elapsed.front() + perGeneration > options.timeLimit) break;
  }
  result.wallSeconds = secondsSince(runStart);
  std::vector<double> cpu{cpuSeconds() - cpuStart};
  cluster.sum(cpu);
  result.cpuSeconds = cpu.front();
  if (options.progress && writer) {
    *options.progress << fmt::format(
        "done: {} generations in {}, {:.0f} simulated s; throughput {:.2f} evaluations of 10 sim-s per wall "
        "second per worker ({} worker{}: {} rank{} x {} process{}), {:.2f} per CPU second; best fitness "
        "{:.4f} "
        "(generation {})\n",
        result.generationsRun, duration(result.wallSeconds), result.simSeconds, result.throughputPerWorker(),
        result.workers, result.workers == 1 ? "" : "s", cluster.size(), cluster.size() == 1 ? "" : "s",
        threads, threads == 1 ? "" : "es", result.throughputPerCpuSecond(), state.best.evaluation.fitness,
        state.best.generation);
  }
  return result;
}

}  // namespace roost::train
