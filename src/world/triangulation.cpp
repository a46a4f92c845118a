#include "roost/world/triangulation.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "roost/world/angles.hpp"

namespace roost::world {

std::optional<PoseEstimate> triangulate(const std::vector<LandmarkSighting>& sightings, const Field& field,
                                        const MeasurementNoise& noise) {
  constexpr int kMax = 8;
  Eigen::Vector2d local[kMax], known[kMax];
  int n = 0;
  unsigned seen = 0;
  for (const auto& s : sightings) {
    const unsigned bit = 1u << static_cast<unsigned>(s.id);
    if ((seen & bit) || n == kMax) continue;  // a landmark reported twice counts once
    seen |= bit;
    local[n] = s.ego.head<2>();
    known[n] = field.landmark(s.id).head<2>();
    ++n;
  }
  if (n < 2) return std::nullopt;

  // Closed form: the rotation that best maps the centred seen points onto the centred known points.
  Eigen::Vector2d localMean = Eigen::Vector2d::Zero(), knownMean = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    localMean += local[i];
    knownMean += known[i];
  }
  localMean /= n;
  knownMean /= n;
  double dot = 0, cross = 0, spread = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = local[i] - localMean, b = known[i] - knownMean;
    dot += a.dot(b);
    cross += a.x() * b.y() - a.y() * b.x();
    spread += b.squaredNorm();
  }
  if (spread < 0.25) return std::nullopt;
  Pose2 pose;
  pose.heading = std::atan2(cross, dot);
  pose.position = knownMean - Pose2{Eigen::Vector2d::Zero(), pose.heading}.toField(localMean);

  // Gauss-Newton on range and bearing, weighted by the measurement noise.
  Eigen::Matrix3d info = Eigen::Matrix3d::Identity();
  for (int iteration = 0; iteration < 3; ++iteration) {
    info.setZero();
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d d = known[i] - pose.position;
      const double q = std::max(d.squaredNorm(), 1e-6), r = std::sqrt(q);
      const double range = local[i].norm();
      const double sr = noise.rangeSigma(range), sb = noise.bearingSigma(range);
      const Eigen::Vector2d residual(range - r, normalizeAngle(std::atan2(local[i].y(), local[i].x()) -
                                                               (std::atan2(d.y(), d.x()) - pose.heading)));
      Eigen::Matrix<double, 2, 3> h;
      h << -d.x() / r, -d.y() / r, 0, d.y() / q, -d.x() / q, -1;
      const Eigen::Vector2d w(1 / (sr * sr), 1 / (sb * sb));
      info += h.transpose() * w.asDiagonal() * h;
      gradient += h.transpose() * w.asDiagonal() * residual;
    }
    const Eigen::Vector3d step = info.ldlt().solve(gradient);
    if (!step.allFinite()) return std::nullopt;
    pose.position += step.head<2>();
    pose.heading = normalizeAngle(pose.heading + step.z());
    if (step.norm() < 1e-6) break;
  }
  PoseEstimate out;
  out.pose = pose;
  out.covariance = info.inverse();
  out.landmarks = n;
  if (!out.covariance.allFinite() || out.covariance.diagonal().minCoeff() <= 0) return std::nullopt;
  return out;
}

}  // namespace roost::world
