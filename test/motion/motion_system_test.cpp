#include "roost/motion/motion_system.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "roost/motion/gait_loader.hpp"
#include "roost/motion/posture.hpp"
#include "roost/motion/script.hpp"

namespace roost::motion {
namespace {

using robot::degToRad;
using robot::index;
using robot::JointId;
using Kind = MotionRequest::Kind;

constexpr double kDt = 0.02;

MotionSystem makeSystem(MotionConfig config = {}) {
  std::vector<std::string> errors;
  auto system = MotionSystem::fromConf(std::filesystem::path(ROOST_SOURCE_DIR) / "conf", config, errors);
  for (const auto& e : errors)
    ADD_FAILURE() << e;
  return system;
}

// A joint-level plant: each joint integrates the velocity commanded in the previous cycle, as the server
// applies an agent's command one cycle late; the stops hold.
struct Plant {
  MotionInput in;
  robot::JointArray pending{};

  const MotionOutput& cycle(MotionSystem& m, const MotionRequest& r) {
    in.time += kDt;
    for (std::size_t i = 0; i < robot::kHingeCount; ++i) {
      in.angles[i] = std::clamp(in.angles[i] + pending[i] * kDt, robot::kJoints[i].minAngle(),
                                robot::kJoints[i].maxAngle());
    }
    const auto& out = m.step(in, r);
    pending = out.velocity;
    return out;
  }
};

double maxJump(const robot::JointArray& a, const robot::JointArray& b) {
  double m = 0;
  for (std::size_t i = 0; i < robot::kHingeCount; ++i)
    m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

TEST(MotionSystem, HoldsThePostureAndRespectsSpeedLimits) {
  auto m = makeSystem();
  Plant p;
  MotionRequest r;  // posture stand
  for (int i = 0; i < 150; ++i) {
    const auto& out = p.cycle(m, r);
    for (std::size_t j = 0; j < robot::kMaxJointCount; ++j) {
      ASSERT_LE(std::abs(out.velocity[j]), robot::kJoints[j].maxSpeed + 1e-12);
      ASSERT_EQ(out.owner[j], JointOwner::kPosture);
    }
  }
  for (std::size_t j = 0; j < robot::kHingeCount; ++j) {
    EXPECT_NEAR(p.in.angles[j], standPosture()[j], degToRad(0.5)) << robot::kJoints[j].perceptor;
  }
  EXPECT_TRUE(m.output().error.empty());
}

// At 2.3 Hz the omni pattern itself moves a hip up to ~11 deg per cycle (the forward swing plus the lift);
// hand-overs must add no jump beyond that.
constexpr double kMaxStep = degToRad(12.5);

TEST(MotionSystem, WalkOwnsTheLegsHeadControllerTheHeadAndHandOversAreSmooth) {
  auto m = makeSystem();
  Plant p;
  MotionRequest r;
  for (int i = 0; i < 50; ++i)
    p.cycle(m, r);
  r.kind = Kind::kWalk;
  r.walk = {0.2, 0, 0.3};
  r.head = std::array{degToRad(30), degToRad(-10)};
  robot::JointArray last = m.output().targets;
  for (int i = 0; i < 150; ++i) {
    const auto& out = p.cycle(m, r);
    ASSERT_LT(maxJump(out.targets, last), kMaxStep) << "cycle " << i;
    last = out.targets;
  }
  const auto& out = m.output();
  EXPECT_EQ(out.owner[index(JointId::kLLeg4)], JointOwner::kGait);
  EXPECT_EQ(out.owner[index(JointId::kRLeg1)], JointOwner::kGait);
  EXPECT_EQ(out.owner[index(JointId::kLArm1)], JointOwner::kPosture);
  EXPECT_EQ(out.owner[index(JointId::kHead1)], JointOwner::kHead);
  EXPECT_NEAR(p.in.angles[index(JointId::kHead1)], degToRad(30), degToRad(1));
  EXPECT_EQ(m.gait().state(), GaitGenerator::State::kWalking);
  EXPECT_GT(m.gait().currentRequest().vx, 0.19);
  // Stop: the gait slows and ramps down, then the posture takes over again, all without jumps.
  r.kind = Kind::kPosture;
  r.head.reset();
  int cycles = 0;
  while (!m.gait().idle() && cycles < 500) {
    ASSERT_LT(maxJump(p.cycle(m, r).targets, last), kMaxStep);
    last = m.output().targets;
    ++cycles;
  }
  EXPECT_TRUE(m.gait().idle());
  for (int i = 0; i < 100; ++i) {
    ASSERT_LT(maxJump(p.cycle(m, r).targets, last), kMaxStep);
    last = m.output().targets;
  }
  for (std::size_t j = 0; j < robot::kHingeCount; ++j) {
    EXPECT_EQ(m.output().owner[j], JointOwner::kPosture);
    EXPECT_NEAR(m.output().targets[j], standPosture()[j], 1e-9);
  }
}

TEST(MotionSystem, ScriptRunsToItsEndHoldsAndRestartsOnANewRun) {
  auto m = makeSystem();
  Plant p;
  MotionRequest r;
  r.kind = Kind::kScript;
  r.script = "kick_left";
  p.cycle(m, r);
  EXPECT_TRUE(m.scriptRunning());
  EXPECT_EQ(m.activeScript(), "kick_left");
  EXPECT_EQ(m.output().owner[index(JointId::kLLeg3)], JointOwner::kScript);
  // A walk request does not cut the script.
  MotionRequest walk;
  walk.kind = Kind::kWalk;
  int cycles = 0;
  while (m.scriptRunning() && cycles < 1000) {
    p.cycle(m, cycles < 20 ? walk : r);
    ++cycles;
  }
  EXPECT_FALSE(m.scriptRunning());
  EXPECT_TRUE(m.scriptActive());  // holding its last targets while still requested
  p.cycle(m, r);
  EXPECT_FALSE(m.scriptRunning());
  r.scriptRun = 1;
  p.cycle(m, r);
  EXPECT_TRUE(m.scriptRunning());
}

TEST(MotionSystem, ScriptWaitsForTheGaitToStopUnlessInterrupting) {
  auto m = makeSystem();
  Plant p;
  MotionRequest walk;
  walk.kind = Kind::kWalk;
  walk.walk = {0.3, 0, 0};
  for (int i = 0; i < 100; ++i)
    p.cycle(m, walk);
  MotionRequest kick;
  kick.kind = Kind::kScript;
  kick.script = "kick_right";
  p.cycle(m, kick);
  EXPECT_FALSE(m.scriptRunning());
  int cycles = 0;
  while (!m.scriptRunning() && cycles < 500) {
    p.cycle(m, kick);
    ++cycles;
  }
  EXPECT_TRUE(m.scriptRunning());
  EXPECT_TRUE(m.gait().idle());
  // With interrupt, a script cuts the walk at once.
  auto m2 = makeSystem();
  Plant p2;
  for (int i = 0; i < 100; ++i)
    p2.cycle(m2, walk);
  kick.interrupt = true;
  p2.cycle(m2, kick);
  EXPECT_TRUE(m2.scriptRunning());
  EXPECT_TRUE(m2.gait().idle());
}

TEST(MotionSystem, MirroredScriptEqualsTheMirrorFile) {
  auto a = makeSystem();
  auto b = makeSystem();
  Plant pa, pb;
  MotionRequest ra, rb;
  ra.kind = rb.kind = Kind::kScript;
  ra.script = "kick_left";
  ra.mirrored = true;
  rb.script = "kick_right";
  for (int i = 0; i < 60; ++i) {
    const auto& oa = pa.cycle(a, ra);
    const auto& ob = pb.cycle(b, rb);
    for (std::size_t j = 0; j < robot::kHingeCount; ++j)
      ASSERT_NEAR(oa.targets[j], ob.targets[j], 1e-9);
  }
}

TEST(MotionSystem, FallStartsTheMatchingGetUp) {
  for (const auto& [acc, script] : {std::pair{Eigen::Vector3d(0, -9.81, 0), "getup_front"},
                                    std::pair{Eigen::Vector3d(0, 9.81, 0), "getup_back"}}) {
    auto m = makeSystem();
    Plant p;
    MotionRequest walk;
    walk.kind = Kind::kWalk;
    for (int i = 0; i < 50; ++i)
      p.cycle(m, walk);
    p.in.acc = acc;
    for (int i = 0; i < 40 && !m.scriptRunning(); ++i)
      p.cycle(m, walk);
    EXPECT_TRUE(m.scriptRunning()) << script;
    EXPECT_EQ(m.activeScript(), script);
    EXPECT_TRUE(m.gait().idle());
    // Standing again: the get-up runs to its end, the robot settles in the stand posture until its
    // gyro and lean are quiet (here at once: 0.3 s), then the walk request is followed again.
    p.in.acc = {0, 0, 9.81};
    for (int i = 0; i < 1000 && m.scriptRunning(); ++i)
      p.cycle(m, walk);
    EXPECT_FALSE(m.scriptRunning());
    EXPECT_TRUE(m.settling());
    int settleCycles = 0;
    for (; settleCycles < 200 && m.settling(); ++settleCycles) {
      p.cycle(m, walk);
      if (m.settling()) {
        EXPECT_TRUE(m.gait().idle());
      }
    }
    EXPECT_FALSE(m.settling());
    EXPECT_NEAR(settleCycles, 0.3 / kDt, 1.5);
    p.cycle(m, walk);
    EXPECT_FALSE(m.gait().idle());
  }
  MotionConfig noGetUp;
  noGetUp.autoGetUp = false;
  auto m = makeSystem(noGetUp);
  Plant p;
  p.in.acc = {0, -9.81, 0};
  for (int i = 0; i < 100; ++i)
    p.cycle(m, MotionRequest{});
  EXPECT_FALSE(m.scriptRunning());
}

// Session 12: a robot lying in its get-up when the agent beams is put upright by the server with the get-up's
// joint angles; going on with the script threw it over again (4 of 20 stretches down > 10 s in session 12's
// series were beams after a goal or at half time). placedUpright() stops the script, forgets the failures,
// and the stand posture holds the robot, with no get-up starting while it stands.
TEST(MotionSystem, ABeamStopsTheGetUpAndTheStandPostureHolds) {
  auto m = makeSystem();
  Plant p;
  MotionRequest walk;
  walk.kind = Kind::kWalk;
  walk.walk.vx = 0.2;
  for (int i = 0; i < 50; ++i)
    p.cycle(m, walk);
  ASSERT_FALSE(m.gait().idle());
  m.placedUpright();  // beamed while walking upright: nothing changes
  EXPECT_FALSE(m.gait().idle());
  const MotionRequest stand;
  for (int i = 0; i < 100; ++i)
    p.cycle(m, stand);
  p.in.acc = {0, 9.81, 0};  // on the back
  for (int i = 0; i < 100 && !(m.scriptRunning() && m.scriptPlayer().lineIndex() >= 2); ++i)
    p.cycle(m, stand);
  ASSERT_TRUE(m.scriptRunning());
  ASSERT_EQ(m.activeScript(), "getup_back");
  const int started = m.getUpsStarted();
  m.placedUpright();
  EXPECT_FALSE(m.scriptRunning());
  EXPECT_FALSE(m.scriptActive());
  EXPECT_FALSE(m.fallDetector().fallen());
  EXPECT_EQ(m.failedBackGetUps(), 0);
  // The beam cycle's perception still reads lying; from the next one on the robot is upright.
  p.cycle(m, stand);
  p.in.acc = {0, 0, 9.81};
  for (int i = 0; i < 100; ++i) {
    const auto& out = p.cycle(m, stand);
    for (std::size_t j = 2; j < robot::kHingeCount; ++j)
      EXPECT_EQ(out.owner[j], JointOwner::kPosture) << j;
  }
  EXPECT_FALSE(m.scriptRunning());
  EXPECT_EQ(m.getUpsStarted(), started);
  EXPECT_LT(maxJump(p.in.angles, standPosture()), 0.05);
}

// A robot still swaying after its get-up keeps settling (stand posture, no walk, a kick request waits)
// until it is quiet, or at most settleMaxTime.
TEST(MotionSystem, SettlingAfterAGetUpWaitsForQuietThenHandsOver) {
  auto m = makeSystem();
  Plant p;
  MotionRequest up;
  up.kind = Kind::kScript;
  up.script = "getup_back";
  for (int i = 0; i < 1000 && (i == 0 || m.scriptRunning()); ++i)
    p.cycle(m, up);
  ASSERT_FALSE(m.scriptRunning());
  ASSERT_TRUE(m.settling());
  MotionRequest kick;
  kick.kind = Kind::kScript;
  kick.script = "kick_left";
  p.in.gyroDegPerSec = {40, 0, 0};  // swaying: never quiet
  const double start = p.in.time;
  while (m.settling() && p.in.time - start < 5) {
    const auto& out = p.cycle(m, kick);
    if (!m.settling()) break;  // the kick starts in the cycle the settling ends
    EXPECT_FALSE(m.scriptActive());
    EXPECT_EQ(out.owner[index(JointId::kLLeg4)], JointOwner::kPosture);
  }
  EXPECT_NEAR(p.in.time - start, MotionConfig{}.settleMaxTime, 2 * kDt);
  EXPECT_TRUE(m.scriptRunning());
  EXPECT_EQ(m.activeScript(), "kick_left");
}

TEST(MotionSystem, UnknownNamesAreReportedAndIgnored) {
  auto m = makeSystem();
  Plant p;
  MotionRequest r;
  r.kind = Kind::kScript;
  r.script = "moonwalk";
  EXPECT_EQ(p.cycle(m, r).error, "unknown script 'moonwalk'");
  EXPECT_FALSE(m.scriptActive());
  r = {};
  r.posture = "handstand";
  EXPECT_EQ(p.cycle(m, r).error, "unknown posture 'handstand'");
  r = {};
  r.kind = Kind::kWalk;
  r.gait = "skip";
  EXPECT_EQ(p.cycle(m, r).error, "unknown gait 'skip'");
  EXPECT_FALSE(m.gait().idle());  // walks on with the current gait
}

TEST(MotionSystem, NaNInputsGiveZeroVelocityForThatJointOnly) {
  auto m = makeSystem();
  MotionInput in;
  in.angles = zeroPosture();
  in.angles[index(JointId::kLLeg3)] = std::numeric_limits<double>::quiet_NaN();
  in.time = std::numeric_limits<double>::quiet_NaN();
  in.gyroDegPerSec = {std::nan(""), 0, 0};
  in.acc = {std::nan(""), 0, 0};
  MotionRequest r;
  r.head = std::array{std::nan(""), 0.0};
  const auto& out = m.step(in, r);
  EXPECT_EQ(out.rejected, (1u << index(JointId::kLLeg3)) | (1u << index(JointId::kHead1)));
  EXPECT_DOUBLE_EQ(out.velocity[index(JointId::kLLeg3)], 0.0);
  EXPECT_DOUBLE_EQ(out.velocity[index(JointId::kHead1)], 0.0);
  EXPECT_NE(out.velocity[index(JointId::kRLeg3)], 0.0);
  for (double v : out.velocity)
    EXPECT_TRUE(std::isfinite(v));
}

TEST(MotionSystem, BalanceFeedbackMovesTheAnklesAndCanBeSwitchedOff) {
  auto run = [](bool balance, Eigen::Vector3d gyro) {
    MotionConfig c;
    c.balance = balance;
    auto m = makeSystem(c);
    Plant p;
    MotionRequest walk;
    walk.kind = Kind::kWalk;
    for (int i = 0; i < 60; ++i)
      p.cycle(m, walk);
    p.in.gyroDegPerSec = gyro;
    for (int i = 0; i < 5; ++i)
      p.cycle(m, walk);
    return m.output().targets;
  };
  const auto off = run(false, {100, 0, 0});
  const auto calm = run(true, {0, 0, 0});
  const auto tippingBack = run(true, {100, 0, 0});
  const auto rollingRight = run(true, {0, 100, 0});
  const auto a5 = index(JointId::kLLeg5), a6 = index(JointId::kRLeg6);
  EXPECT_NEAR(off[a5], calm[a5], 1e-9);  // off: the gyro changes nothing
  // On: the ankles move by gain * rate, in the direction of the shipped gains' sign; 100 deg/s * 0.05 is
  // about 5 deg.
  const auto shipped = makeSystem();
  const auto& gains = shipped.gait().gait().balance;
  ASSERT_NE(gains.anklePitchGyro, 0.0);
  ASSERT_NE(gains.ankleRollGyro, 0.0);
  EXPECT_GT(std::copysign(1.0, gains.anklePitchGyro) * (tippingBack[a5] - calm[a5]), degToRad(2));
  EXPECT_GT(std::copysign(1.0, gains.ankleRollGyro) * (rollingRight[a6] - calm[a6]), degToRad(2));
}

TEST(MotionSystem, ScriptJointsUseTheScriptGainWhateverTheWalkingGain) {
  MotionConfig config;
  config.gain = 8;
  config.scriptGain = 10;
  config.autoGetUp = false;
  auto m = makeSystem(config);
  Plant p;
  MotionRequest r;
  r.kind = Kind::kScript;
  r.script = "getup_front";
  const auto& out = p.cycle(m, r);
  int scripted = 0, posture = 0;
  for (std::size_t i = 0; i < robot::kHingeCount; ++i) {
    const double error = out.targets[i] - p.in.angles[i];
    const double cap = robot::kJoints[i].maxSpeed;
    if (std::abs(error) * 10 >= cap * 0.99 || std::abs(error) < 1e-6) continue;  // clipped or nothing to do
    const double gain = out.velocity[i] / error;
    if (out.owner[i] == JointOwner::kScript) {
      EXPECT_NEAR(gain, 10, 1e-9) << robot::kJoints[i].perceptor;
      ++scripted;
    } else if (out.owner[i] == JointOwner::kPosture) {
      EXPECT_NEAR(gain, 8, 1e-9) << robot::kJoints[i].perceptor;
      ++posture;
    }
  }
  EXPECT_GT(scripted, 0);
}

TEST(MotionSystem, PlaysTheRobotTypesVariantOfAScriptWhenThereIsOne) {
  std::vector<std::string> errors;
  auto gaits = loadGaitDirectory(std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "gaits", errors);
  ScriptLibrary scripts;
  scripts.add(parseScript("llj4=-30 wait=5\n", "probe.mot", "probe"));
  scripts.add(parseScript("llj4=-90 wait=5\n", "probe_type3.mot", "probe_type3"));
  for (const auto& [type, expectDeg] : {std::pair{0, -30.0}, std::pair{1, -30.0}, std::pair{3, -90.0}}) {
    MotionConfig config;
    config.robotType = type;
    config.autoGetUp = false;
    MotionSystem m(config, scripts, gaits);
    Plant p;
    MotionRequest r;
    r.kind = Kind::kScript;
    r.script = "probe";
    for (int i = 0; i < 5; ++i) {
      const auto& out = p.cycle(m, r);
      EXPECT_TRUE(out.error.empty()) << out.error;
      EXPECT_NEAR(out.targets[index(JointId::kLLeg4)], degToRad(expectDeg), 1e-9) << "type " << type;
    }
    EXPECT_EQ(m.activeScript(), "probe");  // the request's name, so the request does not restart it
    EXPECT_EQ(m.scriptPlayer().lineIndex(), 0u);
  }
}

TEST(MotionSystem, ChooseGetUpRollsFromTheBackAfterEnoughFailedBackGetUps) {
  EXPECT_EQ(chooseGetUp(true, 0, 1), GetUpKind::kFront);
  EXPECT_EQ(chooseGetUp(true, 5, 1), GetUpKind::kFront);  // on the front the front get-up, always
  EXPECT_EQ(chooseGetUp(false, 0, 1), GetUpKind::kBack);
  EXPECT_EQ(chooseGetUp(false, 1, 1), GetUpKind::kRoll);
  EXPECT_EQ(chooseGetUp(false, 1, 2), GetUpKind::kBack);
  EXPECT_EQ(chooseGetUp(false, 2, 2), GetUpKind::kRoll);
  EXPECT_EQ(chooseGetUp(false, 0, 0), GetUpKind::kRoll);   // 0: roll at once
  EXPECT_EQ(chooseGetUp(false, 9, -1), GetUpKind::kBack);  // never roll
}

// The other escalation: after failed back get-ups the shuffle (away from a robot at the feet), then the
// back get-up; a roll, when one is loaded, comes first; on the front always the front get-up.
TEST(MotionSystem, ChooseGetUpShufflesAfterFailedBackGetUpsThenPlaysTheBackGetUp) {
  EXPECT_EQ(chooseGetUp(false, 0, -1, 1), GetUpKind::kBack);  // the first try from the back: no shuffle
  EXPECT_EQ(chooseGetUp(false, 1, -1, 1), GetUpKind::kShuffle);
  EXPECT_EQ(chooseGetUp(false, 1, -1, 1, GetUpKind::kShuffle), GetUpKind::kBack);  // shuffled: now rise
  EXPECT_EQ(chooseGetUp(false, 2, -1, 1, GetUpKind::kBack), GetUpKind::kShuffle);  // failed again
  EXPECT_EQ(chooseGetUp(false, 1, -1, 2), GetUpKind::kBack);
  EXPECT_EQ(chooseGetUp(false, 2, -1, 2), GetUpKind::kShuffle);
  EXPECT_EQ(chooseGetUp(false, 0, -1, 0), GetUpKind::kShuffle);  // 0: shuffle before every back get-up
  EXPECT_EQ(chooseGetUp(false, 1, 1, 1), GetUpKind::kRoll);      // the roll first
  EXPECT_EQ(chooseGetUp(true, 1, -1, 1, GetUpKind::kShuffle), GetUpKind::kFront);
  EXPECT_EQ(chooseGetUp(false, 9, -1, -1), GetUpKind::kBack);  // never shuffle
}

// The shipped gaits and scripts plus "roll_probe", a short stand-in roll, named as the roll script.
struct RollProbeSetup {
  RollProbeSetup() {
    const auto conf = std::filesystem::path(ROOST_SOURCE_DIR) / "conf";
    gaits = loadGaitDirectory(conf / "gaits", errors);
    scripts.loadDirectory(conf / "motions");
    scripts.add(parseScript("posture=zero llj2=20 wait=0.4 min=0.4\n", "roll.mot", "roll_probe"));
    config.getUpRoll = "roll_probe";
    config.rollAfterFailedBack =
        1;  // the escalation these tests are about (the default is -1 since session 14)
  }
  std::vector<std::string> errors;
  std::map<std::string, Gait> gaits;
  ScriptLibrary scripts;
  MotionConfig config;
};

// A back get-up whose torso is half up (45 deg) from the leg swing on (lines 3-) is not a failed one: it
// plays to its last line (8) and no other get-up starts.
void expectHalfUpPlaysToTheEnd(const MotionConfig& config, const RollProbeSetup& setup) {
  MotionSystem m(config, setup.scripts, setup.gaits);
  Plant p;
  p.in.acc = {0, 9.81, 0};
  std::size_t maxLine = 0;
  for (int i = 0; i < 1000 && m.getUpsStarted() < 2; ++i) {
    if (m.scriptRunning() && m.scriptPlayer().lineIndex() >= 3)
      p.in.acc = {0, 9.81 * M_SQRT1_2, 9.81 * M_SQRT1_2};
    if (m.scriptRunning()) maxLine = std::max(maxLine, m.scriptPlayer().lineIndex());
    if (m.getUpsStarted() == 1 && !m.scriptRunning() && maxLine == 8) break;
    p.cycle(m, MotionRequest{});
  }
  EXPECT_EQ(maxLine, 8u);
  EXPECT_EQ(m.getUpsStarted(), 1);
}

// A back get-up whose torso rose and fell back is cut as soon as the robot lies again, and the next get-up
// from the back is the roll; after the roll the front get-up follows, and standing resets the count.
TEST(MotionSystem, AFailedBackGetUpIsCutAndTheNextOneRollsOntoTheFront) {
  RollProbeSetup setup;
  ScriptLibrary& scripts = setup.scripts;
  MotionConfig& config = setup.config;
  MotionSystem m(config, scripts, setup.gaits);
  Plant p;
  const auto run = [&](double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i)
      p.cycle(m, MotionRequest{});
  };
  p.in.acc = {0, 9.81, 0};  // lying on the back
  run(0.6);
  ASSERT_TRUE(m.scriptRunning());
  EXPECT_EQ(m.activeScript(), "getup_back");
  EXPECT_EQ(m.getUpsStarted(), 1);
  run(1.5);
  p.in.acc = {0, 0, 9.81};  // rocked up to sitting...
  run(0.6);
  EXPECT_EQ(m.activeScript(), "getup_back");
  p.in.acc = {0, 9.81, 0};  // ...and fell back: cut within the detector's lying time and its filter
  run(0.2);
  EXPECT_EQ(m.activeScript(), "getup_back");
  run(0.4);
  EXPECT_EQ(m.getUpsStarted(), 2);
  EXPECT_EQ(m.failedBackGetUps(), 1);
  EXPECT_EQ(m.activeScript(), "roll_probe");
  EXPECT_TRUE(m.scriptRunning());
  for (int i = 1; i <= 15; ++i) {  // the roll turns it over a side onto its front
    const double a = M_PI * i / 15;
    p.in.acc = {9.81 * std::sin(a), 9.81 * std::cos(a), 0};
    p.cycle(m, MotionRequest{});
  }
  run(0.5);
  EXPECT_EQ(m.activeScript(), "getup_front");
  EXPECT_EQ(m.getUpsStarted(), 3);
  p.in.acc = {0, 0, 9.81};
  run(2.0);
  EXPECT_EQ(m.failedBackGetUps(), 0);
  // Without the roll script loaded (or with rollAfterFailedBack < 0) the back get-up is played again.
  MotionConfig noRoll;
  noRoll.rollAfterFailedBack = -1;
  noRoll.shuffleAfterFailedBack = -1;  // (the shipped shuffle would come next otherwise: the test below)
  MotionSystem again(noRoll, scripts, setup.gaits);
  Plant q;
  q.in.acc = {0, 9.81, 0};
  for (int i = 0; i < 1000 && again.getUpsStarted() < 2; ++i)  // the script ends with the robot still down
    q.cycle(again, MotionRequest{});
  EXPECT_EQ(again.getUpsStarted(), 2);
  EXPECT_EQ(again.activeScript(), "getup_back");
  EXPECT_EQ(again.failedBackGetUps(), 1);
}

// A roll that leaves the robot on its back counts as neither success nor failure of the back get-up: the
// back get-up has its turn again, and after it fails once more, the roll again (back, roll, back, roll).
TEST(MotionSystem, ARollThatLeavesTheRobotOnItsBackGivesTheBackGetUpItsTurnAgain) {
  RollProbeSetup setup;
  ScriptLibrary& scripts = setup.scripts;
  MotionConfig& config = setup.config;
  config.cutFailedGetUp = false;  // every script plays to its end: the order depends on the choice only
  MotionSystem m(config, scripts, setup.gaits);
  Plant p;
  p.in.acc = {0, 9.81, 0};  // lying on the back all the time
  std::vector<std::string> order;
  for (int i = 0; i < 3000 && order.size() < 5; ++i) {
    const int before = m.getUpsStarted();
    p.cycle(m, MotionRequest{});
    if (m.getUpsStarted() != before) order.push_back(m.activeScript());
  }
  EXPECT_EQ(order,
            (std::vector<std::string>{"getup_back", "roll_probe", "getup_back", "roll_probe", "getup_back"}));
  EXPECT_EQ(m.failedBackGetUps(), 0);  // the count after a roll
}

// With the shipped scripts (shuffle_back among them) and no roll: a robot that stays on its back plays
// getup_back, shuffle_back, getup_back, ...; the shuffle counts as neither success nor failure, so the
// failed back get-ups add up. With shuffleAfterFailedBack < 0 it is getup_back every time.
TEST(MotionSystem, FailedBackGetUpsAlternateWithTheShuffle) {
  RollProbeSetup setup;
  for (const int shuffleAfter : {1, -1}) {
    MotionConfig config;  // roll_to_front is not loaded: no roll
    config.cutFailedGetUp = false;
    config.shuffleAfterFailedBack = shuffleAfter;
    MotionSystem m(config, setup.scripts, setup.gaits);
    Plant p;
    p.in.acc = {0, 9.81, 0};  // lying on the back all the time
    std::vector<std::string> order;
    for (int i = 0; i < 5000 && order.size() < 5; ++i) {
      const int before = m.getUpsStarted();
      p.cycle(m, MotionRequest{});
      if (m.getUpsStarted() != before) order.push_back(m.activeScript());
    }
    if (shuffleAfter == 1) {
      EXPECT_EQ(order, (std::vector<std::string>{"getup_back", "shuffle_back", "getup_back", "shuffle_back",
                                                 "getup_back"}));
      EXPECT_EQ(m.failedBackGetUps(), 2);
    } else {
      EXPECT_EQ(order, std::vector<std::string>(5, "getup_back"));
      EXPECT_EQ(m.failedBackGetUps(), 4);
    }
  }
}

// A back get-up that still lies when it reaches its fail=lying line (6 in the shipped scripts: the rock-up
// did not bring the torso up) is cut there and the next get-up starts at once; without the mark it plays
// its last lines on the ground. A torso half up (45 deg: neither upright nor lying) is not cut.
TEST(MotionSystem, ABackGetUpStillLyingPastItsRockUpIsCut) {
  RollProbeSetup setup;
  ASSERT_EQ(setup.scripts.find("getup_back")->failIfLyingFrom(), std::optional<std::size_t>(6));
  for (const bool mark : {true, false}) {
    MotionConfig config;
    config.failIfLyingMark = mark;
    MotionSystem m(config, setup.scripts, setup.gaits);
    Plant p;
    p.in.acc = {0, 9.81, 0};  // lying on the back all the time
    std::size_t lastLine = 0;
    double firstStart = -1, secondStart = -1;
    for (int i = 0; i < 1000 && secondStart < 0; ++i) {
      const int before = m.getUpsStarted();
      if (m.scriptRunning()) lastLine = m.scriptPlayer().lineIndex();
      p.cycle(m, MotionRequest{});
      if (m.getUpsStarted() != before) (firstStart < 0 ? firstStart : secondStart) = p.in.time;
    }
    ASSERT_GT(secondStart, 0);
    EXPECT_EQ(m.failedBackGetUps(), 1);
    EXPECT_EQ(m.activeScript(), "shuffle_back");
    if (mark) {
      EXPECT_EQ(lastLine, 6u);  // cut in the first cycle of the push
    } else {
      EXPECT_EQ(lastLine, 8u);  // played to its end
    }
  }
  // Half up from the swing on (lines 3-): the script goes on past line 6.
  expectHalfUpPlaysToTheEnd(MotionConfig{}, setup);
}

// The back get-up that follows a shuffle starts at its entry=after_shuffle line (1 in the shipped script:
// the shuffle ends with the arms spread, as line 0 sets them; a script marking line 2 starts there); the
// first back get-up, and every one with the mark ignored, at line 0.
TEST(MotionSystem, TheBackGetUpAfterAShuffleStartsAtItsEntryLine) {
  for (const std::size_t fromLine : {std::size_t{1}, std::size_t{2}, std::size_t{0}}) {
    RollProbeSetup setup;
    if (fromLine == 2) {
      MotionScript moved = *setup.scripts.find("getup_back");
      moved.lines[1].entryAfterShuffle = false;
      moved.lines[2].entryAfterShuffle = true;
      setup.scripts.add(moved);
    }
    MotionConfig config;
    config.entryAfterShuffle = fromLine != 0;
    MotionSystem m(config, setup.scripts, setup.gaits);
    Plant p;
    p.in.acc = {0, 9.81, 0};  // lying on the back all the time
    std::vector<std::pair<std::string, std::size_t>> starts;
    for (int i = 0; i < 5000 && starts.size() < 4; ++i) {
      const int before = m.getUpsStarted();
      p.cycle(m, MotionRequest{});
      if (m.getUpsStarted() != before) starts.emplace_back(m.activeScript(), m.scriptPlayer().lineIndex());
    }
    using S = std::vector<std::pair<std::string, std::size_t>>;
    EXPECT_EQ(starts,
              (S{{"getup_back", 0}, {"shuffle_back", 0}, {"getup_back", fromLine}, {"shuffle_back", 0}}));
  }
}

// Session 12: MotionConfig::getUpBackAfterShuffle names the back get-up played right after a shuffle
// (from its own entry line); the first back get-up is still getUpBack. Empty, or a name not loaded:
// getUpBack.
TEST(MotionSystem, TheBackGetUpAfterAShuffleCanBeAnotherScript) {
  using S = std::vector<std::pair<std::string, std::size_t>>;
  const auto run = [](const std::string& afterShuffle) {
    RollProbeSetup setup;
    MotionScript other = *setup.scripts.find("getup_back");
    other.name = "getup_back_other";
    setup.scripts.add(other);
    MotionConfig config;
    config.getUpBackAfterShuffle = afterShuffle;
    MotionSystem m(config, setup.scripts, setup.gaits);
    Plant p;
    p.in.acc = {0, 9.81, 0};  // lying on the back all the time
    S starts;
    for (int i = 0; i < 5000 && starts.size() < 5; ++i) {
      const int before = m.getUpsStarted();
      p.cycle(m, MotionRequest{});
      if (m.getUpsStarted() != before) starts.emplace_back(m.activeScript(), m.scriptPlayer().lineIndex());
    }
    return starts;
  };
  EXPECT_EQ(run("getup_back_other"), (S{{"getup_back", 0},
                                        {"shuffle_back", 0},
                                        {"getup_back_other", 1},
                                        {"shuffle_back", 0},
                                        {"getup_back_other", 1}}));
  const S usual{
      {"getup_back", 0}, {"shuffle_back", 0}, {"getup_back", 1}, {"shuffle_back", 0}, {"getup_back", 1}};
  EXPECT_EQ(run(""), usual);
  EXPECT_EQ(run("not_loaded"), usual);
}

// Session 12: a rock-up that falls back past its fail=lying line is cut once the torso has been more than
// ~70 deg from vertical for failIfLyingTime (default 0.3 s, the fall detector's lying time), and the shuffle
// starts in the same cycle; failIfLyingEarlyLines starts the check that many lines before the mark.
TEST(MotionSystem, ARockUpFallingBackIsCutAfterFailIfLyingTime) {
  struct Cut {
    std::size_t line = 0;  // the back get-up's line when it was cut
    double delay = -1;     // s from the torso falling back to the shuffle's start
  };
  const auto run = [](double lyingTime, int earlyLines, std::size_t fallBackAt) {
    RollProbeSetup setup;
    MotionConfig config;
    config.failIfLyingTime = lyingTime;
    config.failIfLyingEarlyLines = earlyLines;
    MotionSystem m(config, setup.scripts, setup.gaits);
    Plant p;
    p.in.acc = {0, 9.81, 0};  // lying on the back
    Cut cut;
    double fellBack = -1;
    for (int i = 0; i < 1000 && cut.delay < 0; ++i) {
      const std::size_t line = m.scriptRunning() ? m.scriptPlayer().lineIndex() : 0;
      if (m.getUpsStarted() == 1 && line >= 3 && fellBack < 0) {
        // Half up (45 deg) from the swing on, then back on the ground from line fallBackAt.
        p.in.acc = {0, 9.81 * M_SQRT1_2, 9.81 * M_SQRT1_2};
        if (line >= fallBackAt) {
          p.in.acc = {0, 9.81, 0};
          fellBack = p.in.time;
        }
      }
      const int before = m.getUpsStarted();
      p.cycle(m, MotionRequest{});
      if (m.getUpsStarted() != before && before == 1) {
        EXPECT_EQ(m.activeScript(), "shuffle_back");
        EXPECT_EQ(m.failedBackGetUps(), 1);
        cut = {line, p.in.time - fellBack};
      }
    }
    return cut;
  };
  const Cut usual = run(0.3, 0, 6);
  EXPECT_GE(usual.line, 6u);  // (the probe's plant reaches line 6's targets at once: line 7 may start)
  EXPECT_NEAR(usual.delay, 0.3 + 0.12, 0.1);  // the detector's filter, then its 0.3 s
  const Cut sooner = run(0.1, 0, 6);
  EXPECT_GE(sooner.line, 6u);
  EXPECT_LT(sooner.delay, usual.delay - 0.15);
  const Cut early = run(0.1, 1, 5);  // falling back in line 5: cut there
  EXPECT_EQ(early.line, 5u);
  EXPECT_NEAR(early.delay, sooner.delay, 0.03);
  const Cut notEarly = run(0.1, 0, 5);  // without the early line: cut only at line 6
  EXPECT_GE(notEarly.line, 6u);
  const Cut atOnce = run(0, 0, 6);  // 0: as soon as the filtered up is beyond ~70 deg
  EXPECT_GE(atOnce.line, 6u);
  EXPECT_LT(atOnce.delay, sooner.delay);
  EXPECT_GT(atOnce.delay, 0);
  // A torso half up (45 deg) is not cut, even with 0 s: the script plays to its end.
  MotionConfig config;
  config.failIfLyingTime = 0;
  RollProbeSetup setup;
  expectHalfUpPlaysToTheEnd(config, setup);
}

// Session 13: with failIfFallingBack a rock-up whose torso falls back from its lowest tilt is cut as soon as
// it tips back past fallingBackTilt (60 deg), before it lies for failIfLyingTime; from line 5 on (one line
// before the fail=lying line 6), so the swing's own rock back in line 4 does not count. A rock-up that
// rises, or stays half up, plays to its end. The plant turns the torso about its x axis (the gyro x and the
// accelerometer agree): 90 deg is lying on the back.
TEST(MotionSystem, ARockUpFallingBackIsCutAsSoonAsItTipsBack) {
  struct Run {
    int getUps = 0;
    std::size_t cutLine = 0;      // the first get-up's line when the next started
    std::size_t maxLine = 0;      // the first get-up's last line reached
    double delay = -1;            // s from the torso starting to fall back to the next get-up's start
    std::size_t nextMaxLine = 0;  // with followNext: the last line the next get-up (the shuffle) reached
  };
  // The torso goes to `lowest` deg from the swing (line 3) on, back to `swingBack` deg in line 4 if > 0, and
  // falls back to the ground (92 deg) from line `fallBackAt` on (0: never).
  // followNext: after the cut, the accelerometer reads upright for 0.2 s (the landing's own accelerations),
  // then lying; the run goes on until the get-up after the next starts.
  const auto run = [](bool on, double lowest, std::size_t fallBackAt, double swingBack = 0,
                      bool followNext = false) {
    RollProbeSetup setup;
    MotionConfig config;
    config.failIfFallingBack = on;
    MotionSystem m(config, setup.scripts, setup.gaits);
    Plant p;
    double tilt = 90;
    const auto turn = [&](double target, double degPerSec) {
      const double step = std::clamp(target - tilt, -degPerSec * kDt, degPerSec * kDt);
      tilt += step;
      p.in.gyroDegPerSec = {step / kDt, 0, 0};  // positive x: tipping backwards
      p.in.acc = 9.81 * Eigen::Vector3d(0, std::sin(degToRad(tilt)), std::cos(degToRad(tilt)));
    };
    Run r;
    double fellBack = -1;
    for (int i = 0; i < 1500; ++i) {
      const bool first = m.getUpsStarted() == 1 && m.scriptRunning();
      const std::size_t line = first ? m.scriptPlayer().lineIndex() : 0;
      r.maxLine = std::max(r.maxLine, line);
      if (first && fallBackAt > 0 && line >= fallBackAt) {
        if (fellBack < 0) fellBack = p.in.time;
        turn(92, 250);
      } else if (first && line == 4 && swingBack > 0) {
        turn(swingBack, 150);
      } else if (first && line >= 3) {
        turn(lowest, 150);
      } else {
        turn(tilt, 0);
      }
      if (m.getUpsStarted() == 2) {
        r.nextMaxLine = std::max(r.nextMaxLine, m.scriptPlayer().lineIndex());
        const bool landing = p.in.time - fellBack - r.delay < 0.2;
        p.in.acc = landing ? Eigen::Vector3d(0, 0, 9.81) : Eigen::Vector3d(0, 9.81, 0);
        p.in.gyroDegPerSec.setZero();
      }
      const int before = m.getUpsStarted();
      p.cycle(m, MotionRequest{});
      if (before == 1 && m.getUpsStarted() == 2) {
        r.cutLine = line;
        r.delay = p.in.time - fellBack;
        if (!followNext) break;
      }
      if (m.getUpsStarted() == 3) break;
      if (m.getUpsStarted() == 1 && !m.scriptRunning() && r.maxLine == 8) break;  // played to its end
    }
    r.getUps = m.getUpsStarted();
    return r;
  };
  // Up to 45 deg, then back to the ground in line 6: cut within a few cycles, not after lying 0.3 s.
  const Run off = run(false, 45, 6);
  const Run on = run(true, 45, 6);
  ASSERT_EQ(off.getUps, 2);
  ASSERT_EQ(on.getUps, 2);
  EXPECT_GE(off.delay, 0.35);
  EXPECT_EQ(on.cutLine, 6u);
  EXPECT_LT(on.delay, 0.15);
  EXPECT_LT(on.delay, off.delay - 0.2);
  // Falling back already in line 5 (the check's first line): cut there; with the option off only at line 6.
  const Run inLine5 = run(true, 45, 5);
  EXPECT_EQ(inLine5.cutLine, 5u);
  EXPECT_LT(inLine5.delay, 0.15);
  EXPECT_GE(run(false, 45, 5).cutLine, 6u);
  // Rose to sitting (5 deg) and fell back in the rise (line 8): cut before it lies as well.
  const Run fromUp = run(true, 5, 8);
  EXPECT_EQ(fromUp.cutLine, 8u);
  EXPECT_LT(fromUp.delay, 0.3);
  // Rises (5 deg) and stays up, also with the swing's rock back to 70 deg in line 4: plays to its end.
  for (const double swingBack : {0.0, 70.0}) {
    const Run rises = run(true, 5, 0, swingBack);
    EXPECT_EQ(rises.getUps, 1) << swingBack;
    EXPECT_EQ(rises.maxLine, 8u) << swingBack;
  }
  // The shuffle that follows the cut is not cut as "rose and fell" when the accelerometer reads upright
  // while the torso lands: it plays to its last line (5) before the back get-up starts again.
  const Run landing = run(true, 45, 6, 0, true);
  EXPECT_EQ(landing.getUps, 3);
  EXPECT_EQ(landing.nextMaxLine, 5u);
  // Half up (45 deg) and still: not cut, the script plays to its end.
  const Run halfUp = run(true, 45, 0);
  EXPECT_EQ(halfUp.getUps, 1);
  EXPECT_EQ(halfUp.maxLine, 8u);
}

// Session 11: a request's feetBlocked (a robot or the ball at the feet, from the world model) makes the
// fall's first get-up from the back the shuffle, then the back get-up (from its entry line), then on
// failures the usual back, shuffle, ...: from the start when the request says so at the fall, or by
// switching a first back get-up still at rest (lines 0-1) to the shuffle; a back get-up past its rest, one
// after a shuffle, or shuffleFirstIfFeetBlocked off, is not switched.
TEST(MotionSystem, FeetBlockedMakesTheShuffleComeFirst) {
  RollProbeSetup setup;
  using S = std::vector<std::pair<std::string, std::size_t>>;
  // blockedFrom: the cycle from which the request says feetBlocked (0: at the fall; -1: never).
  const auto run = [&](int blockedFrom, bool on) {
    MotionConfig config;
    config.shuffleFirstIfFeetBlocked = on;
    MotionSystem m(config, setup.scripts, setup.gaits);
    Plant p;
    p.in.acc = {0, 9.81, 0};  // lying on the back all the time
    S starts;
    for (int i = 0; i < 5000 && starts.size() < 5; ++i) {
      const int before = m.getUpsStarted();
      MotionRequest r;
      r.feetBlocked = blockedFrom >= 0 && i >= blockedFrom;
      p.cycle(m, r);
      if (m.getUpsStarted() != before) starts.emplace_back(m.activeScript(), m.scriptPlayer().lineIndex());
    }
    return starts;
  };
  const S usual{
      {"getup_back", 0}, {"shuffle_back", 0}, {"getup_back", 1}, {"shuffle_back", 0}, {"getup_back", 1}};
  const S first{
      {"shuffle_back", 0}, {"getup_back", 1}, {"shuffle_back", 0}, {"getup_back", 1}, {"shuffle_back", 0}};
  EXPECT_EQ(run(-1, true), usual);
  EXPECT_EQ(run(0, true), first);
  EXPECT_EQ(run(0, false), usual);
  // Told 0.5 s after the first back get-up started (15 cycles lying + 25: it rests in line 0 or 1): switched.
  const S switched{
      {"getup_back", 0}, {"shuffle_back", 0}, {"getup_back", 1}, {"shuffle_back", 0}, {"getup_back", 1}};
  const S got = run(40, true);
  EXPECT_EQ(got, switched);
  // ... and the switch came at once, not after a failed rock-up: the shuffle starts within the rest.
  MotionSystem m(MotionConfig{}, setup.scripts, setup.gaits);
  Plant p;
  p.in.acc = {0, 9.81, 0};
  std::size_t backLineAtSwitch = 99;
  int failedAtSwitch = -1;
  for (int i = 0; i < 500; ++i) {
    const std::size_t line = m.scriptRunning() ? m.scriptPlayer().lineIndex() : 0;
    const std::string before = m.scriptRunning() ? m.activeScript() : "";
    MotionRequest r;
    r.feetBlocked = i >= 40;
    p.cycle(m, r);
    if (before == "getup_back" && m.activeScript() == "shuffle_back") {
      backLineAtSwitch = line;
      failedAtSwitch = m.failedBackGetUps();
      break;
    }
  }
  EXPECT_LE(backLineAtSwitch, 1u);
  EXPECT_EQ(failedAtSwitch, 0);  // the switched back get-up is no failure
  // Told only once the rock-up has begun (line 2 on): the back get-up plays on, the usual order.
  MotionSystem late(MotionConfig{}, setup.scripts, setup.gaits);
  Plant q;
  q.in.acc = {0, 9.81, 0};
  bool blocked = false;
  S lateStarts;
  for (int i = 0; i < 5000 && lateStarts.size() < 3; ++i) {
    if (late.scriptRunning() && late.activeScript() == "getup_back" && late.scriptPlayer().lineIndex() >= 2)
      blocked = true;
    const int before = late.getUpsStarted();
    MotionRequest r;
    r.feetBlocked = blocked;
    q.cycle(late, r);
    if (late.getUpsStarted() != before)
      lateStarts.emplace_back(late.activeScript(), late.scriptPlayer().lineIndex());
  }
  EXPECT_EQ(lateStarts, (S{{"getup_back", 0}, {"shuffle_back", 0}, {"getup_back", 1}}));
}

// rollFirstIfRobotAtFeet: with a robot at the feet the fall's first get-up from the back is the roll (also
// switched to from the first back get-up's rest), once a fall; then the usual order.
TEST(MotionSystem, ARobotAtTheFeetMakesTheRollComeFirst) {
  RollProbeSetup setup;
  using S = std::vector<std::pair<std::string, std::size_t>>;
  // atFrom: the cycle from which the request says robotAtFeet (-1: never).
  const auto run = [&](int atFrom, bool on, int rollAfter, bool always = false) {
    MotionConfig config = setup.config;
    config.rollFirstIfRobotAtFeet = on;
    config.rollFirstFromBack = always;
    config.rollAfterFailedBack = rollAfter;
    MotionSystem m(config, setup.scripts, setup.gaits);
    Plant p;
    p.in.acc = {0, 9.81, 0};  // lying on the back all the time: the roll never turns it
    S starts;
    int failedAtRoll = -1;
    for (int i = 0; i < 5000 && starts.size() < 5; ++i) {
      const int before = m.getUpsStarted();
      MotionRequest r;
      r.robotAtFeet = atFrom >= 0 && i >= atFrom;
      p.cycle(m, r);
      if (m.getUpsStarted() != before) {
        starts.emplace_back(m.activeScript(), m.scriptPlayer().lineIndex());
        if (m.activeScript() == "roll_probe" && failedAtRoll < 0) failedAtRoll = m.failedBackGetUps();
      }
    }
    if (failedAtRoll > 0) ADD_FAILURE() << "the first roll came after a failed back get-up";
    return starts;
  };
  const S usual{
      {"getup_back", 0}, {"shuffle_back", 0}, {"getup_back", 1}, {"shuffle_back", 0}, {"getup_back", 1}};
  const S first{
      {"roll_probe", 0}, {"getup_back", 0}, {"shuffle_back", 0}, {"getup_back", 1}, {"shuffle_back", 0}};
  EXPECT_EQ(run(-1, true, -1), usual);
  EXPECT_EQ(run(0, true, -1), first);
  EXPECT_EQ(run(0, false, -1), usual);
  // Told 0.5 s into the first back get-up (at rest): switched to the roll, no failure counted.
  const S switched{
      {"getup_back", 0}, {"roll_probe", 0}, {"getup_back", 0}, {"shuffle_back", 0}, {"getup_back", 1}};
  EXPECT_EQ(run(40, true, -1), switched);
  // The first get-up a fall on the back starts with `config` and the same request every cycle, and whether
  // it plays mirrored.
  const auto firstGetUp = [&](const MotionConfig& config, const MotionRequest& r) {
    MotionSystem m(config, setup.scripts, setup.gaits);
    Plant p;
    p.in.acc = {0, 9.81, 0};
    for (int i = 0; i < 500 && m.getUpsStarted() == 0; ++i)
      p.cycle(m, r);
    return std::pair{m.activeScript(), m.activeScriptMirrored()};
  };
  // rollRight plays the roll mirrored.
  for (const bool right : {false, true}) {
    MotionConfig config = setup.config;
    config.rollFirstIfRobotAtFeet = true;
    MotionRequest r;
    r.robotAtFeet = true;
    r.rollRight = right;
    EXPECT_EQ(firstGetUp(config, r), std::pair(std::string("roll_probe"), right));
  }
  // The ball at the feet does it with rollFirstIfBallAtFeet (and only then).
  for (const bool on : {false, true}) {
    MotionConfig config = setup.config;
    config.rollFirstIfBallAtFeet = on;
    config.rollAfterFailedBack = -1;
    MotionRequest r;
    r.ballAtFeet = true;
    EXPECT_EQ(firstGetUp(config, r).first, on ? "roll_probe" : "getup_back");
  }
  // rollFirstFromBack: the roll first with nothing at the feet, mirrored as rollRight says; the request's
  // flags change nothing then.
  for (const bool right : {false, true}) {
    MotionConfig config = setup.config;
    config.rollFirstFromBack = true;
    MotionRequest r;
    r.rollRight = right;
    EXPECT_EQ(firstGetUp(config, r), std::pair(std::string("roll_probe"), right));
    config.rollFirstFromBack = false;
    EXPECT_EQ(firstGetUp(config, r).first, "getup_back");
  }
  // With the old escalation (rollAfterFailedBack 1) as well: the roll first, then after each failed back.
  EXPECT_EQ(
      run(0, true, 1),
      (S{{"roll_probe", 0}, {"getup_back", 0}, {"roll_probe", 0}, {"getup_back", 0}, {"roll_probe", 0}}));
  // The shipped conf since session 15 (roll_always, roll_after_failed 1): the same with nothing at the feet.
  EXPECT_EQ(
      run(-1, true, 1, true),
      (S{{"roll_probe", 0}, {"getup_back", 0}, {"roll_probe", 0}, {"getup_back", 0}, {"roll_probe", 0}}));
}

// robotAtFeet holds a back get-up's rest (line 1, entry=after_shuffle) until the robot has left, up to
// holdRestWhileRobotAtFeet seconds in a fall; a rest is never shorter than the script's own, and the flag
// changes nothing outside the rest.
TEST(MotionSystem, ARobotAtTheFeetHoldsTheBackGetUpsRestUntilItLeaves) {
  RollProbeSetup setup;
  // The durations of the back get-ups' line 1 (the rest) in the first `backs` back get-ups, the request's
  // robotAtFeet given by `atFeet(cycle, line)`.
  const auto rests = [&](double budget, const std::function<bool(int, std::size_t)>& atFeet, int backs) {
    MotionConfig config;
    config.holdRestWhileRobotAtFeet = budget;
    MotionSystem m(config, setup.scripts, setup.gaits);
    Plant p;
    p.in.acc = {0, 9.81, 0};  // lying on the back all the time: every rock-up fails
    std::vector<double> out;
    double restStart = -1;
    for (int i = 0; i < 10000 && static_cast<int>(out.size()) < backs; ++i) {
      const bool back = m.scriptRunning() && m.activeScript() == "getup_back";
      const std::size_t line = back ? m.scriptPlayer().lineIndex() : 99;
      MotionRequest r;
      r.robotAtFeet = atFeet(i, line);
      p.cycle(m, r);
      const bool nowRest =
          m.scriptRunning() && m.activeScript() == "getup_back" && m.scriptPlayer().lineIndex() == 1;
      if (nowRest && restStart < 0) restStart = p.in.time;
      if (!nowRest && restStart >= 0) {
        out.push_back(p.in.time - restStart);
        restStart = -1;
      }
    }
    return out;
  };
  const auto always = [](int, std::size_t) { return true; };
  const auto never = [](int, std::size_t) { return false; };
  const std::vector<double> usual = rests(0, never, 2);
  ASSERT_EQ(usual.size(), 2u);
  EXPECT_NEAR(usual[0], 1.05, 0.03);
  EXPECT_NEAR(usual[1], 1.05, 0.03);
  EXPECT_EQ(rests(0, always, 2), usual);  // no budget: no hold
  EXPECT_EQ(rests(3, never, 2), usual);   // nobody at the feet: no hold
  // Always there: the first rest is longer by the whole budget, the next (after the shuffle) not at all.
  const std::vector<double> held = rests(2.5, always, 2);
  ASSERT_EQ(held.size(), 2u);
  EXPECT_NEAR(held[0], 1.05 + 2.5, 0.03);
  EXPECT_NEAR(held[1], 1.05, 0.03);
  // Leaves 1.6 s into the first rest: the rock-up follows at once (0.55 s of the budget used), and the
  // rest of the budget holds the second rest, the robot being back at the feet by then.
  int restBegan = -1;
  const auto leaves = [&](int i, std::size_t line) {
    if (line == 1 && restBegan < 0) restBegan = i;
    return restBegan < 0 || i < restBegan + 80 || i > restBegan + 200;
  };
  const std::vector<double> left = rests(2.5, leaves, 2);
  ASSERT_EQ(left.size(), 2u);
  EXPECT_NEAR(left[0], 1.6, 0.05);
  EXPECT_NEAR(left[1], 1.05 + 2.5 - 0.55, 0.05);
  // Told only during the rock-up (lines 2-): nothing changes.
  EXPECT_EQ(rests(
                3, [](int, std::size_t line) { return line >= 2 && line != 99; }, 2),
            usual);
}

}  // namespace
}  // namespace roost::motion
