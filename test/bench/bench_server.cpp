// The 22-robot match: roost-server in sync mode with 22 real roost-agent processes (11 a side), measured
// as simulated seconds per wall second from the moment all 22 have joined, beside the bare ODE floor for
// 22 Nao in-process (collision + dWorldStep only) in the same run. Figures: docs/performance.md "## server".
//
// Args of BM_Match22: kick-off (0: they hold their posture in BeforeKickOff, 1: they play after a kick-off),
// ODE island threads of the server, overlap (0: --no-overlap, the default since session 8, the whole world
// stepped after the last (syn); 1: --overlap, islands stepped as their agents answer; in BeforeKickOff,
// where beams are allowed, both are the same). The rate is read from the monitor stream (one frame per
// simulated second, --monitor-interval 50), so the monitor costs next to nothing.

#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "roost/net/connection.hpp"
#include "roost/server/game_log.hpp"
#include "roost/sim/simulation.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Simulated seconds measured after all 22 have joined: 20, or ROOST_BENCH_MATCH_SECONDS (the ctest smoke
// run sets 2: it checks that the match runs, the measurement is the full run's).
double simulatedSeconds() {
  const char* env = std::getenv("ROOST_BENCH_MATCH_SECONDS");
  const double s = env != nullptr ? std::atof(env) : 20.0;
  return std::isfinite(s) && s > 0 ? s : 20.0;
}

// A child process in its own process group, killed with the group when destroyed.
class Child {
 public:
  Child(const std::vector<std::string>& argv, bool captureStdout) {
    int fds[2] = {-1, -1};
    if (captureStdout && ::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::setpgid(0, 0);
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(captureStdout ? fds[1] : null, 1);
      ::dup2(null, 2);
      std::vector<char*> args;
      for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    ::setpgid(pid_, pid_);
    if (captureStdout) {
      ::close(fds[1]);
      out_ = fds[0];
    }
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(-pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // The number at the end of the first stdout line containing needle.
  int readNumberAfter(const std::string& needle) {
    const auto deadline = Clock::now() + 20s;
    while (Clock::now() < deadline) {
      const auto nl = buffer_.find('\n');
      if (nl != std::string::npos) {
        const std::string line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        if (line.find(needle) != std::string::npos) return std::stoi(line.substr(line.rfind(' ') + 1));
        continue;
      }
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, 1000) <= 0) continue;
      char chunk[512];
      const ssize_t n = ::read(out_, chunk, sizeof chunk);
      if (n <= 0) break;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
    throw std::runtime_error("roost-server did not print '" + needle + "'");
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string buffer_;
};

std::optional<double> headerTime(const std::string& frame) {
  const auto pos = frame.find("(time ");
  if (pos == std::string::npos) return std::nullopt;
  return std::strtod(frame.c_str() + pos + 6, nullptr);
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1))
    ++n;
  return n;
}

void BM_Match22(benchmark::State& state) {
  const bool kickOff = state.range(0) != 0;
  const std::string threads = std::to_string(state.range(1));
  const bool overlap = state.range(2) != 0;
  double simulated = 0, wall = 0;
  for (auto _ : state) {
    std::vector<std::string> serverArgs{
        ROOST_SERVER_BIN,     "--sync", "--port",         "0",  "--monitor-port", "0",
        "--monitor-interval", "50",     "--sync-timeout", "20", "--threads",      threads};
    if (kickOff) serverArgs.insert(serverArgs.end(), {"--kickoff-after", "3"});
    serverArgs.push_back(overlap ? "--overlap" : "--no-overlap");
    Child server(serverArgs, true);
    const int port = server.readNumberAfter("listening on port");
    const int monitorPort = server.readNumberAfter("monitor on port");
    auto monitor = roost::net::Connection::connect("127.0.0.1", static_cast<std::uint16_t>(monitorPort), 5s);
    if (!monitor) {
      state.SkipWithError(("monitor: " + monitor.error()).c_str());
      return;
    }
    std::vector<std::unique_ptr<Child>> agents;
    for (int i = 0; i < 22; ++i) {
      agents.push_back(std::make_unique<Child>(
          std::vector<std::string>{ROOST_AGENT_BIN, "--host", "127.0.0.1", "--port", std::to_string(port),
                                   "--team", i < 11 ? "Left" : "Right", "--unum", std::to_string(i % 11 + 1),
                                   "--sync", "--conf", std::string(ROOST_SOURCE_DIR) + "/conf/agent.xml"},
          false));
    }
    // From the first frame with all 22 robots to simulatedSeconds() later.
    std::optional<double> startSim;
    Clock::time_point startWall;
    bool full = false;
    for (;;) {
      const auto r = monitor->receiveFrame(60s);
      if (!r.ok()) {
        state.SkipWithError(("monitor stream ended: " + r.reason).c_str());
        return;
      }
      const auto t = headerTime(r.payload);
      if (r.payload.find("(RSG 0 1)") != std::string::npos) full = count(r.payload, "models/naobody") == 22;
      if (!t || !full) continue;
      if (!startSim) {
        startSim = *t;
        startWall = Clock::now();
      } else if (*t - *startSim >= simulatedSeconds() - 1e-6) {
        simulated += *t - *startSim;
        wall += std::chrono::duration<double>(Clock::now() - startWall).count();
        break;
      }
    }
  }
  state.counters["sim_s_per_wall_s"] = simulated / wall;
  state.counters["wall_ms_per_cycle"] = wall / simulated * 20.0;
}
BENCHMARK(BM_Match22)
    ->ArgNames({"kickoff", "threads", "overlap"})
    ->Args({0, 1, 1})
    ->Args({1, 1, 1})
    ->Args({1, 1, 0})
    ->Args({0, 2, 1})
    ->Args({1, 2, 1})
    ->Args({1, 2, 0})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// The floor in the same run: 22 Nao on the same kind of world, collision and dWorldStep only, wall time.
// Args: ODE island threads, adaptive (1: the faster of the pool and one thread, as the server; 0: the pool).
void BM_OdeFloor22(benchmark::State& state) {
  roost::sim::Simulation sim(roost::sim::SimConfig{.threads = static_cast<unsigned>(state.range(0)),
                                                   .adaptiveThreads = state.range(1) != 0});
  for (int i = 0; i < 22; ++i) {
    const auto a = sim.addAgent(0);
    sim.setTeam(a, i % 11 + 1, i < 11 ? roost::protocol::Side::kLeft : roost::protocol::Side::kRight,
                i < 11 ? "A" : "B");
    sim.beam(a, -1.0 - 1.2 * (i % 11), -6 + 1.2 * (i % 11), 0);
  }
  for (int c = 0; c < 50; ++c)
    sim.step();
  for (auto _ : state)
    sim.stepPhysicsOnly();
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 0.02, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OdeFloor22)
    ->ArgNames({"threads", "adaptive"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->MinTime(3)  // adaptive: long enough for its first two trial windows (25 steps each) not to dominate
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// One game log line of a 22-robot cycle (what the server formats every cycle; the full match log is ~95 MB).
void BM_GameLogLine22(benchmark::State& state) {
  roost::server::LoggedCycle c;
  c.time = 123.46;
  c.gameTime = 120.5;
  c.mode = "PlayOn";
  c.ball = {1.2345, -2.3456, 0.042};
  for (int i = 0; i < 22; ++i) {
    roost::server::LoggedAgent a;
    a.team = i < 11 ? "left" : "right";
    a.teamName = i < 11 ? "Roost" : "Baseline";
    a.unum = i % 11 + 1;
    a.pos = {-10.0 + 0.917 * i, 5.0 - 0.4567 * i, 0.3812};
    a.quat = {0.70711, -0.00062, 0.00062, -0.70711};
    c.agents.push_back(a);
  }
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string line = roost::server::formatLogLine(c);
    bytes += line.size();
    benchmark::DoNotOptimize(line.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_GameLogLine22)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
