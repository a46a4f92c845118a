// The monitor / trainer port with real processes: a monitor gets the header and the scene graph, then
// updates; trainer commands set the play mode, move the ball and an agent, and the game log shows it;
// malformed commands cost nothing but a warning; (killsim) ends the server.
#include <gmock/gmock.h>

#include <cmath>
#include <optional>
#include <thread>

#include "match_fixture.hpp"
#include "roost/net/connection.hpp"

namespace roost::test {
namespace {

using namespace std::chrono_literals;
using MonitorTest = MatchFixture;

// Reads monitor frames until one contains `needle`; fails on timeout or a closed connection.
std::string receiveUntil(net::Connection& monitor, const std::string& needle) {
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline) {
    auto r = monitor.receiveFrame(20s);
    if (!r.ok()) {
      ADD_FAILURE() << "monitor connection lost while waiting for '" << needle << "': " << r.reason;
      return {};
    }
    if (r.payload.find(needle) != std::string::npos) return r.payload;
  }
  ADD_FAILURE() << "no monitor frame with '" << needle << "'";
  return {};
}

TEST_F(MonitorTest, TrainerMovesBallAndAgentAndSetsPlayModeAndTheLogShowsIt) {
  startServer({"--sync", "--stop-after", "120", "--seed", "5"});
  auto conn = net::Connection::connect("127.0.0.1", static_cast<std::uint16_t>(monitorPort_), 5s);
  ASSERT_TRUE(conn) << conn.error();
  net::Connection& monitor = *conn;

  // A new monitor gets the environment header and the whole scene at once, even with no agent yet.
  const auto first = monitor.receiveFrame(10s);
  ASSERT_TRUE(first.ok()) << first.reason;
  EXPECT_EQ(first.payload.rfind("((FieldLength 30)(FieldWidth 20)", 0), 0u);
  EXPECT_THAT(first.payload, ::testing::HasSubstr("(play_modes BeforeKickOff KickOff_Left"));
  EXPECT_THAT(first.payload, ::testing::HasSubstr("(play_mode 0))(RSG 0 1)"));
  EXPECT_THAT(first.payload, ::testing::HasSubstr("models/soccerball.obj"));

  startAgent("Roost", 1);
  // The robot joins: a new scene graph with its body, then updates of the same tree.
  const std::string withRobot = receiveUntil(monitor, "matNum1 matLeft matType0");
  EXPECT_THAT(withRobot, ::testing::HasSubstr("(RSG 0 1)"));
  EXPECT_THAT(withRobot, ::testing::HasSubstr("(team_left Roost)"));
  receiveUntil(monitor, "(RDS 0 1)");

  // Garbage first: logged, the connection stays, the commands after it still count.
  ASSERT_TRUE(monitor.sendFrame("(playMode NoSuchMode)(bogus 1)((").ok());
  ASSERT_TRUE(monitor.sendFrame("(playMode NoSuchMode)(agent (unum 1))").ok());
  ASSERT_TRUE(monitor
                  .sendFrame("(playMode PlayOn)(ball (pos 5 -2 0.042) (vel 0.5 0 0))"
                             "(agent (unum 1) (team Left) (move 2 3 0.4 90))")
                  .ok());
  receiveUntil(monitor, "(play_mode 3)");  // PlayOn is index 3 of play_modes
  ASSERT_TRUE(monitor.sendFrame("(killsim)").ok());
  for (;;) {
    const auto r = monitor.receiveFrame(30s);
    ASSERT_NE(r.status, net::Status::kTimeout) << "(killsim) did not end the server";
    if (!r.ok()) break;
  }
  ASSERT_EQ(waitForServer(), 0);

  const auto log = readLog();
  ASSERT_FALSE(log.empty());
  bool sawAgentMove = false, sawBall = false, sawMode = false;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const auto& cycle = log[i];
    if (!cycle.contains("events")) continue;
    for (const auto& e : cycle["events"]) {
      const std::string text = e.get<std::string>();
      if (text == "trainer playMode PlayOn") {
        sawMode = true;
        EXPECT_EQ(cycle["mode"], "PlayOn");
      }
      if (text.rfind("trainer ball pos 5.00 -2.00 0.04", 0) == 0) {
        sawBall = true;
        const auto& ball = cycle["ball"];
        EXPECT_NEAR(ball[0].get<double>(), 5.0, 0.05);
        EXPECT_NEAR(ball[1].get<double>(), -2.0, 0.02);
      }
      if (text.rfind("trainer agent left 1 pos 2.00 3.00 0.40 rot 90.0", 0) == 0) {
        sawAgentMove = true;
        ASSERT_EQ(cycle["agents"].size(), 1u);
        const auto& pos = cycle["agents"][0]["pos"];
        EXPECT_NEAR(pos[0].get<double>(), 2.0, 0.1);
        EXPECT_NEAR(pos[1].get<double>(), 3.0, 0.1);
      }
    }
  }
  EXPECT_TRUE(sawMode);
  EXPECT_TRUE(sawBall);
  EXPECT_TRUE(sawAgentMove);
  // The last cycles are PlayOn with the ball rolling towards +x from where the trainer put it.
  EXPECT_EQ(log.back()["mode"], "PlayOn");
  EXPECT_GT(log.back()["ball"][0].get<double>(), 5.0);
}

// A trainer in lockstep ((syn), docs/monitor.md): the server steps past each frame only after the trainer's
// answer, so a command sent in answer to the frame of time T is applied before the step to T + 0.02, in
// every run, however late the trainer reads (without the lockstep the server runs on meanwhile).
TEST_F(MonitorTest, ATrainerInLockstepLandsItsCommandInTheNextCycle) {
  startServer({"--sync", "--stop-after", "8", "--seed", "5", "--monitor-interval", "5"});
  auto connected = net::Connection::connect("127.0.0.1", static_cast<std::uint16_t>(monitorPort_), 5s);
  ASSERT_TRUE(connected) << connected.error();
  std::optional<net::Connection> conn(std::move(*connected));
  ASSERT_TRUE(conn->receiveFrame(10s).ok());  // the header and the scene, at once
  ASSERT_TRUE(conn->sendFrame("(syn)").ok());
  startAgent("Roost", 1);
  double at = -1;
  while (at < 0) {
    const auto r = conn->receiveFrame(30s);
    ASSERT_TRUE(r.ok()) << r.reason;
    const auto t = r.payload.find("(time ");
    const double now = t == std::string::npos ? 0.0 : std::stod(r.payload.substr(t + 6, 32));
    if (now >= 3.0) {
      at = now;
      std::this_thread::sleep_for(200ms);  // a slow trainer: the server must wait for it
      ASSERT_TRUE(conn->sendFrame("(ball (pos 3 2 0.042))(syn)").ok());
    } else {
      ASSERT_TRUE(conn->sendFrame("(syn)").ok());
    }
  }
  conn.reset();  // closing ends the lockstep
  ASSERT_EQ(waitForServer(), 0);
  std::optional<double> movedAt;
  for (const auto& cycle : readLog()) {
    for (const auto& e : cycle.value("events", nlohmann::json::array()))
      if (!movedAt && e.get<std::string>().rfind("trainer ball", 0) == 0) movedAt = cycle["t"].get<double>();
  }
  ASSERT_TRUE(movedAt) << "the game log shows no trainer ball command";
  EXPECT_NEAR(at, 3.0, 1e-9);  // frames every 5 cycles: 3.00 s is one
  EXPECT_NEAR(*movedAt, at + 0.02, 1e-9);
}

}  // namespace
}  // namespace roost::test
