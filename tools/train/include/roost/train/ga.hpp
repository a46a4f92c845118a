#pragma once
// The genetic operators. Every child of generation g draws from its own random stream,
// Rng::derive(seed, g << 32 | child), so a generation depends only on the previous one and its fitness,
// never on how many workers evaluated it or on a restart from a checkpoint.

#include <cstdint>
#include <optional>
#include <vector>

#include "roost/sim/rng.hpp"
#include "roost/train/config.hpp"
#include "roost/train/genotype.hpp"

namespace roost::train {

// The index of the fittest of `size` individuals drawn uniformly (with replacement); ties go to the
// lower index. NaN fitness loses to any number.
std::size_t tournament(const std::vector<double>& fitness, int size, sim::Rng& rng);

// Each gene with probability `rate`: += N(0, sigma * (hi - lo)); then repaired into the bounds.
void mutate(Genes& genes, const GeneLayout& layout, double rate, double sigma, sim::Rng& rng);

// Uniform crossover: each gene from `a` or `b` with probability 1/2.
Genes crossover(const Genes& a, const Genes& b, sim::Rng& rng);

// Indices sorted by fitness, best first (NaN last, ties by index).
std::vector<std::size_t> ranking(const std::vector<double>& fitness);

std::uint64_t childStream(std::uint64_t seed, int generation, std::size_t child);

// Generation 0: uniform random, or (with a seed) the seed itself then mutated copies of it.
std::vector<Genes> initialPopulation(const GaConfig& ga, const GeneLayout& layout,
                                     const std::optional<Genes>& seed, double seedSigma);

// Generation `generation` from the evaluated previous one: the `elitism` best unchanged, the others by
// tournament selection, crossover with probability crossoverRate, and mutation.
std::vector<Genes> nextGeneration(const std::vector<Genes>& population, const std::vector<double>& fitness,
                                  const GaConfig& ga, const GeneLayout& layout, int generation);

}  // namespace roost::train
