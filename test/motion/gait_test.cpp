#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "roost/motion/gait.hpp"
#include "roost/motion/gait_generator.hpp"
#include "roost/motion/gait_loader.hpp"
#include "roost/motion/posture.hpp"
#include "roost/robot/kinematics.hpp"

namespace roost::motion {
namespace {

using robot::degToRad;
using robot::index;
using robot::JointId;

Gait omni() {
  return loadGaitFile(std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "gaits" / "omni.xml");
}

const char* kSmall = R"(<gait name="small" frequency="1.5" ramp="0.4">
  <speed vx="0.2" vy="0.1" omega="0.5"/>
  <rate vx="1" vy="1" omega="1"/>
  <pattern input="base">
    <joint name="llj3"><term amp="10" phase="30" offset="20"/><term amp="3" harmonic="2" phase="-90"/></joint>
  </pattern>
  <pattern input="vx" scale="signed">
    <joint name="llj3"><term amp="4" freq="1.5" phase="90" offset="2"/></joint>
  </pattern>
  <pattern input="omega" scale="abs">
    <joint name="llj1"><term offset="-8"/></joint>
  </pattern>
</gait>)";

TEST(Gait, CpgEquationOnHandWrittenGait) {
  const Gait g = parseGait(kSmall, "small.xml");
  EXPECT_EQ(g.name, "small");
  EXPECT_EQ(g.owned, (1u << index(JointId::kLLeg3)) | (1u << index(JointId::kLLeg1)));
  robot::JointArray out{};
  const double w = 2 * robot::kPi * 1.5;
  for (double t : {0.0, 0.13, 0.5, 1.7}) {
    for (double sx : {-1.0, -0.3, 0.0, 0.6, 1.0}) {
      for (double so : {-0.8, 0.0, 0.4}) {
        for (double e : {0.0, 0.5, 1.0}) {
          evaluateGait(g, t, {sx, 0.0, so}, e, out);
          const double base = degToRad(10) * std::sin(w * t + degToRad(30)) + degToRad(20) +
                              degToRad(3) * std::sin(2 * w * t - degToRad(90));
          const double forward = sx * (degToRad(4) * std::sin(w * t + degToRad(90)) + degToRad(2));
          const double rest3 = walkReadyPosture()[index(JointId::kLLeg3)];
          EXPECT_NEAR(out[index(JointId::kLLeg3)], rest3 + e * (base + forward - rest3), 1e-12);
          // llj1 is not in the base pattern: its base is the rest angle (0).
          EXPECT_NEAR(out[index(JointId::kLLeg1)], e * std::abs(so) * degToRad(-8), 1e-12);
          // Joints no pattern drives hold the rest posture.
          EXPECT_DOUBLE_EQ(out[index(JointId::kRLeg4)], walkReadyPosture()[index(JointId::kRLeg4)]);
        }
      }
    }
  }
}

TEST(Gait, WeightModes) {
  EXPECT_DOUBLE_EQ(gaitWeight(GaitScale::kSigned, -0.4), -0.4);
  EXPECT_DOUBLE_EQ(gaitWeight(GaitScale::kPositive, -0.4), 0.0);
  EXPECT_DOUBLE_EQ(gaitWeight(GaitScale::kPositive, 0.4), 0.4);
  EXPECT_DOUBLE_EQ(gaitWeight(GaitScale::kNegative, -0.4), 0.4);
  EXPECT_DOUBLE_EQ(gaitWeight(GaitScale::kNegative, 0.4), 0.0);
  EXPECT_DOUBLE_EQ(gaitWeight(GaitScale::kAbs, -0.4), 0.4);
}

void expectGaitError(const std::string& xml, int line, const std::string& what) {
  try {
    parseGait(xml, "bad.xml");
    FAIL() << "no error for " << xml;
  } catch (const MotionFileError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.xml:" + std::to_string(line) + ": ", 0), 0u) << e.what();
  }
}

std::string gaitWith(const std::string& body, const std::string& rootAttrs = R"(name="g" frequency="2")") {
  return "<gait " + rootAttrs + ">\n<speed vx=\"0.3\" vy=\"0.1\" omega=\"1\"/>\n" + body + "\n</gait>\n";
}
const std::string kBase = "<pattern input=\"base\"><joint name=\"llj3\"><term amp=\"5\"/></joint></pattern>";

TEST(GaitLoader, ShippedGaitLoads) {
  const Gait g = omni();
  EXPECT_EQ(g.name, "omni");
  EXPECT_DOUBLE_EQ(g.frequency, 2.3);
  EXPECT_EQ(g.patterns.size(), 6u);
  EXPECT_TRUE(g.balance.enabled);
  std::vector<std::string> errors;
  const auto all = loadGaitDirectory(std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "gaits", errors);
  for (const auto& e : errors)
    ADD_FAILURE() << e;
  EXPECT_TRUE(all.count("omni"));
}

TEST(GaitLoader, BadFilesNameTheLine) {
  EXPECT_NO_THROW(parseGait(gaitWith(kBase), "bad.xml"));
  expectGaitError("<gait name=\"g\" frequency=\"2\">\n<speed vx=\"1\"\n</gait>", 3, "XML:");
  expectGaitError("", 1, "XML: Document is empty");
  expectGaitError("<walk/>", 1, "root element must be <gait>");
  expectGaitError(gaitWith(kBase + "\n<wobble/>"), 4, "unknown element <wobble>");
  expectGaitError(gaitWith(kBase, R"(name="g" frequency="nan")"), 1, "expects a finite number, got \"nan\"");
  expectGaitError(gaitWith(kBase, R"(name="g" frequency="2x")"), 1, "expects a finite number, got \"2x\"");
  expectGaitError(gaitWith(kBase, R"(name="g" frequency="50")"), 1, "outside [0.1, 10]");
  expectGaitError(gaitWith(kBase, R"(name="g")"), 1, "needs the attribute 'frequency'");
  expectGaitError(gaitWith(kBase, R"(name="g" frequency="2" speed="3")"), 1, "unknown attribute 'speed'");
  expectGaitError(gaitWith(kBase, R"(name="g" frequency="2" rest="fly")"), 1, "unknown rest posture");
  expectGaitError(gaitWith(""), 1, "no base pattern");
  expectGaitError(gaitWith(kBase + "\n" + kBase), 4, "more than one base pattern");
  expectGaitError(gaitWith("<pattern input=\"base\">\n<joint name=\"xx9\"><term/></joint></pattern>"), 4,
                  "unknown joint 'xx9'");
  expectGaitError(gaitWith("<pattern input=\"base\">\n<joint name=\"llj3\"></joint></pattern>"), 4,
                  "has no <term>");
  expectGaitError(
      gaitWith("<pattern input=\"base\"><joint name=\"llj3\">\n<term amp=\"inf\"/></joint></pattern>"), 4,
      "expects a finite number, got \"inf\"");
  expectGaitError(
      gaitWith("<pattern input=\"base\"><joint name=\"llj3\">\n<term amp=\"400\"/></joint></pattern>"), 4,
      "outside [-180, 180]");
  expectGaitError(gaitWith("<pattern input=\"base\"><joint name=\"llj3\">\n<term harmonic=\"2\" freq=\"3\"/>"
                           "</joint></pattern>"),
                  4, "not both");
  expectGaitError(gaitWith("<pattern input=\"base\"><joint name=\"llj3\"><term/></joint>\n"
                           "<joint name=\"llj3\"><term/></joint></pattern>"),
                  4, "appears twice");
  expectGaitError(gaitWith(kBase + "\n<pattern input=\"speed\"/>"), 4, "input must be");
  expectGaitError(gaitWith(kBase + "\n<pattern input=\"vx\" scale=\"half\"/>"), 4, "scale must be");
  expectGaitError(gaitWith(kBase + "\n<balance enabled=\"maybe\"/>"), 4, "true or false");
  expectGaitError(gaitWith(kBase + "\n<rate vx=\"-1\" vy=\"1\" omega=\"1\"/>"), 4, "outside");
  expectGaitError("<gait name=\"g\" frequency=\"2\">\n" + kBase + "\n</gait>", 1, "no <speed>");
  expectGaitError(gaitWith("<pattern input=\"base\">\nhello</pattern>"), 4, "unexpected text");
}

TEST(GaitLoader, MissingFile) {
  EXPECT_THROW(loadGaitFile("/nonexistent/gait.xml"), MotionFileError);
}

// The pattern as a function of the request is continuous: small request changes give small target changes.
TEST(GaitMapping, ContinuousInTheRequest) {
  const Gait g = omni();
  robot::JointArray a{}, b{};
  for (int input = 0; input < 3; ++input) {
    for (double s = -1.0; s < 1.0; s += 0.01) {
      for (double t = 0; t < 0.5; t += 0.05) {
        std::array<double, 3> sa{}, sb{};
        sa[input] = s;
        sb[input] = s + 0.01;
        evaluateGait(g, t, sa, 1.0, a);
        evaluateGait(g, t, sb, 1.0, b);
        for (std::size_t i = 0; i < robot::kMaxJointCount; ++i)
          ASSERT_LT(std::abs(a[i] - b[i]), degToRad(0.6));  // the turn: 2 * 28 deg per unit of s
      }
    }
  }
}

TEST(GaitMapping, ZeroRequestIsSteppingInPlaceAndSignFlipsTheSwing) {
  const Gait g = omni();
  robot::JointArray zero{}, fwd{}, back{};
  const double quarter = 0.25 / g.frequency;  // sin(x) = 1: the left foot is up
  evaluateGait(g, quarter, {0, 0, 0}, 1.0, zero);
  evaluateGait(g, quarter, {1, 0, 0}, 1.0, fwd);
  evaluateGait(g, quarter, {-1, 0, 0}, 1.0, back);
  // In place: symmetric hip pitch swing is absent; lifting: left knee bent more than the right.
  EXPECT_LT(zero[index(JointId::kLLeg4)], zero[index(JointId::kRLeg4)] - degToRad(20));
  // Forward and backward differ by the sign of the swing about the in-place pattern (minus the lean).
  const auto hip = index(JointId::kLLeg3);
  EXPECT_NEAR(fwd[hip] - zero[hip] - degToRad(3), -(back[hip] - zero[hip] + degToRad(3)), 1e-9);
}

TEST(GaitMapping, HipYawPitchStaysInsideItsOneSidedRange) {
  const Gait g = omni();
  robot::JointArray out{};
  for (double so = -1.0; so <= 1.0; so += 0.1) {
    for (double t = 0; t < 0.5; t += 0.01) {
      evaluateGait(g, t, {0, 0, so}, 1.0, out);
      EXPECT_LE(out[index(JointId::kLLeg1)], degToRad(1) + 1e-9);
      EXPECT_LE(out[index(JointId::kRLeg1)], degToRad(1) + 1e-9);
    }
  }
}

// Checked against the robot model's forward kinematics: over a cycle, at every request extreme, the soles
// stay level, a lifted foot clears the ground by at least 2 cm, and the feet never overlap sideways.
TEST(GaitMapping, FeetStayLevelAndLiftOnTheNao) {
  const Gait g = omni();
  const robot::Kinematics k(robot::BodyModel::forType(0));
  robot::JointArray q{};
  for (const std::array<double, 3>& s : std::initializer_list<std::array<double, 3>>{
           {0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 0, 1}}) {
    double maxLiftLeft = 0, maxLiftRight = 0;
    for (double t = 0; t < 1.0 / g.frequency; t += 0.01) {
      evaluateGait(g, t, s, 1.0, q);
      const auto poses = k.forward(q);
      const auto l = k.sole(poses, robot::Foot::kLeft);
      const auto r = k.sole(poses, robot::Foot::kRight);
      // The torso sways up to ~6 degrees in roll around the stance foot; the stance (lower) sole follows it
      // within 8. While turning at full amplitude, lj1 (-56 deg, a yaw-pitch axis) tilts the legs more than
      // the hip pitch's first-order compensation takes back: up to ~14.4 degrees between torso and stance
      // sole, which the simulation trials show the robot carries without a fall (docs/motion.md). The
      // lifted foot only has to land flat, so it gets 15.
      const bool leftStance = l.translation().z() <= r.translation().z();
      const double stanceTolDeg = s[2] != 0 ? 15 : 8;
      for (const auto* sole : {&l, &r}) {
        const Eigen::Vector3d up = sole->linear() * Eigen::Vector3d::UnitZ();
        const bool stance = (sole == &l) == leftStance;
        EXPECT_GT(up.z(), std::cos(degToRad(stance ? stanceTolDeg : 15)))
            << "t " << t << " s " << s[0] << s[1] << s[2] << (stance ? " stance" : " swing");
      }
      maxLiftLeft = std::max(maxLiftLeft, l.translation().z() - r.translation().z());
      maxLiftRight = std::max(maxLiftRight, r.translation().z() - l.translation().z());
      EXPECT_GT(r.translation().x() - l.translation().x(), 0.06) << "t " << t;
    }
    EXPECT_GT(maxLiftLeft, 0.02);
    EXPECT_GT(maxLiftRight, 0.02);
  }
}

TEST(GaitGenerator, StartsRampsFollowsAndStops) {
  GaitGenerator gen(omni());
  const double dt = 0.02;
  EXPECT_TRUE(gen.idle());
  // Idle: the rest posture.
  const auto& idle = gen.step(dt, {}, false);
  EXPECT_DOUBLE_EQ(idle.targets[index(JointId::kLLeg4)], walkReadyPosture()[index(JointId::kLLeg4)]);
  // Start: the amplitude grows over `ramp` seconds while the request is held at 0.
  int cycles = 0;
  while (gen.state() != GaitGenerator::State::kWalking && cycles < 1000) {
    gen.step(dt, {0.3, 0, 0}, true);
    EXPECT_DOUBLE_EQ(gen.currentRequest().vx, 0.0);
    ++cycles;
  }
  EXPECT_NEAR(cycles * dt, gen.gait().ramp, dt + 1e-9);
  // Then the request follows at the rate limit (0.6 m/s^2 -> 0.3 m/s in 0.5 s).
  for (int i = 0; i < 10; ++i)
    gen.step(dt, {0.3, 0, 0}, true);
  EXPECT_NEAR(gen.currentRequest().vx, 10 * dt * gen.gait().maxRate.vx, 1e-9);
  for (int i = 0; i < 100; ++i)
    gen.step(dt, {5.0, 0, 0}, true);
  EXPECT_NEAR(gen.currentRequest().vx, gen.gait().maxSpeed.vx, 1e-9);  // clamped to the gait's speed
  // Stop: slow down first, then ramp down, then idle at the rest posture.
  cycles = 0;
  double envelopeWhenSlow = -1;
  while (!gen.idle() && cycles < 1000) {
    gen.step(dt, {}, false);
    if (envelopeWhenSlow < 0 && std::abs(gen.fractions()[0]) <= 0.05) envelopeWhenSlow = gen.envelope();
    ++cycles;
  }
  EXPECT_TRUE(gen.idle());
  EXPECT_GT(envelopeWhenSlow, 0.9);
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
    EXPECT_NEAR(gen.frame().targets[i], walkReadyPosture()[i], 1e-9);
  }
}

// However abruptly the request changes, targets move no faster from cycle to cycle than the pattern itself
// moves when each request is held steadily.
TEST(GaitGenerator, AbruptRequestChangesAreSmoothed) {
  const double dt = 0.02;
  const WalkRequest requests[] = {{0.3, 0, 0}, {-0.3, 0.12, -0.24}, {0, -0.12, 0.24}, {0.3, 0.12, 0.24}, {}};
  double steadyMax = 0;
  for (const auto& req : requests) {
    GaitGenerator steady(omni());
    robot::JointArray last{};
    for (int i = 0; i < 200; ++i) {
      const auto& f = steady.step(dt, req, true);
      if (i > 100) {
        for (std::size_t j = 0; j < robot::kMaxJointCount; ++j) {
          steadyMax = std::max(steadyMax, std::abs(f.targets[j] - last[j]));
        }
      }
      last = f.targets;
    }
  }
  GaitGenerator gen(omni());
  robot::JointArray last = gen.step(dt, {}, true).targets;
  for (const auto& req : requests) {
    for (int i = 0; i < 50; ++i) {
      const auto& f = gen.step(dt, req, true);
      for (std::size_t j = 0; j < robot::kMaxJointCount; ++j) {
        ASSERT_LT(std::abs(f.targets[j] - last[j]), steadyMax + degToRad(1)) << robot::kJoints[j].perceptor;
      }
      last = f.targets;
    }
  }
}

TEST(GaitGenerator, GaitChangeIsBlended) {
  GaitGenerator gen(omni());
  Gait other = parseGait(kSmall, "small.xml");
  const double dt = 0.02;
  for (int i = 0; i < 50; ++i)
    gen.step(dt, {0.1, 0, 0}, true);
  robot::JointArray last = gen.frame().targets;
  gen.setGait(other, 0.5);
  double maxJump = 0;
  for (int i = 0; i < 50; ++i) {
    const auto& f = gen.step(dt, {0.1, 0, 0}, true);
    for (std::size_t j = 0; j < robot::kMaxJointCount; ++j)
      maxJump = std::max(maxJump, std::abs(f.targets[j] - last[j]));
    last = f.targets;
  }
  EXPECT_LT(maxJump, degToRad(8));
  EXPECT_EQ(gen.gait().name, "small");
  EXPECT_EQ(gen.frame().owned, other.owned);  // the blend is over: only the new gait's joints
}

TEST(GaitGenerator, NaNRequestIsIgnored) {
  GaitGenerator gen(omni());
  for (int i = 0; i < 100; ++i)
    gen.step(0.02, {std::nan(""), 0, 0}, true);
  EXPECT_DOUBLE_EQ(gen.currentRequest().vx, 0.0);
  for (double v : gen.frame().targets)
    EXPECT_TRUE(std::isfinite(v));
  gen.step(std::nan(""), {}, true);
  for (double v : gen.frame().targets)
    EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace roost::motion
