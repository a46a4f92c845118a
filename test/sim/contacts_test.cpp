// The contact surfaces of PROTOCOL.md and how two of them mix (SimSpark's ContactJointHandler).
#include "../../tools/sim/src/contacts.hpp"

#include <gtest/gtest.h>

namespace roost::sim {
namespace {

TEST(Contacts, RobotOnGround) {
  const dSurfaceParameters s = mixSurfaces(surfaceOf(GeomKind::kRobot), surfaceOf(GeomKind::kGround));
  EXPECT_EQ(s.mu, dInfinity);
  EXPECT_DOUBLE_EQ(s.soft_erp, (0.6 + 0.2) / 2);  // both set it
  EXPECT_DOUBLE_EQ(s.soft_cfm, 1e-4);             // only the robot sets it
  EXPECT_DOUBLE_EQ(s.slip1, (0.005 + 0.1) / 2);
  EXPECT_DOUBLE_EQ(s.slip2, s.slip1);
  EXPECT_FALSE(s.mode & dContactBounce);
  EXPECT_TRUE(s.mode & dContactSoftERP);
  EXPECT_TRUE(s.mode & dContactSoftCFM);
  EXPECT_TRUE(s.mode & dContactSlip1);
}

TEST(Contacts, BallOnGroundBounces) {
  const dSurfaceParameters s = mixSurfaces(surfaceOf(GeomKind::kGround), surfaceOf(GeomKind::kBall));
  EXPECT_TRUE(s.mode & dContactBounce);
  EXPECT_DOUBLE_EQ(s.bounce, 0.8);
  EXPECT_DOUBLE_EQ(s.bounce_vel, 0.8);
  EXPECT_DOUBLE_EQ(s.soft_erp, (0.2 + 0.5) / 2);
  EXPECT_DOUBLE_EQ(s.soft_cfm, 0.05);
  EXPECT_DOUBLE_EQ(s.slip1, (0.1 + 0.6) / 2);
}

TEST(Contacts, RobotOnRobotAndGoalPost) {
  const dSurfaceParameters rr = mixSurfaces(surfaceOf(GeomKind::kRobot), surfaceOf(GeomKind::kRobot));
  EXPECT_DOUBLE_EQ(rr.soft_erp, 0.6);
  EXPECT_DOUBLE_EQ(rr.soft_cfm, 1e-4);
  EXPECT_DOUBLE_EQ(rr.slip1, 0.005);
  const dSurfaceParameters bg = mixSurfaces(surfaceOf(GeomKind::kBall), surfaceOf(GeomKind::kGoal));
  EXPECT_DOUBLE_EQ(bg.bounce, 0.8);  // the post sets nothing of its own
  EXPECT_DOUBLE_EQ(bg.soft_erp, 0.5);
}

}  // namespace
}  // namespace roost::sim
