// Tiny runs in the in-process simulation (short trials): resume after a "kill" continues exactly as the
// uninterrupted run, and the number of worker processes does not change the result.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "roost/motion/gait_loader.hpp"
#include "roost/train/trainer.hpp"

namespace {

using namespace roost::train;

TrainConfig tiny() {
  auto c = defaultTrainConfig();
  c.ga.population = 4;
  c.ga.generations = 3;
  c.ga.elitism = 1;
  c.ga.crossoverRate = 0.5;
  c.fitness.trials = 1;
  c.fitness.duration = 0.6;
  c.fitness.settle = 0.2;
  c.init.seedGait = std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "gaits" / "omni.xml";
  c.output.gaitName = "tiny";
  return c;
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("roost_train_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

RunResult run(const Problem& p, const std::filesystem::path& dir, unsigned workers, int stopAfter = 0,
              bool resume = false) {
  Cluster local;
  RunOptions o;
  o.outDir = dir;
  o.threads = workers;
  o.stopAfter = stopAfter;
  o.resume = resume;
  return runTraining(p, o, local);
}

TEST(Fitness, SeedGaitWalksForwardAndAFallIsPenalised) {
  auto c = tiny();
  c.fitness.duration = 3;
  const Problem p(c);
  ASSERT_TRUE(p.seedGenes());
  const auto gait = p.gait(*p.seedGenes());
  const auto walk = runTrial(c.fitness, gait, 1);
  EXPECT_FALSE(walk.fell);
  EXPECT_GT(walk.progress, 0.3);  // the hand gait walks about 0.3 m/s
  EXPECT_NEAR(walk.simSeconds, 3.2, 1e-9);
  EXPECT_DOUBLE_EQ(walk.fitness, walk.progress - c.fitness.driftCost * walk.drift);

  c.fitness.fallHeight = 1.0;  // the torso is always below 1 m: a "fall" in the first cycle
  const auto fall = runTrial(c.fitness, gait, 1);
  EXPECT_TRUE(fall.fell);
  EXPECT_NEAR(fall.simSeconds, 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(fall.fitness, fall.progress - c.fitness.driftCost * fall.drift - c.fitness.fallPenalty);

  // Same seed, same result; the trial does not depend on anything else.
  EXPECT_EQ(runTrial(tiny().fitness, gait, 7).progress, runTrial(tiny().fitness, gait, 7).progress);
}

double keptFrequency(const Problem& p, const Genes& genes, roost::robot::JointId id) {
  for (const auto& jt : p.describe(genes).joints) {
    if (jt.joint == id) return jt.terms.front().freq;
  }
  return -1;
}

TEST(Problem, KeptJointsFollowTheEvolvedBaseFrequencyWhenFrequenciesAreTied) {
  using roost::robot::JointId;
  auto c = tiny();
  c.genotype.freqMax = 8;
  c.genotype.frequency = GenotypeConfig::Frequency::kHarmonic;
  const Problem tied(c);
  auto genes = *tied.seedGenes();
  EXPECT_DOUBLE_EQ(genes[1], 2.3);                                     // omni's step frequency
  EXPECT_DOUBLE_EQ(keptFrequency(tied, genes, JointId::kLLeg2), 2.3);  // the seed: the hip roll sway as it is
  genes[1] = 2.3 * 1.5;
  tied.layout().repair(genes);
  EXPECT_DOUBLE_EQ(keptFrequency(tied, genes, JointId::kLLeg2), 2.3 * 1.5);
  EXPECT_DOUBLE_EQ(keptFrequency(tied, genes, JointId::kRLeg6), 2.3 * 1.5);
  EXPECT_NO_THROW(tied.gait(genes));  // and the agent's loader takes it

  c.genotype.frequency = GenotypeConfig::Frequency::kFree;  // free frequencies: nothing to follow
  const Problem free(c);
  EXPECT_DOUBLE_EQ(keptFrequency(free, genes, JointId::kLLeg2), 2.3);
}

TEST(Problem, Session3RunSettingsLoadAndTheShippedGaitWalksFast) {
  const std::filesystem::path repo(ROOST_SOURCE_DIR);
  const Problem p(loadTrainConfig(repo / "docs" / "train" / "bats_fast_run.xml"));
  EXPECT_EQ(p.layout().size(), 40u);  // 5 left joints x 2 terms x 4, the right leg mirrored
  ASSERT_TRUE(p.seedGenes());
  EXPECT_TRUE(p.layout().inBounds(*p.seedGenes()));

  const auto gait = roost::motion::loadGaitFile(repo / "conf" / "gaits" / "bats_fast.xml");
  EXPECT_EQ(gait.name, "bats_fast");
  auto c = p.config().fitness;
  c.duration = 3;
  const auto walk = runTrial(c, gait, 1);
  EXPECT_FALSE(walk.fell);
  EXPECT_GT(walk.progress, 1.8);  // about 0.99 m/s after the 0.5 s ramp
}

TEST(Trainer, ResumeContinuesExactlyAsTheUninterruptedRun) {
  const Problem p(tiny());
  const auto whole = scratch("whole");
  const auto full = run(p, whole, 1);
  EXPECT_EQ(full.state.next, 3);
  ASSERT_EQ(full.state.history.size(), 3u);

  const auto killed = scratch("killed");
  const auto first = run(p, killed, 1, /*stopAfter=*/1);
  EXPECT_EQ(first.state.next, 1);
  EXPECT_EQ(loadCheckpoint(killed / "checkpoint.json").next, 1);
  const auto resumed = run(p, killed, 1, 0, /*resume=*/true);
  EXPECT_EQ(resumed.generationsRun, 2);
  EXPECT_EQ(resumed.state.population, full.state.population);
  EXPECT_EQ(resumed.state.best.genes, full.state.best.genes);
  for (std::size_t g = 0; g < 3; ++g) {
    EXPECT_EQ(resumed.state.history[g].best, full.state.history[g].best);
    EXPECT_EQ(resumed.state.history[g].mean, full.state.history[g].mean);
  }
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(killed);
}

TEST(Trainer, WorkerCountDoesNotChangeTheResult) {
  const Problem p(tiny());
  const auto a = scratch("one");
  const auto b = scratch("three");
  const auto one = run(p, a, 1);
  const auto three = run(p, b, 3);
  EXPECT_EQ(one.state.population, three.state.population);
  EXPECT_EQ(one.state.best.evaluation.fitness, three.state.best.evaluation.fitness);
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(Trainer, ResumeWithOtherSettingsIsRefused) {
  const auto dir = scratch("other");
  run(Problem(tiny()), dir, 1, 1);
  auto other = tiny();
  other.ga.population = 6;
  EXPECT_THROW(run(Problem(other), dir, 1, 0, true), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(Trainer, OutputsAreWrittenEveryGeneration) {
  const auto dir = scratch("outputs");
  run(Problem(tiny()), dir, 2);
  const auto csv = readFile(dir / "generations.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header + 3 generations
  EXPECT_EQ(csv.rfind("generation,best,mean,", 0), 0u);
  const auto svg = readFile(dir / "fitness.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("polyline"), std::string::npos);
  // The best gait is a conf/gaits file the motion module loads unchanged.
  const auto gait = roost::motion::loadGaitFile(dir / "tiny.xml");
  EXPECT_EQ(gait.name, "tiny");
  std::filesystem::remove_all(dir);
}

}  // namespace
