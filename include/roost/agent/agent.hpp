#pragma once
// One roost-agent process: connects to the server and plays, one message in, one reply out, until the
// server goes away.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "roost/agent/player.hpp"

namespace roost::agent {

struct AgentOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 3100;
  PlayerOptions player;
  std::chrono::milliseconds connectTimeout{5000};
  // A server that sends nothing for this long is taken to be gone.
  std::chrono::milliseconds serverTimeout{30000};
  // At exit print CycleCpu::report() (the thread CPU time of each cycle) on standard error.
  bool cpuReport = false;
  // Write every server message to this file, one per line, and every reply to the same name plus
  // ".replies", one per line (an empty line where nothing was sent): a match to replay offline
  // (bench_agent's BM_AgentReplay, docs/agent-log.md).
  std::string recordPath;
  // Polled between messages and at least every kStopPollInterval while waiting for one: a non-zero value
  // (the signal's number) ends the loop cleanly, as if the server had closed (roost-agent wires it to
  // pendingStopSignal()).
  std::function<int()> stopRequested;
};

inline constexpr std::chrono::milliseconds kStopPollInterval{200};

// Returns the process exit status: 0 when the server closed the connection or a stop was requested, 1 when
// it could not be reached, fell silent, or the connection failed.
int runAgent(const AgentOptions& options, const AgentConfig& config);

}  // namespace roost::agent
