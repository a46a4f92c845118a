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
  // Threads for ODE's island processing in dWorldStep (each robot apart from the others is an island);
  // 1 steps in the calling thread only. More than 1 gives up bit-identical replays: ODE's threaded stepper
  // sums in an order that depends on thread timing, so runs differ in the last bits (and then diverge).
  unsigned threads = 1;
};

}  // namespace roost::sim
