#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fixtures.hpp"
#include "roost/protocol/decode.hpp"
#include "roost/protocol/json.hpp"
#include "roost/protocol/perception_codec.hpp"

namespace roost::protocol {
namespace {

using nlohmann::json;
using test::readLines;

TEST(PerceptionJson, LongestMessage) {
  const auto lines = readLines("server_to_agent.txt");
  Perception p;
  ASSERT_TRUE(parsePerception(lines[45], p).ok());
  const json j = json::parse(perceptionToJson(p));
  EXPECT_DOUBLE_EQ(j["time"].get<double>(), 1310.16);
  EXPECT_EQ(j["gameState"]["playMode"], "BeforeKickOff");
  EXPECT_EQ(j["gameState"]["scoreLeft"], 0);
  EXPECT_DOUBLE_EQ(j["gameState"]["gameTime"].get<double>(), 0.0);
  EXPECT_FALSE(j["gameState"].contains("unum"));
  EXPECT_EQ(j["gyro"], json::array({-0.03, 0.01, -0.25}));
  EXPECT_DOUBLE_EQ(j["accelerometer"][2].get<double>(), 9.81);
  EXPECT_EQ(j["joints"].size(), 22u);
  EXPECT_DOUBLE_EQ(j["joints"]["hj1"].get<double>(), 29.31);
  EXPECT_DOUBLE_EQ(j["joints"]["llj6"].get<double>(), -0.26);
  EXPECT_EQ(j["footForces"]["rf"]["force"], json::array({-0.23, 0.22, 23.06}));
  EXPECT_EQ(j["footForces"]["lf"]["center"], json::array({0.00, -0.02, -0.01}));
  EXPECT_EQ(j["hear"].size(), 2u);
  EXPECT_EQ(j["hear"][0]["team"], "UTA");
  EXPECT_EQ(j["hear"][0]["self"], false);
  EXPECT_DOUBLE_EQ(j["hear"][0]["direction"].get<double>(), -0.15);
  EXPECT_EQ(j["hear"][0]["message"], "#*l#4h#F5nh#a");
  const json& see = j["see"];
  EXPECT_EQ(see["goalPosts"]["G2R"], json::array({29.00, -40.96, 37.79}));
  EXPECT_EQ(see["flags"].size(), 2u);
  EXPECT_EQ(see["flags"]["F2R"], json::array({30.67, -57.21, 27.25}));
  EXPECT_EQ(see["ball"], json::array({13.96, -37.21, 36.28}));
  EXPECT_EQ(see["players"].size(), 22u);
  EXPECT_EQ(see["players"][0]["team"], "UTB");
  EXPECT_EQ(see["players"][0]["id"], 7);
  EXPECT_EQ(see["players"][0]["parts"]["head"], json::array({22.00, -38.14, 38.28}));
  EXPECT_EQ(see["players"][3]["parts"].size(), 4u);
  EXPECT_EQ(see["lines"].size(), 19u);
  EXPECT_EQ(see["lines"][0][1], json::array({17.18, 8.88, 43.30}));
}

TEST(PerceptionJson, SelfHearAndAbsentParts) {
  Perception p;
  ASSERT_TRUE(parsePerception("(time (now 1.00))(hear UTA 2.00 self hi)", p).ok());
  const json j = json::parse(perceptionToJson(p));
  EXPECT_EQ(j["hear"][0]["self"], true);
  EXPECT_FALSE(j["hear"][0].contains("direction"));
  EXPECT_FALSE(j.contains("see"));
  EXPECT_FALSE(j.contains("joints"));
  EXPECT_FALSE(j.contains("gameState"));
}

TEST(Decode, EveryFixtureLineBecomesOneJsonObject) {
  const auto lines = readLines("server_to_agent.txt");
  std::stringstream in, out, err;
  for (const auto& l : lines)
    in << l << "\n";
  EXPECT_EQ(decodeMessages(in, out, err), 0u);
  EXPECT_EQ(err.str(), "");
  std::size_t n = 0;
  for (std::string line; std::getline(out, line); ++n) {
    const json j = json::parse(line);
    EXPECT_TRUE(j.contains("time"));
    EXPECT_EQ(j["joints"].size(), 22u);
  }
  EXPECT_EQ(n, lines.size());
}

TEST(Decode, BadLinesAreReportedAndTheRestDecoded) {
  std::stringstream in(
      "(time (now 1.00))\r\n"
      "\n"
      "(time (now 2.00)\n"
      "(time (now 3.00))(AgentState (temp 40))\n"
      "(GS (t 1)))\n"
      "(time (now 4.00))");
  std::stringstream out, err;
  EXPECT_EQ(decodeMessages(in, out, err), 2u);
  EXPECT_EQ(err.str(),
            "3:16: error: end of input inside the list opened at byte 0 (missing ')')\n"
            "4:17: warning: unknown perceptor 'AgentState' skipped\n"
            "5:10: error: unexpected ')' without a matching '('\n");
  std::vector<double> times;
  for (std::string line; std::getline(out, line);)
    times.push_back(json::parse(line)["time"].get<double>());
  EXPECT_EQ(times, (std::vector<double>{1.0, 3.0, 4.0}));
}

}  // namespace
}  // namespace roost::protocol
