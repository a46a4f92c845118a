// World model update cost per cycle. The input is the longest recorded server message (BeforeKickOff, a See
// with 22 players, ball, flags and lines, both feet, hear) parsed once with roost::protocol; its hear
// lines are replaced by one teammate message in our own say format so that it is decoded and fused like in
// a match. The time advances 20 ms per iteration so every filter predicts, as in a real cycle.
// Run: build/bin/bench_world --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// (figures in docs/performance.md, section "world")
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include <benchmark/benchmark.h>

#include "roost/protocol/perception_codec.hpp"
#include "roost/world/head_control.hpp"
#include "roost/world/world_model.hpp"

namespace {

using roost::protocol::Perception;
using roost::world::WorldModel;

const Perception& fullSeePerception() {
  static const Perception perception = [] {
    const std::string path = std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/server_to_agent.txt";
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::cerr << "cannot open " << path << "\n";
      std::exit(1);
    }
    std::string line, longest;
    while (std::getline(in, line)) {
      if (line.size() > longest.size()) longest = line;
    }
    Perception p;
    const auto report = roost::protocol::parsePerception(longest, p);
    if (!report.ok() || !p.vision) {
      std::cerr << "longest message did not parse into a See\n";
      std::exit(1);
    }
    roost::world::TeamMessage mate;
    mate.unum = 2;
    mate.pose = {{-5, 1}, 0.2};
    mate.poseSigma = 0.1;
    mate.ball = roost::world::TeamMessage::Ball{{0, 0}, {0, 0}, 0.1, 0.2};
    p.heard.clear();
    p.heard.push_back({"UTA", 0, false, -12.5, roost::world::encodeTeamMessage(mate)});
    return p;
  }();
  return perception;
}

WorldModel makeWorld() {
  roost::world::WorldModelConfig config;
  config.teamName = "UTA";
  config.unum = 1;
  config.side = roost::protocol::Side::kLeft;
  return WorldModel(config);
}

void BM_WorldUpdateFullSee(benchmark::State& state) {
  Perception p = fullSeePerception();
  WorldModel world = makeWorld();
  double t = *p.time;
  for (auto _ : state) {
    t += 0.02;
    p.time = t;
    benchmark::DoNotOptimize(world.update(p));
  }
  state.counters["players"] = static_cast<double>(p.vision->players.size());
  state.counters["lines"] = static_cast<double>(p.vision->lines.size());
  state.counters["landmarks"] = static_cast<double>(p.vision->landmarks.size());
}
BENCHMARK(BM_WorldUpdateFullSee);

// The two cycles in three without a See.
void BM_WorldUpdateNoSee(benchmark::State& state) {
  Perception p = fullSeePerception();
  WorldModel world = makeWorld();
  world.update(p);
  p.vision.reset();
  double t = *p.time;
  for (auto _ : state) {
    t += 0.02;
    p.time = t;
    benchmark::DoNotOptimize(world.update(p));
  }
}
BENCHMARK(BM_WorldUpdateNoSee);

void BM_HeadControlDecide(benchmark::State& state) {
  Perception p = fullSeePerception();
  WorldModel world = makeWorld();
  world.update(p);
  roost::world::HeadControl head;
  for (auto _ : state)
    benchmark::DoNotOptimize(head.decide(world));
}
BENCHMARK(BM_HeadControlDecide);

void BM_SayMessage(benchmark::State& state) {
  WorldModel world = makeWorld();
  world.update(fullSeePerception());
  for (auto _ : state)
    benchmark::DoNotOptimize(world.sayMessage());
}
BENCHMARK(BM_SayMessage);

}  // namespace

BENCHMARK_MAIN();
