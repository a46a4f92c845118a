#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "roost/view/encoding.hpp"

namespace roost::view {
namespace {

using nlohmann::json;

std::vector<std::int16_t> int16s(const std::string& b64) {
  const auto bytes = unbase64(b64);
  std::vector<std::int16_t> out;
  for (std::size_t i = 0; i + 1 < bytes.size(); i += 2)
    out.push_back(static_cast<std::int16_t>(bytes[i] | bytes[i + 1] << 8));
  return out;
}

std::vector<std::int32_t> int32s(const std::string& b64) {
  const auto bytes = unbase64(b64);
  std::vector<std::int32_t> out;
  for (std::size_t i = 0; i + 3 < bytes.size(); i += 4)
    out.push_back(static_cast<std::int32_t>(bytes[i] | bytes[i + 1] << 8 | bytes[i + 2] << 16 |
                                            static_cast<std::uint32_t>(bytes[i + 3]) << 24));
  return out;
}

Cycle cycle(double t, const std::string& mode, int left, int right, std::vector<RobotState> robots) {
  Cycle c;
  c.t = t;
  c.gameTime = t;
  c.mode = mode;
  c.scoreLeft = left;
  c.scoreRight = right;
  c.ball[0] = t;
  c.ball[1] = -t;
  c.ball[2] = 0.042;
  c.robots = std::move(robots);
  return c;
}

RobotState robot(const std::string& side, int unum, double x, double y, double h, bool fallen = false) {
  RobotState r;
  r.side = side;
  r.unum = unum;
  r.team = side == "left" ? "Roost" : "RoostB";
  r.x = x;
  r.y = y;
  r.headingDeg = h;
  r.fallen = fallen;
  return r;
}

TEST(Base64, RoundTripsEveryLength) {
  for (std::size_t n = 0; n < 10; ++n) {
    std::vector<std::uint8_t> bytes;
    for (std::size_t i = 0; i < n; ++i)
      bytes.push_back(static_cast<std::uint8_t>(i * 77 + 3));
    EXPECT_EQ(unbase64(base64(bytes)), bytes) << n;
  }
  const std::string text = "Roost";
  EXPECT_EQ(base64(std::vector<std::uint8_t>(text.begin(), text.end())), "Um9vc3Q=");
  EXPECT_THROW(unbase64("abc"), std::invalid_argument);
  EXPECT_THROW(unbase64("ab!d"), std::invalid_argument);
}

TEST(Quantise, MillimetresAndHundredthsOfADegree) {
  EXPECT_EQ(quantiseMetres(1.2345), 1235);  // rounds
  EXPECT_EQ(quantiseMetres(-14.0012), -14001);
  EXPECT_EQ(quantiseMetres(100), 32767);  // clamped
  EXPECT_EQ(quantiseMetres(std::numeric_limits<double>::quiet_NaN()), kMissing);
  EXPECT_EQ(quantiseDegrees(90), 9000);
  EXPECT_EQ(quantiseDegrees(-180), 18000);  // (-180, 180]
  EXPECT_EQ(quantiseDegrees(270), -9000);
  EXPECT_EQ(quantiseDegrees(std::numeric_limits<double>::infinity()), kMissing);
}

TEST(MatchEncoder, KeepsEverySecondCycleAndEveryChange) {
  MatchEncoder enc("game.jsonl", 2);
  enc.add(cycle(0.00, "BeforeKickOff", 0, 0, {robot("left", 1, -1, 2, 0)}));
  enc.add(cycle(0.02, "PlayOn", 0, 0, {robot("left", 1, -1.1, 2, 10)}));
  enc.add(cycle(0.04, "PlayOn", 0, 0, {robot("left", 1, -1.2, 2, 20), robot("right", 3, 4, 5, 180, true)}));
  enc.add(cycle(0.06, "Goal_Left", 1, 0, {robot("left", 1, -1.3, 2, 30), robot("right", 3, 4, 5, 180)}));
  enc.add(cycle(0.08, "Goal_Left", 1, 0, {robot("right", 3, 4.5, 5.5, -90)}));
  EXPECT_EQ(enc.cycles(), 5u);
  EXPECT_EQ(enc.frames(), 3u);
  const json d = enc.finish();
  EXPECT_EQ(d["frames"], 3);
  EXPECT_EQ(d["stride"], 2);
  EXPECT_EQ(int32s(d["t"]), (std::vector<std::int32_t>{0, 4, 8}));
  // The play mode and score changes keep their own times, even on cycles that are not frames.
  EXPECT_EQ(d["modes"], json::parse(R"([[0,"BeforeKickOff"],[2,"PlayOn"],[6,"Goal_Left"]])"));
  EXPECT_EQ(d["scores"], json::parse("[[0,0,0],[6,1,0]]"));
  EXPECT_EQ(d["teams"]["left"], "Roost");
  EXPECT_EQ(d["teams"]["right"], "RoostB");
  EXPECT_EQ(int16s(d["ball"]), (std::vector<std::int16_t>{0, 0, 42, 40, -40, 42, 80, -80, 42}));

  ASSERT_EQ(d["slots"].size(), 2u);
  EXPECT_EQ(d["slots"][0]["side"], "left");
  EXPECT_EQ(d["slots"][1]["unum"], 3);
  // Slot-major: left 1 in frames 0..2, then right 3 (absent in frame 0, before it joined).
  EXPECT_EQ(int16s(d["poses"]), (std::vector<std::int16_t>{-1000, 2000, 0, -1200, 2000, 2000, 0, 0, 0,  //
                                                           0, 0, 0, 4000, 5000, 18000, 4500, 5500, -9000}));
  const auto flags = unbase64(d["flags"]);
  EXPECT_EQ(flags, (std::vector<std::uint8_t>{1, 1, 0, 0, 3, 1}));
}

TEST(MatchEncoder, BeliefsAlignToFramesByTime) {
  MatchEncoder enc("game.jsonl", 2);
  for (int i = 0; i < 6; ++i)
    enc.add(cycle(i * 0.02, "PlayOn", 0, 0, {robot("left", 2, 1, 1, 0)}));
  BeliefTrack track;
  track.source = "agents/left2.jsonl";
  track.side = "left";
  track.unum = 2;
  Belief b;
  b.centis = 4;  // frame 1
  b.hasPose = true;
  b.x = 1.1;
  b.y = 0.9;
  b.headingDeg = 5;
  b.sdX = 0.04;
  b.sdY = 0.05;
  b.sdHeadingDeg = 2.5;
  b.behavior = "play > attack";
  track.beliefs.push_back(b);
  b.centis = 6;  // not a frame: only its behavior counts
  b.behavior = "play > kick";
  track.beliefs.push_back(b);
  enc.addBeliefs(track);
  const json d = enc.finish();
  ASSERT_EQ(d["beliefs"].size(), 1u);
  const json& t = d["beliefs"][0];
  EXPECT_EQ(t["side"], "left");
  EXPECT_EQ(t["unum"], 2);
  EXPECT_EQ(t["lines"], 2);
  EXPECT_EQ(t["matched"], 1);
  EXPECT_EQ(t["behaviors"], json::parse(R"([[4,"play > attack"],[6,"play > kick"]])"));
  const auto v = int16s(t["values"]);
  ASSERT_EQ(v.size(), 3u * kBeliefValues);
  EXPECT_EQ(v[0], kMissing);  // frame 0: no belief line
  const std::vector<std::int16_t> frame1(v.begin() + kBeliefValues, v.begin() + 2 * kBeliefValues);
  EXPECT_EQ(frame1,
            (std::vector<std::int16_t>{1100, 900, 500, 40, 50, 250, kMissing, kMissing, kMissing, 0}));
}

TEST(MatchEncoder, ProblemsGoToThePage) {
  MatchEncoder enc("game.jsonl");
  enc.addProblem("game.jsonl:3: truncated");
  EXPECT_EQ(enc.finish()["problems"], json::parse(R"(["game.jsonl:3: truncated"])"));
  EXPECT_THROW(MatchEncoder("x", 0), std::invalid_argument);
}

}  // namespace
}  // namespace roost::view
