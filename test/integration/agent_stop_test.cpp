// SIGTERM and SIGINT end a real roost-agent cleanly in the middle of a match: it leaves the server, writes
// its belief log to the last complete line, prints its CPU report and exits 0 (scripts/kill-team relies on
// it). Standard error is read through a shell that joins it to standard output.
#include <signal.h>

#include <fstream>
#include <thread>

#include "match_fixture.hpp"

namespace roost::test {
namespace {

class AgentStopTest : public MatchFixture, public ::testing::WithParamInterface<int> {};

TEST_P(AgentStopTest, TheSignalEndsTheLoopWithTheCpuReport) {
  const int signal = GetParam();
  startServer({"--sync", "--stop-after", "120", "--seed", "3"});
  const auto beliefLog = dir_ / "belief.jsonl";
  const std::string command = std::string("exec ") + ROOST_AGENT_BIN + " --host 127.0.0.1 --port " +
                              std::to_string(port_) + " --team Roost --unum 1 --sync --conf " +
                              ROOST_SOURCE_DIR + "/conf/agent.xml --cpu-report --belief-log " +
                              beliefLog.string() + " 2>&1";
  agents_.push_back(std::make_unique<ChildProcess>(std::vector<std::string>{"/bin/sh", "-c", command}));
  ChildProcess& agent = *agents_.back();
  waitForJoin("Roost", 1);
  ASSERT_TRUE(agent.waitForLine("connected to", std::chrono::seconds(10)));
  std::this_thread::sleep_for(std::chrono::seconds(1));  // some cycles played
  ASSERT_EQ(::kill(agent.pid(), signal), 0);

  const auto status = agent.wait(std::chrono::seconds(10));
  ASSERT_TRUE(status) << "the agent did not exit within 10 s of the signal";
  EXPECT_EQ(*status, 0);
  while (agent.readLine(std::chrono::milliseconds(200))) {
  }
  const std::string& out = agent.output();
  const std::string name = signal == SIGTERM ? "SIGTERM" : "SIGINT";
  EXPECT_NE(out.find("stopped by " + name + " after"), std::string::npos) << out;
  const auto report = out.find("cycle CPU over ");
  ASSERT_NE(report, std::string::npos) << out;
  EXPECT_GT(std::stoi(out.substr(report + 15)), 10) << "cycles in the report";

  std::ifstream in(beliefLog);
  std::string line, last;
  int lines = 0;
  while (std::getline(in, line)) {
    last = line;
    ++lines;
  }
  EXPECT_GT(lines, 10);
  EXPECT_TRUE(nlohmann::json::accept(last)) << "the belief log's last line is cut: " << last;
}

INSTANTIATE_TEST_SUITE_P(Signals, AgentStopTest, ::testing::Values(SIGTERM, SIGINT),
                         [](const auto& info) { return info.param == SIGTERM ? "Sigterm" : "Sigint"; });

}  // namespace
}  // namespace roost::test
