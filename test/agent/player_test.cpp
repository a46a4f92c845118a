#include "roost/agent/player.hpp"

#include "../common/recorded_messages.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <vector>

#include "roost/motion/posture.hpp"
#include "roost/protocol/action_codec.hpp"

namespace roost::agent {
namespace {

std::vector<std::string> recordedServerMessages() {
  return roost::test::recordedLines("server_to_agent.txt");
}

protocol::Action parse(const std::string& text) {
  protocol::Action action;
  const auto report = protocol::parseAction(text, action);
  EXPECT_TRUE(report.ok()) << text;
  EXPECT_TRUE(report.warnings.empty()) << text;
  return action;
}

PlayerOptions options(std::string team, int unum, bool sync, std::optional<int> type = std::nullopt) {
  PlayerOptions o;
  o.team = std::move(team);
  o.unum = unum;
  o.sync = sync;
  o.robotType = type;
  return o;
}

// The shipped motions and gaits, no behavior tree: the player stands.
AgentConfig baseConfig() {
  AgentConfig config;
  config.confDir = std::string(ROOST_SOURCE_DIR) + "/conf";
  return config;
}

AgentConfig configWithKeeper() {
  AgentConfig config = baseConfig();
  PlayerConfig keeper;
  keeper.unum = 1;
  keeper.robotType = 2;
  keeper.playerClass = "keeper";
  keeper.beamX = -14;
  keeper.beamY = 0.5;
  config.players[1] = keeper;
  return config;
}

TEST(Player, GreetsWithTheConfiguredRobotTypeAndSyn) {
  Player player(options("Roost", 1, true), configWithKeeper());
  const auto greeting = parse(player.greeting());
  ASSERT_TRUE(greeting.scene);
  EXPECT_EQ(greeting.scene->path, "rsg/agent/nao/nao_hetero.rsg");
  EXPECT_EQ(greeting.scene->robotType, 2);
  EXPECT_TRUE(greeting.syn);
  Player overridden(options("Roost", 1, false, 0), configWithKeeper());
  EXPECT_EQ(parse(overridden.greeting()).scene->robotType, 0);
  EXPECT_FALSE(parse(overridden.greeting()).syn);
}

TEST(Player, InitsOnceThenBeamsWhenItKnowsItsSideAndHoldsThePosture) {
  const auto messages = recordedServerMessages();
  ASSERT_GE(messages.size(), 3u);
  Player player(options("UTA", 1, true), configWithKeeper());

  const auto first = parse(player.onMessage(messages[0]));  // no unum/side yet
  ASSERT_TRUE(first.init);
  EXPECT_EQ(first.init->unum, 1);
  EXPECT_EQ(first.init->teamName, "UTA");
  EXPECT_FALSE(first.beam);
  EXPECT_TRUE(first.syn);

  const auto second = parse(player.onMessage(messages[2]));  // GS (unum 1) (team left), BeforeKickOff
  EXPECT_FALSE(second.init);
  ASSERT_TRUE(second.beam);
  EXPECT_DOUBLE_EQ(second.beam->x, -14);
  EXPECT_DOUBLE_EQ(second.beam->y, 0.5);
  // Every joint is commanded toward the motion system's target: v = gamma * (target - angle), clipped.
  EXPECT_EQ(player.motionRequest().kind, motion::MotionRequest::Kind::kPosture);
  const auto& angles = player.world().body().joints();
  const auto& target = player.motion().output().targets;
  for (std::size_t j = 0; j < robot::kHingeCount; ++j) {
    ASSERT_TRUE(second.jointVelocities[j]) << robot::kJoints[j].effector;
    const double v = *second.jointVelocities[j];
    EXPECT_LE(std::abs(v), robot::kJoints[j].maxSpeed + 1e-9);
    const double error = target[j] - angles[j];
    if (std::abs(error) > 1e-3) {
      EXPECT_GT(v * error, 0) << robot::kJoints[j].effector;
    }
  }

  // Still BeforeKickOff: no second beam.
  EXPECT_FALSE(parse(player.onMessage(messages[2])).beam);
}

// A server message for unum 1 on the left in `mode`, the robot lying on its back (ACC along the chest)
// with its hinges at `anglesDeg`.
std::string lyingMessage(double time, const char* mode, const robot::JointArray& anglesDeg) {
  std::string m = "(time (now " + std::to_string(time) + "))(GS (unum 1) (team left) (t 0.00) (pm " + mode +
                  "))(GYR (n torso) (rt 0 0 0))(ACC (n torso) (a 0 9.81 0))";
  for (std::size_t j = 0; j < robot::kHingeCount; ++j)
    m +=
        "(HJ (n " + std::string(robot::kJoints[j].perceptor) + ") (ax " + std::to_string(anglesDeg[j]) + "))";
  return m;
}

// Beamed, a robot is put upright with its joints as they are: one lying or getting up first takes the stand
// posture (no get-up meanwhile), and is beamed once there, or after 1.5 s at the latest.
TEST(Player, ALyingRobotTakesTheStandPostureBeforeItIsBeamed) {
  robot::JointArray squat{};  // getup_back's push, where session 15's half-time beam found a robot
  squat[robot::index(robot::JointId::kLLeg3)] = squat[robot::index(robot::JointId::kRLeg3)] = 100;
  squat[robot::index(robot::JointId::kLLeg4)] = squat[robot::index(robot::JointId::kRLeg4)] = -130;
  squat[robot::index(robot::JointId::kLLeg5)] = squat[robot::index(robot::JointId::kRLeg5)] = 68;
  robot::JointArray stand{};
  for (std::size_t j = 0; j < robot::kHingeCount; ++j)
    stand[j] = motion::standPosture()[j] * 180 / std::numbers::pi;
  const auto beamedAt = [&](bool reachesStand) {
    Player player(options("Roost", 1, true), configWithKeeper());
    double t = 10;
    for (int k = 0; k < 100; ++k, t += 0.02)  // PlayOn: no beam, the get-up starts
      EXPECT_FALSE(parse(player.onMessage(lyingMessage(t, "PlayOn", squat))).beam);
    EXPECT_TRUE(player.world().fallen());
    EXPECT_TRUE(player.motion().gettingUp());
    const double modeStart = t;
    for (int k = 0; k < 100; ++k, t += 0.02) {
      const bool there = reachesStand && t - modeStart >= 0.4;
      const auto reply = parse(player.onMessage(lyingMessage(t, "BeforeKickOff", there ? stand : squat)));
      if (reply.beam) {
        EXPECT_FALSE(player.motion().holdingForBeam());
        return t - modeStart;
      }
      EXPECT_TRUE(player.motion().holdingForBeam());
      EXPECT_FALSE(player.motion().gettingUp()) << "at " << t;
      EXPECT_EQ(player.motionRequest().kind, motion::MotionRequest::Kind::kPosture);
      EXPECT_EQ(player.motionRequest().posture, "stand");
      const std::size_t knee = robot::index(robot::JointId::kLLeg4);
      EXPECT_GT(*reply.jointVelocities[knee], 0) << "the knee unfolds towards the stand posture's -50 deg";
    }
    return -1.0;
  };
  EXPECT_NEAR(beamedAt(true), 0.4, 0.021);
  EXPECT_NEAR(beamedAt(false), 1.5, 0.021);
}

TEST(Player, BrokenServerMessageIsCountedAndAnsweredWithSynOnly) {
  std::vector<std::string> logged;
  Player player(options("Roost", 3, true), baseConfig(),
                [&](LogLevel, const std::string& text) { logged.push_back(text); });
  player.onMessage(recordedServerMessages()[0]);
  const std::string reply = player.onMessage("(time (now 12.0)(GS (t 0");
  EXPECT_EQ(reply, "(syn)");
  EXPECT_EQ(player.badMessages(), 1u);
  ASSERT_FALSE(logged.empty());
  EXPECT_NE(logged.back().find("byte"), std::string::npos) << logged.back();
  Player noSync(options("Roost", 3, false), baseConfig());
  noSync.onMessage(recordedServerMessages()[0]);
  EXPECT_EQ(noSync.onMessage(")("), "");
}

TEST(Player, EveryRecordedMessageGetsAWellFormedReply) {
  Player player(options("UTA", 1, true), configWithKeeper());
  for (const auto& m : recordedServerMessages()) {
    const auto reply = parse(player.onMessage(m));
    EXPECT_TRUE(reply.syn);
  }
  EXPECT_EQ(player.badMessages(), 0u);
}

}  // namespace
}  // namespace roost::agent

namespace roost::agent {
namespace {

TEST(PlayerTree, EveryShippedPlayerLoadsItsClassTree) {
  const auto config = loadAgentConfig(std::string(ROOST_SOURCE_DIR) + "/conf/agent.xml");
  for (int unum = 1; unum <= 11; ++unum) {
    std::vector<std::string> errors;
    Player player(options("Roost", unum, true), config, [&](LogLevel level, const std::string& text) {
      if (level == LogLevel::kError || level == LogLevel::kWarn) errors.push_back(text);
    });
    ASSERT_NE(player.tree(), nullptr) << "unum " << unum;
    EXPECT_NE(player.tree()->tree(), nullptr) << "unum " << unum;
    EXPECT_TRUE(errors.empty()) << "unum " << unum << ": " << errors.front();
  }
}

// A running player picks up a saved tree at the next message, and keeps the old one when the new file is
// broken, saying where.
TEST(PlayerTree, SavedTreeIsPlayedFromTheNextCycleAndABrokenOneIsRefused) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("roost_player_reload_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "behaviors");
  fs::copy(fs::path(ROOST_SOURCE_DIR) / "conf/motions", dir / "motions", fs::copy_options::recursive);
  fs::copy(fs::path(ROOST_SOURCE_DIR) / "conf/gaits", dir / "gaits", fs::copy_options::recursive);
  std::ofstream(dir / "agent.xml") << R"(<agent><players><player unum="2" class="field" x="-5"/></players>
      <player-classes default="field"><class name="field" tree="behaviors/tree.xml"/></player-classes></agent>)";
  const auto writeTree = [&](const std::string& body) {
    // A new file replaces the old one at once (as editors save), so the watcher never sees half a file.
    std::ofstream(dir / "behaviors/tree.tmp") << body;
    fs::rename(dir / "behaviors/tree.tmp", dir / "behaviors/tree.xml");
  };
  writeTree(R"(<behaviors root="main"><behavior name="main"><step><slot>
      <leaf name="walking" type="walk" vx="1"/></slot></step></behavior></behaviors>)");

  std::vector<std::string> logged;
  Player player(options("Roost", 2, true), loadAgentConfig((dir / "agent.xml").string()),
                [&](LogLevel, const std::string& text) { logged.push_back(text); });
  const auto messages = recordedServerMessages();
  player.onMessage(messages[0]);
  EXPECT_EQ(player.motionRequest().kind, motion::MotionRequest::Kind::kWalk);

  // Different size and a later modification time, so that the change is seen even on coarse clocks.
  writeTree(R"(<behaviors root="main"><behavior name="main"><step><slot>
      <leaf name="standing_still" type="stand" posture="walk_ready"/></slot></step></behavior></behaviors>)");
  fs::last_write_time(dir / "behaviors/tree.xml", fs::file_time_type::clock::now() + std::chrono::seconds(2));
  player.onMessage(messages[4]);
  EXPECT_EQ(player.motionRequest().kind, motion::MotionRequest::Kind::kPosture);
  EXPECT_EQ(player.motionRequest().posture, "walk_ready");

  writeTree(
      "<behaviors root=\"main\">\n<behavior name=\"main\">\n<step><slot>\n<leaf type=\"no_such_leaf\"/>\n"
      "</slot></step></behavior></behaviors>");
  fs::last_write_time(dir / "behaviors/tree.xml", fs::file_time_type::clock::now() + std::chrono::seconds(4));
  logged.clear();
  player.onMessage(messages[5]);
  EXPECT_EQ(player.motionRequest().posture, "walk_ready");  // the old tree plays on
  std::string all;
  for (const auto& l : logged)
    all += l + "\n";
  EXPECT_NE(all.find("tree.xml:4"), std::string::npos) << all;
  EXPECT_NE(all.find("no_such_leaf"), std::string::npos) << all;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace roost::agent

namespace roost::agent {
namespace {

TEST(PlayerSay, TeammatesTakeTurnsToShareTheirBeliefs) {
  // The recorded message naming unum 1 on the left, replayed over 33 consecutive cycles.
  const std::string recorded = recordedServerMessages()[2];
  const auto end = recorded.find("))");
  ASSERT_EQ(recorded.rfind("(time (now ", 0), 0u);
  for (int unum : {1}) {  // the recorded GS names unum 1
    Player player(options("UTA", unum, true), configWithKeeper());
    int said = 0;
    for (int k = 0; k < 33; ++k) {
      const std::string message = "(time (now " + std::to_string(100 + 0.02 * k) + recorded.substr(end);
      const auto reply = parse(player.onMessage(message));
      const auto cycle = std::llround(player.world().time() / 0.02);
      EXPECT_EQ(reply.say.has_value(), cycle % 11 == unum - 1) << "unum " << unum << " cycle " << cycle;
      if (reply.say) {
        ++said;
        EXPECT_FALSE(protocol::sayMessageError(*reply.say));
      }
    }
    EXPECT_EQ(said, 3) << "unum " << unum << " speaks once every 11 cycles";
  }
}

}  // namespace
}  // namespace roost::agent
