// The whole agent cycle without the socket: Player::onMessage on recorded rcssserver3d messages
// (parse, world model update, behavior tick, motion step, write the reply).
//
// BM_AgentReplay replays a match that a roost-agent recorded with --record FILE (its server messages and its
// replies), when ROOST_REPLAY=FILE is set: ROOST_REPLAY_UNUM (default 1), ROOST_REPLAY_TEAM (default Roost)
// and ROOST_REPLAY_CONF (default conf/agent.xml; give the copy the match ran with) must match the match.
// Counters: each cycle's thread CPU time (median, p99, max in us) and `mismatches`, the replies that differ
// from the recorded ones, summed over the replays (0: the agent decides exactly as it did in the match).
// ROOST_REPLAY_CYCLES=OUT writes the last replay's CPU time of each cycle to OUT, one line each
// ("message line, simulated time, us"), to find when in the match the expensive cycles come.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/recorded_messages.hpp"
#include "roost/agent/config.hpp"
#include "roost/agent/cycle_cpu.hpp"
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

std::string env(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

// The (time (now T)) of a server message, or -1.
double simulatedTime(const std::string& message) {
  const auto at = message.find("(time (now ");
  if (at == std::string::npos) return -1;
  return std::strtod(message.c_str() + at + 11, nullptr);
}

void BM_AgentReplay(benchmark::State& state, const std::string& path) {
  const auto messages = roost::test::fileLines(path);
  const auto replies = roost::test::fileLines(path + ".replies");
  const auto config = roost::agent::loadAgentConfig(
      env("ROOST_REPLAY_CONF", std::string(ROOST_SOURCE_DIR) + "/conf/agent.xml"));
  roost::agent::PlayerOptions options;
  options.team = env("ROOST_REPLAY_TEAM", "Roost");
  options.unum = std::stoi(env("ROOST_REPLAY_UNUM", "1"));
  options.sync = true;
  roost::agent::CycleCpu cpu;
  std::size_t mismatches = 0, firstMismatch = 0;
  std::vector<double> lastReplay(messages.size());
  for (auto _ : state) {
    state.PauseTiming();
    auto player = std::make_unique<roost::agent::Player>(options, config);
    state.ResumeTiming();
    for (std::size_t i = 0; i < messages.size(); ++i) {
      const double before = roost::agent::CycleCpu::threadSeconds();
      const std::string reply = player->onMessage(messages[i]);
      lastReplay[i] = roost::agent::CycleCpu::threadSeconds() - before;
      cpu.add(lastReplay[i]);
      if (i < replies.size() && reply != replies[i] && mismatches++ == 0) firstMismatch = i + 1;
    }
    state.PauseTiming();
    player.reset();
    state.ResumeTiming();
  }
  if (const std::string out = env("ROOST_REPLAY_CYCLES", ""); !out.empty()) {
    std::ofstream file(out);
    for (std::size_t i = 0; i < messages.size(); ++i)
      file << i + 1 << ' ' << simulatedTime(messages[i]) << ' ' << lastReplay[i] * 1e6 << '\n';
    if (!file) throw std::runtime_error("ROOST_REPLAY_CYCLES: cannot write " + out);
  }
  state.counters["cycles"] = static_cast<double>(messages.size());
  state.counters["median_us"] = cpu.quantile(0.5) * 1e6;
  state.counters["p99_us"] = cpu.quantile(0.99) * 1e6;
  state.counters["max_us"] = cpu.quantile(1.0) * 1e6;
  state.counters["mismatches"] = static_cast<double>(mismatches);
  state.counters["first_mismatch_line"] = static_cast<double>(firstMismatch);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (const char* replay = std::getenv("ROOST_REPLAY"); replay && *replay) {
    benchmark::RegisterBenchmark("BM_AgentReplay", BM_AgentReplay, std::string(replay))
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  }
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
