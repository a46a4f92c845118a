// The whole agent cycle without the socket: Player::onMessage on recorded rcssserver3d messages
// (parse, world model update, behavior tick, motion step, write the reply).
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>
#include <vector>

#include "../common/recorded_messages.hpp"
#include "roost/agent/config.hpp"
#include "roost/agent/player.hpp"

namespace {

std::vector<std::string> recordedMessages() {
  return roost::test::recordedLines("server_to_agent.txt");
}

void BM_AgentCycleRecordedMessages(benchmark::State& state) {
  const auto messages = recordedMessages();
  const auto config = roost::agent::loadAgentConfig(std::string(ROOST_SOURCE_DIR) + "/conf/agent.xml");
  roost::agent::PlayerOptions options;
  options.team = "UTA";
  options.unum = 9;
  options.sync = true;
  roost::agent::Player player(options, config);
  std::size_t i = 0, bytes = 0;
  for (auto _ : state) {
    const auto& m = messages[i++ % messages.size()];
    bytes += m.size();
    benchmark::DoNotOptimize(player.onMessage(m));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AgentCycleRecordedMessages);

}  // namespace

BENCHMARK_MAIN();
