#pragma once
// The scene of the bit-for-bit stepping tests (island_threads_test, overlapped_step_test): 22 robots in
// pairs 2.5 m apart along x, the two of a pair 0.3 m apart facing each other, pair 5 over the ball, every
// joint driven by a sine so that they run into each other and fall; and the bits they are compared by.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "roost/sim/simulation.hpp"

namespace roost::sim::test {

constexpr int kCollidingPairs = 11;

inline std::vector<AgentId> placeCollidingPairs(Simulation& sim) {
  std::vector<AgentId> ids;
  for (int p = 0; p < kCollidingPairs; ++p) {
    const double x = -12.5 + 2.5 * p;
    for (int k = 0; k < 2; ++k) {
      const AgentId id = sim.addAgent(p % 5);
      sim.setTeam(id, p + 1, k == 0 ? protocol::Side::kLeft : protocol::Side::kRight, k == 0 ? "A" : "B");
      sim.place(id, {x + (k == 0 ? -0.15 : 0.15), 0, 0.385}, k == 0 ? 0 : 180);
      ids.push_back(id);
    }
  }
  sim.setBall({0.0, 0, 0.042}, {0.3, 0.1, 0});
  return ids;
}

inline void driveJoints(Simulation& sim, const std::vector<AgentId>& ids, int cycle) {
  for (std::size_t n = 0; n < ids.size(); ++n) {
    for (std::size_t i = 0; i < robot::kHingeCount; ++i) {
      const double phase = 0.37 * static_cast<double>(i + n) + 0.08 * cycle;
      sim.setJointVelocity(ids[n], robot::jointAt(i), 3.0 * std::sin(phase));
    }
  }
}

struct Bits {
  std::vector<std::uint64_t> values;
  void add(double v) { values.push_back(std::bit_cast<std::uint64_t>(v)); }
  std::size_t size() const { return values.size(); }
};

// The index of the first value that differs (the size if none), for a readable failure.
inline std::size_t firstDifference(const Bits& a, const Bits& b) {
  std::size_t i = 0;
  while (i < a.values.size() && i < b.values.size() && a.values[i] == b.values[i])
    ++i;
  return i;
}

}  // namespace roost::sim::test
