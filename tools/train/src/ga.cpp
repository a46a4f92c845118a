#include "roost/train/ga.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace roost::train {

namespace {

bool better(double a, double b) {
  if (std::isnan(b)) return !std::isnan(a);
  return a > b;
}

std::size_t pick(std::size_t n, sim::Rng& rng) {
  return std::min(n - 1, static_cast<std::size_t>(rng.uniform01() * static_cast<double>(n)));
}

}  // namespace

std::size_t tournament(const std::vector<double>& fitness, int size, sim::Rng& rng) {
  std::size_t best = pick(fitness.size(), rng);
  for (int i = 1; i < size; ++i) {
    const std::size_t c = pick(fitness.size(), rng);
    if (better(fitness[c], fitness[best]) || (fitness[c] == fitness[best] && c < best)) best = c;
  }
  return best;
}

void mutate(Genes& genes, const GeneLayout& layout, double rate, double sigma, sim::Rng& rng) {
  const auto& specs = layout.genes();
  for (std::size_t i = 0; i < genes.size() && i < specs.size(); ++i) {
    // Both draws are made for every gene, so a gene's stream position does not depend on earlier outcomes.
    const double u = rng.uniform01();
    const double step = rng.normal(0, sigma * (specs[i].hi - specs[i].lo));
    if (u < rate) genes[i] += step;
  }
  layout.repair(genes);
}

Genes crossover(const Genes& a, const Genes& b, sim::Rng& rng) {
  Genes c(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    c[i] = rng.uniform01() < 0.5 ? a[i] : b[i];
  return c;
}

std::vector<std::size_t> ranking(const std::vector<double>& fitness) {
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return better(fitness[a], fitness[b]); });
  return order;
}

std::uint64_t childStream(std::uint64_t seed, int generation, std::size_t child) {
  return sim::Rng::derive(seed, (static_cast<std::uint64_t>(generation) << 32) | child);
}

std::vector<Genes> initialPopulation(const GaConfig& ga, const GeneLayout& layout,
                                     const std::optional<Genes>& seed, double seedSigma) {
  std::vector<Genes> pop;
  for (std::size_t i = 0; i < static_cast<std::size_t>(ga.population); ++i) {
    sim::Rng rng(childStream(ga.seed, 0, i));
    if (!seed) {
      pop.push_back(layout.random(rng));
      continue;
    }
    Genes g = *seed;
    if (i > 0) mutate(g, layout, 1.0, seedSigma, rng);
    layout.repair(g);
    pop.push_back(std::move(g));
  }
  return pop;
}

std::vector<Genes> nextGeneration(const std::vector<Genes>& population, const std::vector<double>& fitness,
                                  const GaConfig& ga, const GeneLayout& layout, int generation) {
  std::vector<Genes> next;
  const auto order = ranking(fitness);
  const auto elites = std::min(static_cast<std::size_t>(ga.elitism), population.size());
  for (std::size_t i = 0; i < elites; ++i)
    next.push_back(population[order[i]]);
  for (std::size_t i = next.size(); i < static_cast<std::size_t>(ga.population); ++i) {
    sim::Rng rng(childStream(ga.seed, generation, i));
    Genes child = population[tournament(fitness, ga.tournament, rng)];
    const double u = rng.uniform01();
    const auto other = tournament(fitness, ga.tournament, rng);
    if (u < ga.crossoverRate) child = crossover(child, population[other], rng);
    mutate(child, layout, ga.mutationRate, ga.mutationSigma, rng);
    next.push_back(std::move(child));
  }
  return next;
}

}  // namespace roost::train
