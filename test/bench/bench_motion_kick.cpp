// A series of kicks in the in-process simulation, driven as the agent drives the robot
// (MotionSystem::fromConf("conf"), the simulator's perception every 20 ms cycle, its velocities sent with
// setJointVelocities), with the ball placed where the skills' fine positioning leaves it.
//
// BM_KickSeries/leg:0 (left) | 1 (right)/type:T/trials:N: a Nao of type T stands 2 s at (-3, 0) facing +x
// (yaw varied by +-3 deg), the ball is put with its centre dx ahead of the kicking foot's centre (on type 4
// the whole foot's, heel and toe, since session 7; before, the heel's, 1.8 cm further back) and dy
// beside it (dx uniform in [0.125, 0.15] m, dy in [-0.015, 0.015] m: the kick spot of docs/skills.md, about
// 0.137 m ahead of the foot, within the fine positioning's tolerance), kick_left (mirrored for the right) is
// requested, and the ball is measured 7 s later. Counters: the distance's min / median / max (m), the
// direction off the robot's heading (mean and worst |deg|), kicks within 15 deg, falls (torso below 0.22 m
// at any time), up_after (upright, tilt < 25 deg and torso above 0.3 m, at the end), the ball's speed just
// after contact (mean, m/s) and the score the tuning searches maximise (mean distance along the heading,
// minus 2 m per fall), and fouls: roost-server's self-collision fouls (trial::SelfCollisionReferee, play
// running all the time; ROOST_TRIAL_SELF_COLLISION=0 switches the rule off) summed over the kicks.
//
// Environment: ROOST_TRIAL_N overrides N; ROOST_TRIAL_CONF=DIR reads DIR/motions; ROOST_KICK_SCRIPT=NAME
// plays NAME instead of kick_left;
// ROOST_KICK_DX_MM / ROOST_KICK_DY_MM fix dx / dy (mm) for every kick;
// ROOST_KICK_WINDOW_MM=DXLO,DXHI,DYLO,DYHI draws them from that window instead (mm; dy < 0 is towards the
// other foot; session 11: where the dribble leaves the ball, 0.107-0.207 m ahead of the foot's centre, dy
// -0.055..0.025 m); ROOST_TRIAL_SEED0=S numbers the kicks' seeds from S + 1 instead of 1 (a tuning search
// trains on other seeds than the ones reported); ROOST_TRIAL_TRACE=1 prints each kick, =2 also every cycle of
// the kick's first 1.2 s (script line, the kicking foot's speed and height, the ball's speed, height and
// vertical speed, torso pitch, the kicking leg's angles), =3 the same for 3 s (the ball's flight and bounces:
// a lofted ball goes further than a rolling one, docs/motion.md session 8).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "motion_trial.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/motion/posture.hpp"
#include "roost/robot/robot_type.hpp"
#include "roost/sim/simulation.hpp"

namespace {

using namespace roost;
using motion::MotionRequest;
using robot::JointId;
using trial::inputFrom;
using trial::tiltDeg;
using trial::yawOf;

constexpr double kCycle = 0.02;

int traceLevel() {
  static const int level = [] {
    const char* t = std::getenv("ROOST_TRIAL_TRACE");
    return t != nullptr ? std::max(1, std::atoi(t)) : 0;
  }();
  return level;
}

std::string kickScript() {
  const char* s = std::getenv("ROOST_KICK_SCRIPT");
  return s != nullptr ? s : "kick_left";
}

void send(sim::Simulation& sim, sim::AgentId a, const motion::MotionOutput& out) {
  protocol::Action action;
  for (std::size_t i = 0; i < robot::kHingeCount; ++i)
    action.jointVelocities[i] = out.velocity[i];
  sim.setJointVelocities(a, action);
}

struct Lcg {
  std::uint64_t s;
  double uniform(double lo, double hi) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    std::uint64_t z = s;  // mixed, so consecutive seeds do not give evenly spaced values
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) / 9007199254740992.0;
  }
};

struct Kick {
  double distance = 0;
  double direction = 0;  // deg off the robot's heading, positive = left
  double along = 0;      // distance along the heading
  double ballSpeed = 0;  // highest ball speed seen (m/s)
  bool fell = false;
  bool upAfter = false;
  int fouls = 0;  // self-collision fouls
};

Kick kick(bool left, int type, std::uint64_t seed) {
  Lcg rng{seed * 104729 + (left ? 1 : 2) + static_cast<std::uint64_t>(type) * 17};
  sim::Simulation sim(sim::SimConfig{.seed = seed});
  const auto a = sim.addAgent(type);
  sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
  sim.setPosture(a, motion::standPosture());
  sim.beam(a, -3, 0, rng.uniform(-3, 3));
  trial::SelfCollisionReferee referee(sim);
  motion::MotionConfig config;
  config.jointCount = robot::jointCountForType(type);
  config.robotType = type;
  config.autoGetUp = true;  // as the agent: a kicker that falls gets up again
  config.gain = trial::trialGain();
  auto motion = trial::loadMotionSystem(config);
  MotionRequest request;  // the stand posture
  double dx = rng.uniform(0.125, 0.15), dy = rng.uniform(-0.015, 0.015);
  if (const char* w = std::getenv("ROOST_KICK_WINDOW_MM")) {  // "dx_lo,dx_hi,dy_lo,dy_hi"
    double lo = 0, hi = 0, ylo = 0, yhi = 0;
    if (std::sscanf(w, "%lf,%lf,%lf,%lf", &lo, &hi, &ylo, &yhi) == 4) {
      dx = rng.uniform(lo, hi) / 1000.0;
      dy = rng.uniform(ylo, yhi) / 1000.0;
    }
  }
  if (const char* fixed = std::getenv("ROOST_KICK_DX_MM")) dx = std::atof(fixed) / 1000.0;
  if (const char* fixed = std::getenv("ROOST_KICK_DY_MM")) dy = std::atof(fixed) / 1000.0;
  Eigen::Vector3d ballStart = Eigen::Vector3d::Zero(), footBefore = Eigen::Vector3d::Zero();
  double heading = 0;
  Kick k;
  constexpr int kStandCycles = 100, kKickCycles = 350;
  const auto footId = left ? robot::BodyPartId::kLFoot : robot::BodyPartId::kRFoot;
  // ROOST_KICK_WALK_VX=V (session 11): the robot walks forward at V m/s from 0.4 s on instead of standing,
  // and the kick is requested out of that walk, the ball put still dx + 0.033 m ahead of the torso's centre
  // and footY + dy beside it (the torso frame the skills use; the foot's centre stands ~0.033 m ahead of
  // the torso's when standing), as a dribble that turns into a kick.
  const char* walkEnv = std::getenv("ROOST_KICK_WALK_VX");
  const double walkVx = walkEnv != nullptr ? std::atof(walkEnv) : 0.0;
  for (int c = 0; c < kStandCycles + kKickCycles; ++c) {
    const auto in = inputFrom(sim.perceive(a), c * kCycle);
    if (walkVx > 0 && c == 20) {
      request.kind = MotionRequest::Kind::kWalk;
      request.walk.vx = walkVx;
    }
    if (c == kStandCycles && walkVx > 0) {
      const auto t = sim.truth(a);
      heading = yawOf(t);
      const Eigen::Vector3d ahead(std::cos(heading), std::sin(heading), 0);
      const Eigen::Vector3d leftOf(-std::sin(heading), std::cos(heading), 0);
      const double footY = robot::robotType(type).hip1RelTorsoX;
      ballStart = t.torsoPosition + (dx + 0.033) * ahead + (left ? 1 : -1) * footY * leftOf + dy * leftOf;
      ballStart.z() = 0.042;
      sim.setBall(ballStart);
      request = MotionRequest{};
      request.kind = MotionRequest::Kind::kScript;
      request.script = kickScript();
      request.mirrored = !left;
      // ROOST_KICK_INTERRUPT=1: the kick request interrupts the gait (MotionRequest::interrupt) instead of
      // waiting for it to stop.
      request.interrupt = std::getenv("ROOST_KICK_INTERRUPT") != nullptr;
      footBefore = sim.partPose(a, footId).translation();
    } else if (c == kStandCycles) {
      const auto foot = sim.partPose(a, footId);
      heading = yawOf(sim.truth(a));
      const Eigen::Vector3d ahead(std::cos(heading), std::sin(heading), 0);
      const Eigen::Vector3d leftOf(-std::sin(heading), std::cos(heading), 0);
      // On type 4 the foot part is the heel, toeLength / 2 behind the whole foot's centre (the toe is the
      // front toeLength of the foot box): dx is measured from the whole foot's centre on every type.
      const double heelBack = robot::robotType(type).useToe ? robot::robotType(type).toeLength / 2 : 0.0;
      ballStart = foot.translation() + (dx + heelBack) * ahead + dy * leftOf;
      ballStart.z() = 0.042;
      sim.setBall(ballStart);
      request.kind = MotionRequest::Kind::kScript;
      request.script = kickScript();
      request.mirrored = !left;
      footBefore = foot.translation();
    }
    if (c > kStandCycles && motion.scriptRunning() == false && !motion.fallDetector().fallen()) {
      request = MotionRequest{};  // the kick is over: stand
    }
    send(sim, a, motion.step(in, request));
    sim.step();
    referee.update();
    if (c < kStandCycles) continue;
    const auto truth = sim.truth(a);
    if (truth.torsoPosition.z() < 0.22) k.fell = true;
    k.ballSpeed = std::max(k.ballSpeed, sim.ballVelocity().norm());
    if (traceLevel() >= 2 && c < kStandCycles + (traceLevel() >= 3 ? 150 : 60)) {
      const Eigen::Vector3d foot = sim.partPose(a, footId).translation();
      const auto angles = sim.jointAngles(a);
      const auto deg = [&](JointId j) {
        return robot::radToDeg(angles[robot::index(left ? j : robot::mirrorJoint(j))]);
      };
      const Eigen::Vector3d fwd = truth.torsoOrientation * Eigen::Vector3d::UnitY();
      std::fprintf(stderr,
                   "  t=%.2f line=%zu foot v=%.2f (z %.3f) ball v=%.2f (z %.3f vz %+.2f) pitch=%.1f hip=%.0f "
                   "knee=%.0f ankle=%.0f support hip=%.0f knee=%.0f ankle=%.0f torso x=%.3f\n",
                   (c - kStandCycles + 1) * kCycle, motion.scriptPlayer().lineIndex(),
                   (foot - footBefore).norm() / kCycle, foot.z(), sim.ballVelocity().norm(),
                   sim.ballPosition().z(), sim.ballVelocity().z(),
                   robot::radToDeg(std::asin(std::clamp(fwd.z(), -1.0, 1.0))), deg(JointId::kLLeg3),
                   deg(JointId::kLLeg4), deg(JointId::kLLeg5), deg(JointId::kRLeg3), deg(JointId::kRLeg4),
                   deg(JointId::kRLeg5), truth.torsoPosition.x());
      footBefore = foot;
    }
  }
  const auto truth = sim.truth(a);
  k.upAfter = tiltDeg(truth) < 25 && truth.torsoPosition.z() > 0.3;
  k.fouls = referee.fouls();
  const Eigen::Vector3d moved = sim.ballPosition() - ballStart;
  k.distance = std::hypot(moved.x(), moved.y());
  k.direction = robot::radToDeg(std::remainder(std::atan2(moved.y(), moved.x()) - heading, 2 * M_PI));
  k.along = moved.x() * std::cos(heading) + moved.y() * std::sin(heading);
  if (traceLevel() >= 1) {
    std::fprintf(stderr,
                 "%s type %d seed %llu dx %.3f dy %+.3f: %.2f m, %+.1f deg, ball %.2f m/s%s%s, %d fouls\n",
                 left ? "left" : "right", type, static_cast<unsigned long long>(seed), dx, dy, k.distance,
                 k.direction, k.ballSpeed, k.fell ? ", FELL" : "", k.upAfter ? "" : ", NOT UP", k.fouls);
  }
  return k;
}

void BM_KickSeries(benchmark::State& state) {
  const bool left = state.range(0) == 0;
  const int type = static_cast<int>(state.range(1));
  const char* n = std::getenv("ROOST_TRIAL_N");
  const int trials = n != nullptr ? std::atoi(n) : static_cast<int>(state.range(2));
  const char* seed0 = std::getenv("ROOST_TRIAL_SEED0");
  const int firstSeed = 1 + (seed0 != nullptr ? std::atoi(seed0) : 0);
  std::vector<double> distances;
  int within = 0, falls = 0, up = 0, fouls = 0;
  double dirSum = 0, dirWorst = 0, speedSum = 0, score = 0;
  for (auto _ : state) {
    distances.clear();
    within = falls = up = fouls = 0;
    dirSum = dirWorst = speedSum = score = 0;
    for (int i = 0; i < trials; ++i) {
      const Kick k = kick(left, type, static_cast<std::uint64_t>(i + firstSeed));
      distances.push_back(k.distance);
      if (std::abs(k.direction) <= 15) ++within;
      if (k.fell) ++falls;
      if (k.upAfter) ++up;
      fouls += k.fouls;
      dirSum += std::abs(k.direction);
      dirWorst = std::max(dirWorst, std::abs(k.direction));
      speedSum += k.ballSpeed;
      score += (k.along - (k.fell ? 2.0 : 0.0)) / trials;
    }
  }
  std::sort(distances.begin(), distances.end());
  state.counters["min_m"] = distances.front();
  state.counters["median_m"] = distances[distances.size() / 2];
  state.counters["max_m"] = distances.back();
  state.counters["dir_mean_deg"] = dirSum / trials;
  state.counters["dir_worst_deg"] = dirWorst;
  state.counters["within_15deg"] = within;
  state.counters["falls"] = falls;
  state.counters["up_after"] = up;
  state.counters["ball_mps"] = speedSum / trials;
  state.counters["score"] = score;
  state.counters["fouls"] = fouls;
  state.counters["trials"] = trials;
}
BENCHMARK(BM_KickSeries)
    ->ArgNames({"leg", "type", "trials"})
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4}, {1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
