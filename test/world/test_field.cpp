#include "roost/world/field.hpp"

#include <gtest/gtest.h>

namespace roost::world {
namespace {

using protocol::Landmark;
using protocol::Side;

TEST(Field, LeftTeamSeesTheGlobalPositions) {
  const Field f(Side::kLeft);
  EXPECT_EQ(f.landmark(Landmark::kF1L), Eigen::Vector3d(-15, 10, 0));
  EXPECT_EQ(f.landmark(Landmark::kF2R), Eigen::Vector3d(15, -10, 0));
  EXPECT_EQ(f.landmark(Landmark::kG1L), Eigen::Vector3d(-15, 1.05, 0.8));
  EXPECT_EQ(f.landmark(Landmark::kG2R), Eigen::Vector3d(15, -1.05, 0.8));
  EXPECT_TRUE(f.isOwnGoalPost(Landmark::kG1L));
  EXPECT_FALSE(f.isOwnGoalPost(Landmark::kG1R));
  EXPECT_FALSE(f.isGoalPost(Landmark::kF1L));
}

TEST(Field, RightTeamIsMirroredSoItsOwnGoalIsAtMinusX) {
  const Field f(Side::kRight);
  EXPECT_EQ(f.landmark(Landmark::kF1L), Eigen::Vector3d(15, -10, 0));
  EXPECT_EQ(f.landmark(Landmark::kG1R), Eigen::Vector3d(-15, -1.05, 0.8));
  EXPECT_EQ(f.landmark(Landmark::kG2R), Eigen::Vector3d(-15, 1.05, 0.8));
  EXPECT_TRUE(f.isOwnGoalPost(Landmark::kG1R));
  EXPECT_FALSE(f.isOwnGoalPost(Landmark::kG1L));
  EXPECT_EQ(f.ownGoal(), Eigen::Vector2d(-15, 0));
  EXPECT_EQ(f.toGlobal({-14, 2}), Eigen::Vector2d(14, -2));
  EXPECT_NEAR(f.headingToGlobal(0), 3.14159265358979, 1e-12);
}

TEST(Field, LinesCoverBoundaryHalfwayAndPenaltyAreas) {
  const Field f;
  ASSERT_EQ(f.lines().size(), 11u);
  ASSERT_EQ(f.centreCircle().size(), 10u);
  int penaltyFront = 0;
  for (const auto& l : f.lines()) {
    if (std::abs(std::abs(l.a.x()) - 13.2) < 1e-9 && std::abs(std::abs(l.b.x()) - 13.2) < 1e-9) {
      ++penaltyFront;
      EXPECT_NEAR((l.b - l.a).norm(), 6.0, 1e-9);
    }
  }
  EXPECT_EQ(penaltyFront, 2);
  for (const auto& c : f.centreCircle()) {
    EXPECT_NEAR(c.a.norm(), 2.0, 1e-9);
    EXPECT_NEAR(c.b.norm(), 2.0, 1e-9);
  }
  EXPECT_TRUE(f.contains({14.9, -9.9}));
  EXPECT_FALSE(f.contains({15.5, 0}));
  EXPECT_TRUE(f.contains({15.5, 0}, 1.0));
  EXPECT_EQ(f.ownPenaltyMax(), Eigen::Vector2d(-13.2, 3));
}

}  // namespace
}  // namespace roost::world
