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
// ROOST_KICK_STOP=1 with ROOST_KICK_WALK_VX=V (session 12): the shot out of the dribble as a stop, a fine
// step and the standing kick. The robot walks at V; at 2 s the ball is put AHEAD m ahead of the torso's
// centre (ROOST_KICK_STOP_AHEAD_MM=LO,HI, default 140,240: where the dribble leaves it) and DY beside the
// kicking foot's line (ROOST_KICK_WINDOW_MM's dy range, default -40..10 mm), rolling at
// ROOST_KICK_STOP_BALL_VX (default V: pushed along), and the stand posture is asked for (the gait's stop).
// Once the gait is idle the robot fine-steps (motion::fineStepRequest, from the true ball in the torso
// frame, stop 0.02 m, resume 0.035 m) until the ball is at (X, footY - IN) on the side it is on
// (ROOST_KICK_STOP_GOAL_MM=X,IN, default 165,20: the fine steps stop ~1.5 cm short, inside the standing
// kick's window), waits until the gait has been idle ROOST_KICK_STOP_SETTLE s (default 2.0; 0.5-1.6 s
// give falls after the kick, docs/soccer.md "Session 12: shot") with the ball still, and kicks with that
// foot; at most 6 s from the stop to the kick. ROOST_TRIAL_TRACE=1 prints each trial, =2 also every 0.1 s
// (phase, script line, torso height and tilt, the feet in the torso frame). ROOST_KICK_STOP_GHOST=1: the
// ball is kept off the field until the kick (the fine steps walk to where it was put, not rolling), so
// the robot's steps cannot touch it. ROOST_KICK_STOP_AT=S: the stop at S s instead of 2 s. Extra counters:
// stop_to_kick_s (mean), reached (kicks started), good (started, >= 3 m, within 15 deg, no fall), ball_stop_m
// (mean distance the ball moved from the stop request to the gait's idle).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "motion_trial.hpp"
#include "roost/motion/fine_step.hpp"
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
  int fouls = 0;          // self-collision fouls
  bool reached = true;    // ROOST_KICK_STOP: the kick started
  double stopToKick = 0;  // s from the stop request to the kick's start
  double ballStop = 0;    // m the ball moved during the gait's stop
};

bool stopMode() {
  return std::getenv("ROOST_KICK_STOP") != nullptr && std::getenv("ROOST_KICK_WALK_VX") != nullptr;
}

bool range2(const char* name, double& lo, double& hi) {
  const char* w = std::getenv(name);
  return w != nullptr && std::sscanf(w, "%lf,%lf", &lo, &hi) == 2;
}

// The ball in the torso frame (x forward, y left) from the true poses.
Eigen::Vector2d ballInTorso(const sim::Simulation& sim, sim::AgentId a) {
  const auto t = sim.truth(a);
  const double h = yawOf(t);
  const Eigen::Vector3d d = sim.ballPosition() - t.torsoPosition;
  return {std::cos(h) * d.x() + std::sin(h) * d.y(), -std::sin(h) * d.x() + std::cos(h) * d.y()};
}

// A kicker of type `type` standing at (-3, 0), its yaw drawn from `rng`, judged by the self-collision rule,
// with the agent's MotionSystem (autoGetUp on: a kicker that falls gets up again).
struct KickRig {
  KickRig(int type, std::uint64_t seed, Lcg& rng)
      : sim(sim::SimConfig{.seed = seed}),
        agent(standing(sim, type, rng)),
        referee(sim),
        motion(motionFor(type)) {}

  static sim::AgentId standing(sim::Simulation& sim, int type, Lcg& rng) {
    const auto a = sim.addAgent(type);
    sim.setTeam(a, 1, protocol::Side::kLeft, "Roost");
    sim.setPosture(a, motion::standPosture());
    sim.beam(a, -3, 0, rng.uniform(-3, 3));
    return a;
  }
  static motion::MotionSystem motionFor(int type) {
    motion::MotionConfig config;
    config.jointCount = robot::jointCountForType(type);
    config.robotType = type;
    config.autoGetUp = true;
    config.gain = trial::trialGain();
    return trial::loadMotionSystem(config);
  }

  sim::Simulation sim;
  sim::AgentId agent;
  trial::SelfCollisionReferee referee;
  motion::MotionSystem motion;
};

// ROOST_KICK_STOP (the header): walk, stop, fine step, kick.
Kick stopKick(bool left, int type, std::uint64_t seed) {
  Lcg rng{seed * 104729 + (left ? 1 : 2) + static_cast<std::uint64_t>(type) * 17};
  KickRig rig(type, seed, rng);
  sim::Simulation& sim = rig.sim;
  const sim::AgentId a = rig.agent;
  trial::SelfCollisionReferee& referee = rig.referee;
  motion::MotionSystem& motion = rig.motion;
  const double walkVx = std::atof(std::getenv("ROOST_KICK_WALK_VX"));
  double aLo = 140, aHi = 240, yLo = -40, yHi = 10;
  range2("ROOST_KICK_STOP_AHEAD_MM", aLo, aHi);
  if (const char* w = std::getenv("ROOST_KICK_WINDOW_MM")) {
    double lo = 0, hi = 0;
    std::sscanf(w, "%lf,%lf,%lf,%lf", &lo, &hi, &yLo, &yHi);
  }
  const double ahead = rng.uniform(aLo, aHi) / 1000.0, dy = rng.uniform(yLo, yHi) / 1000.0;
  const char* bv = std::getenv("ROOST_KICK_STOP_BALL_VX");
  const double ballVx = bv != nullptr ? std::atof(bv) : walkVx;
  const double footY = robot::robotType(type).hip1RelTorsoX;
  const bool ghost = std::getenv("ROOST_KICK_STOP_GHOST") != nullptr;
  const char* settleEnv = std::getenv("ROOST_KICK_STOP_SETTLE");
  const char* goalEnv = std::getenv("ROOST_KICK_STOP_GOAL_MM");  // "X,IN": the fine step's goal
  double goalX = 0.165, goalIn = 0.02;
  if (goalEnv != nullptr && std::sscanf(goalEnv, "%lf,%lf", &goalX, &goalIn) == 2) {
    goalX /= 1000.0;
    goalIn /= 1000.0;
  }
  const double settle = settleEnv != nullptr ? std::atof(settleEnv) : 2.0;
  // ROOST_KICK_STOP_AT=S: the stop (and the ball) at S s instead of 2 s (a longer walk before it).
  const char* stopAt = std::getenv("ROOST_KICK_STOP_AT");
  const int kStopCycle = stopAt != nullptr ? std::max(30, static_cast<int>(std::atof(stopAt) / kCycle)) : 100;
  const int kCycles = kStopCycle + 300 + 350;
  enum class Phase { kWalk, kStop, kFine, kKick, kDone } phase = Phase::kWalk;
  MotionRequest request;
  Eigen::Vector3d ballStart = Eigen::Vector3d::Zero(), ballAtStop = Eigen::Vector3d::Zero();
  double heading = 0, standingSince = -1, idleSince = -1, kickStart = -1;
  bool kickLeft = left;
  Kick k;
  k.reached = false;
  for (int c = 0; c < kCycles; ++c) {
    const double now = c * kCycle;
    const auto in = inputFrom(sim.perceive(a), now);
    if (c == 20) {
      request.kind = MotionRequest::Kind::kWalk;
      request.walk.vx = walkVx;
    }
    if (c == kStopCycle) {
      const auto t = sim.truth(a);
      const double h = yawOf(t);
      const Eigen::Vector3d fwd(std::cos(h), std::sin(h), 0), leftOf(-std::sin(h), std::cos(h), 0);
      ballAtStop = t.torsoPosition + ahead * fwd + (left ? 1 : -1) * (footY + dy) * leftOf;
      ballAtStop.z() = 0.042;
      sim.setBall(ballAtStop, ballVx * fwd);
      if (ghost) sim.setBall(Eigen::Vector3d(10, 10, 0.042));
      request = MotionRequest{};  // stand: the gait stops
      phase = Phase::kStop;
    }
    if (phase == Phase::kStop && motion.gait().idle()) {
      k.ballStop = (sim.ballPosition() - ballAtStop).head<2>().norm();
      phase = Phase::kFine;
    }
    if (phase == Phase::kFine) {
      Eigen::Vector2d b = ballInTorso(sim, a);
      if (ghost) {
        const auto t = sim.truth(a);
        const double h = yawOf(t);
        const Eigen::Vector3d d = ballAtStop - t.torsoPosition;
        b = Eigen::Vector2d(std::cos(h) * d.x() + std::sin(h) * d.y(),
                            -std::sin(h) * d.x() + std::cos(h) * d.y());
      }
      kickLeft = b.y() >= 0;
      const Eigen::Vector2d goal(goalX, (kickLeft ? 1 : -1) * (footY - goalIn));
      const Eigen::Vector2d offset = b - goal;  // the robot's step to put the ball there
      const bool standing = standingSince >= 0;
      const double dist = offset.norm();
      const bool stand = standing ? dist <= 0.035 : dist <= 0.02;
      if (!stand) {
        standingSince = idleSince = -1;
        request = MotionRequest{};
        request.kind = MotionRequest::Kind::kWalk;
        request.walk = motion::fineStepRequest(offset, 0.0);
      } else {
        if (standingSince < 0) standingSince = now;
        request = MotionRequest{};
        if (!motion.gait().idle()) idleSince = -1;
        if (motion.gait().idle() && idleSince < 0) idleSince = now;
        if (idleSince >= 0 && now - idleSince >= settle && (ghost || sim.ballVelocity().norm() < 0.05)) {
          const auto t = sim.truth(a);
          heading = yawOf(t);
          if (ghost) sim.setBall(ballAtStop);
          ballStart = sim.ballPosition();
          if (traceLevel() >= 1) {
            const auto foot =
                sim.partPose(a, kickLeft ? robot::BodyPartId::kLFoot : robot::BodyPartId::kRFoot);
            const Eigen::Vector3d d = ballStart - foot.translation();
            const auto angles = sim.jointAngles(a);
            const auto& stand = motion::standPosture();
            for (std::size_t j = 0; j < robot::kHingeCount; ++j) {
              const double off = robot::radToDeg(angles[j] - stand[j]);
              if (std::abs(off) > 1.0) std::fprintf(stderr, "  joint %zu %+.1f deg off the stand\n", j, off);
            }
            std::fprintf(stderr, "  kick start: ball %.3f %+.3f of the torso, %.3f %+.3f of the foot\n",
                         b.x(), b.y(), std::cos(heading) * d.x() + std::sin(heading) * d.y(),
                         -std::sin(heading) * d.x() + std::cos(heading) * d.y());
          }
          request.kind = MotionRequest::Kind::kScript;
          request.script = kickScript();
          request.mirrored = !kickLeft;
          kickStart = now;
          k.reached = true;
          k.stopToKick = now - kStopCycle * kCycle;
          phase = Phase::kKick;
        }
      }
      if (phase == Phase::kFine && now - kStopCycle * kCycle > 6.0) phase = Phase::kDone;
    }
    if (phase == Phase::kKick && now - kickStart > 0.1 && !motion.scriptRunning() &&
        !motion.fallDetector().fallen()) {
      request = MotionRequest{};
      phase = Phase::kDone;
      if (traceLevel() >= 1) std::fprintf(stderr, "  kick over %.2f s after its start\n", now - kickStart);
    }
    send(sim, a, motion.step(in, request));
    sim.step();
    referee.update();
    if (traceLevel() >= 2 && c >= kStopCycle && c % 5 == 0) {
      const auto t = sim.truth(a);
      const double h = yawOf(t);
      const auto rel = [&](robot::BodyPartId id) {
        const Eigen::Vector3d d = sim.partPose(a, id).translation() - t.torsoPosition;
        return Eigen::Vector2d(std::cos(h) * d.x() + std::sin(h) * d.y(),
                               -std::sin(h) * d.x() + std::cos(h) * d.y());
      };
      const Eigen::Vector2d lf = rel(robot::BodyPartId::kLFoot), rf = rel(robot::BodyPartId::kRFoot);
      std::fprintf(stderr, "  t=%.2f phase %d line %zu z %.3f tilt %.1f L %.3f %+.3f R %.3f %+.3f gait %s\n",
                   now - kStopCycle * kCycle, static_cast<int>(phase), motion.scriptPlayer().lineIndex(),
                   t.torsoPosition.z(), tiltDeg(t), lf.x(), lf.y(), rf.x(), rf.y(),
                   motion.gait().idle() ? "idle" : "on");
    }
    if (c >= kStopCycle && sim.truth(a).torsoPosition.z() < 0.22 && !k.fell) {
      k.fell = true;
      if (traceLevel() >= 1)
        std::fprintf(stderr, "  fell %.2f s after the stop, phase %d\n", now - kStopCycle * kCycle,
                     static_cast<int>(phase));
    }
    k.ballSpeed = std::max(k.ballSpeed, c >= kStopCycle && kickStart >= 0 ? sim.ballVelocity().norm() : 0.0);
    if (kickStart >= 0 && now - kickStart > 7.0) break;
  }
  const auto truth = sim.truth(a);
  k.upAfter = tiltDeg(truth) < 25 && truth.torsoPosition.z() > 0.3;
  k.fouls = referee.fouls();
  if (k.reached) {
    const Eigen::Vector3d moved = sim.ballPosition() - ballStart;
    k.distance = std::hypot(moved.x(), moved.y());
    k.direction = robot::radToDeg(std::remainder(std::atan2(moved.y(), moved.x()) - heading, 2 * M_PI));
    k.along = moved.x() * std::cos(heading) + moved.y() * std::sin(heading);
  }
  if (traceLevel() >= 1) {
    std::fprintf(
        stderr,
        "stop %s type %d seed %llu ahead %.3f dy %+.3f: ball moved %.2f m in the stop, %s after %.2f s: "
        "%.2f m, %+.1f deg%s%s, %d fouls\n",
        left ? "left" : "right", type, static_cast<unsigned long long>(seed), ahead, dy, k.ballStop,
        k.reached ? (kickLeft ? "kick_left" : "kick_right") : "NO KICK", k.stopToKick, k.distance,
        k.direction, k.fell ? ", FELL" : "", k.upAfter ? "" : ", NOT UP", k.fouls);
  }
  return k;
}

Kick kick(bool left, int type, std::uint64_t seed) {
  if (stopMode()) return stopKick(left, type, seed);
  Lcg rng{seed * 104729 + (left ? 1 : 2) + static_cast<std::uint64_t>(type) * 17};
  KickRig rig(type, seed, rng);
  sim::Simulation& sim = rig.sim;
  const sim::AgentId a = rig.agent;
  trial::SelfCollisionReferee& referee = rig.referee;
  motion::MotionSystem& motion = rig.motion;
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
  int within = 0, falls = 0, up = 0, fouls = 0, reached = 0, good = 0;
  double dirSum = 0, dirWorst = 0, speedSum = 0, score = 0, stopToKick = 0, ballStop = 0;
  for (auto _ : state) {
    distances.clear();
    within = falls = up = fouls = reached = good = 0;
    dirSum = dirWorst = speedSum = score = stopToKick = ballStop = 0;
    for (int i = 0; i < trials; ++i) {
      const Kick k = kick(left, type, static_cast<std::uint64_t>(i + firstSeed));
      distances.push_back(k.distance);
      if (std::abs(k.direction) <= 15) ++within;
      if (k.fell) ++falls;
      if (k.upAfter) ++up;
      fouls += k.fouls;
      if (k.reached) ++reached;
      if (k.reached && !k.fell && k.distance >= 3 && std::abs(k.direction) <= 15) ++good;
      stopToKick += k.reached ? k.stopToKick : 0.0;
      ballStop += k.ballStop / trials;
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
  if (stopMode()) {
    state.counters["reached"] = reached;
    state.counters["good"] = good;  // started, >= 3 m, within 15 deg, no fall
    state.counters["stop_to_kick_s"] = reached > 0 ? stopToKick / reached : 0.0;
    state.counters["ball_stop_m"] = ballStop;
  }
}
BENCHMARK(BM_KickSeries)
    ->ArgNames({"leg", "type", "trials"})
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4}, {1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
