// Fine positioning end to end in the simulator behind roost-server (tools/sim, in process): a standing Nao
// told to go to a point 0.10 m ahead, beside or behind it closes the gap with motion::fineStepRequest
// (from its true pose, as a skill does from the world model), stops within 2 cm, and must then stand
// within 3 cm of the point without falling. Outcomes only; no timing.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "roost/motion/fine_step.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/sim/simulation.hpp"
#include "sim_motion_input.hpp"

namespace roost::test {
namespace {

using motion::MotionRequest;

double yawOf(const sim::AgentTruth& t) {
  const Eigen::Vector3d forward = t.torsoOrientation * Eigen::Vector3d::UnitY();
  return std::atan2(forward.y(), forward.x());
}

struct Outcome {
  bool stopped = false;
  bool fell = false;
  double error = 0;  // m, 3 s after the stop
};

Outcome goTo(const Eigen::Vector2d& localGoal, double beamYawDeg) {
  sim::Simulation sim(sim::SimConfig{.seed = 3});
  const auto a = sim.addAgent(0);
  sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
  sim.beam(a, -3, 1, beamYawDeg);
  motion::MotionConfig config;
  config.gain = 8;  // the agent's (conf/agent.xml)
  std::vector<std::string> errors;
  auto motion =
      motion::MotionSystem::fromConf(std::filesystem::path(ROOST_SOURCE_DIR) / "conf", config, errors);
  EXPECT_TRUE(errors.empty()) << errors.front();
  MotionRequest request;
  Outcome out;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double goalYaw = 0;
  int stopCycle = -1;
  for (int c = 0; c < 100 + 750 && (stopCycle < 0 || c - stopCycle < 150); ++c) {
    const motion::MotionInput in = motionInputFrom(sim.perceive(a), c);
    const auto truth = sim.truth(a);
    const Eigen::Vector2d here(truth.torsoPosition.x(), truth.torsoPosition.y());
    if (c == 100) {
      goalYaw = yawOf(truth);
      goal = here + Eigen::Rotation2Dd(goalYaw) * localGoal;
    }
    if (c >= 100 && stopCycle < 0) {
      const Eigen::Vector2d offset = Eigen::Rotation2Dd(-yawOf(truth)) * (goal - here);
      if (offset.norm() <= 0.02) {
        stopCycle = c;
        out.stopped = true;
        request = MotionRequest{};  // stand
      } else {
        request.kind = MotionRequest::Kind::kWalk;
        request.walk = motion::fineStepRequest(offset, std::remainder(goalYaw - yawOf(truth), 2 * M_PI));
      }
    }
    const auto& velocities = motion.step(in, request).velocity;
    protocol::Action action;
    for (std::size_t i = 0; i < robot::kHingeCount; ++i)
      action.jointVelocities[i] = velocities[i];
    sim.setJointVelocities(a, action);
    sim.step();
    if (sim.truth(a).torsoPosition.z() < 0.22) out.fell = true;
  }
  const auto end = sim.truth(a);
  out.error = (goal - Eigen::Vector2d(end.torsoPosition.x(), end.torsoPosition.y())).norm();
  return out;
}

class MotionFinePositioning : public ::testing::TestWithParam<int> {};

TEST_P(MotionFinePositioning, ReachesAPointTenCentimetresAwayWithinThreeCentimetres) {
  const Eigen::Vector2d goals[] = {{0.1, 0}, {0, 0.1}, {-0.1, 0}, {0, -0.1}, {0.07, -0.07}};
  const int k = GetParam();
  const auto out = goTo(goals[k], 35.0 * k - 70);
  EXPECT_TRUE(out.stopped);
  EXPECT_FALSE(out.fell);
  EXPECT_LE(out.error, 0.03);
}

INSTANTIATE_TEST_SUITE_P(AheadLeftBehindRightDiagonal, MotionFinePositioning, ::testing::Range(0, 5));

}  // namespace
}  // namespace roost::test
