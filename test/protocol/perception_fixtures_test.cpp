// Every recorded server message parsed field by field, checked against the index and written back.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "perception_equal.hpp"
#include "roost/protocol/perception_codec.hpp"

namespace roost::protocol {
namespace {

using robot::JointId;
using test::readIndex;
using test::readLines;

class ServerMessages : public ::testing::Test {
 protected:
  void SetUp() override {
    lines = readLines("server_to_agent.txt");
    index = readIndex("server_to_agent.index.tsv");
    ASSERT_EQ(lines.size(), 60u);
    ASSERT_EQ(index.size(), lines.size());
  }
  Perception parseLine(std::size_t lineNumber) {
    Perception p;
    EXPECT_TRUE(parser.parse(lines.at(lineNumber - 1), p)) << "line " << lineNumber;
    EXPECT_TRUE(parser.report().warnings.empty())
        << "line " << lineNumber << ": " << parser.report().warnings.front().describe();
    return p;
  }
  std::vector<std::string> lines;
  std::vector<std::vector<std::string>> index;
  PerceptionParser parser;
};

TEST_F(ServerMessages, EveryLineMatchesItsIndexEntry) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    SCOPED_TRACE("line " + std::to_string(i + 1) + " (" + index[i][1] + ")");
    const auto& row =
        index[i];  // line category source_file source_line pm game_t see_players ball hear frp fallen
    ASSERT_EQ(row.size(), 11u);
    Perception p;
    ASSERT_TRUE(parser.parse(lines[i], p)) << parser.report().error->describe();
    EXPECT_TRUE(parser.report().warnings.empty());

    ASSERT_TRUE(p.time.has_value());
    ASSERT_TRUE(p.gameState.has_value());
    EXPECT_EQ(p.gameState->playModeName, row[4]);
    ASSERT_TRUE(p.gameState->playMode.has_value());
    EXPECT_EQ(playModeName(*p.gameState->playMode), row[4]);
    ASSERT_TRUE(p.gameState->gameTime.has_value());
    EXPECT_NEAR(*p.gameState->gameTime, std::stod(row[5]), 1e-9);
    EXPECT_EQ(p.gameState->scoreLeft, 0);
    EXPECT_EQ(p.gameState->scoreRight, 0);
    EXPECT_TRUE(p.gyroDegPerSec.has_value());
    EXPECT_TRUE(p.acceleration.has_value());

    std::size_t joints = 0;
    for (const auto& a : p.jointAnglesDeg)
      joints += a.has_value();
    EXPECT_EQ(joints, 22u);
    EXPECT_FALSE(p.jointAnglesDeg[robot::index(JointId::kLLeg7)].has_value());

    if (row[6] == "-") {
      EXPECT_FALSE(p.vision.has_value());
      EXPECT_EQ(row[7], "-");
    } else {
      ASSERT_TRUE(p.vision.has_value());
      EXPECT_EQ(p.vision->players.size(), std::stoul(row[6]));
      EXPECT_EQ(p.vision->ball.has_value(), row[7] == "True");
    }

    std::set<std::string> expectedHear, actualHear;
    if (row[8] != "-") {
      std::stringstream ss(row[8]);
      for (std::string item; std::getline(ss, item, ',');)
        expectedHear.insert(item);
    }
    for (const auto& h : p.heard) {
      char dir[32];
      std::snprintf(dir, sizeof dir, "%.2f", h.directionDeg);
      actualHear.insert(h.team + ":" + (h.self ? std::string("self") : std::string(dir)));
      EXPECT_FALSE(h.message.empty());
      EXPECT_NEAR(h.time, *p.gameState->gameTime, 1e-9);
    }
    EXPECT_EQ(actualHear, expectedHear);

    std::set<std::string> feet;
    for (const auto& f : p.forces)
      feet.insert(f.name);
    const std::set<std::string> expectedFeet = row[9] == "none"    ? std::set<std::string>{}
                                               : row[9] == "lf+rf" ? std::set<std::string>{"lf", "rf"}
                                                                   : std::set<std::string>{row[9]};
    EXPECT_EQ(feet, expectedFeet);
    EXPECT_EQ(p.gameState->unum.has_value(), row[1].rfind("first_GS_unum", 0) == 0);

    // A robot lying down feels gravity along a horizontal torso axis instead of z.
    if (row[10] == "True") {
      const Eigen::Vector3d a = *p.acceleration;
      EXPECT_GT(std::hypot(a.x(), a.y()), std::abs(a.z())) << a.transpose();
    }
  }
}

TEST_F(ServerMessages, Line1FirstMessageValues) {
  const Perception p = parseLine(1);
  EXPECT_DOUBLE_EQ(*p.time, 1294.66);
  EXPECT_FALSE(p.gameState->unum.has_value());
  EXPECT_EQ(p.gameState->side, Side::kUnknown);
  EXPECT_EQ(*p.gameState->playMode, PlayMode::kBeforeKickOff);
  EXPECT_DOUBLE_EQ(p.gyroDegPerSec->x(), 0.0);
  EXPECT_TRUE(std::signbit(p.gyroDegPerSec->y()));  // "-0.00"
  EXPECT_TRUE(std::signbit(*p.jointAnglesDeg[robot::index(JointId::kHead1)]));
  ASSERT_TRUE(p.vision.has_value());
  const Vision& v = *p.vision;
  ASSERT_EQ(v.landmarks.size(), 2u);
  EXPECT_EQ(v.landmarks[0].id, Landmark::kF1L);
  EXPECT_DOUBLE_EQ(v.landmarks[0].pos.distance, 18.68);
  EXPECT_DOUBLE_EQ(v.landmarks[0].pos.horizontalDeg, 53.85);
  EXPECT_DOUBLE_EQ(v.landmarks[0].pos.verticalDeg, -4.98);
  EXPECT_EQ(v.landmarks[1].id, Landmark::kF1R);
  ASSERT_TRUE(v.ball.has_value());
  EXPECT_DOUBLE_EQ(v.ball->distance, 1.89);
  EXPECT_DOUBLE_EQ(v.ball->horizontalDeg, -0.33);
  EXPECT_DOUBLE_EQ(v.ball->verticalDeg, -57.97);
  ASSERT_EQ(v.lines.size(), 9u);
  EXPECT_DOUBLE_EQ(v.lines[0].begin.distance, 1.90);
  EXPECT_DOUBLE_EQ(v.lines[0].end.verticalDeg, -8.48);
  EXPECT_DOUBLE_EQ(v.lines[8].end.horizontalDeg, 59.99);
  EXPECT_TRUE(v.players.empty());
  EXPECT_TRUE(p.forces.empty());
  EXPECT_TRUE(p.heard.empty());
}

TEST_F(ServerMessages, Line3FirstGameStateWithUnumAndFeet) {
  const Perception p = parseLine(3);
  EXPECT_DOUBLE_EQ(*p.time, 1294.70);
  EXPECT_EQ(p.gameState->unum, 1);
  EXPECT_EQ(p.gameState->side, Side::kLeft);
  EXPECT_EQ(*p.gyroDegPerSec, Eigen::Vector3d(-125.76, 35.45, -85.27));
  EXPECT_DOUBLE_EQ(p.acceleration->z(), 29.42);
  EXPECT_DOUBLE_EQ(*p.jointAnglesDeg[robot::index(JointId::kHead2)], 44.17);
  EXPECT_DOUBLE_EQ(*p.jointAnglesDeg[robot::index(JointId::kRArm1)], -72.20);
  EXPECT_DOUBLE_EQ(*p.jointAnglesDeg[robot::index(JointId::kLArm1)], -76.17);
  EXPECT_DOUBLE_EQ(*p.jointAnglesDeg[robot::index(JointId::kRLeg2)], -39.59);
  EXPECT_DOUBLE_EQ(*p.jointAnglesDeg[robot::index(JointId::kLLeg5)], 2.10);
  ASSERT_EQ(p.forces.size(), 2u);
  EXPECT_EQ(p.forces[0].name, "rf");
  EXPECT_EQ(p.forces[0].center, Eigen::Vector3d(-0.05, 0.09, -0.01));
  EXPECT_EQ(p.forces[0].force, Eigen::Vector3d(32.63, -21.83, -41.79));
  EXPECT_EQ(p.forces[1].name, "lf");
  EXPECT_EQ(p.forces[1].force, Eigen::Vector3d(-62.41, -57.92, 122.19));
  EXPECT_FALSE(p.vision.has_value());
}

TEST_F(ServerMessages, Line4RightTeam) {
  const Perception p = parseLine(4);
  EXPECT_EQ(p.gameState->unum, 5);
  EXPECT_EQ(p.gameState->side, Side::kRight);
}

TEST_F(ServerMessages, Line46LongestMessage) {
  const Perception p = parseLine(46);
  EXPECT_DOUBLE_EQ(*p.time, 1310.16);
  ASSERT_EQ(p.heard.size(), 2u);
  EXPECT_EQ(p.heard[0].team, "UTA");
  EXPECT_DOUBLE_EQ(p.heard[0].time, 0.0);
  EXPECT_FALSE(p.heard[0].self);
  EXPECT_DOUBLE_EQ(p.heard[0].directionDeg, -0.15);
  EXPECT_EQ(p.heard[0].message, "#*l#4h#F5nh#a");
  EXPECT_EQ(p.heard[1].team, "UTB");
  EXPECT_EQ(p.heard[1].message, "#*l#T39Jzm4aa");
  EXPECT_DOUBLE_EQ(p.acceleration->z(), 9.81);
  const Vision& v = *p.vision;
  ASSERT_EQ(v.landmarks.size(), 4u);
  EXPECT_EQ(v.landmarks[0].id, Landmark::kG2R);
  EXPECT_DOUBLE_EQ(v.landmarks[0].pos.distance, 29.00);
  EXPECT_EQ(v.landmarks[1].id, Landmark::kG1R);
  EXPECT_EQ(v.landmarks[2].id, Landmark::kF1R);
  EXPECT_EQ(v.landmarks[3].id, Landmark::kF2R);
  EXPECT_DOUBLE_EQ(v.landmarks[3].pos.verticalDeg, 27.25);
  EXPECT_DOUBLE_EQ(v.ball->distance, 13.96);
  ASSERT_EQ(v.players.size(), 22u);
  EXPECT_EQ(v.players[0].team, "UTB");
  EXPECT_EQ(v.players[0].id, 7);
  ASSERT_EQ(v.players[0].parts.size(), 5u);
  EXPECT_EQ(v.players[0].parts[0].part, PlayerPart::kHead);
  EXPECT_DOUBLE_EQ(v.players[0].parts[0].pos.distance, 22.00);
  EXPECT_DOUBLE_EQ(v.players[0].parts[0].pos.horizontalDeg, -38.14);
  EXPECT_EQ(v.players[0].parts[4].part, PlayerPart::kLFoot);
  EXPECT_DOUBLE_EQ(v.players[0].parts[4].pos.verticalDeg, 36.76);
  // The agent's own body, seen without its head.
  EXPECT_EQ(v.players[3].team, "UTA");
  EXPECT_EQ(v.players[3].id, 1);
  ASSERT_EQ(v.players[3].parts.size(), 4u);
  EXPECT_EQ(v.players[3].parts[0].part, PlayerPart::kRLowerArm);
  std::map<std::string, int> perTeam;
  for (const auto& pl : v.players)
    ++perTeam[pl.team];
  EXPECT_EQ(perTeam["UTA"], 11);
  EXPECT_EQ(perTeam["UTB"], 11);
  EXPECT_EQ(v.lines.size(), 19u);
  EXPECT_FALSE(v.myPos.has_value());
}

TEST_F(ServerMessages, Line23HearSelf) {
  const Perception p = parseLine(23);
  ASSERT_EQ(p.heard.size(), 2u);
  EXPECT_TRUE(p.heard[0].self);
  EXPECT_EQ(p.heard[0].message, "flGuzBpHDS5ja");
  EXPECT_DOUBLE_EQ(p.heard[0].time, 97.44);
  EXPECT_FALSE(p.heard[1].self);
  EXPECT_DOUBLE_EQ(p.heard[1].directionDeg, -34.96);
  EXPECT_DOUBLE_EQ(*p.jointAnglesDeg[robot::index(JointId::kHead1)], -106.41);
  EXPECT_DOUBLE_EQ(*p.jointAnglesDeg[robot::index(JointId::kLLeg6)], -7.86);
}

TEST_F(ServerMessages, Line10PlayOnValues) {
  const Perception p = parseLine(10);
  EXPECT_DOUBLE_EQ(*p.time, 1337.72);
  EXPECT_EQ(*p.gameState->playMode, PlayMode::kPlayOn);
  EXPECT_DOUBLE_EQ(*p.gameState->gameTime, 18.40);
  EXPECT_EQ(p.heard[0].message, "buqfnN#Gm0jsa");
  EXPECT_DOUBLE_EQ(p.heard[0].directionDeg, 96.80);
  ASSERT_EQ(p.vision->players.size(), 20u);
  EXPECT_EQ(p.vision->players[2].id, 4);
  ASSERT_EQ(p.vision->players[2].parts.size(), 1u);  // only (lfoot ...) in view
  EXPECT_EQ(p.vision->players[2].parts[0].part, PlayerPart::kLFoot);
  EXPECT_DOUBLE_EQ(p.vision->players[2].parts[0].pos.horizontalDeg, 59.61);
}

TEST_F(ServerMessages, WrittenBackEqualsTheOriginalText) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    Perception p;
    ASSERT_TRUE(parser.parse(lines[i], p));
    std::string out;
    const auto problem = writePerception(p, out);
    ASSERT_FALSE(problem.has_value()) << *problem;
    EXPECT_EQ(out, lines[i]) << "line " << i + 1;
    Perception back;
    ASSERT_TRUE(parser.parse(out, back)) << "line " << i + 1;
    expectSamePerception(back, p, "line " + std::to_string(i + 1));
  }
}

}  // namespace
}  // namespace roost::protocol
