#include "roost/world/vision_geometry.hpp"

#include <gtest/gtest.h>

#include "roost/world/angles.hpp"
#include "roost/world/camera_pose.hpp"

namespace roost::world {
namespace {

TEST(VisionGeometry, PolarFollowsTheServerConvention) {
  // Straight ahead is +y in the camera frame; positive horizontal is to the left (-x).
  Eigen::Vector3d ahead = polarToCamera({2, 0, 0});
  EXPECT_NEAR(ahead.y(), 2, 1e-12);
  EXPECT_NEAR(ahead.x(), 0, 1e-12);
  Eigen::Vector3d left = polarToCamera({1, 90, 0});
  EXPECT_NEAR(left.x(), -1, 1e-12);
  Eigen::Vector3d up = polarToCamera({1, 0, 30});
  EXPECT_NEAR(up.z(), 0.5, 1e-12);
}

TEST(VisionGeometry, PolarRoundTrip) {
  for (double h : {-60.0, -12.5, 0.0, 33.0, 60.0}) {
    for (double v : {-59.0, -5.0, 0.0, 41.0}) {
      const protocol::Polar p = cameraToPolar(polarToCamera({7.5, h, v}));
      EXPECT_NEAR(p.distance, 7.5, 1e-9);
      EXPECT_NEAR(p.horizontalDeg, h, 1e-9);
      EXPECT_NEAR(p.verticalDeg, v, 1e-9);
    }
  }
}

TEST(CameraPose, ZeroHeadLooksForwardFromTheHeadCentre) {
  const CameraPose cam = cameraPose(Eigen::Matrix3d::Identity(), 0, 0);
  EXPECT_TRUE(cam.cameraToEgo.translation().isApprox(Eigen::Vector3d(0, 0, 0.155)));
  // A point 3 m ahead of the torso at camera height: straight ahead in the image.
  const protocol::Polar p = cam.toPolar({3, 0, 0.155});
  EXPECT_NEAR(p.horizontalDeg, 0, 1e-9);
  EXPECT_NEAR(p.verticalDeg, 0, 1e-9);
  EXPECT_NEAR(p.distance, 3, 1e-9);
}

TEST(CameraPose, HeadYawLeftAndPitchDown) {
  // hj1 = +90 deg turns the head to the left: a point to the left of the robot appears straight ahead.
  const CameraPose left = cameraPose(Eigen::Matrix3d::Identity(), degToRad(90), 0);
  EXPECT_NEAR(left.toPolar({0, 4, 0.155}).horizontalDeg, 0, 1e-9);
  // hj2 = -45 deg looks down: a ground point at 45 deg below the camera appears at the image centre.
  const CameraPose down = cameraPose(Eigen::Matrix3d::Identity(), 0, degToRad(-45));
  const Eigen::Vector3d c = down.cameraToEgo.translation();
  const double height = c.z() + 0.385;
  const protocol::Polar p = down.toPolar({c.x() + height, 0, -0.385});
  EXPECT_NEAR(p.verticalDeg, 0, 1e-9);
  EXPECT_NEAR(p.horizontalDeg, 0, 1e-9);
  // The pitch joint sits 5 mm below the camera, so pitching moves the camera forward a little.
  EXPECT_NEAR(c.x(), 0.005 * std::sin(degToRad(45)), 1e-9);
}

TEST(CameraPose, TorsoTiltForwardTiltsTheView) {
  // Torso pitched 10 deg forward (rotation about the torso's x axis by -10 deg).
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(degToRad(-10), Eigen::Vector3d::UnitX()).toRotationMatrix();
  const CameraPose cam = cameraPose(tilt, 0, 0);
  const Eigen::Vector3d far(100, 0, cam.cameraToEgo.translation().z());
  EXPECT_NEAR(cam.toPolar(far).verticalDeg, 10, 1e-2);  // the horizon moves up in the image
  EXPECT_TRUE(inFieldOfView(cam, far));
  EXPECT_FALSE(inFieldOfView(cam, {-5, 0, 0}));
}

}  // namespace
}  // namespace roost::world
