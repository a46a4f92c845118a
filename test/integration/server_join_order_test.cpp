// Same seed, same 22 agents, sync mode: the same game log byte for byte, whatever order and moment the
// agent processes connect in (docs/sim.md, determinism). The left team is the one whose player sends
// (init) first, as in rcssserver3d, so both runs let a left player in first; everything after that comes
// in a different order, part of it after a pause. The first run overlaps the step with the agents' thinking
// (the default), the second does not.
#include <fstream>
#include <thread>

#include "match_fixture.hpp"

namespace roost::test {
namespace {

using namespace std::chrono_literals;

struct Start {
  std::string team;
  int unum;
  std::chrono::milliseconds pauseBefore{0};
};

class ServerJoinOrderTest : public MatchFixture {
 protected:
  std::string runMatch(const std::vector<Start>& order, const std::string& name, bool overlap) {
    std::vector<std::string> args{
        "--sync", "--seed",          "3", "--wait-for-players", "22",  "--sync-wait", "600", "--sync-timeout",
        "600",    "--kickoff-after", "1", "--stop-after",       "2.5", "--log-joints"};
    args.push_back(overlap ? "--overlap" : "--no-overlap");
    startServer(args);
    for (std::size_t i = 0; i < order.size(); ++i) {
      std::this_thread::sleep_for(order[i].pauseBefore);
      startAgent(order[i].team, order[i].unum);
      if (i == 0) waitForJoin(order[i].team, order[i].unum);  // this team plays left
    }
    EXPECT_EQ(waitForServer(900s), 0);
    agents_.clear();
    server_.reset();
    const std::string log = readLogText();
    std::ofstream(dir_ / (name + ".jsonl")) << log;  // kept when the test fails
    return log;
  }
};

TEST_F(ServerJoinOrderTest, TwentyTwoAgentsInAnyJoinOrderGiveTheSameLog) {
  std::vector<Start> inOrder;
  for (int u = 1; u <= 11; ++u)
    inOrder.push_back({"Left", u});
  for (int u = 1; u <= 11; ++u)
    inOrder.push_back({"Right", u});
  // Left 11 first, then both teams interleaved from the back, the last five after a pause.
  std::vector<Start> shuffled{{"Left", 11}};
  for (int u = 11; u >= 1; --u) {
    shuffled.push_back({"Right", u, u == 3 ? 700ms : 0ms});
    if (u < 11) shuffled.push_back({"Left", u});
  }
  // The second also steps the whole world after the last (syn) instead of island by island (--no-overlap):
  // the overlapped step must not change the game either (test/sim/overlapped_step_test.cpp: the bits).
  const std::string first = runMatch(inOrder, "in_order", true);
  const std::string second = runMatch(shuffled, "shuffled", false);
  const auto lines = readLog();
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front()["agents"].size(), 22U) << "every robot is in from the first cycle";
  EXPECT_NEAR(lines.back()["t"].get<double>(), 2.5, 0.03);
  EXPECT_NE(first.find("KickOff_Left"), std::string::npos) << "the kick-off should have come";
  EXPECT_EQ(firstLogDifference(second, first), "")
      << "the join order or the overlapped step changed the game log";
}

}  // namespace
}  // namespace roost::test
