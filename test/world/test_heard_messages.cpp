// The world model keeps what our team said (decoded, with the time heard): the strategy's board and the
// skills read team talk from the world, never from the Perception.
#include <gtest/gtest.h>

#include "roost/world/world_model.hpp"

namespace roost::world {
namespace {

protocol::HeardMessage heard(const std::string& team, double t, const std::string& message,
                             bool self = false) {
  protocol::HeardMessage h;
  h.team = team;
  h.time = t;
  h.self = self;
  h.directionDeg = self ? 0 : 30;
  h.message = message;
  return h;
}

TeamMessage said(int unum, double x, double y) {
  TeamMessage m;
  m.unum = unum;
  m.pose = Pose2{{x, y}, 0.5};
  m.poseSigma = 0.1;
  TeamMessage::Ball b;
  b.position = {x + 1, y};
  m.ball = b;
  return m;
}

WorldModel ourWorld() {
  WorldModelConfig config;
  config.teamName = "Roost";
  config.unum = 4;
  return WorldModel(config);
}

TEST(HeardMessages, OurTeamsMessagesOfTheCycleWithTheTimeHeard) {
  WorldModel world = ourWorld();
  protocol::Perception p;
  p.time = 12.34;
  p.heard.push_back(heard("Roost", 12.32, encodeTeamMessage(said(7, -3, 2))));
  p.heard.push_back(heard("Other", 12.32, encodeTeamMessage(said(9, 5, 5))));  // not ours to decode
  p.heard.push_back(heard("Roost", 12.32, encodeTeamMessage(said(4, -1, -1)), true));
  world.update(p);

  const auto& messages = world.teamMessages();
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0].message.unum, 7);
  EXPECT_FALSE(messages[0].self);
  EXPECT_DOUBLE_EQ(messages[0].time, 12.34);  // the server time of the cycle it was heard in
  EXPECT_NEAR(messages[0].message.pose.position.x(), -3, 0.01);
  ASSERT_TRUE(messages[0].message.ball);
  EXPECT_NEAR(messages[0].message.ball->position.x(), -2, 0.01);
  EXPECT_EQ(messages[1].message.unum, 4);
  EXPECT_TRUE(messages[1].self);

  ASSERT_NE(world.lastHeardFrom(7), nullptr);
  EXPECT_DOUBLE_EQ(world.lastHeardFrom(7)->time, 12.34);
  EXPECT_EQ(world.lastHeardFrom(4), nullptr);  // our own words are not a teammate's
  EXPECT_EQ(world.lastHeardFrom(9), nullptr);
  EXPECT_EQ(world.lastHeardFrom(0), nullptr);
  EXPECT_EQ(world.lastHeardFrom(99), nullptr);
}

TEST(HeardMessages, OnlyTheLatestCycleIsInTeamMessagesButTheLastWordStays) {
  WorldModel world = ourWorld();
  protocol::Perception p;
  p.time = 1.0;
  p.heard.push_back(heard("Roost", 0.98, encodeTeamMessage(said(2, -10, 0))));
  world.update(p);
  ASSERT_EQ(world.teamMessages().size(), 1u);

  protocol::Perception next;
  next.time = 1.02;
  world.update(next);
  EXPECT_TRUE(world.teamMessages().empty());
  ASSERT_NE(world.lastHeardFrom(2), nullptr);
  EXPECT_DOUBLE_EQ(world.lastHeardFrom(2)->time, 1.0);

  protocol::Perception later;
  later.time = 1.04;
  later.heard.push_back(heard("Roost", 1.02, encodeTeamMessage(said(2, -9, 1))));
  world.update(later);
  EXPECT_DOUBLE_EQ(world.lastHeardFrom(2)->time, 1.04);
  EXPECT_NEAR(world.lastHeardFrom(2)->message.pose.position.x(), -9, 0.01);
}

TEST(HeardMessages, GarbageIsRejectedNamingTheSpeakerAndKeptOut) {
  WorldModel world = ourWorld();
  protocol::Perception p;
  p.time = 2.0;
  std::string truncated = encodeTeamMessage(said(3, 0, 0));
  truncated.resize(9);
  p.heard.push_back(heard("Roost", 1.98, truncated));
  p.heard.push_back(heard("Roost", 1.98, "0123456789abcdef"));
  p.heard.push_back(heard("Roost", 1.98, "x", true));  // our own, in some other encoding: left out silently
  const auto& report = world.update(p);
  EXPECT_TRUE(world.teamMessages().empty());
  ASSERT_EQ(report.rejected.size(), 2u);
  for (const auto& line : report.rejected)
    EXPECT_EQ(line.rfind("hear Roost ", 0), 0u) << line;
  EXPECT_EQ(world.lastHeardFrom(3), nullptr);
}

}  // namespace
}  // namespace roost::world
