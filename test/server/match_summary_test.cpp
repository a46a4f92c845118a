#include "roost/server/match_summary.hpp"

#include <gtest/gtest.h>

namespace roost::server {
namespace {

LoggedAgent player(const std::string& side, int unum, double z, bool fallen) {
  LoggedAgent a;
  a.team = side;
  a.teamName = side == "left" ? "Roost" : "Other";
  a.unum = unum;
  a.pos = {-3, 1, z};
  a.fallen = fallen;
  return a;
}

TEST(MatchSummary, CountsFallsAsTransitionsAndReportsTheScore) {
  MatchSummary summary;
  const bool fallenSequence[] = {false, true, true, false, true, false};
  double t = 10;
  for (bool fallen : fallenSequence) {
    summary.recordPlayer(player("left", 2, fallen ? 0.1 : 0.36, fallen));
    summary.recordPlayer(player("right", 5, 0.37, false));
    LoggedCycle c;
    c.time = t;
    t += 0.02;
    c.mode = "PlayOn";
    c.score = {2, 1};
    summary.recordCycle(c);
  }
  const auto& left = summary.players().at({"left", 2});
  EXPECT_EQ(left.falls, 2);
  EXPECT_EQ(left.cycles, 6);
  EXPECT_DOUBLE_EQ(left.lowestTorso, 0.1);
  EXPECT_EQ(summary.players().at({"right", 5}).falls, 0);
  const auto text = summary.format();
  EXPECT_NE(text.find("final score: Roost 2 - 1 Other"), std::string::npos) << text;
  EXPECT_NE(text.find("Roost #2 (type 0): played 0.12 s, 2 falls"), std::string::npos) << text;
  EXPECT_NE(text.find("match over after 0.12 simulated s"), std::string::npos) << text;
}

TEST(MatchSummary, EmptyMatchSaysSo) {
  EXPECT_NE(MatchSummary().format().find("no cycle played"), std::string::npos);
}

}  // namespace
}  // namespace roost::server
