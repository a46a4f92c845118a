#include "roost/sim/vision.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "roost/robot/joints.hpp"
#include "roost/sim/field.hpp"
#include "roost/sim/simulation.hpp"

namespace roost::sim {
namespace {

using Eigen::Vector3d;

TEST(VisionGeometry, PolarCoordinatesInTheCameraFrame) {
  protocol::Polar p = toPolar({0, 5, 0});
  EXPECT_NEAR(p.distance, 5, 1e-12);
  EXPECT_NEAR(p.horizontalDeg, 0, 1e-12);
  EXPECT_NEAR(p.verticalDeg, 0, 1e-12);
  p = toPolar({-3, 3, 0});  // ahead and to the left
  EXPECT_NEAR(p.horizontalDeg, 45, 1e-12);
  p = toPolar({3, 3, 0});
  EXPECT_NEAR(p.horizontalDeg, -45, 1e-12);
  p = toPolar({0, 1, 1});
  EXPECT_NEAR(p.verticalDeg, 45, 1e-12);
  EXPECT_NEAR(p.distance, std::sqrt(2.0), 1e-12);
  p = toPolar({0, -2, 0});  // straight behind
  EXPECT_NEAR(std::abs(p.horizontalDeg), 180, 1e-12);
  p = toPolar({1, 0, -1});
  EXPECT_NEAR(p.horizontalDeg, -90, 1e-12);
  EXPECT_NEAR(p.verticalDeg, -45, 1e-12);
}

TEST(VisionGeometry, FieldOfView) {
  const VisionParams params;
  EXPECT_TRUE(inView(toPolar({0, 5, 0}), params));
  EXPECT_TRUE(inView(toPolar({-5 * std::tan(robot::degToRad(59)), 5, 0}), params));
  EXPECT_FALSE(inView(toPolar({-5 * std::tan(robot::degToRad(61)), 5, 0}), params));
  EXPECT_FALSE(inView(toPolar({0, 1, 2}), params));     // 63 degrees up
  EXPECT_FALSE(inView(toPolar({0, -5, 0}), params));    // behind
  EXPECT_FALSE(inView(toPolar({0, 0.05, 0}), params));  // too close
}

TEST(VisionGeometry, LinesAreClippedToTheView) {
  const VisionParams params;
  // A line across the view 4 m ahead, 1 m below, from far right to far left.
  const auto clipped = clipToView({20, 4, -1}, {-20, 4, -1}, params);
  ASSERT_TRUE(clipped);
  EXPECT_NEAR(toPolar(clipped->first).horizontalDeg, -60, 1e-9);
  EXPECT_NEAR(toPolar(clipped->second).horizontalDeg, 60, 1e-9);
  // Entirely behind: nothing.
  EXPECT_FALSE(clipToView({-1, -3, 0}, {1, -3, 0}, params));
  // Inside: unchanged.
  const auto inside = clipToView({-1, 4, -1}, {1, 5, -1}, params);
  ASSERT_TRUE(inside);
  EXPECT_TRUE(inside->first.isApprox(Vector3d(-1, 4, -1)));
  EXPECT_TRUE(inside->second.isApprox(Vector3d(1, 5, -1)));
  // Starting behind the camera, ending in front: clipped at the edge of the view.
  const auto half = clipToView({0, -5, -1}, {0, 5, -1}, params);
  ASSERT_TRUE(half);
  EXPECT_NEAR(toPolar(half->first).verticalDeg, -60, 1e-9);
}

TEST(VisionGeometry, NoiseHasTheRcssserver3dSigmas) {
  const VisionParams params;
  Rng rng(99);
  const protocol::Polar truth{10, 20, -5};
  const int n = 20000;
  double sd = 0, sh = 0, sv = 0, md = 0, mh = 0;
  for (int i = 0; i < n; ++i) {
    const protocol::Polar p = addNoise(truth, rng, params);
    md += p.distance - 10;
    mh += p.horizontalDeg - 20;
    sd += std::pow(p.distance - 10, 2);
    sh += std::pow(p.horizontalDeg - 20, 2);
    sv += std::pow(p.verticalDeg + 5, 2);
  }
  EXPECT_NEAR(md / n, 0, 0.0005);
  EXPECT_NEAR(mh / n, 0, 0.005);
  EXPECT_NEAR(std::sqrt(sd / n), 0.0965 * 10 / 100, 0.0965 * 10 / 100 * 0.05);
  EXPECT_NEAR(std::sqrt(sh / n), 0.1480, 0.1480 * 0.05);
  EXPECT_NEAR(std::sqrt(sv / n), 0.1225, 0.1225 * 0.05);
}

TEST(VisionGeometry, SeeReportsLandmarksInViewOnly) {
  // Camera at (-5, 0, 0.5) looking along +x (its forward y axis mapped to field +x).
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.linear() = Eigen::AngleAxisd(-robot::kPi / 2, Vector3d::UnitZ()).toRotationMatrix();
  camera.translation() = Vector3d(-5, 0, 0.5);
  VisibleWorld world;
  world.ball = Vector3d(-3, 1, 0.042);
  VisionParams params;
  params.noise = false;
  Rng rng(1);
  const protocol::Vision v = see(camera, Vector3d::Zero(), world, params, rng);
  // G1R at (15, 1.05, 0.8): 20 m ahead, 1.05 m left, 0.3 m up.
  bool g1r = false;
  for (const auto& l : v.landmarks) {
    EXPECT_NE(l.id, protocol::Landmark::kF1L);  // behind
    EXPECT_NE(l.id, protocol::Landmark::kG1L);
    if (l.id == protocol::Landmark::kG1R) {
      g1r = true;
      const Vector3d rel(20, 1.05, 0.3);
      EXPECT_NEAR(l.pos.distance, rel.norm(), 1e-9);
      EXPECT_NEAR(l.pos.horizontalDeg, robot::radToDeg(std::atan2(1.05, 20)), 1e-9);
      EXPECT_NEAR(l.pos.verticalDeg, robot::radToDeg(std::asin(0.3 / rel.norm())), 1e-9);
    }
  }
  EXPECT_TRUE(g1r);
  EXPECT_EQ(v.landmarks.size(), 4u);  // the four on the right side
  ASSERT_TRUE(v.ball);
  EXPECT_NEAR(v.ball->horizontalDeg, robot::radToDeg(std::atan2(1, 2)), 1e-9);
  EXPECT_FALSE(v.lines.empty());
  for (const auto& line : v.lines) {
    EXPECT_LE(std::abs(line.begin.horizontalDeg), 60 + 1e-9);
    EXPECT_LE(std::abs(line.end.horizontalDeg), 60 + 1e-9);
  }
}

TEST(VisionInSimulation, SeeEveryThirdCycleWithOtherRobots) {
  SimConfig config;
  config.beamNoise = false;
  config.visionNoise = false;
  config.groundTruthVision = true;
  Simulation sim(config);
  const AgentId a = sim.addAgent(0);
  const AgentId b = sim.addAgent(0);
  sim.setTeam(a, 1, protocol::Side::kLeft, "A");
  sim.setTeam(b, 2, protocol::Side::kRight, "B");
  sim.beam(a, -5, 0, 0);
  sim.beam(b, -12, 0, 0);  // right team: at (12, 0), facing -x
  int seen = 0;
  for (int c = 0; c < 6; ++c) {
    const protocol::Perception p = sim.perceive(a);
    if (sim.cycle() % 3 == 0) {
      ASSERT_TRUE(p.vision) << sim.cycle();
      ++seen;
      const auto& v = *p.vision;
      ASSERT_TRUE(v.myPos);
      EXPECT_NEAR(v.myPos->x(), sim.truth(a).torsoPosition.x(), 1e-12);
      EXPECT_NEAR(*v.myOrienDeg, 0, 1e-6);
      bool other = false;
      for (const auto& player : v.players) {
        if (player.team != "B") continue;
        other = true;
        EXPECT_EQ(player.id, 2);
        EXPECT_EQ(player.parts.size(), 5u);
        for (const auto& part : player.parts) {
          if (part.part != protocol::PlayerPart::kHead) continue;
          const Vector3d rel = sim.partPose(a, robot::BodyPartId::kHead).inverse() *
                               sim.partPose(b, robot::BodyPartId::kHead).translation();
          EXPECT_NEAR(part.pos.distance, rel.norm(), 1e-9);
        }
      }
      EXPECT_TRUE(other);
    } else {
      EXPECT_FALSE(p.vision);
    }
    sim.step();
  }
  EXPECT_EQ(seen, 2);
}

}  // namespace
}  // namespace roost::sim
