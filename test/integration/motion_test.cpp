// The motion module end to end: roost-server in sync mode and one real roost-agent playing a small
// behavior tree (written into a temporary conf directory beside links to the repository's motions and
// gaits) that stands, walks forward, or walks and gets up when fallen. Everything is read back from the
// server's game log, in simulated time; no wall-clock timing is asserted.
#include <gmock/gmock.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <regex>

#include <Eigen/Core>

#include "match_fixture.hpp"
#include "roost/net/connection.hpp"

namespace roost::test {
namespace {

using namespace std::chrono_literals;

class MotionTest : public MatchFixture {
 protected:
  // A conf directory with agent.xml (player 1, type 0, beamed to (-6, 0) facing +x, class "probe"),
  // probe.xml holding `body` as the body behavior, and the repository's motions and gaits.
  std::string writeConf(const std::string& body) {
    const auto conf = dir_ / "conf";
    std::filesystem::create_directories(conf);
    const std::filesystem::path repo = std::filesystem::path(ROOST_SOURCE_DIR) / "conf";
    std::filesystem::create_directory_symlink(repo / "motions", conf / "motions");
    std::filesystem::create_directory_symlink(repo / "gaits", conf / "gaits");
    std::ofstream(conf / "agent.xml") << R"(<?xml version="1.0"?>
<agent>
  <controller gain="8"/>
  <players><player unum="1" type="0" class="probe" x="-6" y="0"/></players>
  <player-classes default="probe"><class name="probe" tree="probe.xml"/></player-classes>
</agent>
)";
    std::ofstream(conf / "probe.xml") << R"(<?xml version="1.0" encoding="UTF-8"?>
<behaviors root="probe">
  <behavior name="probe">
    <step><slot><loop name="body_loop"><use ref="body"/></loop></slot></step>
  </behavior>
)" << body << "\n</behaviors>\n";
    return (conf / "agent.xml").string();
  }

  // startAgent always names the repository's agent.xml; this one plays the test's conf instead.
  void startProbeAgent(const std::string& conf) {
    agents_.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{ROOST_AGENT_BIN, "--host", "127.0.0.1", "--port", std::to_string(port_),
                                 "--team", "Roost", "--unum", "1", "--sync", "--conf", conf}));
  }

  struct Sample {
    double t;
    Eigen::Vector3d pos;
    double upZ;  // the torso's up axis, z component in the field frame (1 = upright)
  };
  // The agent's torso in every logged cycle it is on the field.
  std::vector<Sample> trajectory() const {
    std::vector<Sample> out;
    for (const auto& cycle : readLog()) {
      if (cycle["agents"].empty()) continue;
      const auto& a = cycle["agents"][0];
      const auto& q = a["quat"];
      const double x = q[1], y = q[2];  // [w, x, y, z]: the rotated z axis has z = 1 - 2 (x^2 + y^2)
      out.push_back({cycle["t"].get<double>(),
                     {a["pos"][0].get<double>(), a["pos"][1].get<double>(), a["pos"][2].get<double>()},
                     1 - 2 * (x * x + y * y)});
    }
    return out;
  }
};

bool upright(const auto& s) {
  return s.pos.z() > 0.3 && s.upZ > std::cos(25 * M_PI / 180);
}

TEST_F(MotionTest, StandsOnTheStandPostureWithoutDrifting) {
  const auto conf = writeConf(R"(  <leaf name="body" type="stand"/>)");
  startServer({"--sync", "--stop-after", "8", "--seed", "3"});
  startProbeAgent(conf);
  ASSERT_EQ(waitForServer(), 0);
  const auto path = trajectory();
  ASSERT_GT(path.size(), 350u);
  std::optional<Eigen::Vector3d> settled;
  for (const auto& s : path) {
    if (s.t - path.front().t < 1.0) continue;  // the beam
    EXPECT_TRUE(upright(s)) << "t " << s.t << " z " << s.pos.z();
    if (!settled) settled = s.pos;
    EXPECT_LT((s.pos - *settled).head<2>().norm(), 0.02) << "t " << s.t;
  }
}

TEST_F(MotionTest, WalksForwardAFewMetresWithoutFalling) {
  const auto conf = writeConf(R"(  <leaf name="body" type="walk" vx="1"/>)");
  startServer({"--sync", "--stop-after", "14", "--seed", "4"});
  startProbeAgent(conf);
  ASSERT_EQ(waitForServer(), 0);
  const auto path = trajectory();
  ASSERT_GT(path.size(), 600u);
  std::optional<Sample> start;
  for (const auto& s : path) {
    if (s.t - path.front().t < 1.0) continue;  // the beam
    if (!start) start = s;
    EXPECT_TRUE(upright(s)) << "t " << s.t << " z " << s.pos.z();
  }
  ASSERT_TRUE(start);
  const Eigen::Vector3d moved = path.back().pos - start->pos;
  const double seconds = path.back().t - start->t;
  // Beamed facing +x: forward is +x. 0.3 m/s asked; the trials measure 0.32-0.35 m/s, so 2.5 m in 12 s is
  // a margin, not a target.
  EXPECT_GT(moved.x(), 2.5) << "in " << seconds << " s";
  EXPECT_LT(std::abs(moved.y()), 0.25 * moved.x());
}

// The dropped walking robot lands on its back; getup_back (which starts by coming to rest in a known lying
// pose, for exactly this kind of fall: bench_motion_getup BM_GetUpAfterFall) must get it up.
TEST_F(MotionTest, GetsUpAfterBeingDroppedWhileWalking) {
  const auto conf = writeConf(R"(  <priority name="body" preempt="always">
    <leaf name="recover" type="get_up" when="fallen" commit="true"/>
    <leaf name="forward" type="walk" vx="1"/>
  </priority>)");
  startServer({"--sync", "--stop-after", "25", "--seed", "5"});
  auto conn = net::Connection::connect("127.0.0.1", static_cast<std::uint16_t>(monitorPort_), 5s);
  ASSERT_TRUE(conn) << conn.error();
  startProbeAgent(conf);
  // Once the robot has walked for a while, the trainer lifts it 0.9 m (upright, as it is) and lets go: a
  // walking robot lands badly and falls (in the in-process check it always did from 0.8 m).
  const std::regex timeField(R"(\(time ([0-9.]+)\))");
  double t = 0;
  while (t < 5.0) {
    auto frame = conn->receiveFrame(30s);
    ASSERT_TRUE(frame.ok()) << frame.reason;
    std::smatch m;
    if (std::regex_search(frame.payload, m, timeField)) t = std::stod(m[1]);
  }
  const double dropX = -6 + 0.33 * (t - 1), dropY = 0;  // roughly where it walked to; only z matters
  ASSERT_TRUE(conn->sendFrame("(agent (unum 1) (team Left) (pos " + std::to_string(dropX) + " " +
                              std::to_string(dropY) + " 0.9))")
                  .ok());
  ASSERT_EQ(waitForServer(), 0);

  const auto path = trajectory();
  ASSERT_FALSE(path.empty());
  std::optional<double> fellAt, upAt;
  double upSince = -1;
  for (const auto& s : path) {
    if (!fellAt) {
      if (s.pos.z() < 0.2) fellAt = s.t;
      continue;
    }
    if (!upright(s)) {
      upSince = -1;
      continue;
    }
    if (upSince < 0) upSince = s.t;
    if (s.t - upSince >= 1.0) {
      upAt = upSince;
      break;
    }
  }
  ASSERT_TRUE(fellAt) << "the drop did not make the robot fall";
  ASSERT_TRUE(upAt) << "fell at " << *fellAt << " and never stood up for 1 s again";
  // Fall detection takes ~0.5 s, the get-up scripts 2.2-3.8 s (docs/motion.md); simulated seconds.
  EXPECT_LT(*upAt - *fellAt, 8.0);
  EXPECT_TRUE(upright(path.back())) << "lying again at the end";
}

}  // namespace
}  // namespace roost::test
