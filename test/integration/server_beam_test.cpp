// roost-server's beam rule with a raw client, as rcssserver3d: a beam before the kick-off places the robot,
// one after it is ignored, and the refusal is logged once per play mode.
#include "match_fixture.hpp"
#include "roost/net/connection.hpp"

namespace roost::test {
namespace {

using namespace std::chrono_literals;

class ServerBeamTest : public MatchFixture {};

TEST_F(ServerBeamTest, BeamsAfterTheKickOffAreIgnoredAndLoggedOnce) {
  startServer({"--sync", "--stop-after", "2", "--kickoff-after", "1", "--seed", "2"});
  auto conn = net::Connection::connect("127.0.0.1", static_cast<std::uint16_t>(port_), 5s);
  ASSERT_TRUE(conn) << conn.error();
  ASSERT_TRUE(conn->sendFrame("(scene rsg/agent/nao/nao.rsg)(syn)").ok());
  ASSERT_TRUE(conn->sendFrame("(init (unum 3)(teamname Raw))(syn)").ok());
  // Every cycle: the same beam, as league agents do; it only counts before the kick-off.
  for (;;) {
    const auto r = conn->receiveFrame(30s);
    if (!r.ok()) break;
    const bool kickedOff = r.payload.find("(pm BeforeKickOff)") == std::string::npos;
    ASSERT_TRUE(conn->sendFrame(kickedOff ? "(beam -6 -2 0)(syn)" : "(beam -3 1 90)(syn)").ok());
  }
  ASSERT_EQ(waitForServer(), 0);
  const auto log = readLog();
  ASSERT_EQ(log.size(), 100u);
  int refusals = 0;
  for (const auto& c : log) {
    if (!c.contains("events")) continue;
    for (const auto& e : c["events"]) {
      const std::string text = e.get<std::string>();
      if (text.rfind("beam refused", 0) == 0) {
        ++refusals;
        EXPECT_EQ(text, "beam refused left 3 in KickOff_Left");
      }
    }
  }
  EXPECT_EQ(refusals, 1);
  // Before the kick-off it stood where it beamed; at the end it is still there, not at (-6, -2).
  const auto& before = log[45]["agents"][0]["pos"];
  EXPECT_NEAR(before[0].get<double>(), -3, 0.1);
  EXPECT_NEAR(before[1].get<double>(), 1, 0.1);
  const auto& after = log.back()["agents"][0]["pos"];
  EXPECT_NEAR(after[0].get<double>(), -3, 0.3);
  EXPECT_NEAR(after[1].get<double>(), 1, 0.3);
  EXPECT_EQ(log.back()["mode"], "KickOff_Left");
}

}  // namespace
}  // namespace roost::test
