// Walking trials of conf/gaits/omni.xml in the in-process simulation, driven exactly as the agent drives
// the robot: MotionSystem::fromConf("conf"), fed the simulator's perception (joint angles, gyro, acc)
// every 20 ms cycle, its velocities sent with setJointVelocities. Outcomes, not costs: the counters are
// the figures of docs/motion.md; the CPU time only says what a trial costs.
//
// Every run: a type-0 Nao beamed at (-3, 0) (yaw varied by the seed, +-0.05 m of beam noise), 2 s in the
// walk_ready stance, then the requests. A run has fallen when the torso's centre drops below 0.22 m.
//
// BM_WalkRuns/runs:N: N runs (seeds 1..N) of 10 s at vx 0.3 (omni's full forward amplitude). Counters: falls,
// mean/min forward speed along the robot's initial heading. BM_Curve/seconds:S: vx 0.3, omega 0.15 (a 2 m
// radius asked) for S s; a circle fitted to the torso path (least squares): radius_m and rms_m (the path's
// distance from that circle). BM_Push/balance:B/speed_dm_s:V/runs:N: walking at vx 0.3 (or in place when
// ROOST_PUSH_INPLACE is set), after 3-4 s the robot is shoved from a random direction (front, back, left or
// right): the ball hits its torso, 0.30 m above the ground, at V/10 m/s on 5 consecutive cycles (the
// simulator has no push command; this is a trainer's ball, put just outside the torso each cycle); falls in N
// runs with the gait's balance feedback on (B=1) or off (B=0). ROOST_TRIAL_TRACE=1 prints every run.
// BM_AbruptChange/balance:B/runs:N: the request jumps every 1.0 s between random extremes (full forward,
// backward, sideways, turning, forward + turning) for 12 s; falls in N runs.
//
// Environment: ROOST_TRIAL_CONF=DIR reads DIR/gaits and DIR/motions instead of the repository's conf;
// ROOST_TRIAL_GAIN=G sets the controller gain (the agent's is 8). BM_Direction/dir:D: 10 s of full sideways
// (D=0 left, 1 right) or turning (2 left, 3 right) request; counters: speed (m/s) or turn rate (deg/s).
// ROOST_TRIAL_TYPE=T walks a robot of type T (0-4) instead of type 0; ROOST_TRIAL_SEED=S runs BM_Direction
// and BM_Curve with seed S (the beam yaw) instead of 1.
// BM_Collision/balance:B/mode:M/runs:N: two robots walking into each other (the match's most common fall,
// docs/motion.md "Falls in matches"); falls of each in N runs. Mode 2 (crossing) with ROOST_TRIAL_CROSSING=1.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Dense>

#include "motion_trial.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/sim/simulation.hpp"

namespace {

using namespace roost;
using motion::MotionInput;
using motion::MotionRequest;
using motion::MotionSystem;
using motion::WalkRequest;
using trial::inputFrom;
using trial::tiltDeg;
using trial::yawOf;

constexpr double kCycle = 0.02;

MotionSystem makeSystem(bool balance) {
  motion::MotionConfig config;
  config.autoGetUp = false;  // a fall ends the run's interest; getting up is bench_motion_trials' part
  config.balance = balance;
  // ROOST_TRIAL_GAIN: the controller gain (default the MotionSystem's 10; the agent's conf/agent.xml uses 8).
  if (const char* g = std::getenv("ROOST_TRIAL_GAIN")) config.gain = std::atof(g);
  return trial::loadMotionSystem(config);
}

int robotType() {
  const char* t = std::getenv("ROOST_TRIAL_TYPE");
  return t != nullptr ? std::clamp(std::atoi(t), 0, 4) : 0;
}

std::uint64_t directionSeed() {
  const char* s = std::getenv("ROOST_TRIAL_SEED");
  return s != nullptr ? static_cast<std::uint64_t>(std::max(1, std::atoi(s))) : 1;
}

struct Lcg {
  std::uint64_t s;
  double uniform(double lo, double hi) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(s >> 11) / 9007199254740992.0;
  }
};

struct RunResult {
  bool fell = false;
  Eigen::Vector2d moved = Eigen::Vector2d::Zero();  // in the robot's initial frame (x forward, y left)
  double turnDeg = 0;
  int selfCollisionCycles = 0;
  std::vector<Eigen::Vector2d> path;  // torso centre, field frame, every cycle of the walk
};

// request(t) gives the walk request t s after the walk started; event(sim, agent, t) may disturb the run.
using RequestFn = std::function<WalkRequest(double)>;
using EventFn = std::function<void(sim::Simulation&, sim::AgentId, double)>;

RunResult walkRun(std::uint64_t seed, bool balance, double seconds, const RequestFn& request,
                  const EventFn& event = {}) {
  Lcg rng{seed * 104729 + 17};
  sim::Simulation sim(sim::SimConfig{.seed = seed});
  const auto a = sim.addAgent(robotType());
  sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
  sim.beam(a, -3, 0, rng.uniform(-20, 20));
  auto motion = makeSystem(balance);
  MotionRequest req;
  RunResult r;
  constexpr int kStandCycles = 100;
  const int walkCycles = static_cast<int>(std::lround(seconds / kCycle));
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  double yaw0 = 0, lastYaw = 0, turn = 0;
  for (int c = 0; c < kStandCycles + walkCycles; ++c) {
    const auto in = inputFrom(sim.perceive(a), c * kCycle);
    const double t = (c - kStandCycles) * kCycle;
    if (c == kStandCycles) {
      start = sim.truth(a).torsoPosition;
      yaw0 = lastYaw = yawOf(sim.truth(a));
      req.kind = MotionRequest::Kind::kWalk;
    }
    if (c >= kStandCycles) {
      req.walk = request(t);
      if (event) event(sim, a, t);
    }
    const auto& out = motion.step(in, req);
    protocol::Action action;
    for (std::size_t i = 0; i < robot::kHingeCount; ++i)
      action.jointVelocities[i] = out.velocity[i];
    sim.setJointVelocities(a, action);
    sim.step();
    if (c < kStandCycles) continue;
    const auto truth = sim.truth(a);
    if (truth.torsoPosition.z() < 0.22) r.fell = true;
    if (!sim.selfCollisions(a).empty()) ++r.selfCollisionCycles;
    const double y = yawOf(truth);
    turn += std::remainder(y - lastYaw, 2 * robot::kPi);
    lastYaw = y;
    r.path.emplace_back(truth.torsoPosition.x(), truth.torsoPosition.y());
  }
  const Eigen::Vector3d d = sim.truth(a).torsoPosition - start;
  const Eigen::Rotation2Dd toLocal(-yaw0);
  r.moved = toLocal * Eigen::Vector2d(d.x(), d.y());
  r.turnDeg = robot::radToDeg(turn);
  return r;
}

void BM_WalkRuns(benchmark::State& state) {
  const int runs = static_cast<int>(state.range(0));
  constexpr double kSeconds = 10;
  int falls = 0;
  double sum = 0, slowest = 1e9;
  for (auto _ : state) {
    falls = 0;
    sum = 0;
    slowest = 1e9;
    for (int i = 0; i < runs; ++i) {
      const auto r = walkRun(static_cast<std::uint64_t>(i + 1), true, kSeconds, [](double) {
        return WalkRequest{0.3, 0, 0};
      });
      if (r.fell) ++falls;
      const double v = r.moved.x() / kSeconds;
      sum += v;
      slowest = std::min(slowest, v);
    }
  }
  state.counters["falls"] = falls;
  state.counters["runs"] = runs;
  state.counters["mean_vx_m_s"] = sum / runs;
  state.counters["min_vx_m_s"] = slowest;
}
BENCHMARK(BM_WalkRuns)->ArgNames({"runs"})->Arg(20)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_Direction(benchmark::State& state) {
  const int dir = static_cast<int>(state.range(0));
  const std::array<WalkRequest, 4> requests{{{0, 0.16, 0}, {0, -0.16, 0}, {0, 0, 0.9}, {0, 0, -0.9}}};
  RunResult r;
  for (auto _ : state) {
    r = walkRun(directionSeed(), true, 10, [&](double) { return requests[static_cast<std::size_t>(dir)]; });
  }
  state.counters["vx_m_s"] = r.moved.x() / 10;
  state.counters["vy_m_s"] = r.moved.y() / 10;
  state.counters["turn_deg_s"] = r.turnDeg / 10;
  state.counters["self_collision_cycles"] = r.selfCollisionCycles;
  state.counters["fell"] = r.fell;
}
BENCHMARK(BM_Direction)->ArgNames({"dir"})->DenseRange(0, 3)->Iterations(1)->Unit(benchmark::kMillisecond);

// Least-squares circle through the points (Kasa's algebraic fit): x^2 + y^2 + D x + E y + F = 0.
struct Circle {
  Eigen::Vector2d centre;
  double radius;
  double rms;
};
Circle fitCircle(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(pts.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    A(k, 0) = pts[i].x();
    A(k, 1) = pts[i].y();
    A(k, 2) = 1;
    b(k) = -pts[i].squaredNorm();
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  Circle c;
  c.centre = {-s(0) / 2, -s(1) / 2};
  c.radius = std::sqrt(std::max(0.0, c.centre.squaredNorm() - s(2)));
  double sq = 0;
  for (const auto& p : pts)
    sq += std::pow((p - c.centre).norm() - c.radius, 2);
  c.rms = std::sqrt(sq / static_cast<double>(pts.size()));
  return c;
}

void BM_Curve(benchmark::State& state) {
  const double seconds = static_cast<double>(state.range(0));
  Circle c{};
  RunResult r;
  for (auto _ : state) {
    // ROOST_CURVE_OMEGA: the turn request (rad/s) instead of 0.15 (v / omega = 2 m).
    const char* w = std::getenv("ROOST_CURVE_OMEGA");
    const double omega = w != nullptr ? std::atof(w) : 0.15;
    r = walkRun(directionSeed(), true, seconds, [&](double) { return WalkRequest{0.3, 0, omega}; });
    // The first second is the start (amplitude ramp, request rate limit): leave it out of the fit.
    const std::vector<Eigen::Vector2d> steady(r.path.begin() + 50, r.path.end());
    c = fitCircle(steady);
  }
  state.counters["radius_m"] = c.radius;
  state.counters["rms_m"] = c.rms;
  state.counters["turned_deg"] = r.turnDeg;
  state.counters["fell"] = r.fell;
}
BENCHMARK(BM_Curve)->ArgNames({"seconds"})->Arg(20)->Iterations(1)->Unit(benchmark::kMillisecond);

bool traceOn() {
  static const bool on = std::getenv("ROOST_TRIAL_TRACE") != nullptr;
  return on;
}

// A push: the ball hits the torso on this many consecutive cycles. In a check, 5 hits at 10 m/s from the
// side changed the walking torso's sideways speed by about 0.25 m/s.
constexpr int kPushCycles = 5;

void BM_Push(benchmark::State& state) {
  const bool balance = state.range(0) != 0;
  const double speed = static_cast<double>(state.range(1)) / 10.0;
  const int runs = static_cast<int>(state.range(2));
  const bool inPlace = std::getenv("ROOST_PUSH_INPLACE") != nullptr;
  int falls = 0, hits = 0;
  for (auto _ : state) {
    falls = hits = 0;
    for (int i = 0; i < runs; ++i) {
      Lcg rng{static_cast<std::uint64_t>(i + 1) * 7717};
      const double when = rng.uniform(3, 4);
      const int from = static_cast<int>(rng.uniform(0, 4));  // 0 front, 1 back, 2 left, 3 right
      int thrown = 0;
      const auto push = [&](sim::Simulation& sim, sim::AgentId a, double t) {
        if (thrown >= kPushCycles || t < when) return;
        ++thrown;
        const auto truth = sim.truth(a);
        const double yaw = yawOf(truth);
        const double dir = yaw + std::array{0.0, robot::kPi, robot::kPi / 2, -robot::kPi / 2}[from];
        // Just outside the torso in that direction, flying at it: it hits within this cycle.
        const Eigen::Vector3d aim(truth.torsoPosition.x(), truth.torsoPosition.y(), 0.30);
        const Eigen::Vector3d offset(std::cos(dir), std::sin(dir), 0);
        sim.setBall(aim + 0.13 * offset, -speed * offset);
      };
      const auto r = walkRun(
          static_cast<std::uint64_t>(i + 1), balance, 8,
          [&](double) {
            return WalkRequest{inPlace ? 0.0 : 0.3, 0, 0};
          },
          push);
      if (r.fell) ++falls;
      ++hits;
      if (traceOn())
        std::fprintf(stderr, "push run %d from %d at %.2f s: %s\n", i + 1, from, when,
                     r.fell ? "FELL" : "up");
    }
  }
  state.counters["falls"] = falls;
  state.counters["runs"] = hits;
}
BENCHMARK(BM_Push)
    ->ArgNames({"balance", "speed_dm_s", "runs"})
    ->ArgsProduct({{0, 1}, {200, 300, 400, 500}, {20}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

void BM_AbruptChange(benchmark::State& state) {
  const bool balance = state.range(0) != 0;
  const int runs = static_cast<int>(state.range(1));
  const std::array<WalkRequest, 8> extremes{{{0.3, 0, 0},
                                             {-0.3, 0, 0},
                                             {0, 0.16, 0},
                                             {0, -0.16, 0},
                                             {0, 0, 0.9},
                                             {0, 0, -0.9},
                                             {0.3, 0, 0.3},
                                             {0.3, 0, -0.3}}};
  int falls = 0;
  for (auto _ : state) {
    falls = 0;
    for (int i = 0; i < runs; ++i) {
      Lcg rng{static_cast<std::uint64_t>(i + 1) * 31337};
      std::vector<WalkRequest> sequence;
      for (int k = 0; k < 12; ++k)
        sequence.push_back(extremes[static_cast<std::size_t>(rng.uniform(0, 8)) % extremes.size()]);
      const auto r = walkRun(static_cast<std::uint64_t>(i + 1), balance, 12, [&](double t) {
        return sequence[std::min(sequence.size() - 1, static_cast<std::size_t>(t))];
      });
      if (r.fell) ++falls;
    }
  }
  state.counters["falls"] = falls;
  state.counters["runs"] = runs;
}
BENCHMARK(BM_AbruptChange)
    ->ArgNames({"balance", "runs"})
    ->ArgsProduct({{0, 1}, {20}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// Two robots walking into each other, as in a match's crowd at the ball: A walks forward at vx 0.3 from
// (-3, 0) towards +x; B, 1.2 m ahead and offset sideways by the seed (up to +-0.15 m), walks towards A
// (mode 0), stands in the walk (stepping in place, mode 1), or walks across A's path from the side
// (mode 2, B starts 0.6 m to the side and 0.7 m ahead, walking at vx 0.3 towards A's path). Both keep
// their request through the contact for 6 s. Counters: falls of A and B (torso below 0.22 m).
void BM_Collision(benchmark::State& state) {
  const bool balance = state.range(0) != 0;
  const int mode = static_cast<int>(state.range(1));
  const int runs = static_cast<int>(state.range(2));
  int fallsA = 0, fallsB = 0;
  for (auto _ : state) {
    fallsA = fallsB = 0;
    for (int i = 0; i < runs; ++i) {
      const auto seed = static_cast<std::uint64_t>(i + 1);
      Lcg rng{seed * 7919 + 3};
      sim::Simulation sim(sim::SimConfig{.seed = seed});
      const auto a = sim.addAgent(robotType());
      const auto b = sim.addAgent(robotType());
      sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
      sim.setTeam(b, 2, protocol::Side::kLeft, "Roost");
      const double offset = rng.uniform(-0.15, 0.15);
      sim.beam(a, -3, 0, rng.uniform(-5, 5));
      if (mode == 2) {
        sim.beam(b, -2.3, 0.6 + offset, -90 + rng.uniform(-10, 10));
      } else {
        sim.beam(b, -1.8, offset, 180 + rng.uniform(-10, 10));
      }
      auto ma = makeSystem(balance);
      auto mb = makeSystem(balance);
      MotionRequest ra, rb;
      bool fellA = false, fellB = false;
      double closest = 1e9;
      constexpr int kStand = 100, kWalk = 300;
      for (int c = 0; c < kStand + kWalk; ++c) {
        if (c == kStand) {
          ra.kind = rb.kind = MotionRequest::Kind::kWalk;
          ra.walk = WalkRequest{0.3, 0, 0};
          rb.walk = mode == 1 ? WalkRequest{0, 0, 0} : WalkRequest{0.3, 0, 0};
        }
        for (auto [id, m, r] : {std::tuple{a, &ma, &ra}, std::tuple{b, &mb, &rb}}) {
          const auto& out = m->step(inputFrom(sim.perceive(id), c * kCycle), *r);
          protocol::Action action;
          for (std::size_t j = 0; j < robot::kHingeCount; ++j)
            action.jointVelocities[j] = out.velocity[j];
          sim.setJointVelocities(id, action);
        }
        sim.step();
        if (c < kStand) continue;
        if (sim.truth(a).torsoPosition.z() < 0.22) fellA = true;
        if (sim.truth(b).torsoPosition.z() < 0.22) fellB = true;
        closest =
            std::min(closest, (sim.truth(a).torsoPosition - sim.truth(b).torsoPosition).head<2>().norm());
      }
      fallsA += fellA;
      fallsB += fellB;
      if (traceOn())
        std::fprintf(stderr, "collision mode %d run %d: A %s, B %s, closest %.2f m\n", mode, i + 1,
                     fellA ? "FELL" : "up", fellB ? "FELL" : "up", closest);
    }
  }
  state.counters["falls_a"] = fallsA;
  state.counters["falls_b"] = fallsB;
  state.counters["runs"] = runs;
}
BENCHMARK(BM_Collision)
    ->ArgNames({"balance", "mode", "runs"})
    ->ArgsProduct({{0, 1}, {0, 1}, {20}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
// The crossing (mode 2) only with ROOST_TRIAL_CROSSING set: the smoke test runs every registered trial.
const bool kCrossingRegistered = [] {
  if (std::getenv("ROOST_TRIAL_CROSSING") == nullptr) return false;
  benchmark::RegisterBenchmark("BM_Collision", BM_Collision)
      ->ArgNames({"balance", "mode", "runs"})
      ->ArgsProduct({{0, 1}, {2}, {20}})
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
