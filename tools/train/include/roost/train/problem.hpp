#pragma once
// One training problem: the config, the gene layout, and the joints a seed gait contributes unchanged.
// Turns genes into the gait text the agent would load, and evaluates them.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "roost/motion/gait.hpp"
#include "roost/train/config.hpp"
#include "roost/train/fitness.hpp"
#include "roost/train/gait_xml.hpp"
#include "roost/train/genotype.hpp"

namespace roost::train {

class Problem {
 public:
  // Loads the seed gait when the config names one (throws motion::MotionFileError).
  explicit Problem(TrainConfig config);

  const TrainConfig& config() const { return config_; }
  const GeneLayout& layout() const { return layout_; }
  // The seed gait as genes (nullopt without one).
  const std::optional<Genes>& seedGenes() const { return seedGenes_; }

  GaitDescription describe(const Genes& genes) const;
  std::string gaitText(const Genes& genes, const std::string& comment = {}) const;
  motion::Gait gait(const Genes& genes) const;  // gaitText through motion::parseGait

  // The simulator seeds of a generation's trials: the same for every individual of the generation (a fair
  // comparison), new each generation.
  std::vector<std::uint64_t> trialSeeds(int generation) const;
  Evaluation evaluate(const Genes& genes, int generation) const;

 private:
  TrainConfig config_;
  GeneLayout layout_;
  std::optional<Genes> seedGenes_;
  std::vector<JointTerms> fixed_;  // the seed's joints outside the genotype
  double seedBaseFreq_ = 0;        // the seed's first term frequency when frequencies are tied, else 0
};

}  // namespace roost::train
