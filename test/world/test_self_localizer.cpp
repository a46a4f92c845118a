#include "roost/world/self_localizer.hpp"

#include <algorithm>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "roost/world/angles.hpp"
#include "roost/world/naive_localizer.hpp"
#include "synthetic_vision.hpp"

namespace roost::world {
namespace {

using protocol::Landmark;

struct Frame {
  std::vector<LandmarkSighting> landmarks;
  std::vector<LineSighting> lines;
};

Frame toSightings(const protocol::Vision& v, const test::TrueCamera& cam) {
  const CameraPose camera = cameraPose(cam.tilt, cam.headYaw, cam.headPitch);
  Frame f;
  for (const auto& l : v.landmarks)
    f.landmarks.push_back({l.id, camera.toEgo(l.pos)});
  for (const auto& l : v.lines)
    f.lines.push_back({camera.toEgo(l.begin).head<2>(), camera.toEgo(l.end).head<2>()});
  return f;
}

// Range/bearing measurement drawn from exactly the filter's own noise model.
LandmarkSighting modelSighting(const Field& field, const Pose2& truth, Landmark id,
                               const MeasurementNoise& noise, std::mt19937& rng) {
  const Eigen::Vector2d local = truth.toLocal(field.landmark(id).head<2>());
  const double r = local.norm();
  std::normal_distribution<double> g(0, 1);
  const double range = r + noise.rangeSigma(r) * g(rng);
  const double bearing = std::atan2(local.y(), local.x()) + noise.bearingSigma(r) * g(rng);
  return {id, {range * std::cos(bearing), range * std::sin(bearing), 0}};
}

SelfLocalizer::Params noProcessNoise() {
  SelfLocalizer::Params p;
  p.walkPositionPerSec = p.walkHeadingPerSec = 0;
  return p;
}

TEST(SelfLocalizer, StationaryLandmarksConvergeWithTheAnalyticCovariance) {
  const Field field;
  const Pose2 truth{{-5, 3}, degToRad(20)};
  const std::vector<Landmark> ids{Landmark::kF1R, Landmark::kG1R, Landmark::kF2R};
  const auto params = noProcessNoise();
  const Eigen::Matrix3d prior = Eigen::Vector3d(0.5 * 0.5, 0.5 * 0.5, 0.2 * 0.2).asDiagonal();
  constexpr int kFrames = 30;

  // Information form at the truth: P^-1 = P0^-1 + sum H^T R^-1 H.
  Eigen::Matrix3d info = prior.inverse();
  for (int f = 0; f < kFrames; ++f) {
    for (auto id : ids) {
      const Eigen::Vector2d d = field.landmark(id).head<2>() - truth.position;
      const double q = d.squaredNorm(), r = std::sqrt(q);
      Eigen::Matrix<double, 2, 3> h;
      h << -d.x() / r, -d.y() / r, 0, d.y() / q, -d.x() / q, -1;
      const Eigen::Vector2d w(1 / std::pow(params.noise.rangeSigma(r), 2),
                              1 / std::pow(params.noise.bearingSigma(r), 2));
      info += h.transpose() * w.asDiagonal() * h;
    }
  }
  const Eigen::Matrix3d expected = info.inverse();

  std::mt19937 rng(42);
  std::normal_distribution<double> g(0, 1);
  double nees = 0;
  constexpr int kRuns = 300;
  for (int run = 0; run < kRuns; ++run) {
    SelfLocalizer loc(params);
    // Start from a prior drawn with the prior covariance, so the NEES is meaningful.
    Pose2 start = truth;
    start.position += Eigen::Vector2d(0.5 * g(rng), 0.5 * g(rng));
    start.heading += 0.2 * g(rng);
    loc.reset(start, prior);
    for (int f = 0; f < kFrames; ++f) {
      std::vector<LandmarkSighting> s;
      for (auto id : ids)
        s.push_back(modelSighting(field, truth, id, params.noise, rng));
      const auto result = loc.update(s, {}, field);
      EXPECT_FALSE(result.reinitialized);
    }
    if (run == 0) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          EXPECT_NEAR(loc.covariance()(i, j), expected(i, j),
                      0.05 * std::sqrt(expected(i, i) * expected(j, j)));
        }
      }
    }
    Eigen::Vector3d e;
    e << loc.pose().position - truth.position, normalizeAngle(loc.pose().heading - truth.heading);
    nees += e.dot(loc.covariance().inverse() * e);
  }
  // Mean normalised estimation error squared of a consistent filter is the state dimension.
  EXPECT_NEAR(nees / kRuns, 3.0, 0.45);
}

TEST(Odometry, ComposesInTheFrameReachedSoFar) {
  Odometry a, b;
  a.delta << 1, 0, kPi / 2;  // forward 1 m, then turn left
  b.delta << 1, 0, 0;        // forward 1 m in the new heading: to the left of the start
  a.covariance.diagonal() << 0.01, 0.02, 0.001;
  b.covariance.diagonal() << 0.04, 0.0, 0.0;
  const Odometry c = compose(a, b);
  EXPECT_NEAR(c.delta.x(), 1, 1e-12);
  EXPECT_NEAR(c.delta.y(), 1, 1e-12);
  EXPECT_NEAR(c.delta.z(), kPi / 2, 1e-12);
  EXPECT_NEAR(c.covariance(0, 0), 0.01, 1e-12);  // b's forward doubt is sideways in a's frame
  EXPECT_NEAR(c.covariance(1, 1), 0.06, 1e-12);
}

TEST(SelfLocalizer, OdometryMovesThePoseAndGrowsTheCovariance) {
  SelfLocalizer loc;
  loc.reset({{0, 0}, degToRad(90)}, Eigen::Matrix3d::Identity() * 1e-4);
  Odometry odo;
  odo.delta << 0.1, 0, 0;  // forward, which is +y when facing 90 deg
  for (int i = 0; i < 10; ++i)
    loc.predict(odo, 0.02);
  EXPECT_NEAR(loc.pose().position.x(), 0, 1e-9);
  EXPECT_NEAR(loc.pose().position.y(), 1.0, 1e-9);
  EXPECT_GT(loc.covariance()(1, 1), 1e-4);
  EXPECT_GT(loc.covariance()(0, 0), loc.covariance()(1, 1));  // heading doubt spreads sideways
  odo.delta << 0, 0, degToRad(90);
  loc.predict(odo, 0.02);
  EXPECT_NEAR(loc.pose().heading, kPi, 1e-9);
}

TEST(SelfLocalizer, FirstTriangulationInitialises) {
  const Field field;
  SelfLocalizer loc;
  EXPECT_FALSE(loc.initialized());
  test::SyntheticVision vision(field, 3);
  test::TrueCamera cam{{{-3, 1}, degToRad(170)}};
  const auto frame = toSightings(vision.see(cam), cam);
  ASSERT_GE(frame.landmarks.size(), 2u);
  EXPECT_TRUE(loc.update(frame.landmarks, frame.lines, field).reinitialized);
  EXPECT_TRUE(loc.initialized());
  EXPECT_LT((loc.pose().position - cam.pose.position).norm(), 0.1);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
}

// A robot walking a course while its head sweeps, seen through the synthetic rcssserver3d vision; the
// filter gets the true motion plus 10 % odometry error.
struct CourseResult {
  std::vector<double> ekfPos, ekfHeading, naivePos, naiveHeading;
};

CourseResult runCourse(bool useLines, unsigned seed) {
  const Field field;
  test::SyntheticVision vision(field, seed);
  SelfLocalizer::Params params;
  if (!useLines) params.minLineLength = 1e9;
  SelfLocalizer loc(params);
  NaiveLocalizer naive;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);

  test::TrueCamera cam{{{-10, -6}, degToRad(30)}};
  loc.reset({{-10.05, -6.05}, degToRad(35)},
            Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.1 * 0.1).asDiagonal());
  CourseResult out;
  for (int cycle = 0; cycle < 1500; ++cycle) {
    const double t = cycle * 0.02;
    Odometry truthStep;
    truthStep.delta << 0.006, 0.0, 0.15 * std::sin(t * 0.5) * 0.02;  // 0.3 m/s, slowly weaving
    cam.pose.position = cam.pose.toField(truthStep.delta.head<2>());
    cam.pose.heading = normalizeAngle(cam.pose.heading + truthStep.delta.z());
    cam.headYaw = degToRad(100) * std::sin(t * 1.3);
    cam.headPitch = degToRad(-20);
    Odometry measured = truthStep;
    measured.delta.x() *= 1 + 0.1 * g(rng);
    measured.delta.z() += 0.002 * g(rng);
    loc.predict(measured, 0.02);
    if (cycle % 3 != 0) continue;
    const auto frame = toSightings(vision.see(cam), cam);
    loc.update(frame.landmarks, frame.lines, field);
    naive.update(frame.landmarks, field);
    if (cycle < 100) continue;  // after the first two seconds
    out.ekfPos.push_back((loc.pose().position - cam.pose.position).norm());
    out.ekfHeading.push_back(std::abs(radToDeg(normalizeAngle(loc.pose().heading - cam.pose.heading))));
    if (naive.estimate()) {
      out.naivePos.push_back((naive.estimate()->pose.position - cam.pose.position).norm());
      out.naiveHeading.push_back(
          std::abs(radToDeg(normalizeAngle(naive.estimate()->pose.heading - cam.pose.heading))));
    }
  }
  return out;
}

TEST(SelfLocalizer, TracksAWalkingRobotUnderRestrictedVision) {
  const CourseResult r = runCourse(true, 11);
  std::printf("EKF: position median %.3f m, p95 %.3f m, heading median %.2f deg\n", median(r.ekfPos),
              percentile(r.ekfPos, 0.95), median(r.ekfHeading));
  std::printf("naive: position median %.3f m, p95 %.3f m, heading median %.2f deg\n", median(r.naivePos),
              percentile(r.naivePos, 0.95), median(r.naiveHeading));
  EXPECT_LT(median(r.ekfPos), 0.10);
  EXPECT_LT(percentile(r.ekfPos, 0.95), 0.30);
  EXPECT_LT(median(r.ekfHeading), 3.0);
  // The naive localizer holds stale fixes while the robot walks: the filter must beat it.
  ASSERT_FALSE(r.naivePos.empty());
  EXPECT_LT(median(r.ekfPos), median(r.naivePos));
}

TEST(SelfLocalizer, FieldLinesHelpWhenFewLandmarksAreInView) {
  const CourseResult with = runCourse(true, 5), without = runCourse(false, 5);
  std::printf(
      "with lines: p95 %.3f m, heading median %.2f deg; without: p95 %.3f m, heading median %.2f deg\n",
      percentile(with.ekfPos, 0.95), median(with.ekfHeading), percentile(without.ekfPos, 0.95),
      median(without.ekfHeading));
  EXPECT_LE(percentile(with.ekfPos, 0.95), percentile(without.ekfPos, 0.95) * 1.05);
  EXPECT_LT(median(with.ekfHeading), 3.0);
}

TEST(SelfLocalizer, RecoversFromKidnapping) {
  const Field field;
  test::SyntheticVision vision(field, 9);
  SelfLocalizer loc;
  test::TrueCamera cam{{{-6, 4}, 0}};
  loc.reset(cam.pose, Eigen::Matrix3d::Identity() * 1e-3);
  for (int frame = 0; frame < 30; ++frame) {
    cam.headYaw = degToRad(60) * std::sin(frame * 0.3);
    const auto f = toSightings(vision.see(cam), cam);
    loc.update(f.landmarks, f.lines, field);
  }
  ASSERT_LT((loc.pose().position - cam.pose.position).norm(), 0.1);

  // Carried elsewhere without being told.
  cam.pose = {{5, -3}, degToRad(-120)};
  int framesToRecover = -1;
  for (int frame = 0; frame < 100; ++frame) {  // 100 frames = 6 s
    cam.headYaw = degToRad(110) * std::sin(frame * 0.25);
    const auto f = toSightings(vision.see(cam), cam);
    loc.update(f.landmarks, f.lines, field);
    if ((loc.pose().position - cam.pose.position).norm() < 0.15 &&
        std::abs(normalizeAngle(loc.pose().heading - cam.pose.heading)) < degToRad(3)) {
      framesToRecover = frame;
      break;
    }
  }
  ASSERT_GE(framesToRecover, 0) << "never recovered";
  std::printf("recovered after %d vision frames\n", framesToRecover);
  EXPECT_LE(framesToRecover, 50);  // within 3 s
}

TEST(SelfLocalizer, GatesAnOutlierLandmark) {
  const Field field;
  SelfLocalizer loc;
  const Pose2 truth{{0, 0}, 0};
  loc.reset(truth, Eigen::Matrix3d::Identity() * 1e-3);
  // F1R reported 3 m too far: rejected, the estimate stays.
  const Eigen::Vector2d local = truth.toLocal(field.landmark(Landmark::kF1R).head<2>());
  const Eigen::Vector2d far = local * (local.norm() + 3) / local.norm();
  const auto r = loc.update({{Landmark::kF1R, {far.x(), far.y(), -0.385}}}, {}, field);
  EXPECT_EQ(r.landmarksRejected, 1);
  EXPECT_EQ(r.landmarksAccepted, 0);
  EXPECT_LT(loc.pose().position.norm(), 1e-9);
  EXPECT_EQ(loc.disagreementFrames(), 1);
}

}  // namespace
}  // namespace roost::world
