#include "roost/world/team_message.hpp"

#include <random>

#include <gtest/gtest.h>

#include "roost/world/angles.hpp"

namespace roost::world {
namespace {

TeamMessage sample() {
  TeamMessage m;
  m.unum = 7;
  m.pose = {{-3.217, 5.55}, degToRad(-137)};
  m.poseSigma = 0.08;
  m.fallen = true;
  TeamMessage::Ball b;
  b.position = {11.02, -7.4};
  b.velocity = {-2.5, 1.25};
  b.sigma = 0.3;
  b.age = 0.4;
  m.ball = b;
  return m;
}

TEST(TeamMessage, FitsTheSayRules) {
  const std::string s = encodeTeamMessage(sample());
  EXPECT_EQ(s.size(), kTeamMessageLength);
  EXPECT_LE(s.size(), 20u);
  for (char c : s) {
    EXPECT_TRUE(isSayCharacter(c)) << "bad character " << int(c);
    EXPECT_NE(c, ' ');
    EXPECT_NE(c, '(');
    EXPECT_NE(c, ')');
  }
}

TEST(TeamMessage, RoundTripWithinTheQuantisation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-15, 15), uy(-10, 10), ua(-kPi, kPi), uv(-7, 7), us(0.02, 5),
      uage(0, 3);
  for (int i = 0; i < 500; ++i) {
    TeamMessage m;
    m.unum = 1 + i % 11;
    m.pose = {{ux(rng), uy(rng)}, ua(rng)};
    m.poseSigma = us(rng);
    m.fallen = i % 3 == 0;
    if (i % 4 != 0) m.ball = TeamMessage::Ball{{ux(rng), uy(rng)}, {uv(rng), uv(rng)}, us(rng), uage(rng)};
    const std::string s = encodeTeamMessage(m);
    std::string error;
    const auto d = decodeTeamMessage(s, &error);
    ASSERT_TRUE(d) << error;
    EXPECT_EQ(d->unum, m.unum);
    EXPECT_LE((d->pose.position - m.pose.position).cwiseAbs().maxCoeff(), 0.005);
    EXPECT_LE(std::abs(normalizeAngle(d->pose.heading - m.pose.heading)), degToRad(0.71));
    EXPECT_GE(d->poseSigma, m.poseSigma - 1e-9);  // sigmas round up, never claim more certainty
    EXPECT_LE(d->poseSigma, m.poseSigma * 1.5 + 1e-9);
    EXPECT_EQ(d->fallen, m.fallen);
    ASSERT_EQ(d->ball.has_value(), m.ball.has_value());
    if (m.ball) {
      EXPECT_LE((d->ball->position - m.ball->position).cwiseAbs().maxCoeff(), 0.005);
      EXPECT_LE((d->ball->velocity - m.ball->velocity).cwiseAbs().maxCoeff(), 0.035);
      EXPECT_NEAR(d->ball->age, m.ball->age, 0.051);
      EXPECT_GE(d->ball->sigma, m.ball->sigma - 1e-9);
    }
  }
}

TEST(TeamMessage, OutOfRangeValuesAreClamped) {
  TeamMessage m;
  m.unum = 3;
  m.pose = {{40, -40}, 0};
  m.poseSigma = 1e6;
  const auto d = decodeTeamMessage(encodeTeamMessage(m));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->pose.position.x(), 16, 1e-9);
  EXPECT_NEAR(d->pose.position.y(), -12, 1e-9);
  EXPECT_GT(d->poseSigma, 5);
}

TEST(TeamMessage, RejectsWhatIsNotOurs) {
  std::string error;
  EXPECT_FALSE(decodeTeamMessage("", &error));
  EXPECT_NE(error.find("length"), std::string::npos);
  EXPECT_FALSE(decodeTeamMessage("hello", &error));
  EXPECT_FALSE(decodeTeamMessage("0123456789abcdef0123", &error));
  EXPECT_FALSE(decodeTeamMessage("abc def ghijklmno", &error));
  // Every single-character corruption is caught (checksum, tag or alphabet).
  const std::string good = encodeTeamMessage(sample());
  int caught = 0, total = 0;
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (char c : {'!', 'A', 'z', '~', '"', ' '}) {
      if (good[i] == c) continue;
      std::string bad = good;
      bad[i] = c;
      ++total;
      if (!decodeTeamMessage(bad)) ++caught;
    }
  }
  // An 8-bit checksum lets about 1 in 256 through; over ~100 corruptions allow one.
  EXPECT_GE(caught, total - 1);
}

}  // namespace
}  // namespace roost::world
