// roost-server's ODE island threads do not change a match: a real agent through a kick-off in sync mode,
// the same seed, gives the same game log byte for byte with --threads 2 (the pool on every step), run after
// run, with --threads 2 adaptive (the default) and with --threads 1. test/sim/island_threads_test.cpp proves
// the physics bits for 22 robots that collide. (With 22 agents the log is not reproducible even with
// --threads 1: how many cycles pass while the agents join depends on when each connects; docs/sim.md.)
#include <fstream>
#include <iterator>

#include "match_fixture.hpp"

namespace roost::test {
namespace {

using namespace std::chrono_literals;

class ServerThreadsTest : public MatchFixture {
 protected:
  std::string runMatch(const std::string& threads, bool adaptive) {
    std::vector<std::string> args{"--sync", "--seed",          "5", "--threads",
                                  threads,  "--kickoff-after", "1", "--sync-timeout",
                                  "600",    "--stop-after",    "6", "--log-joints"};
    if (!adaptive) args.push_back("--no-adaptive-threads");
    startServer(args);
    startAgent("Roost", 9);
    EXPECT_EQ(waitForServer(900s), 0);
    agents_.clear();
    server_.reset();
    std::ifstream in(logPath_);
    std::string log{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::ofstream(dir_ / ("run" + std::to_string(++runs_) + "_threads" + threads + ".jsonl")) << log;
    return log;
  }
  int runs_ = 0;
};

TEST_F(ServerThreadsTest, OneAgentGivesTheSameLogOnThePoolAdaptiveAndWithOneThread) {
  const std::string first = runMatch("2", false);
  ASSERT_GT(first.size(), 10000U);
  EXPECT_NE(first.find("KickOff_Left"), std::string::npos) << "the kick-off should have come";
  EXPECT_EQ(firstLogDifference(runMatch("2", false), first), "") << "two runs on the pool differ";
  EXPECT_EQ(firstLogDifference(runMatch("2", true), first), "") << "adaptive and the pool differ";
  EXPECT_EQ(firstLogDifference(runMatch("1", true), first), "") << "--threads 2 and --threads 1 differ";
}

}  // namespace
}  // namespace roost::test
