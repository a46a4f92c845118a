#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "roost/train/config.hpp"

namespace {

using namespace roost::train;
using roost::robot::JointId;

std::string errorOf(const std::string& xml) {
  try {
    parseTrainConfig(xml, "t.xml", ".");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TrainConfig, DefaultsAreTheBatsValues) {
  const auto c = parseTrainConfig("<train/>", "t.xml", ".");
  EXPECT_EQ(c.ga.population, 200);
  EXPECT_EQ(c.ga.tournament, 2);
  EXPECT_EQ(c.genotype.terms, 2);
  EXPECT_EQ(c.genotype.joints, (std::vector<JointId>{JointId::kLLeg3, JointId::kLLeg4, JointId::kLLeg5,
                                                     JointId::kRLeg3, JointId::kRLeg4, JointId::kRLeg5}));
  EXPECT_FALSE(c.genotype.symmetric);
  EXPECT_EQ(c.fitness.task, Task::kForward);
  EXPECT_DOUBLE_EQ(c.fitness.duration, 10);
  EXPECT_TRUE(c.fitness.noise);
  EXPECT_TRUE(c.init.seedGait.empty());
}

TEST(TrainConfig, ShippedFileLoadsAndResolvesTheSeedGait) {
  const auto path = std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "train.xml";
  const auto c = loadTrainConfig(path);
  EXPECT_EQ(c.ga.population, 200);
  EXPECT_TRUE(std::filesystem::exists(c.init.seedGait)) << c.init.seedGait;
  EXPECT_EQ(c.init.seedGait.filename(), "omni.xml");
}

TEST(TrainConfig, ReadsEverySection) {
  const auto c = parseTrainConfig(R"(<train>
    <ga seed="9" population="10" generations="3" tournament="3" elitism="2" crossover="0.5"
        mutation_rate="0.2" mutation_sigma="0.1"/>
    <genotype joints="llj3 rlj3" terms="3" symmetric="true" freq_min="1" freq_max="3" frequency="harmonic"/>
    <init gait="gaits/omni.xml" sigma="0.01" keep_other_joints="false"/>
    <fitness task="curve" duration="4" trials="3" noise="false" radius="1.5" gain="10"/>
    <output gait_name="fast" speed="1.2"/>
  </train>)",
                                  "t.xml", "/base");
  EXPECT_EQ(c.ga.seed, 9u);
  EXPECT_EQ(c.ga.elitism, 2);
  EXPECT_DOUBLE_EQ(c.ga.crossoverRate, 0.5);
  EXPECT_EQ(c.genotype.terms, 3);
  EXPECT_TRUE(c.genotype.symmetric);
  EXPECT_EQ(c.genotype.frequency, GenotypeConfig::Frequency::kHarmonic);
  EXPECT_EQ(c.init.seedGait, std::filesystem::path("/base/gaits/omni.xml"));
  EXPECT_FALSE(c.init.keepOtherJoints);
  EXPECT_EQ(c.fitness.task, Task::kCurve);
  EXPECT_FALSE(c.fitness.noise);
  EXPECT_DOUBLE_EQ(c.fitness.gain, 10);
  EXPECT_EQ(c.output.gaitName, "fast");
}

TEST(TrainConfig, ErrorsNameFileAndLine) {
  EXPECT_EQ(errorOf("<train>\n  <ga population=\"nan\"/>\n</train>"),
            "t.xml:2: <ga>: 'population' expects a finite number, got \"nan\"");
  EXPECT_EQ(errorOf("<train>\n\n  <ga population=\"1\"/>\n</train>"),
            "t.xml:3: <ga>: 'population' = 1 is outside [2, 100000]");
  EXPECT_EQ(errorOf("<train>\n<ga popul=\"4\"/></train>"),
            "t.xml:2: <ga>: unknown attribute 'popul' (allowed: seed, population, generations, tournament, "
            "elitism, crossover, mutation_rate, mutation_sigma)");
  EXPECT_EQ(errorOf("<train>\n<gaa/></train>"), "t.xml:2: unknown element <gaa> in <train>");
  EXPECT_EQ(errorOf("<train>\n<genotype joints=\"llj3 knee\"/></train>"), "t.xml:2: unknown joint 'knee'");
  EXPECT_EQ(errorOf("<train>\n<genotype joints=\"llj3 rlj4\" symmetric=\"true\"/></train>"),
            "t.xml:2: symmetric: joint 'llj3' needs its mirror 'rlj3' in the list");
  EXPECT_EQ(errorOf("<train><fitness task=\"dance\"/></train>"),
            "t.xml:1: task must be forward, sideways, turning, curve or kick, got 'dance'");
  EXPECT_EQ(errorOf("<train><ga population=\"4\" elitism=\"4\"/></train>"),
            "t.xml:1: elitism must be smaller than the population");
  EXPECT_EQ(errorOf("<train><ga population=\"2.5\"/></train>"),
            "t.xml:1: attribute 'population' must be a whole number");
  EXPECT_EQ(errorOf("<train>\n<ga/>\n<ga/></train>"), "t.xml:3: <ga> appears twice");
  EXPECT_EQ(errorOf("<other/>"), "t.xml:1: root element must be <train>, got <other>");
  EXPECT_EQ(errorOf("<train>oops</train>"), "t.xml:1: unexpected text in <train>");
  const auto malformed = errorOf("<train>\n<ga\n");
  EXPECT_EQ(malformed.rfind("t.xml:", 0), 0u) << malformed;
  EXPECT_NE(malformed.find("XML:"), std::string::npos) << malformed;
}

TEST(TrainConfig, MissingFileIsAnError) {
  try {
    loadTrainConfig("/nonexistent/train.xml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/train.xml:0: cannot open the file");
  }
}

}  // namespace
