#pragma once

#include <cstdint>

namespace roost::sim {

struct SimConfig {
  std::uint64_t seed = 1;
  double startTime = 0;   // (time (now ...)) of cycle 0
  bool beamNoise = true;  // uniform +-0.05 m, +-10 deg on every beam, as rcssserver3d
  bool visionNoise = true;
  int visionInterval = 3;          // See every this many cycles; 0 turns vision off
  bool groundTruthVision = false;  // mypos, myorien, ballpos in See (off in competition)
  // Threads for ODE's island processing in dWorldStep (each robot apart from the others is an island,
  // robots touching each other or the ball share one). Each island is stepped in one thread, so any count
  // gives the same bits as 1 (tools/sim/src/island_stepper.hpp says how, docs/sim.md why ODE's own
  // threading does not).
  unsigned threads = 1;
  // With threads > 1: time the steps and use whichever of the pool and the calling thread is faster under
  // the machine's load (island_stepper.hpp); false always uses the pool. Either way the same bits.
  bool adaptiveThreads = true;
};

}  // namespace roost::sim
