// Strategy costs: the role assignment of 10 robots to 10 roles (cost matrix of squared distances plus the
// Hungarian method; target <= 50 us), and one whole strategy cycle. Figures: docs/performance.md, "strategy".
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <Eigen/Core>

#include "roost/strategy/hungarian.hpp"
#include "roost/strategy/play_loader.hpp"
#include "roost/strategy/strategy_config.hpp"
#include "roost/strategy/team_strategy.hpp"

namespace {

using roost::strategy::CostMatrix;
using roost::strategy::HungarianSolver;

struct Scene {
  std::vector<Eigen::Vector2d> robots, targets;
};

std::vector<Scene> scenes(std::size_t n, int count) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-15, 15), y(-10, 10);
  std::vector<Scene> out(static_cast<std::size_t>(count));
  for (auto& s : out) {
    for (std::size_t i = 0; i < n; ++i) {
      s.robots.emplace_back(x(rng), y(rng));
      s.targets.emplace_back(x(rng), y(rng));
    }
  }
  return out;
}

void BM_AssignRoles(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto all = scenes(n, 64);
  HungarianSolver solver;
  CostMatrix costs(n, n);
  std::size_t k = 0;
  for (auto _ : state) {
    const Scene& s = all[k++ % all.size()];
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t c = 0; c < n; ++c)
        costs(r, c) = (s.robots[r] - s.targets[c]).squaredNorm();
    }
    benchmark::DoNotOptimize(solver.solve(costs).total);
  }
}
BENCHMARK(BM_AssignRoles)->Arg(10)->Arg(5)->Arg(11);

// One whole strategy cycle for 11 robots with the shipped conf/strategy.xml and conf/plays: observation,
// Bayes step, play FSM and the role match of 10 field roles in their priority groups. Argument 1: the
// shipped role-match hysteresis; 0: none (every match afresh).
void BM_StrategyCycle(benchmark::State& state) {
  auto config = roost::strategy::loadStrategyConfig(std::string(ROOST_SOURCE_DIR) + "/conf/strategy.xml");
  if (state.range(0) == 0) config.config->hysteresis = roost::strategy::RoleHysteresis::none();
  auto plays = roost::strategy::loadPlayDirectory(config.config->playsDir);
  roost::strategy::TeamStrategy strategy(*config.config, std::move(plays.plays));
  const auto all = scenes(11, 64);
  std::vector<roost::strategy::Situation> situations;
  for (const auto& s : all) {
    roost::strategy::Situation sit;
    sit.mode = roost::protocol::PlayMode::kPlayOn;
    sit.ball = roost::strategy::BallInfo{s.targets[0], {0.5, 0}};
    for (int u = 1; u <= 11; ++u)
      sit.teammates.push_back({u, s.robots[static_cast<std::size_t>(u - 1)], false});
    for (int u = 1; u <= 11; ++u)
      sit.opponents.push_back(s.targets[static_cast<std::size_t>(u - 1)]);
    situations.push_back(sit);
  }
  std::size_t k = 0;
  double t = 0;
  for (auto _ : state) {
    auto& sit = situations[k++ % situations.size()];
    sit.time = t += 0.02;
    benchmark::DoNotOptimize(strategy.step(sit).roles.entries.size());
  }
}
BENCHMARK(BM_StrategyCycle)->Arg(1)->Arg(0);

}  // namespace

BENCHMARK_MAIN();
