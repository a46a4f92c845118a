#pragma once
// Where roost-server's main thread spends its time (--phase-times): every switch of phase reads the
// thread's CPU clock and the wall clock and charges what passed to the phase it leaves, so the phases add
// up to the whole run. Off by default (no clock is read then).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace roost::server {

class PhaseTimes {
 public:
  enum Phase : std::size_t {
    kWait,      // in poll(): waiting for the agents' frames (wall only, nearly no CPU)
    kParse,     // the agents' frames: parsing, actions, readyToStep
    kJoin,      // robots entering, say
    kStep,      // Simulation::step (with the overlap: what is left of it, and waiting for the batches)
    kReferee,   // the referee and its events
    kRecord,    // the game log line and the summary
    kMonitors,  // monitor frames
    kPrepare,   // prepareStep: collision, vision gathering, the islands (overlap only)
    kPerceive,  // Simulation::perceive for every agent
    kWrite,     // the perceptions' S-expressions
    kSend,      // net::Server::send
    kOther,     // everything else of the loop
    kCount
  };

  void enable();
  bool enabled() const { return on_; }
  // Charges the time since the last switch to the current phase and enters next; returns the phase left.
  Phase enter(Phase next) {
    if (!on_) return current_;
    return switchTo(next);
  }
  // "phase CPU/wall ms a cycle" for every phase, the main thread's CPU and the process's (so the other
  // threads': the island batches, the ODE pool).
  std::string report(std::uint64_t cycles) const;
  // Seconds charged to a phase so far (the current one up to its last switch).
  double cpuSeconds(Phase p) const { return cpu_[p]; }
  double wallSeconds(Phase p) const { return wall_[p]; }

 private:
  Phase switchTo(Phase next);

  bool on_ = false;
  Phase current_ = kOther;
  double lastCpu_ = 0, lastWall_ = 0, startCpu_ = 0, startWall_ = 0, startProcessCpu_ = 0;
  std::array<double, kCount> cpu_{}, wall_{};
};

}  // namespace roost::server
