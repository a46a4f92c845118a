// --wait-for-players: in sync mode the match does not step on while the second team is still starting.
#include <thread>

#include "match_fixture.hpp"

namespace roost::test {
namespace {

using namespace std::chrono_literals;

class ServerWaitTest : public MatchFixture {};

// The first cycle (simulated time) in which the log holds `count` agents, or -1.
double firstTimeWith(const std::vector<nlohmann::json>& log, std::size_t count) {
  for (const auto& c : log)
    if (c["agents"].size() >= count) return c["t"].get<double>();
  return -1;
}

TEST_F(ServerWaitTest, NothingIsSteppedUntilEveryPlayerHasJoined) {
  startServer({"--sync", "--stop-after", "3", "--wait-for-players", "2", "--seed", "1"});
  startAgent("Roost", 9);
  waitForJoin("Roost", 9);
  // A slow second team: alone in sync mode, the first agent would play many simulated seconds meanwhile.
  std::this_thread::sleep_for(1500ms);
  startAgent("Other", 9);
  ASSERT_EQ(waitForServer(), 0);
  const auto log = readLog();
  ASSERT_FALSE(log.empty());
  const double bothIn = firstTimeWith(log, 2);
  ASSERT_GE(bothIn, 0) << "the second player never appears in the log";
  EXPECT_LT(bothIn, 0.5) << "the server stepped on without the second team";
  EXPECT_NEAR(log.back()["t"].get<double>(), 3.0, 0.03);
}

TEST_F(ServerWaitTest, WithoutTheOptionTheFirstTeamPlaysOn) {
  startServer({"--sync", "--stop-after", "60", "--seed", "1"});
  startAgent("Roost", 9);
  waitForJoin("Roost", 9);
  std::this_thread::sleep_for(1500ms);
  startAgent("Other", 9);
  ASSERT_EQ(waitForServer(), 0);
  const double bothIn = firstTimeWith(readLog(), 2);
  // The contrast case: the lone agent was stepped meanwhile (the match may even be over before the second
  // player arrives).
  EXPECT_TRUE(bothIn < 0 || bothIn > 0.5) << "both in at " << bothIn;
}

}  // namespace
}  // namespace roost::test
