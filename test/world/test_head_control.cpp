#include "roost/world/head_control.hpp"

#include <gtest/gtest.h>

#include "roost/world/angles.hpp"
#include "synthetic_vision.hpp"

namespace roost::world {
namespace {

protocol::Perception perception(double t, const test::TrueCamera& cam, std::optional<protocol::Vision> v) {
  protocol::Perception p;
  p.time = t;
  p.gyroDegPerSec = Eigen::Vector3d::Zero();
  p.acceleration = Eigen::Vector3d(0, 0, 9.81);
  p.jointAnglesDeg[robot::index(robot::JointId::kHead1)] = radToDeg(cam.headYaw);
  p.jointAnglesDeg[robot::index(robot::JointId::kHead2)] = radToDeg(cam.headPitch);
  p.vision = std::move(v);
  return p;
}

// Closes the loop: the head goes where the controller says (at the joint speed limit), the synthetic
// vision sees from there.
struct Loop {
  Field field;
  test::SyntheticVision vision{field, 17};
  WorldModel world;
  HeadControl head;
  test::TrueCamera cam;
  std::optional<Eigen::Vector3d> ball;
  HeadCommand last;
  int cycle = 0;

  void run(int cycles) {
    for (int i = 0; i < cycles; ++i, ++cycle) {
      std::optional<protocol::Vision> v;
      if (cycle % 3 == 0) v = vision.see(cam, ball);
      world.update(perception(cycle * 0.02, cam, v));
      last = head.decide(world);
      const double step = robot::kDefaultMaxSpeed * 0.02;
      cam.headYaw += std::clamp(last.yaw - cam.headYaw, -step, step);
      cam.headPitch += std::clamp(last.pitch - cam.headPitch, -step, step);
    }
  }
};

TEST(HeadControl, UnknownPoseScansUntilLocalizedThenFindsAndTracksTheBall) {
  Loop loop;
  loop.cam.pose = {{-6, 3}, kPi};  // facing the own goal, the ball behind
  loop.ball = Eigen::Vector3d(-4, 2.5, 0.042);
  loop.cycle = 1;  // the first message has no See
  loop.run(1);
  EXPECT_EQ(loop.last.mode, HeadMode::kLocalize);
  EXPECT_FALSE(loop.world.self().initialized());
  loop.run(400);
  ASSERT_TRUE(loop.world.self().initialized());
  ASSERT_TRUE(loop.world.ball().known());
  EXPECT_EQ(loop.last.mode, HeadMode::kTrackBall);
  // Aimed at the ball: yaw along its bearing, pitch down towards it.
  const Eigen::Vector2d rel = loop.world.ballRelative();
  EXPECT_NEAR(loop.last.yaw, std::clamp(std::atan2(rel.y(), rel.x()), degToRad(-119), degToRad(119)),
              degToRad(2));
  EXPECT_LT(loop.last.pitch, degToRad(-10));
  EXPECT_LT((loop.world.ball().position() - loop.ball->head<2>()).norm(), 0.1);
}

TEST(HeadControl, LostBallMeansScanning) {
  Loop loop;
  loop.cam.pose = {{0, 0}, 0};
  loop.run(300);  // no ball anywhere
  ASSERT_TRUE(loop.world.self().initialized());
  EXPECT_FALSE(loop.world.ball().known());
  EXPECT_EQ(loop.last.mode, HeadMode::kScan);
  double minYaw = 1, maxYaw = -1;
  for (int i = 0; i < 150; ++i) {
    loop.run(1);
    minYaw = std::min(minYaw, loop.last.yaw);
    maxYaw = std::max(maxYaw, loop.last.yaw);
  }
  EXPECT_LT(minYaw, degToRad(-90));
  EXPECT_GT(maxYaw, degToRad(90));
}

TEST(HeadControl, GlancesAtLandmarksWhenThePoseDrifts) {
  Loop loop;
  loop.cam.pose = {{-3, 0}, 0};
  loop.ball = Eigen::Vector3d(-2, 0, 0.042);
  HeadControl::Params params;
  params.glanceSigma = 0.0;  // any doubt at all asks for a glance
  loop.head = HeadControl(params);
  bool tracked = false, glanced = false;
  for (int i = 0; i < 600 && !(tracked && glanced); ++i) {
    loop.run(1);
    if (loop.last.mode == HeadMode::kTrackBall) tracked = true;
    if (tracked && loop.last.mode == HeadMode::kLocalize) glanced = true;
  }
  EXPECT_TRUE(tracked);
  EXPECT_TRUE(glanced);
}

TEST(HeadControl, BestLocalizeYawBringsAtLeastTwoLandmarksIntoView) {
  for (const Pose2& pose :
       {Pose2{{-14, 0}, kPi / 2}, Pose2{{0, 0}, 0}, Pose2{{10, -8}, 2.5}, Pose2{{-5, 9}, -1}}) {
    WorldModel world;
    world.notifyBeam(pose.position.x(), pose.position.y(), radToDeg(pose.heading));
    const Pose2 believed = world.pose();  // the beam clamps x to the own half
    const double yaw = HeadControl::bestLocalizeYaw(world, degToRad(119));
    EXPECT_LE(std::abs(yaw), degToRad(119));
    int inView = 0;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector2d l =
          believed.toLocal(world.field().landmark(static_cast<protocol::Landmark>(i)).head<2>());
      if (std::abs(normalizeAngle(std::atan2(l.y(), l.x()) - yaw)) < degToRad(55)) ++inView;
    }
    EXPECT_GE(inView, 2) << "at " << believed.position.transpose();
  }
}

}  // namespace
}  // namespace roost::world
