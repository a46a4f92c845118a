// Clients that send garbage, oversized lengths, half a frame and then silence, a robot that never syncs,
// or connect and vanish: each costs only its own connection, and the agent in the match plays on.
#include <set>

#include "match_fixture.hpp"
#include "roost/net/connection.hpp"
#include "roost/protocol/perception_codec.hpp"

namespace roost::test {
namespace {

using namespace std::chrono_literals;
using RogueClientTest = MatchFixture;

net::Connection connectTo(int port) {
  auto c = net::Connection::connect("127.0.0.1", static_cast<std::uint16_t>(port), 5s);
  EXPECT_TRUE(c) << c.error();
  return std::move(*c);
}

// The server must close the connection: a read ends with closed or error, never with a timeout.
void expectClosedByServer(net::Connection& c, const char* what) {
  for (;;) {
    const auto r = c.receiveFrame(20s);
    ASSERT_NE(r.status, net::Status::kTimeout) << what << ": the server kept the connection open";
    if (!r.ok()) return;
  }
}

TEST_F(RogueClientTest, RogueClientsLoseTheirConnectionAndTheMatchGoesOn) {
  startServer({"--sync", "--stop-after", "60", "--sync-timeout", "1", "--seed", "3"});
  auto& agent = startAgent("Roost", 2);

  auto garbage = connectTo(port_);
  ASSERT_TRUE(garbage.sendFrame("((((not a message").ok());
  auto binary = connectTo(port_);
  ASSERT_TRUE(binary.sendFrame(std::string("\x01\x02\x7f\xff(scene)", 9)).ok());
  auto oversized = connectTo(port_);
  ASSERT_TRUE(oversized.sendBytes(std::string("\xff\xff\xff\xf0", 4)).ok());
  auto halfFrame = connectTo(port_);
  ASSERT_TRUE(halfFrame.sendBytes(std::string("\x00\x00\x01\x00(scene rsg", 14)).ok());
  auto neverSyncs = connectTo(port_);
  ASSERT_TRUE(neverSyncs.sendFrame("(scene rsg/agent/nao/nao.rsg)").ok());
  auto badScene = connectTo(port_);
  ASSERT_TRUE(badScene.sendFrame("(scene rsg/agent/nao/nao_hetero.rsg 9)(syn)").ok());
  { auto vanishes = connectTo(port_); }

  expectClosedByServer(garbage, "malformed S-expression");
  expectClosedByServer(binary, "binary bytes");
  expectClosedByServer(oversized, "oversized length");
  expectClosedByServer(badScene, "robot type 9");
  expectClosedByServer(neverSyncs, "robot that never sends (syn)");
  auto initFirst = connectTo(port_);
  ASSERT_TRUE(initFirst.sendFrame("(init (unum 3)(teamname Roost))(syn)").ok());
  expectClosedByServer(initFirst, "init before scene");
  // All of that happened while the match was running, not at its end.
  ASSERT_FALSE(server_->wait(0ms)) << "the server stopped early";

  ASSERT_EQ(waitForServer(), 0);
  const auto status = agent.wait(30s);
  ASSERT_TRUE(status);
  EXPECT_EQ(*status, 0);

  const auto cycles = readLog();
  ASSERT_EQ(cycles.size(), 3000u);
  // The agent joined in the first cycles and was in every one after that.
  std::size_t firstWithAgent = cycles.size();
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    if (!cycles[i]["agents"].empty()) {
      firstWithAgent = i;
      break;
    }
  }
  ASSERT_LT(firstWithAgent, 10u);
  for (std::size_t i = firstWithAgent; i < cycles.size(); ++i) {
    ASSERT_EQ(cycles[i]["agents"].size(), 1u) << "cycle " << i;
    EXPECT_GT(cycles[i]["agents"][0]["pos"][2].get<double>(), 0.35) << "cycle " << i;
  }
}

// Scripted clients against the server's admission rules, in real-time mode so that none has to answer.
TEST_F(RogueClientTest, DuplicateTwelfthAndThirdTeamPlayersAreRefused) {
  startServer({"--stop-after", "30"});
  // Joins and returns the connection with the side and uniform number the server's first GS names.
  auto join = [&](const std::string& init, protocol::Side* side = nullptr, int* unum = nullptr) {
    auto c = connectTo(port_);
    EXPECT_TRUE(c.sendFrame("(scene rsg/agent/nao/nao.rsg)" + init).ok());
    for (int i = 0; i < 20 && (side || unum); ++i) {
      const auto r = c.receiveFrame(20s);
      if (!r.ok()) break;
      protocol::Perception p;
      protocol::parsePerception(r.payload, p);
      if (p.gameState && p.gameState->unum) {
        if (side) *side = p.gameState->side;
        if (unum) *unum = *p.gameState->unum;
        break;
      }
    }
    return c;
  };
  protocol::Side side = protocol::Side::kUnknown;
  int unum = 0;
  auto first = join("(init (unum 0)(teamname Alpha))", &side, &unum);
  EXPECT_EQ(side, protocol::Side::kLeft);  // the first team to connect plays left
  EXPECT_EQ(unum, 1);                      // unum 0: the server assigns the lowest free one
  auto second = join("(init (unum 7)(teamname Beta))", &side, &unum);
  EXPECT_EQ(side, protocol::Side::kRight);
  EXPECT_EQ(unum, 7);

  auto duplicate = join("(init (unum 1)(teamname Alpha))");
  expectClosedByServer(duplicate, "duplicate uniform number");
  auto outOfRange = join("(init (unum 12)(teamname Alpha))");
  expectClosedByServer(outOfRange, "uniform number 12");
  auto thirdTeam = join("(init (unum 2)(teamname Gamma))");
  expectClosedByServer(thirdTeam, "third team");

  std::vector<net::Connection> alpha;
  for (int n = 2; n <= 11; ++n)
    alpha.push_back(join("(init (unum 0)(teamname Alpha))", &side, &unum));
  EXPECT_EQ(unum, 11);
  auto twelfth = join("(init (unum 0)(teamname Alpha))");
  expectClosedByServer(twelfth, "twelfth player");

  // The players that were admitted are all still connected.
  EXPECT_TRUE(first.receiveFrame(20s).ok());
  EXPECT_TRUE(second.receiveFrame(20s).ok());
  for (auto& c : alpha)
    EXPECT_TRUE(c.receiveFrame(20s).ok());
  server_->terminate();
  EXPECT_EQ(waitForServer(), 0);
  const auto cycles = readLog();
  ASSERT_FALSE(cycles.empty());
  std::size_t left = 0, right = 0;
  for (const auto& a : cycles.back()["agents"])
    (a["team"] == "left" ? left : right)++;
  EXPECT_EQ(left, 11u);
  EXPECT_EQ(right, 1u);
}

}  // namespace
}  // namespace roost::test
