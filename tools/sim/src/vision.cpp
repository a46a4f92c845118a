#include "roost/sim/vision.hpp"

#include <algorithm>
#include <cmath>

#include "roost/robot/joints.hpp"
#include "roost/sim/field.hpp"

namespace roost::sim {

protocol::Polar toPolar(const Eigen::Vector3d& p) {
  protocol::Polar polar;
  polar.distance = p.norm();
  double h = robot::radToDeg(std::atan2(p.y(), p.x())) - 90.0;
  if (h <= -180) h += 360;
  polar.horizontalDeg = h;
  polar.verticalDeg = polar.distance > 0
                          ? 90.0 - robot::radToDeg(std::acos(std::clamp(p.z() / polar.distance, -1.0, 1.0)))
                          : 0.0;
  return polar;
}

bool inView(const protocol::Polar& polar, const VisionParams& params) {
  return polar.distance >= params.minDistance && std::abs(polar.horizontalDeg) <= params.halfFovDeg &&
         std::abs(polar.verticalDeg) <= params.halfFovDeg;
}

namespace {

// The four planes of the view (all through the camera centre): inside where n . p >= 0 for every one.
struct ViewPlanes {
  explicit ViewPlanes(const VisionParams& params) {
    const double c = std::cos(robot::degToRad(params.halfFovDeg));
    const double s = std::sin(robot::degToRad(params.halfFovDeg));
    normals[0] = Eigen::Vector3d(c, s, 0);
    normals[1] = Eigen::Vector3d(-c, s, 0);
    normals[2] = Eigen::Vector3d(0, s, -c);
    normals[3] = Eigen::Vector3d(0, s, c);
  }
  Eigen::Vector3d normals[4];
};

std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> clip(const Eigen::Vector3d& a,
                                                                const Eigen::Vector3d& b,
                                                                const ViewPlanes& planes) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector3d d = b - a;
  for (const Eigen::Vector3d& n : planes.normals) {
    const double fa = n.dot(a);
    const double fd = n.dot(d);
    if (std::abs(fd) < 1e-15) {
      if (fa < 0) return std::nullopt;
      continue;
    }
    const double t = -fa / fd;
    if (fd > 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 >= t1) return std::nullopt;
  }
  return std::make_pair(Eigen::Vector3d(a + t0 * d), Eigen::Vector3d(a + t1 * d));
}

}  // namespace

std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> clipToView(const Eigen::Vector3d& a,
                                                                      const Eigen::Vector3d& b,
                                                                      const VisionParams& params) {
  return clip(a, b, ViewPlanes(params));
}

protocol::Polar addNoise(const protocol::Polar& polar, Rng& rng, const VisionParams& params) {
  protocol::Polar noisy = polar;
  noisy.distance += polar.distance / 100.0 * rng.normal(0, params.distanceSigma);
  noisy.horizontalDeg += rng.normal(0, params.horizontalSigmaDeg);
  noisy.verticalDeg += rng.normal(0, params.verticalSigmaDeg);
  return noisy;
}

protocol::Vision see(const Eigen::Isometry3d& camera, const Eigen::Vector3d& cameraError,
                     const VisibleWorld& world, const VisionParams& params, Rng& rng) {
  const Eigen::Isometry3d toCamera = camera.inverse();
  const auto local = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return toCamera * p + cameraError; };
  const auto noisy = [&](const protocol::Polar& p) { return params.noise ? addNoise(p, rng, params) : p; };
  // A point behind the camera (y < 0) has a horizontal angle beyond +-90 deg, so with a field of view
  // narrower than that it is out of view without its polar coordinates (most of the field, for most
  // robots: this skips their atan2 and acos). Nothing else changes, the noise included.
  const bool skipBehind = params.halfFovDeg < 90;
  const auto inViewAt = [&](const Eigen::Vector3d& p, protocol::Polar& polar) {
    if (skipBehind && p.y() < 0) return false;
    polar = toPolar(p);
    return inView(polar, params);
  };

  protocol::Vision v;
  protocol::Polar polar;
  for (const field::LandmarkSpec& l : field::landmarks()) {
    if (inViewAt(local(l.position), polar)) v.landmarks.push_back({l.id, noisy(polar)});
  }
  if (inViewAt(local(world.ball), polar)) v.ball = noisy(polar);

  for (const VisibleRobot& r : world.robots) {
    protocol::SeenPlayer seen;
    for (const auto& [part, position] : r.parts) {
      if (r.self && part == protocol::PlayerPart::kHead) continue;
      if (inViewAt(local(position), polar)) seen.parts.push_back({part, noisy(polar)});
    }
    if (seen.parts.empty()) continue;
    seen.team = r.team;
    seen.id = r.unum;
    v.players.push_back(std::move(seen));
  }

  const ViewPlanes planes(params);
  for (const field::LineSpec& line : field::lines()) {
    const auto clipped = clip(local(line.a), local(line.b), planes);
    if (!clipped) continue;
    const protocol::Polar begin = toPolar(clipped->first), end = toPolar(clipped->second);
    if (begin.distance < params.minDistance && end.distance < params.minDistance) continue;
    v.lines.push_back({noisy(begin), noisy(end)});
  }
  return v;
}

}  // namespace roost::sim
