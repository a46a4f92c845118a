#include "roost/world/self_localizer.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "roost/world/angles.hpp"

namespace roost::world {

namespace {

constexpr double kGrossMetres = 1.5;  // a disagreeing triangulation this far off counts double

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

// d(R(theta) e)/d theta
Eigen::Vector2d rotationDerivative(double a, const Eigen::Vector2d& e) {
  const double c = std::cos(a), s = std::sin(a);
  return {-s * e.x() - c * e.y(), c * e.x() - s * e.y()};
}

}  // namespace

void SelfLocalizer::reset(const Pose2& pose, const Eigen::Matrix3d& covariance) {
  pose_ = pose;
  pose_.heading = normalizeAngle(pose_.heading);
  cov_ = covariance;
  initialized_ = true;
  disagreement_ = 0;
}

void SelfLocalizer::forget() {
  initialized_ = false;
  disagreement_ = 0;
  cov_ = Eigen::Matrix3d::Identity() * 100;
}

void SelfLocalizer::inflate(const Eigen::Matrix3d& extra) {
  cov_ += extra;
}

void SelfLocalizer::predict(const Odometry& odometry, double dt) {
  const Eigen::Vector3d& d = odometry.delta;
  const double c = std::cos(pose_.heading), s = std::sin(pose_.heading);
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -s * d.x() - c * d.y();
  f(1, 2) = c * d.x() - s * d.y();
  Eigen::Matrix3d g = Eigen::Matrix3d::Identity();
  g.topLeftCorner<2, 2>() = rotation(pose_.heading);

  Eigen::Matrix3d q = odometry.covariance;
  if (q.isZero()) {
    const double trans = params_.odometryTransRel * d.head<2>().norm();
    const double rot =
        params_.odometryRotRel * std::abs(d.z()) + 0.2 * params_.odometryRotRel * d.head<2>().norm();
    q.diagonal() << trans * trans, trans * trans, rot * rot;
  }
  pose_.position += g.topLeftCorner<2, 2>() * d.head<2>();
  pose_.heading = normalizeAngle(pose_.heading + d.z());
  cov_ = f * cov_ * f.transpose() + g * q * g.transpose();
  const double wp = params_.walkPositionPerSec, wh = params_.walkHeadingPerSec;
  cov_.diagonal() += Eigen::Vector3d(wp * wp, wp * wp, wh * wh) * std::max(dt, 0.0);
}

bool SelfLocalizer::updateLandmark(const Eigen::Vector3d& known, const Eigen::Vector2d& local) {
  const Eigen::Vector2d d = known.head<2>() - pose_.position;
  const double q = std::max(d.squaredNorm(), 1e-6), r = std::sqrt(q);
  const double range = local.norm();
  const Eigen::Vector2d residual(range - r, normalizeAngle(std::atan2(local.y(), local.x()) -
                                                           (std::atan2(d.y(), d.x()) - pose_.heading)));
  Eigen::Matrix<double, 2, 3> h;
  h << -d.x() / r, -d.y() / r, 0, d.y() / q, -d.x() / q, -1;
  const double sr = noiseScale_ * params_.noise.rangeSigma(range);
  const double sb = noiseScale_ * params_.noise.bearingSigma(range);
  Eigen::Matrix2d s = h * cov_ * h.transpose();
  s(0, 0) += sr * sr;
  s(1, 1) += sb * sb;
  const Eigen::Matrix2d sInv = s.inverse();
  if (residual.dot(sInv * residual) > params_.landmarkGate) return false;
  const Eigen::Matrix<double, 3, 2> k = cov_ * h.transpose() * sInv;
  const Eigen::Vector3d step = k * residual;
  pose_.position += step.head<2>();
  pose_.heading = normalizeAngle(pose_.heading + step.z());
  // Joseph form keeps the covariance symmetric and positive.
  const Eigen::Matrix3d ikh = Eigen::Matrix3d::Identity() - k * h;
  Eigen::Matrix2d rm = Eigen::Matrix2d::Zero();
  rm.diagonal() << sr * sr, sb * sb;
  cov_ = ikh * cov_ * ikh.transpose() + k * rm * k.transpose();
  return true;
}

bool SelfLocalizer::scalarUpdate(double residual, const Eigen::RowVector3d& h, double variance, double gate) {
  const double s = (h * cov_ * h.transpose())(0, 0) + variance;
  if (residual * residual / s > gate) return false;
  const Eigen::Vector3d k = cov_ * h.transpose() / s;
  pose_.position += k.head<2>() * residual;
  pose_.heading = normalizeAngle(pose_.heading + k.z() * residual);
  const Eigen::Matrix3d ikh = Eigen::Matrix3d::Identity() - k * h;
  cov_ = ikh * cov_ * ikh.transpose() + k * variance * k.transpose();
  return true;
}

int SelfLocalizer::updateLine(const LineSighting& line, const Field& field) {
  const Eigen::Vector2d seen = line.end - line.begin;
  if (seen.norm() < params_.minLineLength) return 0;
  const Eigen::Matrix2d rot = rotation(pose_.heading);
  const Eigen::Vector2d w1 = pose_.position + rot * line.begin, w2 = pose_.position + rot * line.end;
  const Eigen::Vector2d seenDir = (w2 - w1).normalized();
  if (lineAngleGateDeg_ != params_.lineAngleGateDeg) {
    lineAngleGateDeg_ = params_.lineAngleGateDeg;
    lineAngleGateSin_ = std::sin(degToRad(lineAngleGateDeg_));
  }
  const double angleGate = lineAngleGateSin_;

  const FieldLine* best = nullptr;
  double bestScore = std::numeric_limits<double>::infinity(), secondScore = bestScore;
  for (const FieldLine& fl : field.lines()) {
    const Eigen::Vector2d dir = (fl.b - fl.a).normalized();
    if (std::abs(dir.x() * seenDir.y() - dir.y() * seenDir.x()) > angleGate) continue;
    const Eigen::Vector2d n(-dir.y(), dir.x());
    const double length = (fl.b - fl.a).norm(), margin = 1.0;
    const double t1 = (w1 - fl.a).dot(dir), t2 = (w2 - fl.a).dot(dir);
    if (std::max(t1, t2) < -margin || std::min(t1, t2) > length + margin) continue;
    const double h1 = (w1 - fl.a).dot(n), h2 = (w2 - fl.a).dot(n);
    const double score = h1 * h1 + h2 * h2;
    if (score < bestScore) {
      secondScore = bestScore;
      bestScore = score;
      best = &fl;
    } else if (score < secondScore) {
      secondScore = score;
    }
  }
  if (!best || secondScore < params_.lineAmbiguityRatio * bestScore + 0.05) return 0;

  const Eigen::Vector2d dir = (best->b - best->a).normalized();
  const Eigen::Vector2d n(-dir.y(), dir.x());
  int accepted = 0;
  for (const Eigen::Vector2d* e : {&line.begin, &line.end}) {
    const Eigen::Vector2d w = pose_.toField(*e);
    const double residual = -(w - best->a).dot(n);  // the measurement is "on the line": 0
    Eigen::RowVector3d h;
    h << n.x(), n.y(), n.dot(rotationDerivative(pose_.heading, *e));
    const double sigma = noiseScale_ * (params_.lineSigma + params_.lineRelSigma * e->norm());
    accepted += scalarUpdate(residual, h, sigma * sigma, params_.lineGate) ? 1 : 0;
  }
  return accepted > 0 ? 1 : 0;
}

SelfLocalizer::VisionResult SelfLocalizer::update(const std::vector<LandmarkSighting>& landmarks,
                                                  const std::vector<LineSighting>& lines, const Field& field,
                                                  double noiseScale) {
  VisionResult result;
  noiseScale_ = std::isfinite(noiseScale) && noiseScale > 0 ? noiseScale : 1.0;
  triangulation_ = triangulate(landmarks, field, params_.noise);
  if (triangulation_ && noiseScale_ != 1.0) triangulation_->covariance *= noiseScale_ * noiseScale_;

  if (!initialized_) {
    if (triangulation_) {
      reset(triangulation_->pose, triangulation_->covariance);
      result.reinitialized = true;
    }
    return result;  // the triangulation used every landmark already
  }

  bool disagrees = false, grossly = false;
  if (triangulation_) {
    Eigen::Vector3d diff;
    diff << triangulation_->pose.position - pose_.position,
        normalizeAngle(triangulation_->pose.heading - pose_.heading);
    const Eigen::Matrix3d s = cov_ + triangulation_->covariance;
    disagrees = diff.dot(s.ldlt().solve(diff)) > params_.kidnapMahalanobis;
    // Metres away and itself sure: counts double, so that a robot that sees landmarks only now and then
    // (lying, after a referee moved it) restarts after two such frames instead of four.
    const double sure = std::sqrt(triangulation_->covariance.topLeftCorner<2, 2>().trace());
    grossly = disagrees && diff.head<2>().norm() > kGrossMetres && sure < kGrossMetres / 4;
  }

  for (const auto& l : landmarks) {
    if (updateLandmark(field.landmark(l.id), l.ego.head<2>())) {
      ++result.landmarksAccepted;
    } else {
      ++result.landmarksRejected;
    }
  }
  if (result.landmarksRejected > 0 && result.landmarksAccepted == 0) disagrees = true;

  if (disagrees) {
    disagreement_ += grossly ? 2 : 1;
  } else if (result.landmarksAccepted > 0) {
    disagreement_ = 0;
  }
  if (disagreement_ >= params_.kidnapFrames) {
    if (triangulation_) {
      reset(triangulation_->pose, triangulation_->covariance);
      result.reinitialized = true;
    } else {
      // No way to restart yet: open the gates so that what is seen can pull the estimate.
      inflate(Eigen::Vector3d(1.0, 1.0, 0.1).asDiagonal());
      disagreement_ = 0;
    }
    return result;
  }

  for (const auto& line : lines)
    result.linesAccepted += updateLine(line, field);
  return result;
}

void SelfLocalizer::updatePosition(const Eigen::Vector2d& position, const Eigen::Matrix2d& covariance) {
  Eigen::Matrix<double, 2, 3> h = Eigen::Matrix<double, 2, 3>::Zero();
  h(0, 0) = h(1, 1) = 1;
  const Eigen::Matrix2d s = h * cov_ * h.transpose() + covariance;
  const Eigen::Matrix<double, 3, 2> k = cov_ * h.transpose() * s.inverse();
  const Eigen::Vector3d step = k * (position - pose_.position);
  pose_.position += step.head<2>();
  pose_.heading = normalizeAngle(pose_.heading + step.z());
  const Eigen::Matrix3d ikh = Eigen::Matrix3d::Identity() - k * h;
  cov_ = ikh * cov_ * ikh.transpose() + k * covariance * k.transpose();
}

}  // namespace roost::world
