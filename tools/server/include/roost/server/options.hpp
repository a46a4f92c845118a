#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace roost::server {

struct ServerOptions {
  std::string host = "0.0.0.0";
  std::uint16_t port = 3100;  // 0: an ephemeral port, printed on standard output
  // Monitor / trainer port (docs/monitor.md); 0: an ephemeral port, printed on standard output.
  std::optional<std::uint16_t> monitorPort = 3200;  // nullopt: no monitor port
  int monitorInterval = 1;                          // send the scene to monitors every Nth cycle
  bool sync = false;                                // step as soon as every agent has sent (syn)
  // Sync mode: an agent that has not sent (syn) for this long (wall clock) is dropped so the rest go on.
  std::chrono::milliseconds syncTimeout{5000};
  std::uint64_t seed = 1;
  std::optional<double> stopAfter;       // simulated seconds, then exit 0
  std::string logFile;                   // JSON Lines game log; empty: none
  bool logJoints = false;                // add every agent's joint angles to the log
  std::size_t maxFrameSize = 64u << 10;  // incoming frames; rcssserver3d agents send a few hundred bytes
  bool groundTruth = false;              // mypos, myorien, ballpos in See
  bool visionNoise = true;
  unsigned threads = 2;  // ODE island threads (SimConfig::threads; adaptive: the faster of the pool and one)
  bool adaptiveThreads = true;  // SimConfig::adaptiveThreads
  // Sync mode: step the islands of robots whose agents have sent (syn) while the others still think
  // (Simulation::prepareStep; the same bits, docs/sim.md "The overlapped step"). Off by default since
  // session 8: on this machine the serial step was 4-6 % faster and the overlap costs 8-16 % more server
  // CPU (docs/performance.md, "## server").
  bool overlapStep = false;
  // Print where the main thread spent each cycle (CPU and wall time per phase) when the server stops.
  bool phaseTimes = false;
  int maxPlayersPerTeam = 11;
  bool printSummary = false;
  // Kick off by itself after this many simulated seconds in BeforeKickOff, at the start and at half
  // time (rcssserver3d waits for a monitor's (kickOff ...) unless its automatic kick-off is on). Unset:
  // never.
  std::optional<double> kickOffAfter;
  // Exit this many simulated seconds after GameOver (rcssserver3d's AutomaticQuit). Unset: keep serving.
  std::optional<double> quitAfterGameOver;
  // Sync mode without any robot: before the first robot arrives, wait this long (wall clock) without
  // stepping, so that every run starts at cycle 0; after that (and whenever every robot has left) step in
  // real time, so that nothing waits forever and --stop-after is reached.
  std::chrono::milliseconds syncWait{60000};
  // Sync mode: do not step until this many players have joined (or syncWait has passed since the start),
  // so that a match does not begin before the last team has connected.
  int waitForPlayers = 0;
  double halfTime = 300;  // s of game time per half (naosoccersim.rb's RuleHalfTime)
};

}  // namespace roost::server
