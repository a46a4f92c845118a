#pragma once
// A small stand-in for rcssserver3d's restricted vision (PROTOCOL.md): the camera at the head centre, field
// of view +-60 deg both ways, nothing closer than 0.1 m, distance noise N(0, 0.0965) * d / 100, angle noise
// sigma 0.1480 / 0.1225 deg, a fixed camera calibration offset of +-5 mm per axis, two printed decimals.

#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "roost/protocol/perception.hpp"
#include "roost/robot/joints.hpp"
#include "roost/world/angles.hpp"
#include "roost/world/camera_pose.hpp"
#include "roost/world/field.hpp"
#include "roost/world/pose2.hpp"

namespace roost::world::test {

struct TrueCamera {
  Pose2 pose;  // torso ground point and heading, own frame
  double torsoHeight = 0.385;
  Eigen::Matrix3d tilt = Eigen::Matrix3d::Identity();  // torso frame -> level frame
  double headYaw = 0, headPitch = 0;
};

struct TruePlayer {
  std::string team;
  int id = 0;
  Eigen::Vector2d position;
  double headHeight = 0.54;
};

class SyntheticVision {
 public:
  SyntheticVision(const Field& field, unsigned seed, bool noise = true)
      : field_(field), rng_(seed), noise_(noise) {
    std::uniform_real_distribution<double> u(-0.005, 0.005);
    if (noise_) calibration_ = {u(rng_), u(rng_), u(rng_)};
  }

  // The polar reading of a point (own frame, 3-D), or nullopt if out of view.
  std::optional<protocol::Polar> observe(const TrueCamera& cam, const Eigen::Vector3d& point) {
    const Eigen::Vector2d local = cam.pose.toLocal(point.head<2>());
    const Eigen::Vector3d ego(local.x(), local.y(), point.z() - cam.torsoHeight);
    const CameraPose camera = cameraPose(cam.tilt, cam.headYaw, cam.headPitch);
    const Eigen::Vector3d inCamera = camera.cameraToEgo.inverse() * ego + calibration_;
    protocol::Polar p = cameraToPolar(inCamera);
    if (p.distance < 0.1 || std::abs(p.horizontalDeg) > 60 || std::abs(p.verticalDeg) > 60)
      return std::nullopt;
    if (noise_) {
      p.distance += p.distance * gauss(0.0965) / 100;
      p.horizontalDeg += gauss(0.1480);
      p.verticalDeg += gauss(0.1225);
    }
    p.distance = round2(p.distance);
    p.horizontalDeg = round2(p.horizontalDeg);
    p.verticalDeg = round2(p.verticalDeg);
    return p;
  }

  protocol::Vision see(const TrueCamera& cam, const std::optional<Eigen::Vector3d>& ball = std::nullopt,
                       const std::vector<TruePlayer>& players = {}, bool withLines = true) {
    protocol::Vision v;
    for (int i = 0; i < 8; ++i) {
      const auto id = static_cast<protocol::Landmark>(i);
      if (auto p = observe(cam, field_.landmark(id))) v.landmarks.push_back({id, *p});
    }
    if (ball) v.ball = observe(cam, *ball);
    if (withLines) {
      for (const auto& l : field_.lines())
        addLine(cam, l, v);
      for (const auto& l : field_.centreCircle())
        addLine(cam, l, v);
    }
    for (const auto& tp : players) {
      protocol::SeenPlayer sp;
      sp.team = tp.team;
      sp.id = tp.id;
      const Eigen::Vector3d h(tp.position.x(), tp.position.y(), tp.headHeight);
      if (auto p = observe(cam, h)) sp.parts.push_back({protocol::PlayerPart::kHead, *p});
      for (double side : {-0.06, 0.06}) {
        const Eigen::Vector3d foot(tp.position.x() + side, tp.position.y(), 0.02);
        if (auto p = observe(cam, foot)) {
          sp.parts.push_back({side < 0 ? protocol::PlayerPart::kRFoot : protocol::PlayerPart::kLFoot, *p});
        }
      }
      if (!sp.parts.empty()) v.players.push_back(sp);
    }
    return v;
  }

 private:
  void addLine(const TrueCamera& cam, const FieldLine& line, protocol::Vision& v) {
    std::optional<protocol::Polar> first, last;
    constexpr int kSteps = 120;
    for (int i = 0; i <= kSteps; ++i) {
      const Eigen::Vector2d q = line.a + (line.b - line.a) * (double(i) / kSteps);
      const Eigen::Vector3d point(q.x(), q.y(), 0);
      if (!visible(cam, point)) continue;
      auto p = observe(cam, point);
      if (!p) continue;
      if (!first) first = p;
      last = p;
    }
    if (first && last) v.lines.push_back({*first, *last});
  }

  bool visible(const TrueCamera& cam, const Eigen::Vector3d& point) const {
    const Eigen::Vector2d local = cam.pose.toLocal(point.head<2>());
    const Eigen::Vector3d ego(local.x(), local.y(), point.z() - cam.torsoHeight);
    const CameraPose camera = cameraPose(cam.tilt, cam.headYaw, cam.headPitch);
    const protocol::Polar p = cameraToPolar(camera.cameraToEgo.inverse() * ego + calibration_);
    return p.distance >= 0.1 && std::abs(p.horizontalDeg) <= 60 && std::abs(p.verticalDeg) <= 60;
  }

  double gauss(double sigma) { return std::normal_distribution<double>(0, sigma)(rng_); }
  static double round2(double x) { return std::round(x * 100) / 100; }

  Field field_;
  std::mt19937 rng_;
  bool noise_;
  Eigen::Vector3d calibration_ = Eigen::Vector3d::Zero();
};

// One server message for a standing robot: time, gyro, accelerometer, head joints, feet, and the See given
// (every third cycle in the tests).
inline protocol::Perception standingPerception(double t, const TrueCamera& cam,
                                               std::optional<protocol::Vision> vision) {
  protocol::Perception p;
  p.time = t;
  protocol::GameState gs;
  gs.gameTime = t;
  gs.playMode = protocol::PlayMode::kPlayOn;
  p.gameState = gs;
  p.gyroDegPerSec = Eigen::Vector3d::Zero();
  p.acceleration = Eigen::Vector3d(0, 0, 9.81);
  p.jointAnglesDeg[robot::index(robot::JointId::kHead1)] = radToDeg(cam.headYaw);
  p.jointAnglesDeg[robot::index(robot::JointId::kHead2)] = radToDeg(cam.headPitch);
  for (std::size_t i = 2; i < robot::kHingeCount; ++i)
    p.jointAnglesDeg[i] = 0.0;
  p.forces.push_back({"lf", {0, 0, 0}, {0, 0, 22}});
  p.forces.push_back({"rf", {0, 0, 0}, {0, 0, 23}});
  p.vision = std::move(vision);
  return p;
}

}  // namespace roost::world::test
