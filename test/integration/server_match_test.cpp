// roost-server's match flow with real processes: two halves in sync mode with 22 agents (short halves),
// the second half kicked off by the other team, GameOver and the exit after it; sync mode without any
// agent does not wait forever.
#include <algorithm>
#include <map>

#include "match_fixture.hpp"

namespace roost::test {
namespace {

using namespace std::chrono_literals;

class ServerMatchTest : public MatchFixture {};

TEST_F(ServerMatchTest, SyncModeWithoutAgentsStepsInRealTimeAfterTheWait) {
  startServer({"--sync", "--sync-wait", "0.2", "--stop-after", "1"});
  ASSERT_EQ(waitForServer(60s), 0);
  const auto log = readLog();
  ASSERT_EQ(log.size(), 50u);  // 1 s of 20 ms cycles
  EXPECT_EQ(log.back()["mode"], "BeforeKickOff");
}

TEST_F(ServerMatchTest, TwoHalvesWithTwentyTwoAgentsEndInGameOver) {
  // 3 s halves; kick-off 1 s into each BeforeKickOff; exit 1 s after GameOver.
  startServer({"--sync", "--seed", "11", "--half-time", "3", "--kickoff-after", "1", "--quit-after-game-over",
               "1", "--sync-timeout", "60", "--stop-after", "120"});
  for (int unum = 1; unum <= 11; ++unum) {
    startAgent("Roost", unum);
    startAgent("Other", unum);
  }
  ASSERT_EQ(waitForServer(600s), 0);
  const auto log = readLog();
  ASSERT_FALSE(log.empty());

  std::vector<std::string> modes;  // the sequence of play modes, each once
  std::map<std::string, double> firstGameTime;
  std::size_t maxAgents = 0;
  for (const auto& c : log) {
    const std::string mode = c["mode"];
    if (modes.empty() || modes.back() != mode) modes.push_back(mode);
    if (!firstGameTime.count(mode + std::to_string(modes.size())))
      firstGameTime[mode + std::to_string(modes.size())] = c["game_time"].get<double>();
    maxAgents = std::max(maxAgents, c["agents"].size());
  }
  EXPECT_EQ(maxAgents, 22u);
  std::string sequence;
  for (const auto& m : modes)
    sequence += m + " ";
  // Whatever happens in play (goals, kick-ins, fouls), the halves come in this order.
  const auto find = [&](const std::string& m, std::size_t from) {
    auto it = std::find(modes.begin() + static_cast<long>(from), modes.end(), m);
    return static_cast<std::size_t>(it - modes.begin());
  };
  const std::size_t firstKickOff = find("KickOff_Left", 0);
  ASSERT_LT(firstKickOff, modes.size()) << sequence;
  const std::size_t halfTime = find("BeforeKickOff", firstKickOff);
  ASSERT_LT(halfTime, modes.size()) << sequence;
  const std::size_t secondKickOff = find("KickOff_Right", halfTime);
  ASSERT_LT(secondKickOff, modes.size()) << sequence;
  EXPECT_EQ(secondKickOff, halfTime + 1) << sequence;  // the other team kicks off the second half
  EXPECT_EQ(modes.back(), "GameOver") << sequence;
  EXPECT_EQ(std::count(modes.begin(), modes.end(), "GameOver"), 1) << sequence;

  // The clock: 3.00 at half time (standing still in BeforeKickOff), 6.00 at GameOver.
  bool sawHalfTime = false;
  for (const auto& c : log) {
    if (c["mode"] == "BeforeKickOff" && c["game_time"].get<double>() > 0) {
      sawHalfTime = true;
      EXPECT_NEAR(c["game_time"].get<double>(), 3.0, 1e-6);
    }
  }
  EXPECT_TRUE(sawHalfTime);
  EXPECT_NEAR(log.back()["game_time"].get<double>(), 6.0, 1e-6);
  // The server quit by itself 1 s after GameOver.
  std::size_t gameOverCycles = 0;
  for (const auto& c : log)
    gameOverCycles += c["mode"] == "GameOver";
  EXPECT_NEAR(static_cast<double>(gameOverCycles), 50, 1);
}

}  // namespace
}  // namespace roost::test
