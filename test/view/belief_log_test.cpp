#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "roost/view/belief_log.hpp"

namespace roost::view {
namespace {

const std::string kLine =
    R"({"t":12.34,"unum":2,"team":"Roost","side":"left","pose":[-5.0213,0.0112,-0.84],)"
    R"("pose_sd":[0.0412,0.0388,0.91],"naive":[-4.9870,0.0452,-1.20],"ball":[0.0123,-0.0031],)"
    R"("ball_seen_age":0.06,"fallen":false})";

TEST(BeliefLog, ReadsTheDocumentedLine) {
  std::istringstream in(kLine + "\n");
  const BeliefTrack track = readBeliefLog(in, "b.jsonl");
  EXPECT_FALSE(track.error);
  EXPECT_EQ(track.side, "left");
  EXPECT_EQ(track.unum, 2);
  ASSERT_EQ(track.beliefs.size(), 1u);
  const Belief& b = track.beliefs[0];
  EXPECT_EQ(b.centis, 1234);
  EXPECT_TRUE(b.hasPose);
  EXPECT_DOUBLE_EQ(b.x, -5.0213);
  EXPECT_DOUBLE_EQ(b.headingDeg, -0.84);
  EXPECT_DOUBLE_EQ(b.sdY, 0.0388);
  EXPECT_TRUE(b.hasBall);
  EXPECT_DOUBLE_EQ(b.ballY, -0.0031);
  EXPECT_DOUBLE_EQ(b.ballSeenAge, 0.06);
  EXPECT_EQ(b.behavior, "");
}

TEST(BeliefLog, NullsBeforeTheFirstFixAndABehaviorPath) {
  std::istringstream in(
      R"({"t":0.02,"unum":0,"team":"Roost","side":"unknown","pose":null,"pose_sd":null,"ball":null,)"
      R"("ball_seen_age":null,"fallen":false,"behavior":["play","attack","walk_to"]})"
      "\n" +
      kLine + "\n");
  const BeliefTrack track = readBeliefLog(in, "b.jsonl");
  EXPECT_FALSE(track.error);
  ASSERT_EQ(track.beliefs.size(), 2u);
  EXPECT_FALSE(track.beliefs[0].hasPose);
  EXPECT_FALSE(track.beliefs[0].hasBall);
  EXPECT_LT(track.beliefs[0].ballSeenAge, 0);
  EXPECT_EQ(track.beliefs[0].behavior, "play > attack > walk_to");
  EXPECT_EQ(track.side, "left");  // from the line that names it
}

TEST(BeliefLog, ABadLineIsReportedAndTheLinesBeforeItKept) {
  std::istringstream in(kLine + "\n" + kLine + "\n" + kLine.substr(0, 40));
  const BeliefTrack track = readBeliefLog(in, "b.jsonl");
  ASSERT_TRUE(track.error);
  EXPECT_EQ(track.error->line(), 3u);
  EXPECT_NE(std::string(track.error->what()).find("b.jsonl:3: truncated"), std::string::npos);
  EXPECT_EQ(track.beliefs.size(), 2u);

  std::istringstream wrong(R"({"t":1,"unum":2,"side":"left","pose":"here"})");
  const BeliefTrack bad = readBeliefLog(wrong, "w.jsonl");
  ASSERT_TRUE(bad.error);
  EXPECT_NE(bad.error->message().find("'pose'"), std::string::npos);
}

TEST(BeliefLog, AFileThatNeverNamesItsRobotIsAnError) {
  std::istringstream in(R"({"t":1,"unum":0,"side":"unknown","pose":null})");
  const BeliefTrack track = readBeliefLog(in, "b.jsonl");
  ASSERT_TRUE(track.error);
  EXPECT_NE(track.error->message().find("side and uniform number"), std::string::npos);
}

TEST(BeliefLog, ReadsEveryJsonlFileOfAFolder) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("roost-view-beliefs-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "b.jsonl") << kLine << "\n";
  std::string right = kLine;
  right.replace(right.find("\"left\""), 6, "\"right\"");
  std::ofstream(dir / "a.jsonl") << right << "\n";
  std::ofstream(dir / "notes.txt") << "not a log\n";
  const auto tracks = readBeliefDir(dir);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].side, "right");  // sorted by file name
  EXPECT_EQ(tracks[1].side, "left");
  std::filesystem::remove_all(dir);
  EXPECT_THROW(readBeliefDir(dir), std::runtime_error);
}

}  // namespace
}  // namespace roost::view
