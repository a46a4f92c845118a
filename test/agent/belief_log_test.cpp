#include "roost/agent/belief_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "roost/protocol/perception_codec.hpp"

namespace roost::agent {
namespace {

std::vector<std::string> recordedMessages() {
  std::ifstream in(std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/server_to_agent.txt");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line))
    lines.push_back(line);
  return lines;
}

nlohmann::json beliefAfterFirstMessage(protocol::Side side) {
  const auto messages = recordedMessages();
  EXPECT_FALSE(messages.empty());
  protocol::Perception p;
  EXPECT_TRUE(protocol::parsePerception(messages.at(0), p).ok());
  world::WorldModelConfig config;
  config.teamName = "Roost";
  config.unum = 3;
  config.side = side;
  world::WorldModel world(config);
  world.update(p);
  return nlohmann::json::parse(beliefLine(world));
}

// The first recorded message puts a left-side robot near (0, -1.13) facing +y (test_world_model.cpp).
TEST(BeliefLog, LineHoldsTheBeliefInFieldCoordinates) {
  const auto j = beliefAfterFirstMessage(protocol::Side::kLeft);
  EXPECT_DOUBLE_EQ(j["t"].get<double>(), 1294.66);
  EXPECT_EQ(j["unum"], 3);
  EXPECT_EQ(j["team"], "Roost");
  EXPECT_EQ(j["side"], "left");
  ASSERT_TRUE(j["pose"].is_array());
  EXPECT_NEAR(j["pose"][0].get<double>(), 0, 0.15);
  EXPECT_NEAR(j["pose"][1].get<double>(), -1.13, 0.2);
  EXPECT_NEAR(j["pose"][2].get<double>(), 90, 3);
  ASSERT_EQ(j["pose_sd"].size(), 3u);
  for (const auto& sd : j["pose_sd"])
    EXPECT_GT(sd.get<double>(), 0);
  ASSERT_TRUE(j["naive"].is_array());
  EXPECT_NEAR(j["naive"][1].get<double>(), -1.13, 0.3);
  ASSERT_TRUE(j["ball"].is_array());
  EXPECT_EQ(j["ball"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["ball_seen_age"].get<double>(), 0);
  EXPECT_EQ(j["fallen"], false);
}

// Landmark names are global, so the same message puts a right-side agent at the same field place; its world
// model holds that place mirrored (own frame), and the log must undo the mirroring.
TEST(BeliefLog, RightSideIsMirroredBackToFieldCoordinates) {
  const auto left = beliefAfterFirstMessage(protocol::Side::kLeft);
  const auto right = beliefAfterFirstMessage(protocol::Side::kRight);
  EXPECT_EQ(right["side"], "right");
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(right["pose"][i].get<double>(), left["pose"][i].get<double>(), 1e-3) << i;
    EXPECT_NEAR(right["ball"][i].get<double>(), left["ball"][i].get<double>(), 1e-3) << i;
  }
  EXPECT_NEAR(std::remainder(right["pose"][2].get<double>() - left["pose"][2].get<double>(), 360), 0, 0.02);
}

// The players the world model tracks are logged in field coordinates too, whichever side the agent plays.
TEST(BeliefLog, TrackedPlayersAreLoggedInFieldCoordinatesOnEitherSide) {
  const auto messages = recordedMessages();
  std::size_t withPlayer = 0;
  while (withPlayer < messages.size() && messages[withPlayer].find("(P (team") == std::string::npos)
    ++withPlayer;
  ASSERT_LT(withPlayer, messages.size()) << "no recorded message shows a player";
  nlohmann::json lines[2];
  for (int s = 0; s < 2; ++s) {
    world::WorldModelConfig config;
    config.teamName = "Roost";
    config.unum = 3;
    config.side = s == 0 ? protocol::Side::kLeft : protocol::Side::kRight;
    world::WorldModel world(config);
    for (std::size_t i = 0; i <= withPlayer; ++i) {
      protocol::Perception p;
      ASSERT_TRUE(protocol::parsePerception(messages[i], p).ok());
      world.update(p);
    }
    lines[s] = nlohmann::json::parse(beliefLine(world));
  }
  ASSERT_TRUE(lines[0]["players"].is_array());
  ASSERT_FALSE(lines[0]["players"].empty());
  ASSERT_EQ(lines[0]["players"].size(), lines[1]["players"].size());
  for (std::size_t i = 0; i < lines[0]["players"].size(); ++i) {
    const auto& l = lines[0]["players"][i];
    const auto& r = lines[1]["players"][i];
    EXPECT_EQ(l["id"], r["id"]);
    EXPECT_EQ(l["fallen"], r["fallen"]);
    EXPECT_GE(l["age"].get<double>(), 0);
    for (int k = 0; k < 2; ++k) {
      EXPECT_LT(std::abs(l["pos"][k].get<double>()), 16);
      EXPECT_NEAR(l["pos"][k].get<double>(), r["pos"][k].get<double>(), 2e-3) << i << " " << k;
    }
  }
}

TEST(BeliefLog, RightSideOwnFrameIsTheMirrorOfTheLoggedPose) {
  protocol::Perception p;
  ASSERT_TRUE(protocol::parsePerception(recordedMessages().at(0), p).ok());
  world::WorldModelConfig config;
  config.side = protocol::Side::kRight;
  world::WorldModel world(config);
  world.update(p);
  const auto j = nlohmann::json::parse(beliefLine(world));
  EXPECT_NEAR(j["pose"][0].get<double>(), -world.pose().position.x(), 1e-3);
  EXPECT_NEAR(j["pose"][1].get<double>(), -world.pose().position.y(), 1e-3);
  EXPECT_NEAR(std::remainder(j["pose"][2].get<double>() - world.pose().heading * 180 / M_PI - 180, 360), 0,
              0.02);
}

TEST(BeliefLog, BeforeAnyVisionPoseAndBallAreNull) {
  world::WorldModel world;
  const auto j = nlohmann::json::parse(beliefLine(world));
  EXPECT_TRUE(j["pose"].is_null());
  EXPECT_TRUE(j["pose_sd"].is_null());
  EXPECT_TRUE(j["naive"].is_null());
  EXPECT_TRUE(j["ball"].is_null());
  EXPECT_TRUE(j["ball_seen_age"].is_null());
}

TEST(BeliefLog, ActiveBehaviorPathIsLoggedWhenGivenAndLeftOutOtherwise) {
  world::WorldModel world;
  const auto with = nlohmann::json::parse(beliefLine(world, {"attacker", "body", "dribble \"x\""}));
  ASSERT_TRUE(with["behavior"].is_array());
  EXPECT_EQ(with["behavior"], nlohmann::json::array({"attacker", "body", "dribble \"x\""}));
  EXPECT_FALSE(nlohmann::json::parse(beliefLine(world)).contains("behavior"));
}

TEST(BeliefLog, WritesOneParsableLinePerCycle) {
  const auto path = std::filesystem::temp_directory_path() / "roost_belief_log_test.jsonl";
  const auto messages = recordedMessages();
  ASSERT_GE(messages.size(), 10u);
  {
    BeliefLog log(path.string());
    world::WorldModel world;
    protocol::PerceptionParser parser;
    for (std::size_t i = 0; i < 10; ++i) {
      protocol::Perception p;
      ASSERT_TRUE(parser.parse(messages[i], p)) << "message " << i;
      world.update(p);
      log.write(world);
    }
  }
  std::ifstream in(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << "line " << n << ": " << line;
    for (const char* key :
         {"t", "unum", "team", "side", "pose", "pose_sd", "naive", "ball", "ball_seen_age", "fallen"})
      EXPECT_TRUE(j.contains(key)) << "line " << n << " lacks " << key;
    EXPECT_TRUE(j["t"].is_number());
    EXPECT_TRUE(j["fallen"].is_boolean());
  }
  EXPECT_EQ(n, 10);
  std::filesystem::remove(path);
}

TEST(BeliefLog, UnwritablePathIsAnErrorNamingIt) {
  try {
    BeliefLog log("/nonexistent-dir/belief.jsonl");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/belief.jsonl"), std::string::npos);
  }
}

}  // namespace
}  // namespace roost::agent
