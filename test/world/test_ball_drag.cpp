// The ball filter's drag against roost-server's ball: data/roost_server_ball_rolls.csv holds six rolls of the
// true ball from a roost-server game log (scripts/measure-localization BUILD ball-rolls, written by
// `roost-ball-drag-fit GAME.jsonl --csv`): the trainer set the ball down at 1-5 m/s and it rolled freely for
// 2.5-4 s. The filter sees the first 0.3 s of each roll and then predicts the rest with nothing else.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "roost/world/ball_tracker.hpp"

namespace roost::world {
namespace {

struct Sample {
  double t;
  Eigen::Vector2d p;
};

std::map<int, std::vector<Sample>> readRolls() {
  const std::string path = std::string(ROOST_SOURCE_DIR) + "/test/world/data/roost_server_ball_rolls.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::map<int, std::vector<Sample>> rolls;
  std::string line;
  std::getline(in, line);  // header
  for (int n = 2; std::getline(in, line); ++n) {
    std::istringstream s(line);
    int roll = 0;
    double t = 0, x = 0, y = 0;
    char c1 = 0, c2 = 0, c3 = 0;
    s >> roll >> c1 >> t >> c2 >> x >> c3 >> y;
    EXPECT_FALSE(s.fail()) << path << ":" << n;
    rolls[roll].push_back({t, {x, y}});
  }
  return rolls;
}

TEST(BallDrag, DefaultDragPredictsRoostServerRollsForSeconds) {
  const auto rolls = readRolls();
  ASSERT_EQ(rolls.size(), 6u);
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * 0.02 * 0.02;
  for (const auto& [id, roll] : rolls) {
    ASSERT_GT(roll.back().t - roll.front().t, 2.3) << "roll " << id;
    BallTracker ball;
    double last = roll.front().t;
    std::size_t i = 0;
    for (; i < roll.size() && roll[i].t - roll.front().t <= 0.3; ++i) {
      ball.predict(roll[i].t - last);
      last = roll[i].t;
      if (i == 0) {
        ball.reset(roll[i].p, r);
      } else {
        ball.update(roll[i].p, r);
      }
    }
    // From here on the filter only predicts: over the next 2+ s the error stays within 3 cm plus 3 % of
    // the distance rolled since (the old default drag, 0.385 /s, was off by 0.3-1.7 m after 2 s).
    const Eigen::Vector2d seenUntil = roll[i - 1].p;
    double worst = 0;
    for (; i < roll.size(); ++i) {
      ball.predict(roll[i].t - last);
      last = roll[i].t;
      const double error = (ball.position() - roll[i].p).norm();
      const double allowed = 0.03 + 0.03 * (roll[i].p - seenUntil).norm();
      EXPECT_LT(error, allowed) << "roll " << id << " at " << roll[i].t - roll.front().t << " s";
      worst = std::max(worst, error);
    }
    // Where it stops: the resting position predicted from the last sighting is where the roll ended.
    std::printf("roll %d: %.2f m, worst prediction error %.3f m\n", id,
                (roll.back().p - roll.front().p).norm(), worst);
  }
}

TEST(BallDrag, RestingPositionIsWhereTheRollEnds) {
  for (const auto& [id, roll] : readRolls()) {
    BallTracker ball;
    ball.reset(roll[0].p, Eigen::Matrix2d::Identity() * 1e-4);
    double last = roll[0].t;
    for (std::size_t i = 1; i < roll.size() && roll[i].t - roll[0].t <= 0.5; ++i) {
      ball.predict(roll[i].t - last);
      last = roll[i].t;
      ball.update(roll[i].p, Eigen::Matrix2d::Identity() * 1e-4);
    }
    // The roll was cut when the ball slowed below 5 cm/s, which is 5 cm / k before the true stop.
    const double k = ball.params().drag;
    const double tail = 0.05 / k;
    EXPECT_NEAR((ball.restingPosition() - roll.back().p).norm(), tail,
                0.05 + 0.03 * (roll.back().p - roll[0].p).norm())
        << "roll " << id;
  }
}

}  // namespace
}  // namespace roost::world
