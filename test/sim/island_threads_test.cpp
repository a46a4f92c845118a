#include <gtest/gtest.h>

#include <cstddef>

#include "colliding_pairs.hpp"
#include "roost/sim/simulation.hpp"

// ODE island threading (SimConfig::threads > 1) must give the same bits as one thread, run after run:
// 22 robots in pairs that run into each other and fall, one pair over the ball.
namespace roost::sim {
namespace {

using test::Bits;
using test::firstDifference;

constexpr int kCycles = 300;

struct Trace {
  Bits bits;                      // every robot's torso pose and joint angles and the ball, every cycle
  std::size_t robotContacts = 0;  // robot-robot contacts summed over the cycles
  bool ballTouched = false;
};

// adaptive false: every step on the pool; true: the pool and the calling thread by turns, as fast.
Trace run(unsigned threads, bool adaptive = false) {
  Simulation sim(SimConfig{.seed = 7, .threads = threads, .adaptiveThreads = adaptive});
  const std::vector<AgentId> ids = test::placeCollidingPairs(sim);
  Trace t;
  for (int c = 0; c < kCycles; ++c) {
    test::driveJoints(sim, ids, c);
    sim.step();
    t.robotContacts += sim.robotContacts().size();
    for (AgentId id : ids) {
      const AgentTruth truth = sim.truth(id);
      for (int k = 0; k < 3; ++k)
        t.bits.add(truth.torsoPosition[k]);
      for (double q : truth.torsoOrientation.coeffs())
        t.bits.add(q);
      for (double a : sim.jointAngles(id))
        t.bits.add(a);
    }
    const Eigen::Vector3d ball = sim.ballPosition();
    for (int k = 0; k < 3; ++k)
      t.bits.add(ball[k]);
  }
  t.ballTouched = sim.lastBallTouch().has_value();
  return t;
}

TEST(IslandThreads, TwoThreadsGiveTheSameBitsRunAfterRun) {
  const Trace first = run(2);
  EXPECT_GT(first.robotContacts, 100U) << "the robots should run into each other";
  EXPECT_TRUE(first.ballTouched);
  for (int repeat = 0; repeat < 2; ++repeat) {
    const Trace again = run(2);
    ASSERT_EQ(again.bits.size(), first.bits.size());
    EXPECT_EQ(firstDifference(again.bits, first.bits), first.bits.size()) << "repeat " << repeat;
    EXPECT_EQ(again.robotContacts, first.robotContacts);
  }
}

TEST(IslandThreads, TwoThreadsGiveTheSameBitsAsOne) {
  const Trace one = run(1);
  const Trace two = run(2);
  ASSERT_EQ(two.bits.size(), one.bits.size());
  EXPECT_EQ(firstDifference(two.bits, one.bits), one.bits.size());
  EXPECT_EQ(two.robotContacts, one.robotContacts);
  // Switching between the pool and one thread (every 25 steps at first) changes nothing either.
  const Trace adaptive = run(2, true);
  ASSERT_EQ(adaptive.bits.size(), one.bits.size());
  EXPECT_EQ(firstDifference(adaptive.bits, one.bits), one.bits.size());
}

}  // namespace
}  // namespace roost::sim
