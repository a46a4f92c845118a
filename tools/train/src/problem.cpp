#include "roost/train/problem.hpp"

#include <algorithm>

#include "roost/motion/gait_loader.hpp"
#include "roost/sim/rng.hpp"

namespace roost::train {

Problem::Problem(TrainConfig config) : config_(std::move(config)), layout_(config_.genotype) {
  if (config_.init.seedGait.empty()) return;
  const auto seed = motion::loadGaitFile(config_.init.seedGait);
  const auto terms = collapseGait(seed, taskInput(config_.fitness.task));
  seedGenes_ = layout_.fromTerms(terms);
  if (!config_.init.keepOtherJoints) return;
  if (config_.genotype.frequency != GenotypeConfig::Frequency::kFree && !seedGenes_->empty())
    seedBaseFreq_ = (*seedGenes_)[1];
  const auto& joints = config_.genotype.joints;
  for (const auto& jt : terms) {
    if (std::find(joints.begin(), joints.end(), jt.joint) == joints.end()) fixed_.push_back(jt);
  }
}

GaitDescription Problem::describe(const Genes& genes) const {
  GaitDescription d;
  d.name = config_.output.gaitName;
  d.frequency = config_.output.frequency;
  d.input = taskInput(config_.fitness.task);
  d.speed = config_.output.nominalSpeed;
  d.startTime = config_.fitness.startTime;
  d.joints = layout_.expand(genes);
  d.joints.insert(d.joints.end(), fixed_.begin(), fixed_.end());
  // With tied frequencies the kept joints (the seed's sway, ...) follow the evolved base frequency, so they
  // stay in step with the legs instead of beating against them.
  if (seedBaseFreq_ > 0 && genes.size() > 1 && genes[1] > 0) {
    const double ratio = genes[1] / seedBaseFreq_;
    for (auto it = d.joints.end() - static_cast<std::ptrdiff_t>(fixed_.size()); it != d.joints.end(); ++it) {
      for (auto& t : it->terms)
        t.freq *= ratio;
    }
  }
  return d;
}

std::string Problem::gaitText(const Genes& genes, const std::string& comment) const {
  auto d = describe(genes);
  d.comment = comment;
  return gaitXml(d);
}

motion::Gait Problem::gait(const Genes& genes) const {
  return motion::parseGait(gaitText(genes), config_.output.gaitName + ".xml");
}

std::vector<std::uint64_t> Problem::trialSeeds(int generation) const {
  std::vector<std::uint64_t> seeds;
  for (int t = 0; t < config_.fitness.trials; ++t) {
    const auto stream = (static_cast<std::uint64_t>(generation) << 16) + static_cast<std::uint64_t>(t);
    seeds.push_back(sim::Rng::derive(config_.ga.seed ^ 0x7261696e5eedULL, stream));
  }
  return seeds;
}

Evaluation Problem::evaluate(const Genes& genes, int generation) const {
  return evaluateGait(config_.fitness, gait(genes), trialSeeds(generation));
}

}  // namespace roost::train
