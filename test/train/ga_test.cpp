#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "roost/train/ga.hpp"

namespace {

using namespace roost::train;

GeneLayout layout() {
  return GeneLayout(defaultTrainConfig().genotype);
}

TEST(Selection, TournamentOfTwoPicksTheBetterOfTwoDraws) {
  // Fitness equal to the index: with size 2 the winner is the larger of two uniform draws, so index i wins
  // with probability (2 i + 1) / n^2.
  const int n = 10;
  std::vector<double> fitness(n);
  std::iota(fitness.begin(), fitness.end(), 0.0);
  std::vector<int> wins(n, 0);
  roost::sim::Rng rng(1);
  const int draws = 200000;
  for (int k = 0; k < draws; ++k)
    ++wins[tournament(fitness, 2, rng)];
  for (int i = 0; i < n; ++i) {
    const double expected = (2.0 * i + 1) / (n * n);
    EXPECT_NEAR(static_cast<double>(wins[i]) / draws, expected, 0.005) << i;
  }
}

TEST(Selection, SizeOneIsUniformAndNanLoses) {
  std::vector<double> fitness{std::nan(""), 1.0};
  roost::sim::Rng rng(2);
  int second = 0;
  for (int k = 0; k < 10000; ++k)
    second += tournament(fitness, 1, rng) == 1 ? 1 : 0;
  EXPECT_NEAR(second / 10000.0, 0.5, 0.02);
  for (int k = 0; k < 1000; ++k) {
    // Size 2: NaN only wins when it is drawn twice.
    const auto w = tournament(fitness, 2, rng);
    (void)w;
  }
  EXPECT_EQ(ranking({std::nan(""), 3, 5, 3}), (std::vector<std::size_t>{2, 1, 3, 0}));
}

TEST(Mutation, RateZeroChangesNothingRateOneStepsWithSigma) {
  const auto l = layout();
  roost::sim::Rng rng(4);
  auto g = l.random(rng);
  auto same = g;
  mutate(same, l, 0.0, 0.05, rng);
  EXPECT_EQ(same, g);

  // The offsets of llj3's first term: range 62.5 deg, sigma 0.01 -> steps of 0.625 deg, far from the
  // bounds at the middle of the range.
  const std::size_t c = 3;
  double sum = 0, sumSq = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    Genes x = g;
    x[c] = (l.genes()[c].lo + l.genes()[c].hi) / 2;
    const double before = x[c];
    mutate(x, l, 1.0, 0.01, rng);
    EXPECT_TRUE(l.inBounds(x));
    sum += x[c] - before;
    sumSq += (x[c] - before) * (x[c] - before);
  }
  const double range = l.genes()[c].hi - l.genes()[c].lo;
  EXPECT_NEAR(sum / n, 0, 0.02);
  EXPECT_NEAR(std::sqrt(sumSq / n), 0.01 * range, 0.01 * range * 0.03);
}

TEST(Mutation, RatePerGene) {
  const auto l = layout();
  roost::sim::Rng rng(6);
  int changed = 0, total = 0;
  for (int k = 0; k < 500; ++k) {
    auto g = l.random(rng);
    // Amplitudes small so the speed repair never rescales them.
    for (std::size_t i = 0; i < g.size(); i += 4)
      g[i] = 1;
    const auto before = g;
    mutate(g, l, 0.1, 1e-4, rng);
    for (std::size_t i = 0; i < g.size(); ++i) {
      changed += g[i] != before[i] ? 1 : 0;
      ++total;
    }
  }
  EXPECT_NEAR(static_cast<double>(changed) / total, 0.1, 0.01);
}

TEST(Crossover, EveryGeneFromOneParent) {
  Genes a(48, 1.0), b(48, 2.0);
  roost::sim::Rng rng(7);
  const auto c = crossover(a, b, rng);
  int fromA = 0;
  for (double v : c) {
    EXPECT_TRUE(v == 1.0 || v == 2.0);
    fromA += v == 1.0 ? 1 : 0;
  }
  EXPECT_GT(fromA, 10);
  EXPECT_LT(fromA, 38);
}

TEST(Generations, ElitesSurviveAndChildrenAreDeterministic) {
  const auto l = layout();
  GaConfig ga;
  ga.population = 12;
  ga.elitism = 2;
  ga.crossoverRate = 0.5;
  const auto pop = initialPopulation(ga, l, std::nullopt, 0.05);
  ASSERT_EQ(pop.size(), 12u);
  std::vector<double> fitness(12);
  for (std::size_t i = 0; i < 12; ++i)
    fitness[i] = static_cast<double>((i * 7) % 12);  // best: i = 5 (11), then 10 (10)
  const auto next = nextGeneration(pop, fitness, ga, l, 1);
  ASSERT_EQ(next.size(), 12u);
  EXPECT_EQ(next[0], pop[5]);
  EXPECT_EQ(next[1], pop[10]);
  for (const auto& g : next)
    EXPECT_TRUE(l.inBounds(g));
  EXPECT_EQ(nextGeneration(pop, fitness, ga, l, 1), next);
  EXPECT_NE(nextGeneration(pop, fitness, ga, l, 2), next);
}

TEST(Generations, SeededStartKeepsTheSeedFirst) {
  const auto l = layout();
  GaConfig ga;
  ga.population = 5;
  roost::sim::Rng rng(9);
  const auto seed = l.random(rng);
  const auto pop = initialPopulation(ga, l, seed, 0.02);
  EXPECT_EQ(pop[0], seed);
  for (std::size_t i = 1; i < pop.size(); ++i) {
    EXPECT_NE(pop[i], seed);
    EXPECT_TRUE(l.inBounds(pop[i]));
  }
}

}  // namespace
