// The hand-over from a finished get-up to the walk, with the real agent in the loop: the integration
// test MotionTest.GetsUpAfterBeingDroppedWhileWalking (get_up when fallen, else walk at full speed; the
// walking robot lifted to 0.9 m and let go) replayed in process, with the drop swept over consecutive
// cycles so that every phase of the gait is hit. In the integration test the
// cycle the trainer's command lands in depends on the wall clock; here it is the parameter.
//
// Each run: a roost::agent::Player (the agent without its socket) reads a conf written like the
// integration test's (player 1, type T, controller gain 8, the repository's motions and gaits) and is
// fed the simulator's perception as the server writes it; its reply is parsed and applied as the server
// applies it (joint velocities, beam). At 5 s + k cycles the robot is placed upright 0.9 m up (what the
// trainer's (agent (pos X Y 0.9)) does) and falls.
//
// BM_DropHandOver/type:T/drops:N: N drops (ROOST_TRIAL_N; 1 by default, for the ctest smoke run), the k-th
// (k = 0..N-1) at 5 s + 7 k cycles (7 cycles = 0.14 s against the gait's 0.43 s cycle: the drops spread
// over its phase and over 5-12 s of walking). Counters: fell (the torso went
// below 0.2 m), up_in_8s (upright held 1 s, the hold starting within 8 s of the fall, the integration
// test's criterion), stayed_up (of those, upright in every cycle from the hold's start to the end of the
// run, 20 s after the drop), worst_up_s (the latest such start, s after the fall), and refalls (falls after
// the first get-up, summed). ROOST_TRIAL_TRACE=1 prints each run (2: every 0.1 s); ROOST_TRIAL_END=S runs
// S s after the drop instead of 20; ROOST_TRIAL_DROP=k runs only drop k. Play runs (PlayOn) with
// roost-server's self-collision foul (trial::SelfCollisionReferee; ROOST_TRIAL_SELF_COLLISION=0 switches it
// off, as in the integration test, whose play mode stays BeforeKickOff); counter fouls: summed over the runs.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "motion_trial.hpp"
#include "roost/agent/config.hpp"
#include "roost/agent/player.hpp"
#include "roost/protocol/action_codec.hpp"
#include "roost/protocol/perception_codec.hpp"
#include "roost/sim/simulation.hpp"

namespace {

using namespace roost;

constexpr double kCycle = 0.02;
using trial::sanityFailed;

int traceLevel() {
  static const int level = [] {
    const char* t = std::getenv("ROOST_TRIAL_TRACE");
    return t != nullptr ? std::max(1, std::atoi(t)) : 0;
  }();
  return level;
}

// The integration test's conf, for robot type `type`, in a fresh folder under the temp directory.
std::string writeConf(int type) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("roost_handover_" + std::to_string(::getpid()) + "_" + std::to_string(type));
  std::filesystem::create_directories(dir);
  for (const char* sub : {"motions", "gaits"}) {
    std::filesystem::remove(dir / sub);
    std::filesystem::create_directory_symlink(trial::confDir() / sub, dir / sub);
  }
  std::ofstream(dir / "agent.xml") << "<?xml version=\"1.0\"?>\n<agent>\n  <controller gain=\""
                                   << trial::trialGain() << "\"/>\n  <players><player unum=\"1\" type=\""
                                   << type
                                   << "\" class=\"probe\" x=\"-6\" y=\"0\"/></players>\n"
                                      "  <player-classes default=\"probe\"><class name=\"probe\" "
                                      "tree=\"probe.xml\"/></player-classes>\n</agent>\n";
  std::ofstream(dir / "probe.xml") << R"(<?xml version="1.0" encoding="UTF-8"?>
<behaviors root="probe">
  <behavior name="probe">
    <step><slot><loop name="body_loop"><use ref="body"/></loop></slot></step>
  </behavior>
  <priority name="body" preempt="always">
    <leaf name="recover" type="get_up" when="fallen" commit="true"/>
    <leaf name="forward" type="walk" vx="1"/>
  </priority>
</behaviors>
)";
  return (dir / "agent.xml").string();
}

struct Run {
  bool fell = false;
  double fellAt = 0;
  double upAt = -1;       // start of the first 1 s upright hold after the fall
  bool stayedUp = false;  // upright from upAt to the end
  int refalls = 0;        // torso below 0.2 m again after having been upright (held 1 s or not)
  int fouls = 0;          // self-collision fouls
};

bool upright(const sim::AgentTruth& t) {
  return t.torsoPosition.z() > 0.3 && trial::tiltDeg(t) < 25;
}

Run dropRun(const std::string& conf, int type, int dropCycle, double endTime) {
  sim::Simulation sim(sim::SimConfig{.seed = 5});
  const auto a = sim.addAgent(type);
  sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
  trial::SelfCollisionReferee referee(sim);
  agent::PlayerOptions options;
  options.team = "Roost";
  options.unum = 1;
  options.sync = true;
  agent::Player player(options, agent::loadAgentConfig(conf));
  const int drop = static_cast<int>(std::lround(5.0 / kCycle)) + 7 * dropCycle;
  const int cycles = drop + static_cast<int>(std::lround(endTime / kCycle));
  std::string message;
  protocol::Action action;
  Run r;
  double upSince = -1;
  bool wasUp = false, down = false;
  for (int c = 0; c < cycles; ++c) {
    message.clear();
    if (auto error = protocol::writePerception(sim.perceive(a), message)) {
      std::fprintf(stderr, "perception: %s\n", error->c_str());
      break;
    }
    const std::string reply = player.onMessage(message);
    action = {};
    protocol::parseAction(reply, action);
    sim.setJointVelocities(a, action);
    if (action.beam) sim.beam(a, action.beam->x, action.beam->y, action.beam->rotDeg);
    if (c == drop) {
      const auto t = sim.truth(a);
      sim.place(a, {t.torsoPosition.x(), t.torsoPosition.y(), 0.9}, robot::radToDeg(trial::yawOf(t)));
    }
    sim.step();
    referee.update();
    r.fouls = referee.fouls();
    const auto t = sim.truth(a);
    const double now = sim.time();
    if (traceLevel() >= 2 && c > drop && c % 5 == 0) {
      const auto& m = player.motion();
      const Eigen::Vector3d up = t.torsoOrientation.inverse() * Eigen::Vector3d::UnitZ();
      std::fprintf(
          stderr,
          "    t=%.2f z=%.3f tilt=%.0f up(torso) %.2f %.2f world %s, %s line %zu, gait %s %.2f, req %d\n",
          now, t.torsoPosition.z(), trial::tiltDeg(t), up.x(), up.y(),
          player.world().fallen() ? "fallen" : "up", m.scriptActive() ? m.activeScript().c_str() : "-",
          m.scriptPlayer().lineIndex(), m.gait().idle() ? "idle" : "on", m.gait().envelope(),
          static_cast<int>(player.motionRequest().kind));
    }
    if (!r.fell) {
      if (c > drop && t.torsoPosition.z() < 0.2) {
        r.fell = true;
        r.fellAt = now;
        down = true;
      }
      continue;
    }
    const bool up = upright(t);
    if (up) wasUp = true;
    if (t.torsoPosition.z() < 0.2) {
      if (!down && wasUp) ++r.refalls;
      down = true;
    } else if (up) {
      down = false;
    }
    if (r.upAt >= 0) {
      if (!up) r.stayedUp = false;
      continue;
    }
    if (!up) {
      upSince = -1;
      continue;
    }
    if (upSince < 0) upSince = now;
    if (now - upSince >= 1.0) {
      r.upAt = upSince;
      r.stayedUp = true;
    }
  }
  if (traceLevel() >= 1) {
    std::fprintf(stderr, "type %d drop %d (t=%.2f): %s fell %.2f up %.2f (%.2f s) %s, refalls %d, fouls %d\n",
                 type, dropCycle, drop * kCycle, r.fell ? "" : "NO FALL", r.fellAt, r.upAt, r.upAt - r.fellAt,
                 r.stayedUp ? "stayed up" : "LYING AGAIN", r.refalls, r.fouls);
  }
  return r;
}

void BM_DropHandOver(benchmark::State& state) {
  const int type = static_cast<int>(state.range(0));
  const char* n = std::getenv("ROOST_TRIAL_N");
  const int drops = n != nullptr ? std::atoi(n) : static_cast<int>(state.range(1));
  const char* end = std::getenv("ROOST_TRIAL_END");
  const double endTime = end != nullptr ? std::atof(end) : 20.0;  // s after the drop
  const auto conf = writeConf(type);
  const char* only = std::getenv("ROOST_TRIAL_DROP");  // one drop cycle only (for a trace)
  int fell = 0, upIn8 = 0, stayed = 0, refalls = 0, fouls = 0;
  double worst = 0;
  for (auto _ : state) {
    for (int k = 0; k < drops; ++k) {
      if (only != nullptr && std::atoi(only) != k) continue;
      const Run r = dropRun(conf, type, k, endTime);
      fouls += r.fouls;
      if (!r.fell) continue;
      ++fell;
      refalls += r.refalls;
      if (r.upAt < 0 || r.upAt - r.fellAt >= 8.0) continue;
      ++upIn8;
      worst = std::max(worst, r.upAt - r.fellAt);
      if (r.stayedUp) ++stayed;
    }
  }
  state.counters["drops"] = drops;
  state.counters["fell"] = fell;
  state.counters["up_in_8s"] = upIn8;
  state.counters["stayed_up"] = stayed;
  state.counters["worst_up_s"] = worst;
  state.counters["refalls"] = refalls;
  state.counters["fouls"] = fouls;
  // The integration test's case: a failure is a regression, reported in the exit code (the ctest smoke).
  if (type == 0 && stayed < drops && only == nullptr) {
    state.SkipWithError("type 0: a drop after which the robot was not up within 8 s and staying up");
    sanityFailed = true;
  }
}
BENCHMARK(BM_DropHandOver)
    ->ArgNames({"type", "drops"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  return roost::trial::runBenchmarks(argc, argv);
}
