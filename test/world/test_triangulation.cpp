#include "roost/world/triangulation.hpp"

#include <gtest/gtest.h>

#include "roost/world/angles.hpp"
#include "roost/world/naive_localizer.hpp"
#include "synthetic_vision.hpp"

namespace roost::world {
namespace {

std::vector<LandmarkSighting> exactSightings(const Field& field, const Pose2& pose,
                                             std::initializer_list<protocol::Landmark> ids) {
  std::vector<LandmarkSighting> out;
  for (auto id : ids) {
    const Eigen::Vector3d l = field.landmark(id);
    const Eigen::Vector2d local = pose.toLocal(l.head<2>());
    out.push_back({id, {local.x(), local.y(), l.z() - 0.385}});
  }
  return out;
}

TEST(Triangulation, ExactFromTwoLandmarks) {
  const Field field;
  const Pose2 truth{{-4, 2.5}, degToRad(130)};
  auto fix =
      triangulate(exactSightings(field, truth, {protocol::Landmark::kF1L, protocol::Landmark::kG1L}), field);
  ASSERT_TRUE(fix);
  EXPECT_NEAR(fix->pose.position.x(), -4, 1e-6);
  EXPECT_NEAR(fix->pose.position.y(), 2.5, 1e-6);
  EXPECT_NEAR(fix->pose.heading, degToRad(130), 1e-6);
  EXPECT_EQ(fix->landmarks, 2);
}

TEST(Triangulation, NeedsTwoDistinctLandmarks) {
  const Field field;
  const Pose2 truth{{0, 0}, 0};
  EXPECT_FALSE(triangulate(exactSightings(field, truth, {protocol::Landmark::kF1R}), field));
  EXPECT_FALSE(
      triangulate(exactSightings(field, truth, {protocol::Landmark::kF1R, protocol::Landmark::kF1R}), field));
  EXPECT_FALSE(triangulate({}, field));
}

TEST(Triangulation, NoisyFixIsConsistentWithItsCovariance) {
  const Field field;
  test::SyntheticVision vision(field, 7);
  const Pose2 truth{{3, -2}, degToRad(10)};
  test::TrueCamera cam{truth};
  double nees = 0;
  int n = 0;
  for (int i = 0; i < 200; ++i) {
    const protocol::Vision v = vision.see(cam);
    std::vector<LandmarkSighting> s;
    const CameraPose camera = cameraPose(cam.tilt, cam.headYaw, cam.headPitch);
    for (const auto& l : v.landmarks)
      s.push_back({l.id, camera.toEgo(l.pos)});
    auto fix = triangulate(s, field);
    ASSERT_TRUE(fix);
    Eigen::Vector3d e(fix->pose.position.x() - 3, fix->pose.position.y() + 2,
                      normalizeAngle(fix->pose.heading - truth.heading));
    EXPECT_LT(e.head<2>().norm(), 0.15);
    nees += e.dot(fix->covariance.inverse() * e);
    ++n;
  }
  // The model's noise is deliberately a little pessimistic: the mean NEES must not exceed its 3 dof.
  EXPECT_LT(nees / n, 3.5);
  EXPECT_GT(nees / n, 0.05);
}

TEST(NaiveLocalizer, HoldsTheLatestFix) {
  const Field field;
  NaiveLocalizer naive;
  EXPECT_FALSE(naive.estimate());
  const Pose2 a{{-1, 1}, 0.3};
  EXPECT_TRUE(
      naive.update(exactSightings(field, a, {protocol::Landmark::kF1R, protocol::Landmark::kF2R}), field));
  EXPECT_FALSE(naive.update(exactSightings(field, a, {protocol::Landmark::kF1R}), field));
  ASSERT_TRUE(naive.estimate());
  EXPECT_NEAR(naive.estimate()->pose.position.x(), -1, 1e-6);
}

}  // namespace
}  // namespace roost::world
