// Perceptors in another order, malformed perceptors, truncated and corrupted messages.
// gcc 12 reports a false -Wrestrict for "literal" + std::string (GCC bug 105329).
#pragma GCC diagnostic ignored "-Wrestrict"
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "perception_equal.hpp"
#include "roost/protocol/perception_codec.hpp"
#include "roost/sexp/writer.hpp"

namespace roost::protocol {
namespace {

using robot::JointId;
using test::readLines;

std::string subtreeText(sexp::Expr e, std::string_view text) {
  // From the node's offset to the end of its balanced extent.
  const std::size_t start = e.offset();
  if (!e.isList()) return std::string(e.text());
  int depth = 0;
  for (std::size_t i = start; i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    if (text[i] == ')' && --depth == 0) return std::string(text.substr(start, i - start + 1));
  }
  return {};
}

// The message's top-level perceptors, and inside each the sub-elements after the head, reordered.
std::string shuffled(const std::string& message, std::mt19937& rng) {
  sexp::Document doc;
  EXPECT_TRUE(doc.parse(message));
  std::vector<std::string> perceptors;
  for (const sexp::Expr e : doc.root()) {
    std::vector<std::string> parts;
    for (sexp::Expr c = e.first().next(); c; c = c.next())
      parts.push_back(subtreeText(c, message));
    // hear's values are positional, See's objects keep their order within a kind: leave those alone.
    if (e.head() != "hear" && e.head() != "See") std::shuffle(parts.begin(), parts.end(), rng);
    std::string p = "(" + std::string(e.head());
    for (const auto& part : parts)
      p += " " + part;
    perceptors.push_back(p + ")");
  }
  std::shuffle(perceptors.begin(), perceptors.end(), rng);
  std::string out;
  for (const auto& p : perceptors)
    out += p + (rng() % 2 ? " " : "");
  return out;
}

TEST(PerceptionOrder, PerceptorsInAnyOrderGiveTheSamePerception) {
  const auto lines = readLines("server_to_agent.txt");
  std::mt19937 rng(1234);
  PerceptionParser parser;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    Perception expected, actual;
    ASSERT_TRUE(parser.parse(lines[i], expected));
    const std::string reordered = shuffled(lines[i], rng);
    ASSERT_NE(reordered, lines[i]);
    ASSERT_TRUE(parser.parse(reordered, actual)) << parser.report().error->describe();
    EXPECT_TRUE(parser.report().warnings.empty());
    expectSamePerception(actual, expected, "line " + std::to_string(i + 1), true);
    // Written back, the server's order is restored (up to hear/FRP order, which we keep as received).
    std::string out;
    ASSERT_FALSE(writePerception(actual, out).has_value());
    Perception again;
    ASSERT_TRUE(parser.parse(out, again));
    expectSamePerception(again, expected, "rewritten line " + std::to_string(i + 1), true);
  }
}

// The parser remembers the previous message's joint order; a message in another order, or with a joint
// left out, still puts every angle on its own joint.
TEST(PerceptionOrder, HingeJointsInAnotherOrderThanTheMessageBefore) {
  PerceptionParser parser;
  Perception p;
  ASSERT_TRUE(parser.parse("(HJ (n hj1) (ax 1))(HJ (n hj2) (ax 2))(HJ (n raj1) (ax 3))", p));
  ASSERT_TRUE(parser.parse("(HJ (n raj1) (ax 4))(HJ (n hj1) (ax 5))", p));
  EXPECT_EQ(p.jointAnglesDeg[robot::index(JointId::kRArm1)], 4.0);
  EXPECT_EQ(p.jointAnglesDeg[robot::index(JointId::kHead1)], 5.0);
  EXPECT_FALSE(p.jointAnglesDeg[robot::index(JointId::kHead2)].has_value());
  ASSERT_TRUE(parser.parse("(HJ (n raj1) (ax 6))(HJ (n hj2) (ax 7))(HJ (n hj1) (ax 8))", p));
  EXPECT_EQ(p.jointAnglesDeg[robot::index(JointId::kRArm1)], 6.0);
  EXPECT_EQ(p.jointAnglesDeg[robot::index(JointId::kHead2)], 7.0);
  EXPECT_EQ(p.jointAnglesDeg[robot::index(JointId::kHead1)], 8.0);
  ASSERT_TRUE(parser.parse("(HJ (n nope) (ax 1))(HJ (n hj1) (ax 9))", p));
  EXPECT_EQ(p.jointAnglesDeg[robot::index(JointId::kHead1)], 9.0);
  EXPECT_EQ(parser.report().warnings.size(), 1u);
}

TEST(PerceptionOrder, VisionObjectsInAnyOrder) {
  Perception p;
  const auto report = parsePerception(
      "(See (L (pol 1 2 3) (pol 4 5 6)) (P (id 3) (lfoot (pol 1 1 1)) (team X)) (B (pol 7 8 9)) (G1L (pol 1 "
      "2 3)))"
      "(time (now 5))",
      p);
  ASSERT_TRUE(report.ok());
  EXPECT_TRUE(report.warnings.empty());
  ASSERT_TRUE(p.vision);
  EXPECT_EQ(p.vision->lines.size(), 1u);
  ASSERT_EQ(p.vision->players.size(), 1u);
  EXPECT_EQ(p.vision->players[0].team, "X");
  EXPECT_EQ(p.vision->players[0].id, 3);
  EXPECT_DOUBLE_EQ(p.vision->ball->verticalDeg, 9);
  EXPECT_EQ(p.vision->landmarks[0].id, Landmark::kG1L);
  EXPECT_DOUBLE_EQ(*p.time, 5);
}

struct BadPerceptor {
  std::string perceptor;  // inserted between valid time and GYR perceptors
  std::string fragment;   // expected in the warning
  std::size_t offsetInPerceptor;
};

class MalformedPerceptor : public ::testing::TestWithParam<BadPerceptor> {};

TEST_P(MalformedPerceptor, IsDroppedWithAWarningAndTheRestKept) {
  const std::string prefix = "(time (now 12.5))";
  const std::string message =
      prefix + GetParam().perceptor + "(GYR (n torso) (rt 1 2 3))(HJ (n hj1) (ax 4.5))";
  Perception p;
  const auto report = parsePerception(message, p);
  ASSERT_TRUE(report.ok());
  ASSERT_EQ(report.warnings.size(), 1u) << message;
  const Issue& w = report.warnings[0];
  EXPECT_NE(w.message.find(GetParam().fragment), std::string::npos) << w.describe();
  EXPECT_EQ(w.offset, prefix.size() + GetParam().offsetInPerceptor) << w.describe();
  EXPECT_DOUBLE_EQ(*p.time, 12.5);
  EXPECT_EQ(*p.gyroDegPerSec, Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(*p.jointAnglesDeg[robot::index(JointId::kHead1)], 4.5);
  EXPECT_FALSE(p.jointAnglesDeg[robot::index(JointId::kHead2)].has_value());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedPerceptor,
    ::testing::Values(BadPerceptor{"(HJ (n hj9) (ax 1))", "unknown joint 'hj9'", 7},
                      BadPerceptor{"(HJ (n hj2) (ax 1 2))", "HJ (ax): expected 1 value, found 2", 12},
                      BadPerceptor{"(HJ (n hj2))", "missing (ax", 0},
                      BadPerceptor{"(HJ (n hj2) (ax 1.2.3))", "trailing characters", 16},
                      BadPerceptor{"(HJ (n hj2) (ax nan))", "NaN and infinity", 16},
                      BadPerceptor{"(HJ (n hj2) (ax -inf))", "NaN and infinity", 16},
                      BadPerceptor{"(HJ (n hj2) (ax 1e999))", "number out of range", 16},
                      BadPerceptor{"(HJ (n hj2) (ax (1)))", "expected a number", 16},
                      BadPerceptor{"(HJ (n hj2) (ax 1) (bogus 3))", "unknown element 'bogus'", 19},
                      BadPerceptor{"(HJ hj2 1)", "expected a (name ...) element", 4},
                      BadPerceptor{"(ACC (n torso) (a 1 2))", "expected 3 values, found 2", 15},
                      BadPerceptor{"(ACC (n head) (a 1 2 3))", "unknown body 'head'", 8},
                      BadPerceptor{"(FRP (n xf) (c 0 0 0) (f 0 0 0))", "unknown foot 'xf'", 8},
                      BadPerceptor{"(FRP (n lf) (c 0 0 0))", "expected (n NAME) (c X Y Z) (f X Y Z)", 0},
                      BadPerceptor{"(GS (unum 99999999999) (pm PlayOn))", "number out of range", 10},
                      BadPerceptor{"(GS (team middle))", "expected left or right", 10},
                      BadPerceptor{"(GS (sl x))", "GS (sl): 'x' not a number", 8},
                      BadPerceptor{"(hear UTA 1.0 self)", "hear time: 'UTA' not a number",
                                   6},  // read as (hear TIME DIR MSG)
                      BadPerceptor{"(hear UTA)", "expected (hear TEAM TIME", 0},
                      BadPerceptor{"(hear UTA 1.0 up msg)", "hear direction: 'up' not a number", 14},
                      BadPerceptor{"(hear UTA 1.0 self (x))", "must be an atom", 19},
                      BadPerceptor{"(AgentState (temp 48) (battery 75))",
                                   "unknown perceptor 'AgentState' skipped", 0},
                      BadPerceptor{"stray", "not a (perceptor ...) list", 0},
                      BadPerceptor{"()", "not a (perceptor ...) list", 0},
                      BadPerceptor{"(time (now 1 2))", "expected 1 value, found 2", 6}));

TEST(MalformedVision, OneBadObjectIsDroppedTheRestOfSeeKept) {
  const std::string msg =
      "(See (B (pol 1 2)) (F1L (pol 1 2 3)) (P (team A) (id x) (head (pol 1 1 1))) (P (team A) (id 2) (knee "
      "(pol 1 "
      "1 1)) (head (pol 1 2 nan))) (L (pol 1 2 3)) (Q (pol 1 2 3)) (G1L (pol 4 5 6)))";
  Perception p;
  const auto report = parsePerception(msg, p);
  ASSERT_TRUE(report.ok());
  ASSERT_TRUE(p.vision.has_value());
  EXPECT_FALSE(p.vision->ball.has_value());
  ASSERT_EQ(p.vision->landmarks.size(), 2u);
  EXPECT_EQ(p.vision->landmarks[1].id, Landmark::kG1L);
  EXPECT_TRUE(p.vision->players.empty());
  EXPECT_TRUE(p.vision->lines.empty());
  std::vector<std::string> messages;
  for (const auto& w : report.warnings)
    messages.push_back(w.describe());
  ASSERT_EQ(report.warnings.size(), 6u) << ::testing::PrintToString(messages);
  EXPECT_EQ(report.warnings[0].offset, msg.find("(pol 1 2)"));
  EXPECT_NE(report.warnings[0].message.find("expected 3 values, found 2; object dropped"), std::string::npos);
  EXPECT_EQ(report.warnings[1].offset, msg.find("x)"));
  EXPECT_EQ(report.warnings[2].offset, msg.find("(knee"));  // unknown part: skipped, player kept so far
  EXPECT_NE(report.warnings[2].message.find("unknown body part 'knee' skipped"), std::string::npos);
  EXPECT_EQ(report.warnings[3].offset, msg.find("nan"));
  EXPECT_EQ(report.warnings[4].offset, msg.find("(L"));
  EXPECT_EQ(report.warnings[5].offset, msg.find("(Q"));
  EXPECT_NE(report.warnings[5].message.find("unknown object 'Q' skipped"), std::string::npos);
}

TEST(MalformedPerception, UnknownPlayModeIsKeptByName) {
  Perception p;
  const auto report = parsePerception("(GS (t 1.00) (pm Penalty_Left))", p);
  ASSERT_TRUE(report.ok());
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_EQ(p.gameState->playModeName, "Penalty_Left");
  EXPECT_FALSE(p.gameState->playMode.has_value());
  std::string out;
  ASSERT_FALSE(writePerception(p, out));
  EXPECT_EQ(out, "(GS (t 1.00) (pm Penalty_Left))");
}

TEST(MalformedPerception, StructuralErrorsRejectTheMessage) {
  Perception p;
  p.time = 3.0;
  for (const auto& [text, offset] : std::vector<std::pair<std::string, std::size_t>>{
           {"(time (now 1.0)", 15},
           {"(time (now 1.0)))", 16},
           {"", 0},
           {"(time (now 1.0))\x01", 16},
           {std::string(100, '(') + std::string(100, ')'), 64}}) {
    const auto report = parsePerception(text, p);
    ASSERT_FALSE(report.ok()) << text;
    EXPECT_EQ(report.error->offset, offset) << report.error->describe();
    EXPECT_FALSE(p.time.has_value());  // out was reset
  }
}

TEST(MalformedPerception, TruncatedAtEveryByte) {
  const auto lines = readLines("server_to_agent.txt");
  PerceptionParser parser;
  for (std::size_t line : {1u, 3u, 10u, 23u, 46u}) {
    const std::string& msg = lines[line - 1];
    std::size_t accepted = 0;
    for (std::size_t n = 0; n < msg.size(); ++n) {
      const std::string prefix = msg.substr(0, n);
      Perception p;
      if (!parser.parse(prefix, p)) {
        ASSERT_LE(parser.report().error->offset, n);
        continue;
      }
      // Accepted prefixes end between perceptors: they decode to those perceptors, exactly.
      ++accepted;
      EXPECT_TRUE(parser.report().warnings.empty()) << "line " << line << " prefix " << n;
      std::string out;
      ASSERT_FALSE(writePerception(p, out).has_value());
      EXPECT_EQ(out, prefix) << "line " << line << " prefix " << n;
    }
    sexp::Document doc;
    ASSERT_TRUE(doc.parse(msg));
    EXPECT_EQ(accepted, doc.root().size() - 1) << "line " << line;  // every top-level boundary but the end
  }
}

TEST(MalformedPerception, FlippedBytesNeverCrashAndAreReportedInside) {
  const auto lines = readLines("server_to_agent.txt");
  PerceptionParser parser;
  std::mt19937 rng(99);
  for (std::size_t line : {3u, 10u, 46u}) {
    const std::string& msg = lines[line - 1];
    for (std::size_t i = 0; i < msg.size(); ++i) {
      std::string mutated = msg;
      mutated[i] = static_cast<char>(mutated[i] ^ (1u << (rng() % 8)));
      Perception p;
      if (parser.parse(mutated, p)) {
        for (const auto& w : parser.report().warnings)
          ASSERT_LT(w.offset, mutated.size()) << w.describe();
        std::string out;
        // Whatever was accepted can be written back (only finite numbers, plain atoms get through).
        const auto problem = writePerception(p, out);
        EXPECT_FALSE(problem.has_value()) << "byte " << i << ": " << *problem;
      } else {
        ASSERT_LE(parser.report().error->offset, mutated.size());
        EXPECT_FALSE(parser.report().error->message.empty());
      }
    }
  }
}

TEST(PerceptionWrite, RejectsWhatCannotBeWritten) {
  Perception p;
  p.time = std::numeric_limits<double>::quiet_NaN();
  std::string out = "keep";
  auto problem = writePerception(p, out);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("non-finite value in time"), std::string::npos);
  EXPECT_EQ(out, "keep");

  Perception q;
  q.heard.push_back(HeardMessage{"UTA", 1.0, true, 0, "two words"});
  problem = writePerception(q, out);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("hear message 'two words' is not a plain atom"), std::string::npos);
  EXPECT_EQ(out, "keep");
}

TEST(PerceptionWrite, GroundTruthAndToes) {
  Perception p;
  p.vision.emplace();
  p.vision->myPos = Eigen::Vector3d(1, -2, 0.5);
  p.vision->myOrienDeg = 90;
  p.vision->ballPos = Eigen::Vector3d(0, 0, 0.04);
  p.jointAnglesDeg[robot::index(JointId::kLLeg7)] = 10;
  p.forces.push_back(ForceResistance{"lf1", Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 5)});
  std::string out;
  ASSERT_FALSE(writePerception(p, out).has_value());
  EXPECT_EQ(out,
            "(See (mypos 1.00 -2.00 0.50) (myorien 90.00) (ballpos 0.00 0.00 0.04))(HJ (n llj7) (ax 10.00))"
            "(FRP (n lf1) (c 0.00 0.00 0.00) (f 0.00 0.00 5.00))");
  Perception back;
  const auto report = parsePerception(out, back);
  ASSERT_TRUE(report.ok());
  EXPECT_TRUE(report.warnings.empty());
  expectSamePerception(back, p, "ground truth");
}

}  // namespace
}  // namespace roost::protocol
