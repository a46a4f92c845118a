// roost-server: the ODE stand-in for rcssserver3d.
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <iostream>

#include "roost/server/soccer_server.hpp"

namespace {

roost::server::SoccerServer* g_server = nullptr;

void onSignal(int) {
  if (g_server) g_server->stop();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"roost-server: a RoboCup 3D soccer server (rcssserver3d agent protocol) on ODE"};
  roost::server::ServerOptions options;
  double syncTimeoutSeconds = 5.0;
  double stopAfter = 0;
  app.add_option("--host", options.host, "address to listen on")->capture_default_str();
  app.add_option("--port", options.port, "agent port (0: pick a free one and print it)")
      ->capture_default_str();
  int monitorPort = 3200;
  app.add_option("--monitor-port", monitorPort,
                 "monitor/trainer port (0: pick a free one and print it; -1: none), docs/monitor.md")
      ->check(CLI::Range(-1, 65535))
      ->capture_default_str();
  app.add_option("--monitor-interval", options.monitorInterval, "send the scene to monitors every Nth cycle")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--sync", options.sync, "step as soon as every agent has sent (syn)");
  app.add_option("--sync-timeout", syncTimeoutSeconds, "sync mode: drop an agent silent for this long (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--seed", options.seed, "seed of every random choice (noise, spawn)")->capture_default_str();
  auto* stopOption = app.add_option("--stop-after", stopAfter, "exit 0 after this many simulated seconds")
                         ->check(CLI::PositiveNumber);
  app.add_option("--log", options.logFile, "write a JSON Lines game log (docs/game-log.md)");
  app.add_flag("--log-joints", options.logJoints, "include every agent's joint angles in the game log");
  double kickOffAfter = 0;
  auto* kickOffOption =
      app.add_option("--kickoff-after", kickOffAfter,
                     "kick off by itself after this many simulated seconds in BeforeKickOff (each half)")
          ->check(CLI::NonNegativeNumber);
  double quitAfterGameOver = 0;
  auto* quitOption = app.add_option("--quit-after-game-over", quitAfterGameOver,
                                    "exit 0 this many simulated seconds after GameOver (rcssserver3d's "
                                    "AutomaticQuit waits 10)")
                         ->check(CLI::NonNegativeNumber);
  double syncWaitSeconds = 60;
  app.add_option("--sync-wait", syncWaitSeconds,
                 "sync mode: wait this long (s) for the first robot before stepping in real time")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--wait-for-players", options.waitForPlayers,
                 "sync mode: do not step until this many players have joined (at most --sync-wait)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--half-time", options.halfTime, "game seconds per half (two halves)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--summary", options.printSummary,
               "print a summary of the match on standard output at the end");
  app.add_option(
         "--threads", options.threads,
         "ODE island threads (the same bits for any count; the faster of the pool and one thread is used)")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  app.add_flag(
      "!--no-adaptive-threads", options.adaptiveThreads,
      "with --threads > 1, step on the pool always instead of the faster of the pool and one thread");
  app.add_flag(
      "--overlap,!--no-overlap", options.overlapStep,
      "sync mode: step each island once its agents have answered instead of the whole world after the "
      "last (syn) (the same game; off by default)");
  app.add_flag(
      "--phase-times", options.phaseTimes,
      "at the end, log the main thread's CPU and wall time per phase of a cycle (perception, send, ...)");
  app.add_flag("--ground-truth", options.groundTruth, "add mypos, myorien and ballpos to See");
  app.add_flag("!--no-vision-noise", options.visionNoise, "turn off the noise of See");
  app.add_option("--max-frame", options.maxFrameSize, "largest accepted agent message (bytes)")
      ->check(CLI::Range(std::size_t{64}, std::size_t{16} << 20))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  options.syncTimeout = std::chrono::milliseconds(static_cast<long>(syncTimeoutSeconds * 1000));
  if (monitorPort < 0)
    options.monitorPort.reset();
  else
    options.monitorPort = static_cast<std::uint16_t>(monitorPort);
  if (stopOption->count() > 0) options.stopAfter = stopAfter;
  if (kickOffOption->count() > 0) options.kickOffAfter = kickOffAfter;
  if (quitOption->count() > 0) options.quitAfterGameOver = quitAfterGameOver;
  options.syncWait = std::chrono::milliseconds(static_cast<long>(syncWaitSeconds * 1000));

  std::signal(SIGPIPE, SIG_IGN);
  try {
    roost::server::SoccerServer server(options);
    g_server = &server;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    // Scripts and tests read the port from this line, so it goes to standard output, at once.
    std::printf("roost-server listening on port %u\n", static_cast<unsigned>(server.port()));
    if (server.monitorPort() != 0)
      std::printf("roost-server monitor on port %u\n", static_cast<unsigned>(server.monitorPort()));
    std::fflush(stdout);
    const int status = server.run();
    g_server = nullptr;
    return status;
  } catch (const std::exception& e) {
    std::cerr << "roost-server: " << e.what() << "\n";
    return 1;
  }
}
