// The shipped roll (conf/motions/roll_to_front.mot) end to end in the simulator behind roost-server
// (tools/sim, in process): a standing Nao of each fielded body type is tipped onto its back (the ankles
// driven toes-up); with MotionConfig::rollFirstIfRobotAtFeet and the request's robotAtFeet, motion's
// automatic get-up rolls it face down and getup_front puts it on its feet. Outcomes in simulated time only.
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "roost/motion/motion_system.hpp"
#include "roost/sim/simulation.hpp"
#include "sim_motion_input.hpp"

namespace roost::test {
namespace {

using motion::MotionRequest;
using robot::JointId;

struct RollOutcome {
  std::optional<double> onBackAt;    // s, lying face up (chest axis up)
  std::optional<double> faceDownAt;  // s, after that: face down
  std::optional<double> upAt;        // s, after that: upright and high, held 1 s
  std::string firstGetUp;            // the first script motion started after the fall
};

RollOutcome tipOverAndRecover(int type, bool rollFirst, bool rollRight = false) {
  sim::Simulation sim(sim::SimConfig{.seed = 7});
  const auto a = sim.addAgent(type);
  sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
  sim.beam(a, -3, 1, 0);
  motion::MotionConfig config;
  config.gain = 8;  // the agent's (conf/agent.xml)
  config.jointCount = robot::jointCountForType(type);
  config.robotType = type;
  config.rollFirstIfRobotAtFeet = rollFirst;
  std::vector<std::string> errors;
  auto motion =
      motion::MotionSystem::fromConf(std::filesystem::path(ROOST_SOURCE_DIR) / "conf", config, errors);
  EXPECT_TRUE(errors.empty()) << errors.front();
  RollOutcome out;
  double upSince = -1;
  for (int c = 0; c < 1200 && !out.upAt; ++c) {
    const motion::MotionInput in = motionInputFrom(sim.perceive(a), c);
    MotionRequest request;
    request.robotAtFeet = true;  // as the get_up leaf says it from the world model
    request.rollRight = rollRight;
    const int startedBefore = motion.getUpsStarted();
    protocol::Action action;
    const auto& velocities = motion.step(in, request).velocity;
    for (std::size_t i = 0; i < robot::kHingeCount; ++i)
      action.jointVelocities[i] = velocities[i];
    if (c >= 50 && c < 70) {  // tip it backwards: the ankles toes-up for 0.4 s
      for (auto j : {JointId::kLLeg5, JointId::kRLeg5})
        action.jointVelocities[robot::index(j)] = -4.0;
    }
    if (out.firstGetUp.empty() && motion.getUpsStarted() != startedBefore)
      out.firstGetUp = motion.activeScript();
    sim.setJointVelocities(a, action);
    sim.step();
    const auto truth = sim.truth(a);
    const double t = c * 0.02;
    const double chestUp = (truth.torsoOrientation * Eigen::Vector3d::UnitY()).z();
    const double upZ = (truth.torsoOrientation * Eigen::Vector3d::UnitZ()).z();
    if (!out.onBackAt) {
      if (truth.torsoPosition.z() < 0.2 && chestUp > 0.7) out.onBackAt = t;
      continue;
    }
    if (!out.faceDownAt && chestUp < -0.7) out.faceDownAt = t;
    const bool upright = truth.torsoPosition.z() > 0.3 && upZ > std::cos(25 * M_PI / 180);
    if (!upright) {
      upSince = -1;
    } else {
      if (upSince < 0) upSince = t;
      if (t - upSince >= 1.0) out.upAt = upSince;
    }
  }
  return out;
}

// (type, to the right: the script mirrored)
class MotionRoll : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(MotionRoll, ARobotOnItsBackWithARobotAtItsFeetRollsFaceDownAndGetsUp) {
  const auto out = tipOverAndRecover(std::get<0>(GetParam()), true, std::get<1>(GetParam()));
  ASSERT_TRUE(out.onBackAt) << "the tip did not put the robot on its back";
  EXPECT_EQ(out.firstGetUp, "roll_to_front");
  ASSERT_TRUE(out.faceDownAt) << "never face down after lying on the back at " << *out.onBackAt;
  ASSERT_TRUE(out.upAt) << "face down at " << *out.faceDownAt << ", never up for 1 s";
  EXPECT_LT(*out.upAt - *out.onBackAt, 7.0);  // bench: 5.18 s from the get-up's start (docs/motion.md)
}

// Without the option the same fall is the rock-up from the back (the shipped default).
TEST(MotionRollDefault, WithoutTheOptionTheBackGetUpComesFirst) {
  const auto out = tipOverAndRecover(0, false);
  ASSERT_TRUE(out.onBackAt);
  EXPECT_EQ(out.firstGetUp, "getup_back");
  EXPECT_FALSE(out.faceDownAt);
  EXPECT_TRUE(out.upAt);
}

INSTANTIATE_TEST_SUITE_P(FieldedTypesBothWays, MotionRoll,
                         ::testing::Combine(::testing::Values(0, 2, 4), ::testing::Bool()));

}  // namespace
}  // namespace roost::test
