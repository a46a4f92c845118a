#include "roost/train/fitness.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "roost/motion/motion_system.hpp"
#include "roost/motion/posture.hpp"
#include "roost/sim/simulation.hpp"

namespace roost::train {

namespace {

double yawOf(const sim::AgentTruth& t) {
  const Eigen::Vector3d forward = t.torsoOrientation * Eigen::Vector3d::UnitY();
  return std::atan2(forward.y(), forward.x());
}

motion::WalkRequest fullRequest(const motion::Gait& gait, Task task) {
  motion::WalkRequest w;
  switch (task) {
    case Task::kSideways:
      w.vy = gait.maxSpeed.vy;
      break;
    case Task::kTurning:
      w.omega = gait.maxSpeed.omega;
      break;
    default:
      w.vx = gait.maxSpeed.vx;
      break;
  }
  return w;
}

}  // namespace

motion::MotionInput motionInputFrom(const protocol::Perception& p, double fallbackTime) {
  motion::MotionInput in;
  in.time = p.time.value_or(fallbackTime);
  for (std::size_t i = 0; i < robot::kHingeCount; ++i)
    in.angles[i] = robot::degToRad(p.jointAnglesDeg[i].value_or(0));
  if (p.gyroDegPerSec) in.gyroDegPerSec = *p.gyroDegPerSec;
  if (p.acceleration) in.acc = *p.acceleration;
  return in;
}

TrialResult runTrial(const FitnessConfig& config, const motion::Gait& gait, std::uint64_t seed,
                     bool countSelfCollisions) {
  sim::SimConfig sc;
  sc.seed = seed;
  sc.beamNoise = config.noise;
  sc.visionNoise = config.noise;
  sc.visionInterval = 0;  // walking reads no vision; See would only cost time
  sim::Simulation sim(sc);
  const auto a = sim.addAgent(config.robotType);
  sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
  sim.beam(a, -3, 0, 0);
  sim.setPosture(a, motion::standPosture());

  motion::MotionConfig mc;
  mc.jointCount = robot::jointCountForType(config.robotType);
  mc.autoGetUp = false;
  mc.gain = config.gain;
  mc.defaultGait = gait.name;
  std::map<std::string, motion::Gait> gaits{{gait.name, gait}};
  motion::MotionSystem motion(mc, motion::ScriptLibrary{}, std::move(gaits));

  const int settleCycles = static_cast<int>(std::lround(config.settle / 0.02));
  const int walkCycles = std::max(1, static_cast<int>(std::lround(config.duration / 0.02)));
  motion::MotionRequest request;
  TrialResult r;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d ballStart = Eigen::Vector3d::Zero();
  Eigen::Vector2d heading(1, 0), left(0, 1);
  double yaw = 0, turned = 0;
  int cycles = 0;
  for (int c = 0; c < settleCycles + walkCycles; ++c) {
    if (c == settleCycles) {
      const auto t = sim.truth(a);
      start = t.torsoPosition;
      yaw = yawOf(t);
      heading = {std::cos(yaw), std::sin(yaw)};
      left = {-heading.y(), heading.x()};
      request.kind = motion::MotionRequest::Kind::kWalk;
      request.walk = fullRequest(gait, config.task);
      if (config.task == Task::kKick) {
        const Eigen::Vector3d foot = sim.partPose(a, robot::BodyPartId::kLFoot).translation();
        ballStart = {foot.x() + 0.12 * heading.x(), foot.y() + 0.12 * heading.y(), 0.042};
        sim.setBall(ballStart);
      }
    }
    const auto& out = motion.step(motionInputFrom(sim.perceive(a), c * 0.02), request);
    protocol::Action action;
    for (std::size_t i = 0; i < mc.jointCount; ++i)
      action.jointVelocities[i] = out.velocity[i];
    sim.setJointVelocities(a, action);
    sim.step();
    ++cycles;
    const auto t = sim.truth(a);
    if (c >= settleCycles) {
      const double y = yawOf(t);
      turned += std::remainder(y - yaw, 2 * robot::kPi);
      yaw = y;
      if (countSelfCollisions && !sim.selfCollisions(a).empty()) ++r.selfCollisionCycles;
    }
    if (t.torsoPosition.z() < config.fallHeight) {
      r.fell = true;
      break;
    }
  }
  r.simSeconds = cycles * 0.02;
  const auto t = sim.truth(a);
  const Eigen::Vector2d d = (t.torsoPosition - start).head<2>();
  switch (config.task) {
    case Task::kForward:
      r.progress = d.dot(heading);
      r.drift = std::abs(d.dot(left));
      break;
    case Task::kSideways:
      r.progress = d.dot(left);
      r.drift = std::abs(d.dot(heading));
      break;
    case Task::kTurning:
      r.progress = turned;
      r.drift = d.norm();
      break;
    case Task::kCurve: {
      // Centre of the left circle through the start; the swept angle about it, counter-clockwise.
      const Eigen::Vector2d centre = start.head<2>() + config.radius * left;
      const Eigen::Vector2d from = start.head<2>() - centre;
      const Eigen::Vector2d to = t.torsoPosition.head<2>() - centre;
      const double swept = std::atan2(from.x() * to.y() - from.y() * to.x(), from.dot(to));
      r.progress = config.radius * swept;
      r.drift = std::abs(to.norm() - config.radius);
      break;
    }
    case Task::kKick: {
      const Eigen::Vector2d b = (sim.ballPosition() - ballStart).head<2>();
      r.progress = b.dot(heading);
      r.drift = std::abs(b.dot(left));
      break;
    }
  }
  r.fitness = r.progress - config.driftCost * r.drift - (r.fell ? config.fallPenalty : 0.0);
  return r;
}

Evaluation evaluateGait(const FitnessConfig& config, const motion::Gait& gait,
                        const std::vector<std::uint64_t>& seeds) {
  Evaluation e;
  for (const auto seed : seeds) {
    const auto r = runTrial(config, gait, seed);
    e.fitness += r.fitness;
    e.progress += r.progress;
    e.drift += r.drift;
    e.falls += r.fell ? 1 : 0;
    e.simSeconds += r.simSeconds;
  }
  if (!seeds.empty()) {
    const double n = static_cast<double>(seeds.size());
    e.fitness /= n;
    e.progress /= n;
    e.drift /= n;
  }
  return e;
}

}  // namespace roost::train
