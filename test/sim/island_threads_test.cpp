#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "roost/sim/simulation.hpp"

// ODE island threading (SimConfig::threads > 1) must give the same bits as one thread, run after run:
// 22 robots in pairs that run into each other and fall, one pair over the ball.
namespace roost::sim {
namespace {

constexpr int kCycles = 300;
constexpr int kPairs = 11;

struct Trace {
  std::vector<std::uint64_t> bits;  // every robot's torso pose and joint angles and the ball, every cycle
  std::size_t robotContacts = 0;    // robot-robot contacts summed over the cycles
  bool ballTouched = false;
};

void add(Trace& t, double v) {
  t.bits.push_back(std::bit_cast<std::uint64_t>(v));
}

// adaptive false: every step on the pool; true: the pool and the calling thread by turns, as fast.
Trace run(unsigned threads, bool adaptive = false) {
  Simulation sim(SimConfig{.seed = 7, .threads = threads, .adaptiveThreads = adaptive});
  std::vector<AgentId> ids;
  for (int p = 0; p < kPairs; ++p) {
    // Pairs 2.5 m apart along x, the two of a pair 0.3 m apart facing each other; pair 5 stands on the ball.
    const double x = -12.5 + 2.5 * p;
    for (int k = 0; k < 2; ++k) {
      const AgentId id = sim.addAgent(p % 5);
      sim.setTeam(id, p + 1, k == 0 ? protocol::Side::kLeft : protocol::Side::kRight, k == 0 ? "A" : "B");
      sim.place(id, {x + (k == 0 ? -0.15 : 0.15), 0, 0.385}, k == 0 ? 0 : 180);
      ids.push_back(id);
    }
  }
  sim.setBall({0.0, 0, 0.042}, {0.3, 0.1, 0});
  Trace t;
  for (int c = 0; c < kCycles; ++c) {
    for (std::size_t n = 0; n < ids.size(); ++n) {
      for (std::size_t i = 0; i < robot::kHingeCount; ++i) {
        const double phase = 0.37 * static_cast<double>(i + n) + 0.08 * c;
        sim.setJointVelocity(ids[n], robot::jointAt(i), 3.0 * std::sin(phase));
      }
    }
    sim.step();
    t.robotContacts += sim.robotContacts().size();
    for (AgentId id : ids) {
      const AgentTruth truth = sim.truth(id);
      for (int k = 0; k < 3; ++k)
        add(t, truth.torsoPosition[k]);
      for (double q : truth.torsoOrientation.coeffs())
        add(t, q);
      for (double a : sim.jointAngles(id))
        add(t, a);
    }
    const Eigen::Vector3d ball = sim.ballPosition();
    for (int k = 0; k < 3; ++k)
      add(t, ball[k]);
  }
  t.ballTouched = sim.lastBallTouch().has_value();
  return t;
}

// The index of the first value that differs (the size if none), for a readable failure.
std::size_t firstDifference(const Trace& a, const Trace& b) {
  std::size_t i = 0;
  while (i < a.bits.size() && i < b.bits.size() && a.bits[i] == b.bits[i])
    ++i;
  return i;
}

TEST(IslandThreads, TwoThreadsGiveTheSameBitsRunAfterRun) {
  const Trace first = run(2);
  EXPECT_GT(first.robotContacts, 100U) << "the robots should run into each other";
  EXPECT_TRUE(first.ballTouched);
  for (int repeat = 0; repeat < 2; ++repeat) {
    const Trace again = run(2);
    ASSERT_EQ(again.bits.size(), first.bits.size());
    EXPECT_EQ(firstDifference(again, first), first.bits.size()) << "repeat " << repeat;
    EXPECT_EQ(again.robotContacts, first.robotContacts);
  }
}

TEST(IslandThreads, TwoThreadsGiveTheSameBitsAsOne) {
  const Trace one = run(1);
  const Trace two = run(2);
  ASSERT_EQ(two.bits.size(), one.bits.size());
  EXPECT_EQ(firstDifference(two, one), one.bits.size());
  EXPECT_EQ(two.robotContacts, one.robotContacts);
  // Switching between the pool and one thread (every 25 steps at first) changes nothing either.
  const Trace adaptive = run(2, true);
  ASSERT_EQ(adaptive.bits.size(), one.bits.size());
  EXPECT_EQ(firstDifference(adaptive, one), one.bits.size());
}

}  // namespace
}  // namespace roost::sim
