#include "roost/server/game_log.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace roost::server {
namespace {

LoggedCycle sampleCycle() {
  LoggedCycle c;
  c.time = 12.34;
  c.gameTime = 2.5;
  c.mode = "PlayOn";
  c.score = {1, 0};
  c.ball = {0.5, -1.25, 0.042};
  LoggedAgent a;
  a.team = "left";
  a.teamName = "Ro\"ost";
  a.unum = 7;
  a.robotType = 2;
  a.pos = {-3.0, 1.0, 0.38};
  a.quat = {1, 0, 0, 0};
  a.jointsDeg = {{"hj1", 10.5}, {"llj4", -0.0001}};
  c.agents.push_back(a);
  c.events.push_back("goal left 7");
  return c;
}

TEST(GameLog, LineIsValidJsonWithTheDocumentedKeys) {
  const auto line = formatLogLine(sampleCycle());
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto j = nlohmann::json::parse(line);
  EXPECT_DOUBLE_EQ(j["t"].get<double>(), 12.34);
  EXPECT_EQ(j["mode"], "PlayOn");
  EXPECT_EQ(j["score"], nlohmann::json::array({1, 0}));
  EXPECT_DOUBLE_EQ(j["ball"][1].get<double>(), -1.25);
  ASSERT_EQ(j["agents"].size(), 1u);
  const auto& a = j["agents"][0];
  EXPECT_EQ(a["team"], "left");
  EXPECT_EQ(a["name"], "Ro\"ost");
  EXPECT_EQ(a["unum"], 7);
  EXPECT_DOUBLE_EQ(a["pos"][2].get<double>(), 0.38);
  EXPECT_EQ(a["quat"].size(), 4u);
  EXPECT_DOUBLE_EQ(a["joints"]["hj1"].get<double>(), 10.5);
  EXPECT_EQ(j["events"][0], "goal left 7");
}

TEST(GameLog, NegativeZeroAndNonFiniteValuesAreNormalised) {
  auto c = sampleCycle();
  c.ball = {-0.00001, NAN, INFINITY};
  const auto line = formatLogLine(c);
  EXPECT_NE(line.find("\"ball\":[0.0000,null,null]"), std::string::npos) << line;
  EXPECT_NE(line.find("\"llj4\":0.00"), std::string::npos) << line;
}

TEST(GameLog, NumbersKeepTheirFixedDecimalsAtAnyMagnitude) {
  auto c = sampleCycle();
  c.ball = {1e30, -123456.789, 0.00005};
  const auto line = formatLogLine(c);
  EXPECT_NE(line.find("\"ball\":[1000000000000000019884624838656.0000,-123456.7890,0.0001]"),
            std::string::npos)
      << line;
  c.ball = {-1e300, 0, 0};
  const auto huge = formatLogLine(c);
  EXPECT_NE(huge.find("\"ball\":[-"
                      "10000000000000000525047602552044202487044685811081591549158541155118024579889081957863"
                      "71375080447864043704443832883878176942523235360430575644792184786706982848387200926575"
                      "80373783023379478809005936895323497079994508111903896764088007465274278014249457925878"
                      "8820056842838115669472196386865459400540160.0000,0.0000,0.0000]"),
            std::string::npos);
}

TEST(GameLog, WritesOneLinePerCycle) {
  const auto path =
      std::filesystem::temp_directory_path() / ("roost_log_" + std::to_string(getpid()) + ".jsonl");
  {
    GameLog log(path.string());
    log.write(sampleCycle());
    log.write(sampleCycle());
  }
  std::ifstream in(path);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    EXPECT_TRUE(nlohmann::json::accept(line)) << line;
    ++lines;
  }
  EXPECT_EQ(lines, 2);
  std::filesystem::remove(path);
}

TEST(GameLog, UnwritablePathIsReported) {
  try {
    GameLog log("/nonexistent-dir/x.jsonl");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.jsonl"), std::string::npos);
  }
}

}  // namespace
}  // namespace roost::server
