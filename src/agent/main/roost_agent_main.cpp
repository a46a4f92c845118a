// roost-agent: one RoboCup 3D soccer player.
#include <CLI/CLI.hpp>

#include <spdlog/spdlog.h>

#include <csignal>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "roost/agent/agent.hpp"
#include "roost/agent/config.hpp"
#include "roost/agent/leaves.hpp"
#include "roost/agent/stop_signal.hpp"
#include "roost/behavior/check.hpp"
#include "roost/protocol/decode.hpp"

namespace {

int decode(const std::string& path) {
  if (path == "-") return roost::protocol::decodeMessages(std::cin, std::cout, std::cerr) == 0 ? 0 : 1;
  std::ifstream in(path);
  if (!in) {
    std::cerr << "roost-agent: cannot read " << path << "\n";
    return 2;
  }
  const std::size_t failed = roost::protocol::decodeMessages(in, std::cout, std::cerr);
  if (failed > 0) std::cerr << path << ": " << failed << " message(s) could not be decoded\n";
  return failed == 0 ? 0 : 1;
}

int check(const std::string& path) {
  roost::behavior::Registry registry;
  roost::agent::registerAgentBehaviors(registry);
  return roost::behavior::checkTreeFile(path, registry, std::cout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"roost-agent: a RoboCup 3D simulation soccer player (rcssserver3d protocol)"};
  roost::agent::AgentOptions options;
  std::string confPath = ROOST_DEFAULT_CONF;
  std::string decodePath, checkPath, logLevel = "info";
  int robotType = -1;
  double serverTimeout = 30;
  app.add_option("--host", options.host, "server address")->capture_default_str();
  app.add_option("--port", options.port, "server agent port")->capture_default_str();
  app.add_option("--team", options.player.team, "team name")->capture_default_str();
  app.add_option("--unum", options.player.unum, "uniform number (0: the server assigns one)")
      ->check(CLI::Range(0, 11))
      ->capture_default_str();
  app.add_option("--type", robotType, "robot type 0-4 (default: from the configuration)")
      ->check(CLI::Range(0, 4));
  app.add_option("--conf", confPath, "agent configuration (conf/agent.xml)")->capture_default_str();
  app.add_flag("--sync", options.player.sync, "append (syn) to every message (server in sync mode)");
  app.add_option("--belief-log", options.player.beliefLog,
                 "write the world model's belief every cycle to this JSON Lines file (docs/agent-log.md)");
  app.add_flag("--trace", options.player.trace,
               "log the behavior trace of every tick (with --log-level debug)");
  app.add_flag("--cpu-report", options.cpuReport,
               "at exit print the median, 99th percentile and maximum CPU time of a cycle");
  app.add_option("--record", options.recordPath,
                 "write every server message to FILE and every reply to FILE.replies, one per line");
  app.add_option("--server-timeout", serverTimeout, "exit when the server is silent this long (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--log-level", logLevel, "debug, info, warn or error")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}))
      ->capture_default_str();
  app.add_option("--decode", decodePath,
                 "print server messages (one per line, - for stdin) as JSON and exit");
  app.add_option("--check", checkPath, "print a behavior tree file and its problems, and exit");
  CLI11_PARSE(app, argc, argv);

  if (!decodePath.empty()) return decode(decodePath);
  if (!checkPath.empty()) return check(checkPath);

  spdlog::set_level(spdlog::level::from_str(logLevel));
  std::signal(SIGPIPE, SIG_IGN);
  roost::agent::installStopSignalHandlers();
  options.stopRequested = roost::agent::pendingStopSignal;
  if (robotType >= 0) options.player.robotType = robotType;
  options.serverTimeout = std::chrono::milliseconds(static_cast<long>(serverTimeout * 1000));
  try {
    const auto config = roost::agent::loadAgentConfig(confPath);
    return roost::agent::runAgent(options, config);
  } catch (const roost::agent::ConfigError& e) {
    std::cerr << "roost-agent: " << e.what() << "\n";
    return 2;
  } catch (const std::runtime_error& e) {
    std::cerr << "roost-agent: " << e.what() << "\n";
    return 2;
  }
}
