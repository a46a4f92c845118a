#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <unistd.h>

#include "roost/train/checkpoint.hpp"

namespace {

using namespace roost::train;

Checkpoint sample() {
  Checkpoint c;
  c.fingerprint = "genes=3 population=2";
  c.next = 4;
  c.population = {{0.1, 1.0 / 3.0, -1e-300}, {std::nextafter(1.0, 2.0), 123456.789, -0.0}};
  c.history = {{0, 1.5, 0.25, -5.0, 1.6, 0.1, 0.5, 42.0, 1.25},
               {1, 2.0 / 3.0, 0.1, -4.5, 0.7, 0.2, 0.25, 40.5, 1.5}};
  c.best = {1, {0.5, 0.25, 0.125}, {2.0 / 3.0, 0.7, 0.2, 0, 21}};
  c.totalSimSeconds = 82.5;
  c.totalWallSeconds = 2.75;
  return c;
}

TEST(Checkpoint, RoundTripIsBitExact) {
  const auto c = sample();
  const auto back = parseCheckpoint(checkpointText(c), "x");
  EXPECT_EQ(back.fingerprint, c.fingerprint);
  EXPECT_EQ(back.next, 4);
  EXPECT_EQ(back.population, c.population);
  ASSERT_EQ(back.history.size(), 2u);
  EXPECT_EQ(back.history[1].best, 2.0 / 3.0);
  EXPECT_EQ(back.history[1].simSeconds, 40.5);
  EXPECT_EQ(back.best.genes, c.best.genes);
  EXPECT_EQ(back.best.evaluation.fitness, 2.0 / 3.0);
  EXPECT_EQ(back.best.generation, 1);
  EXPECT_EQ(back.totalWallSeconds, 2.75);
}

TEST(Checkpoint, NanSurvives) {
  auto c = sample();
  c.history[0].mean = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(parseCheckpoint(checkpointText(c), "x").history[0].mean));
}

TEST(Checkpoint, TruncatedOrForeignTextIsAnErrorNamingTheSource) {
  const auto text = checkpointText(sample());
  for (const std::string& bad : {text.substr(0, text.size() / 2), std::string("{}"), std::string("[1,2]"),
                                 std::string("{\"format\": \"something else\"}")}) {
    try {
      parseCheckpoint(bad, "run/checkpoint.json");
      FAIL() << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("run/checkpoint.json: bad checkpoint: ", 0), 0u) << e.what();
    }
  }
}

TEST(Checkpoint, SaveIsAtomicAndLoads) {
  const auto dir = std::filesystem::temp_directory_path() / ("roost_ckpt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "checkpoint.json";
  saveCheckpoint(path, sample());
  auto c = sample();
  c.next = 5;
  saveCheckpoint(path, c);
  EXPECT_EQ(loadCheckpoint(path).next, 5);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);  // no temporary left behind
  EXPECT_THROW(loadCheckpoint(dir / "missing.json"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
