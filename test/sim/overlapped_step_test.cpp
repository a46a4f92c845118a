#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "colliding_pairs.hpp"
#include "roost/protocol/perception_codec.hpp"
#include "roost/sim/simulation.hpp"

// The overlapped step (prepareStep, readyToStep, step) must give the same bits as step() alone: 22 robots in
// pairs that run into each other and fall, one pair over the ball, made ready in a random order with random
// pauses so that the islands go in batches of every size, on the pool and in one thread.
namespace roost::sim {
namespace {

using test::Bits;
using test::firstDifference;

constexpr int kCycles = 80;

struct Trace {
  Bits bits;                // every part's pose, torso velocity, the ball, every cycle
  std::string perceptions;  // every agent's perception as sent, before every step
  std::size_t robotContacts = 0;
  std::size_t multiBatchCycles = 0;  // cycles stepped in more than one dWorldStep
  bool ballTouched = false;
};

Trace run(unsigned threads, bool overlapped, std::uint32_t orderSeed) {
  Simulation sim(SimConfig{.seed = 7, .threads = threads, .adaptiveThreads = false});
  const std::vector<AgentId> ids = test::placeCollidingPairs(sim);
  std::mt19937 order(orderSeed);
  Trace t;
  for (int c = 0; c < kCycles; ++c) {
    test::driveJoints(sim, ids, c);
    // Every agent's perception of the state before the step, as the server sends them.
    std::vector<std::string> perceptions(ids.size());
    const auto perceive = [&](std::size_t n) {
      if (auto error = protocol::writePerception(sim.perceive(ids[n]), perceptions[n]))
        throw std::runtime_error(*error);
    };
    if (overlapped) {
      // Perceived in a random order, a random part of the agents made ready as they go, with pauses (so
      // that islands are stepped meanwhile); step() makes the others ready.
      sim.prepareStep();
      std::vector<std::size_t> agents(ids.size());
      for (std::size_t n = 0; n < agents.size(); ++n)
        agents[n] = n;
      std::shuffle(agents.begin(), agents.end(), order);
      const std::size_t readyCount = order() % (ids.size() + 1);
      for (std::size_t k = 0; k < agents.size(); ++k) {
        perceive(agents[k]);
        if (k < readyCount) sim.readyToStep(ids[agents[k]]);
        if (order() % 3 == 0) std::this_thread::sleep_for(std::chrono::microseconds(order() % 400));
      }
    } else {
      for (std::size_t n = 0; n < ids.size(); ++n)
        perceive(n);
    }
    for (const std::string& text : perceptions) {
      t.perceptions += text;
      t.perceptions += '\n';
    }
    // Said after islands may have been stepped: heard from where the speaker's head was before the step.
    for (std::size_t n = 0; n < ids.size(); ++n)
      if ((n + static_cast<std::size_t>(c)) % 7 == 0) sim.say(ids[n], std::to_string(1000 + c));
    sim.step();
    if (overlapped && sim.lastStepBatches() > 1) ++t.multiBatchCycles;
    t.robotContacts += sim.robotContacts().size();
    for (AgentId id : ids) {
      for (const auto& part : robot::BodyModel::forType(sim.truth(id).robotType).parts()) {
        const Eigen::Isometry3d pose = sim.partPose(id, part.id);
        for (int r = 0; r < 3; ++r)
          for (int k = 0; k < 4; ++k)
            t.bits.add(pose.matrix()(r, k));
      }
      const Eigen::Vector3d v = sim.torsoLinearVelocity(id);
      for (int k = 0; k < 3; ++k)
        t.bits.add(v[k]);
    }
    const Eigen::Vector3d ball = sim.ballPosition();
    const Eigen::Vector3d ballV = sim.ballVelocity();
    for (int k = 0; k < 3; ++k) {
      t.bits.add(ball[k]);
      t.bits.add(ballV[k]);
    }
  }
  t.ballTouched = sim.lastBallTouch().has_value();
  return t;
}

TEST(OverlappedStep, IslandsInRandomBatchesGiveTheBitsOfOneStep) {
  const Trace serial = run(1, false, 1);
  EXPECT_GT(serial.robotContacts, 50U) << "the robots should run into each other";
  EXPECT_TRUE(serial.ballTouched);
  for (const auto& [threads, seed] : {std::pair{2U, 11U}, std::pair{1U, 12U}}) {
    const Trace overlapped = run(threads, true, seed);
    ASSERT_EQ(overlapped.bits.size(), serial.bits.size());
    EXPECT_EQ(firstDifference(overlapped.bits, serial.bits), serial.bits.size())
        << threads << " threads, seed " << seed;
    EXPECT_EQ(overlapped.perceptions, serial.perceptions) << threads << " threads, seed " << seed;
    EXPECT_EQ(overlapped.robotContacts, serial.robotContacts);
    EXPECT_GT(overlapped.multiBatchCycles, static_cast<std::size_t>(kCycles / 4))
        << "most cycles should be stepped in several batches";
  }
}

TEST(OverlappedStep, WhatWouldMoveABodyIsRefusedWhilePrepared) {
  Simulation sim(SimConfig{.seed = 3});
  const AgentId id = sim.addAgent(0);
  sim.prepareStep();
  EXPECT_TRUE(sim.stepPrepared());
  EXPECT_THROW(sim.place(id, {0, 0, 0.4}, 0), std::logic_error);
  EXPECT_THROW(sim.setBall({1, 0, 0.1}), std::logic_error);
  EXPECT_THROW(sim.addAgent(0), std::logic_error);
  EXPECT_THROW(sim.removeAgent(id), std::logic_error);
  EXPECT_NO_THROW(sim.perceive(id));
  sim.readyToStep(id);
  EXPECT_THROW(sim.perceive(id), std::logic_error);
  sim.step();
  EXPECT_FALSE(sim.stepPrepared());
  EXPECT_NO_THROW(sim.place(id, {0, 0, 0.4}, 0));
}

}  // namespace
}  // namespace roost::sim
