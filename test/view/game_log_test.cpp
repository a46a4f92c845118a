#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "roost/view/game_log.hpp"

namespace roost::view {
namespace {

const std::string kLine =
    R"({"t":12.34,"game_time":2.50,"mode":"PlayOn","score":[1,0],"ball":[1.5000,-2.2500,0.0420],)"
    R"("agents":[{"team":"left","name":"Roost","unum":1,"type":0,"pos":[-14.0012,0.0301,0.3611],)"
    R"("quat":[0.67308,0.00006,-0.00006,-0.73957],"fallen":false},)"
    R"({"team":"right","name":"RoostB","unum":7,"type":2,"pos":[3.0,4.0,0.1],"quat":[1,0,0,0],"fallen":true}],)"
    R"("events":["join left 1 Roost type 0"]})";

TEST(GameLog, ParsesACycle) {
  const Cycle c = parseCycle(kLine, "game.jsonl", 1);
  EXPECT_DOUBLE_EQ(c.t, 12.34);
  EXPECT_DOUBLE_EQ(c.gameTime, 2.5);
  EXPECT_EQ(c.mode, "PlayOn");
  EXPECT_EQ(c.scoreLeft, 1);
  EXPECT_EQ(c.scoreRight, 0);
  EXPECT_DOUBLE_EQ(c.ball[0], 1.5);
  EXPECT_DOUBLE_EQ(c.ball[1], -2.25);
  ASSERT_EQ(c.robots.size(), 2u);
  EXPECT_EQ(c.robots[0].side, "left");
  EXPECT_EQ(c.robots[0].team, "Roost");
  EXPECT_EQ(c.robots[0].unum, 1);
  EXPECT_DOUBLE_EQ(c.robots[0].x, -14.0012);
  EXPECT_FALSE(c.robots[0].fallen);
  EXPECT_EQ(c.robots[1].type, 2);
  EXPECT_TRUE(c.robots[1].fallen);
  ASSERT_EQ(c.events.size(), 1u);
  EXPECT_EQ(c.events[0], "join left 1 Roost type 0");
}

TEST(GameLog, HeadingFromTheTorsoQuaternion) {
  // Upright and facing +x is a yaw of -90 deg about z (docs/game-log.md).
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(headingFromQuat(s, 0, 0, -s), 0, 1e-9);
  // Identity: the body's y axis (forward) is the field's +y.
  EXPECT_NEAR(headingFromQuat(1, 0, 0, 0), 90, 1e-9);
  // Yaw of +90 deg: facing -x.
  EXPECT_NEAR(std::abs(headingFromQuat(s, 0, 0, s)), 180, 1e-9);
  // The example of docs/game-log.md faces roughly +x.
  EXPECT_NEAR(headingFromQuat(0.67308, 0.00006, -0.00006, -0.73957), 0, 6);
}

TEST(GameLog, NullBallIsNaN) {
  std::string line = kLine;
  line.replace(line.find("[1.5000,-2.2500,0.0420]"), 23, "[null,null,null]");
  const Cycle c = parseCycle(line, "game.jsonl", 1);
  EXPECT_TRUE(std::isnan(c.ball[0]));
}

void expectError(const std::string& line, const std::string& fragment) {
  try {
    parseCycle(line, "game.jsonl", 42);
    FAIL() << "no error for " << line;
  } catch (const LogError& e) {
    EXPECT_EQ(e.line(), 42u);
    EXPECT_EQ(e.source(), "game.jsonl");
    EXPECT_NE(std::string(e.what()).find("game.jsonl:42: "), std::string::npos) << e.what();
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
  }
}

TEST(GameLog, BadLinesNameTheProblem) {
  expectError("{\"t\":1", "not valid JSON");
  expectError("[1,2]", "not a JSON object");
  expectError(R"({"game_time":0,"mode":"PlayOn","score":[0,0],"ball":[0,0,0],"agents":[]})", "'t'");
  expectError(R"({"t":null,"game_time":0,"mode":"PlayOn","score":[0,0],"ball":[0,0,0],"agents":[]})",
              "'t' is null");
  expectError(R"({"t":1,"game_time":0,"mode":3,"score":[0,0],"ball":[0,0,0],"agents":[]})", "'mode'");
  expectError(R"({"t":1,"game_time":0,"mode":"PlayOn","score":[0],"ball":[0,0,0],"agents":[]})", "'score'");
  expectError(R"({"t":1,"game_time":0,"mode":"PlayOn","score":[0,0],"ball":[0,0],"agents":[]})", "'ball'");
  expectError(R"({"t":1,"game_time":0,"mode":"PlayOn","score":[0,0],"ball":[0,0,0],"agents":{}})",
              "'agents'");
  expectError(R"({"t":1,"game_time":0,"mode":"PlayOn","score":[0,0],"ball":[0,0,0],)"
              R"("agents":[{"team":"middle","unum":1,"pos":[0,0,0],"quat":[1,0,0,0]}]})",
              "'team'");
  expectError(R"({"t":1,"game_time":0,"mode":"PlayOn","score":[0,0],"ball":[0,0,0],)"
              R"("agents":[{"team":"left","unum":1,"pos":[0,"x",0],"quat":[1,0,0,0]}]})",
              "'pos'");
  expectError(R"({"t":1,"game_time":0,"mode":"PlayOn","score":[0,0],"ball":[0,0,0],)"
              R"("agents":[{"team":"left","unum":1000,"pos":[0,0,0],"quat":[1,0,0,0]}]})",
              "out of range");
}

TEST(GameLog, ReadsLinesAndSkipsBlankOnes) {
  std::istringstream in(kLine + "\n\n" + kLine + "\n");
  int n = 0;
  const ReadResult r = readGameLog(in, "game.jsonl", [&](const Cycle&) { ++n; });
  EXPECT_EQ(n, 2);
  EXPECT_EQ(r.cycles, 2u);
  EXPECT_FALSE(r.error);
}

TEST(GameLog, ATruncatedLastLineIsReportedWithItsNumber) {
  std::istringstream in(kLine + "\n" + kLine + "\n" + kLine.substr(0, 100));
  int n = 0;
  const ReadResult r = readGameLog(in, "game.jsonl", [&](const Cycle&) { ++n; });
  EXPECT_EQ(n, 2);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->line(), 3u);
  EXPECT_NE(r.error->message().find("truncated"), std::string::npos) << r.error->what();
}

TEST(GameLog, ABrokenLineInTheMiddleStopsTheReading) {
  std::istringstream in(kLine + "\n{\"t\": oops}\n" + kLine + "\n");
  int n = 0;
  const ReadResult r = readGameLog(in, "game.jsonl", [&](const Cycle&) { ++n; });
  EXPECT_EQ(n, 1);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->line(), 2u);
  EXPECT_EQ(r.error->message().find("truncated"), std::string::npos);
  EXPECT_NE(r.error->message().find("not valid JSON"), std::string::npos);
}

TEST(GameLog, AnEmptyLogIsAnError) {
  std::istringstream in("\n\n");
  const ReadResult r = readGameLog(in, "empty.jsonl", [](const Cycle&) {});
  ASSERT_TRUE(r.error);
  EXPECT_NE(r.error->message().find("no cycles"), std::string::npos);
}

TEST(GameLog, TheRecordedFixtureReadsWhole) {
  std::ifstream in(ROOST_SOURCE_DIR "/test/view/data/goal.jsonl");
  ASSERT_TRUE(in);
  std::size_t robots = 0;
  bool sawGoal = false;
  const ReadResult r = readGameLog(in, "goal.jsonl", [&](const Cycle& c) {
    robots = std::max(robots, c.robots.size());
    sawGoal = sawGoal || c.mode == "Goal_Left";
  });
  EXPECT_FALSE(r.error) << r.error->what();
  EXPECT_GT(r.cycles, 100u);
  EXPECT_GE(robots, 2u);
  EXPECT_TRUE(sawGoal);
}

}  // namespace
}  // namespace roost::view
