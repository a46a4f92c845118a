#include "roost/agent/agent.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <optional>
#include <string_view>

#include "roost/agent/cycle_cpu.hpp"
#include "roost/net/connection.hpp"

namespace roost::agent {

namespace {

// --record: the server's messages and our replies, one per line each, in two files.
class Recorder {
 public:
  explicit Recorder(const std::string& path) {
    if (path.empty()) return;
    in_ = std::fopen(path.c_str(), "w");
    out_ = std::fopen((path + ".replies").c_str(), "w");
  }
  ~Recorder() {
    if (in_) std::fclose(in_);
    if (out_) std::fclose(out_);
  }
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;
  bool failed(const std::string& path) const { return !path.empty() && (!in_ || !out_); }
  void message(std::string_view text) { line(in_, text); }
  void reply(std::string_view text) { line(out_, text); }

 private:
  static void line(std::FILE* f, std::string_view text) {
    if (!f) return;
    // A line a message: newlines (never sent by the servers) would split it, so they become spaces.
    for (const char c : text)
      std::fputc(c == '\n' ? ' ' : c, f);
    std::fputc('\n', f);
  }
  std::FILE* in_ = nullptr;
  std::FILE* out_ = nullptr;
};

int stopRequested(const AgentOptions& options) {
  return options.stopRequested ? options.stopRequested() : 0;
}

std::string signalName(int signal) {
  if (signal == SIGTERM) return "SIGTERM";
  if (signal == SIGINT) return "SIGINT";
  return "signal " + std::to_string(signal);
}

// The next frame within options.serverTimeout, waiting in slices of at most kStopPollInterval so that a
// stop request is seen soon; nullopt (and the request in stopSignal) when one came first. A slice that
// times out leaves the connection as it was, so a frame arriving across slices is not lost.
std::optional<net::Received> receiveOrStop(net::Connection& connection, const AgentOptions& options,
                                           int& stopSignal) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + options.serverTimeout;
  for (;;) {
    if ((stopSignal = stopRequested(options)) != 0) return std::nullopt;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    net::Received message =
        connection.receiveFrame(std::clamp(left, std::chrono::milliseconds(0), kStopPollInterval));
    if (message.status != net::Status::kTimeout) return message;
    if (left <= kStopPollInterval) {
      message.reason = "no frame within " + std::to_string(options.serverTimeout.count()) + " ms";
      return message;
    }
  }
}

}  // namespace

int runAgent(const AgentOptions& options, const AgentConfig& config) {
  const std::string name = "agent " + options.player.team + " #" + std::to_string(options.player.unum);
  auto logger = spdlog::get(name);
  if (!logger) logger = spdlog::stderr_color_mt(name);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  LogSink sink = [logger](LogLevel level, const std::string& text) {
    switch (level) {
      case LogLevel::kDebug:
        logger->debug("{}", text);
        break;
      case LogLevel::kInfo:
        logger->info("{}", text);
        break;
      case LogLevel::kWarn:
        logger->warn("{}", text);
        break;
      case LogLevel::kError:
        logger->error("{}", text);
        break;
    }
  };

  Player player(options.player, config, sink);
  CycleCpu cpu;
  struct CpuReport {
    const CycleCpu& cpu;
    bool on;
    ~CpuReport() {
      if (on) std::fprintf(stderr, "%s\n", cpu.report().c_str());
    }
  } cpuReport{cpu, options.cpuReport};
  Recorder recorder(options.recordPath);
  if (recorder.failed(options.recordPath)) {
    logger->error("cannot write the record {}", options.recordPath);
    return 1;
  }
  auto connection = net::Connection::connect(options.host, options.port, options.connectTimeout);
  if (!connection) {
    logger->error("cannot connect to the server: {}", connection.error());
    return 1;
  }
  logger->info("connected to {}:{} as robot type {}", options.host, options.port, player.robotType());
  if (auto sent = connection->sendFrame(player.greeting()); !sent.ok()) {
    logger->error("cannot send to the server: {}", sent.reason);
    return 1;
  }
  for (;;) {
    int stopSignal = 0;
    std::optional<net::Received> received = receiveOrStop(*connection, options, stopSignal);
    if (!received) {
      logger->info("stopped by {} after {} cycles; leaving the server", signalName(stopSignal),
                   player.cyclesSeen());
      connection->close();
      return 0;
    }
    net::Received& message = *received;
    if (message.status == net::Status::kClosed) {
      logger->info("the server closed the connection ({}) after {} cycles; exiting", message.reason,
                   player.cyclesSeen());
      return 0;
    }
    if (!message.ok()) {
      logger->error("lost the server: {} ({})", message.reason, net::statusName(message.status));
      return 1;
    }
    const double before = options.cpuReport ? CycleCpu::threadSeconds() : 0.0;
    const std::string reply = player.onMessage(message.payload);
    if (options.cpuReport) cpu.add(CycleCpu::threadSeconds() - before);
    recorder.message(message.payload);
    recorder.reply(reply);
    if (reply.empty()) continue;
    if (auto sent = connection->sendFrame(reply); !sent.ok()) {
      if (sent.status == net::Status::kClosed) {
        logger->info("the server closed the connection ({}); exiting", sent.reason);
        return 0;
      }
      logger->error("cannot send to the server: {}", sent.reason);
      return 1;
    }
  }
}

}  // namespace roost::agent
