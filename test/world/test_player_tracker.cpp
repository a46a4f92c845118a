#include "roost/world/player_tracker.hpp"

#include <gtest/gtest.h>

namespace roost::world {
namespace {

TEST(PlayerTracker, KeepsTeammatesAndOpponentsApartByNumber) {
  PlayerTracker t;
  t.observe(true, 3, {1, 1}, Eigen::Matrix2d::Identity() * 0.01, 0, false, true);
  t.observe(false, 3, {-2, 4}, Eigen::Matrix2d::Identity() * 0.01, 0, true, true);
  ASSERT_NE(t.find(true, 3), nullptr);
  ASSERT_NE(t.find(false, 3), nullptr);
  EXPECT_EQ(t.find(true, 3)->position, Eigen::Vector2d(1, 1));
  EXPECT_TRUE(t.find(false, 3)->fallen);
  EXPECT_EQ(t.teammates().size(), 1u);
  EXPECT_EQ(t.opponents().size(), 1u);
  EXPECT_EQ(t.players().size(), 2u);
  EXPECT_EQ(t.find(true, 4), nullptr);
  EXPECT_EQ(t.find(true, 99), nullptr);
}

TEST(PlayerTracker, FusesRepeatedSightings) {
  PlayerTracker t;
  t.observe(true, 2, {0, 0}, Eigen::Matrix2d::Identity() * 0.04, 0, false, true);
  t.observe(true, 2, {1, 0}, Eigen::Matrix2d::Identity() * 0.04, 0.06, false, true);
  const auto* p = t.find(true, 2);
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->position.x(), 0.5, 1e-9);  // equal weights
  EXPECT_NEAR(p->covariance(0, 0), 0.02, 1e-9);
  EXPECT_DOUBLE_EQ(p->lastSeen, 0.06);
}

TEST(PlayerTracker, UnseenPlayersGrowUncertainAndAgeOut) {
  PlayerTracker::Params params;
  params.maxAge = 2.0;
  PlayerTracker t(params);
  t.observe(false, 7, {3, 3}, Eigen::Matrix2d::Identity() * 0.01, 10.0, false, true);
  t.predict(1.0);
  EXPECT_GT(t.find(false, 7)->covariance(0, 0), 0.4);
  t.ageOut(11.9);
  EXPECT_NE(t.find(false, 7), nullptr);
  t.ageOut(12.1);
  EXPECT_EQ(t.find(false, 7), nullptr);
}

}  // namespace
}  // namespace roost::world
