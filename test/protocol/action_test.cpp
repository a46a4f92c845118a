// gcc 12 reports a false -Wrestrict for "literal" + std::string (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "roost/protocol/action_codec.hpp"

namespace roost::protocol {
namespace {

using robot::JointId;
using test::readIndex;
using test::readLines;

std::size_t jointCount(const Action& a) {
  std::size_t n = 0;
  for (const auto& v : a.jointVelocities)
    n += v.has_value();
  return n;
}

void expectSameAction(const Action& a, const Action& b, const std::string& where) {
  ASSERT_EQ(a.scene.has_value(), b.scene.has_value()) << where;
  if (a.scene) {
    EXPECT_EQ(a.scene->path, b.scene->path) << where;
    EXPECT_EQ(a.scene->robotType, b.scene->robotType) << where;
  }
  ASSERT_EQ(a.init.has_value(), b.init.has_value()) << where;
  if (a.init) {
    EXPECT_EQ(a.init->unum, b.init->unum) << where;
    EXPECT_EQ(a.init->teamName, b.init->teamName) << where;
  }
  ASSERT_EQ(a.beam.has_value(), b.beam.has_value()) << where;
  if (a.beam) {
    EXPECT_EQ(a.beam->x, b.beam->x) << where;
    EXPECT_EQ(a.beam->y, b.beam->y) << where;
    EXPECT_EQ(a.beam->rotDeg, b.beam->rotDeg) << where;
  }
  for (std::size_t i = 0; i < a.jointVelocities.size(); ++i) {
    EXPECT_EQ(a.jointVelocities[i], b.jointVelocities[i]) << where << " joint " << i;
  }
  EXPECT_EQ(a.say, b.say) << where;
  EXPECT_EQ(a.syn, b.syn) << where;
}

TEST(AgentMessages, EveryLineMatchesItsCategoryAndWritesBackIdentically) {
  const auto lines = readLines("agent_to_server.txt");
  const auto index = readIndex("agent_to_server.index.tsv");
  ASSERT_EQ(lines.size(), 30u);
  ASSERT_EQ(index.size(), lines.size());
  ActionParser parser;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string where = "line " + std::to_string(i + 1) + " (" + index[i][1] + ")";
    const std::string& category = index[i][1];
    Action a;
    ASSERT_TRUE(parser.parse(lines[i], a)) << where;
    EXPECT_TRUE(parser.report().warnings.empty()) << where;
    EXPECT_TRUE(a.syn) << where;  // the recorded agent runs in sync mode
    EXPECT_EQ(a.scene.has_value(), category == "scene") << where;
    EXPECT_EQ(a.init.has_value(), category == "init") << where;
    EXPECT_EQ(a.beam.has_value(), category == "beam" || lines[i].rfind("(beam", 0) == 0) << where;
    EXPECT_EQ(a.say.has_value(), category == "say" || category == "say_and_joints" ||
                                     lines[i].find("(say ") != std::string::npos)
        << where;
    const bool hasJoints = category != "scene" && category != "init" && category != "syn_only";
    EXPECT_EQ(jointCount(a), hasJoints ? 22u : 0u) << where;

    std::string out;
    const auto problem = writeAction(a, out);
    ASSERT_FALSE(problem.has_value()) << where << ": " << *problem;
    EXPECT_EQ(out, lines[i]) << where;
    Action back;
    ASSERT_TRUE(parser.parse(out, back)) << where;
    expectSameAction(back, a, where);
  }
}

TEST(AgentMessages, ConcreteValues) {
  const auto lines = readLines("agent_to_server.txt");
  Action a;
  ASSERT_TRUE(parseAction(lines[0], a).ok());
  EXPECT_EQ(a.scene->path, "rsg/agent/nao/nao_hetero.rsg");
  EXPECT_EQ(a.scene->robotType, 0);
  ASSERT_TRUE(parseAction(lines[1], a).ok());
  EXPECT_EQ(a.scene->robotType, 2);
  ASSERT_TRUE(parseAction(lines[2], a).ok());
  EXPECT_EQ(a.init->unum, 1);
  EXPECT_EQ(a.init->teamName, "UTA");
  ASSERT_TRUE(parseAction(lines[3], a).ok());
  EXPECT_EQ(a.init->unum, 5);
  EXPECT_EQ(a.init->teamName, "UTB");
  ASSERT_TRUE(parseAction(lines[4], a).ok());
  EXPECT_TRUE(a.syn);
  EXPECT_EQ(jointCount(a), 0u);
  ASSERT_TRUE(parseAction(lines[6], a).ok());
  EXPECT_DOUBLE_EQ(a.beam->x, -14);
  EXPECT_DOUBLE_EQ(a.beam->y, 0);
  EXPECT_DOUBLE_EQ(a.beam->rotDeg, 0);
  EXPECT_DOUBLE_EQ(*a.jointVelocities[robot::index(JointId::kHead1)], -1.07001);
  EXPECT_DOUBLE_EQ(*a.jointVelocities[robot::index(JointId::kLLeg6)], -0.00246998);
  EXPECT_DOUBLE_EQ(*a.jointVelocities[robot::index(JointId::kRLeg6)], -0.023538);
  ASSERT_TRUE(parseAction(lines[10], a).ok());
  EXPECT_DOUBLE_EQ(*a.jointVelocities[robot::index(JointId::kLArm3)], -3.36);
  EXPECT_DOUBLE_EQ(*a.jointVelocities[robot::index(JointId::kHead2)], -13.3724);
  ASSERT_TRUE(parseAction(lines[11], a).ok());
  EXPECT_FALSE(a.beam.has_value());
  EXPECT_DOUBLE_EQ(*a.jointVelocities[robot::index(JointId::kLArm3)], 1.47961e-08);
  EXPECT_DOUBLE_EQ(*a.jointVelocities[robot::index(JointId::kRArm3)], -1.47961e-08);
  ASSERT_TRUE(parseAction(lines[17], a).ok());
  EXPECT_EQ(a.say, "#9B#1x#GiMOda");
  EXPECT_DOUBLE_EQ(*a.jointVelocities[robot::index(JointId::kHead1)], 0.48144);
}

TEST(ActionParse, EffectorsInAnyOrder) {
  Action a, b;
  ASSERT_TRUE(parseAction("(syn)(rle6 1)(say hi)(he1 -0)(init (teamname T)(unum 3))(beam 1 2 3)", a).ok());
  ASSERT_TRUE(
      parseAction("(beam 1 2 3) (init (unum 3) (teamname T)) (he1 -0) (say hi) (rle6 1e+00) (syn)", b).ok());
  expectSameAction(a, b, "reordered");
  EXPECT_TRUE(std::signbit(*a.jointVelocities[robot::index(JointId::kHead1)]));
  std::string out;
  ASSERT_FALSE(writeAction(a, out));
  EXPECT_EQ(out, "(init (unum 3)(teamname T))(beam 1 2 3)(he1 -0)(rle6 1)(say hi)(syn)");
}

struct BadEffector {
  std::string effector;
  std::string fragment;
  std::size_t offset;
};

class MalformedEffector : public ::testing::TestWithParam<BadEffector> {};

TEST_P(MalformedEffector, IsDroppedWithAWarning) {
  const std::string prefix = "(he1 0.5)";
  const std::string message = prefix + GetParam().effector + "(he2 -1)(syn)";
  Action a;
  const auto report = parseAction(message, a);
  ASSERT_TRUE(report.ok());
  ASSERT_EQ(report.warnings.size(), 1u) << message;
  EXPECT_NE(report.warnings[0].message.find(GetParam().fragment), std::string::npos)
      << report.warnings[0].describe();
  EXPECT_EQ(report.warnings[0].offset, prefix.size() + GetParam().offset) << report.warnings[0].describe();
  EXPECT_DOUBLE_EQ(*a.jointVelocities[0], 0.5);
  EXPECT_DOUBLE_EQ(*a.jointVelocities[1], -1);
  EXPECT_TRUE(a.syn);
  EXPECT_FALSE(a.say.has_value());
  EXPECT_FALSE(a.beam.has_value());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedEffector,
    ::testing::Values(BadEffector{"(lae9 1)", "unknown effector 'lae9' skipped", 0},
                      BadEffector{"(lae1 nan)", "NaN and infinity", 6},
                      BadEffector{"(lae1 1 2)", "expected 1 value, found 2", 0},
                      BadEffector{"(lae1 1e400)", "number out of range", 6},
                      BadEffector{"(beam 1 2)", "beam: expected 3 values, found 2", 0},
                      BadEffector{"(beam 1 x 2)", "beam: 'x' not a number", 8},
                      BadEffector{"(say abcdefghijklmnopqrstu)", "21 characters, at most 20", 5},
                      BadEffector{"(say a b)", "say: expected 1 value, found 2", 0},
                      BadEffector{"(say \"a b\")", "say: the message must be an atom", 5},
                      BadEffector{"(say (x))", "must be an atom", 5},
                      BadEffector{"(scene rsg/agent/nao/nao_hetero.rsg 7)", "robot type 7 not in 0-4", 36},
                      BadEffector{"(scene)", "expected (scene PATH)", 0},
                      BadEffector{"(init (unum x)(teamname A))", "init (unum): 'x' not a number", 12},
                      BadEffector{"(init (unum 1)(team A))", "unknown element 'team'", 14},
                      BadEffector{"(syn 1)", "syn: expected 0 values, found 1", 0},
                      BadEffector{"42", "not an (effector ...) list", 0}));

TEST(ActionParse, StructuralErrorsReject) {
  Action a;
  auto report = parseAction("(he1 1)(he2 2", a);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error->offset, 13u);
  EXPECT_FALSE(a.jointVelocities[0].has_value());
  report = parseAction("(say \xC3\xA9)", a);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error->offset, 5u);
}

TEST(ActionParse, TruncatedAtEveryByte) {
  const auto lines = readLines("agent_to_server.txt");
  ActionParser parser;
  for (std::size_t line : {1u, 3u, 7u, 23u}) {
    const std::string& msg = lines[line - 1];
    for (std::size_t n = 0; n < msg.size(); ++n) {
      const std::string prefix = msg.substr(0, n);
      Action a;
      if (parser.parse(prefix, a)) {
        std::string out;
        ASSERT_FALSE(writeAction(a, out));
        EXPECT_EQ(out, prefix) << "line " << line << " prefix " << n;
      } else {
        EXPECT_LE(parser.report().error->offset, n);
      }
    }
  }
}

TEST(SayValidation, TheProtocolsRule) {
  EXPECT_FALSE(sayMessageError("#*l#4h#F5nh#a").has_value());
  EXPECT_FALSE(sayMessageError(std::string(20, 'x')).has_value());
  EXPECT_FALSE(sayMessageError("!~").has_value());
  EXPECT_EQ(*sayMessageError(""), "empty message");
  EXPECT_NE(sayMessageError(std::string(21, 'x'))->find("21 characters"), std::string::npos);
  for (const char c : {' ', '(', ')', '"', '\x7F', '\x1F', '\t'}) {
    EXPECT_TRUE(sayMessageError(std::string("ab") + c).has_value()) << int(c);
  }
  EXPECT_TRUE(sayMessageError("\xC3\xA9").has_value());
}

TEST(ActionWrite, RejectsWhatCannotBeSent) {
  std::string out = "x";
  Action a;
  a.say = "hello world";
  auto problem = writeAction(a, out);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("say: character 0x20 at position 5"), std::string::npos);
  EXPECT_EQ(out, "x");
  a.say.reset();
  a.jointVelocities[robot::index(JointId::kRLeg4)] = std::numeric_limits<double>::infinity();
  problem = writeAction(a, out);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(*problem, "rle4: non-finite velocity");
  a.jointVelocities = {};
  a.beam = BeamRequest{0, std::numeric_limits<double>::quiet_NaN(), 0};
  EXPECT_TRUE(writeAction(a, out).has_value());
  a.beam.reset();
  a.init = InitRequest{1, "my team"};
  EXPECT_TRUE(writeAction(a, out).has_value());
  EXPECT_EQ(out, "x");
}

TEST(ActionWrite, ToesAndShortestNumbers) {
  Action a;
  a.scene = SceneRequest{"rsg/agent/nao/nao_hetero.rsg", 4};
  a.jointVelocities[robot::index(JointId::kLLeg7)] = 0.1;
  a.jointVelocities[robot::index(JointId::kRLeg7)] = 1e-300;
  std::string out;
  ASSERT_FALSE(writeAction(a, out));
  EXPECT_EQ(out, "(scene rsg/agent/nao/nao_hetero.rsg 4)(lle7 0.1)(rle7 1e-300)");
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-6.14, 6.14);
  for (int k = 0; k < 200; ++k) {
    Action r;
    for (std::size_t i = 0; i < robot::kHingeCount; ++i)
      r.jointVelocities[i] = d(rng);
    out.clear();
    ASSERT_FALSE(writeAction(r, out));
    Action back;
    ASSERT_TRUE(parseAction(out, back).ok());
    expectSameAction(back, r, "random");
  }
}

}  // namespace
}  // namespace roost::protocol
