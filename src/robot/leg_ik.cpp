#include "roost/robot/leg_ik.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace roost::robot {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// Rotation errors are weighted as metres per radian, so a 1 mm and a 0.5 deg error weigh about the same.
constexpr double kRotationWeight = 0.1;
constexpr int kMaxIterations = 60;

Isometry3d hinge(const Vector3d& anchor, const Vector3d& axis, double angle) {
  return Eigen::Translation3d(anchor) * Eigen::AngleAxisd(angle, axis) * Eigen::Translation3d(-anchor);
}

Vector3d rotationError(const Eigen::Matrix3d& target, const Eigen::Matrix3d& actual) {
  const Eigen::AngleAxisd aa(target * actual.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace

std::array<JointId, 6> LegIk::legJoints(Foot foot) {
  if (foot == Foot::kLeft) {
    return {JointId::kLLeg1, JointId::kLLeg2, JointId::kLLeg3,
            JointId::kLLeg4, JointId::kLLeg5, JointId::kLLeg6};
  }
  return {JointId::kRLeg1, JointId::kRLeg2, JointId::kRLeg3,
          JointId::kRLeg4, JointId::kRLeg5, JointId::kRLeg6};
}

LegAngles LegIk::fromJoints(Foot foot, const JointArray& angles) {
  LegAngles q{};
  const auto ids = legJoints(foot);
  for (std::size_t i = 0; i < 6; ++i)
    q[i] = angles[index(ids[i])];
  return q;
}

void LegIk::toJoints(Foot foot, const LegAngles& leg, JointArray& angles) {
  const auto ids = legJoints(foot);
  for (std::size_t i = 0; i < 6; ++i)
    angles[index(ids[i])] = leg[i];
}

LegIk::LegIk(const BodyModel& model) {
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    Chain& c = chains_[foot == Foot::kLeft ? 0 : 1];
    const auto ids = legJoints(foot);
    for (std::size_t i = 0; i < 6; ++i) {
      const HingeSpec* h = model.hinge(ids[i]);
      c.anchor[i] = h->anchor;
      c.axis[i] = h->axis;
      c.lo[i] = h->minAngle;
      c.hi[i] = h->maxAngle;
    }
    const BodyPartId footPart = foot == Foot::kLeft ? BodyPartId::kLFoot : BodyPartId::kRFoot;
    c.soleAtZero = model.part(footPart).position + Vector3d(0, 0, -model.footHeight() / 2);
  }
}

Isometry3d LegIk::sole(Foot foot, const LegAngles& q) const {
  const Chain& c = chains_[foot == Foot::kLeft ? 0 : 1];
  Isometry3d t = Isometry3d::Identity();
  for (std::size_t i = 0; i < 6; ++i)
    t = t * hinge(c.anchor[i], c.axis[i], q[i]);
  return t * Eigen::Translation3d(c.soleAtZero);
}

LegAngles LegIk::guess(const Chain& c, double hipYawPitch, const Isometry3d& target) const {
  // Hip at the lj1-lj3 anchor, ankle at the lj5 anchor carried along by the foot's orientation.
  const Eigen::Matrix3d& r = target.linear();
  const Vector3d ankle = target.translation() + r * (c.anchor[4] - c.soleAtZero);
  LegAngles q{};
  q[0] = hipYawPitch;
  const Eigen::Matrix3d r1 = Eigen::AngleAxisd(q[0], c.axis[0]).toRotationMatrix();
  const Vector3d v = r1.transpose() * (ankle - c.anchor[0]);
  q[1] = std::atan2(-v.x(), -v.z());
  const double l1 = (c.anchor[3] - c.anchor[0]).norm();
  const double l2 = (c.anchor[4] - c.anchor[3]).norm();
  const double d = std::clamp(v.norm(), 1e-6, l1 + l2);
  const double cosInner = std::clamp((l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2), -1.0, 1.0);
  q[3] = -(kPi - std::acos(cosInner));
  const double forward = std::atan2(v.y(), std::hypot(v.x(), v.z()));
  q[2] = forward + std::asin(std::clamp(l2 * std::sin(-q[3]) / d, -1.0, 1.0));
  const Eigen::Matrix3d upper = r1 * Eigen::AngleAxisd(q[1], c.axis[1]) * Eigen::AngleAxisd(q[2], c.axis[2]) *
                                Eigen::AngleAxisd(q[3], c.axis[3]);
  const Eigen::Matrix3d rest = upper.transpose() * r;  // = Rx(lj5) * Ry(lj6)
  q[5] = std::asin(std::clamp(rest(0, 2), -1.0, 1.0));
  q[4] = std::atan2(rest(2, 1), rest(1, 1));
  for (std::size_t i = 0; i < 6; ++i)
    q[i] = std::clamp(q[i], c.lo[i], c.hi[i]);
  return q;
}

LegIkResult LegIk::refine(const Chain& c, const Isometry3d& target, LegAngles q) const {
  auto forward = [&c](const LegAngles& a, std::array<Isometry3d, 6>* before) {
    Isometry3d t = Isometry3d::Identity();
    for (std::size_t i = 0; i < 6; ++i) {
      if (before) (*before)[i] = t;
      t = t * hinge(c.anchor[i], c.axis[i], a[i]);
    }
    return Isometry3d(t * Eigen::Translation3d(c.soleAtZero));
  };
  auto errorOf = [&target](const Isometry3d& s) {
    Vector6d e;
    e.head<3>() = target.translation() - s.translation();
    e.tail<3>() = kRotationWeight * rotationError(target.linear(), s.linear());
    return e;
  };

  LegIkResult result;
  std::array<Isometry3d, 6> before;
  Isometry3d s = forward(q, &before);
  Vector6d e = errorOf(s);
  double lambda = 1e-4;
  int it = 0;
  for (; it < kMaxIterations; ++it) {
    if (e.head<3>().norm() < kPositionTolerance * 1e-3 &&
        e.tail<3>().norm() < kRotationWeight * kOrientationTolerance * 1e-3) {
      break;
    }
    Matrix6d jac;
    const Vector3d tip = s.translation();
    for (std::size_t i = 0; i < 6; ++i) {
      const Vector3d a = before[i].linear() * c.axis[i];
      const Vector3d p = before[i] * c.anchor[i];
      jac.block<3, 1>(0, static_cast<int>(i)) = a.cross(tip - p);
      jac.block<3, 1>(3, static_cast<int>(i)) = kRotationWeight * a;
    }
    const Matrix6d jtj = jac.transpose() * jac;
    const Vector6d jte = jac.transpose() * e;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      const Vector6d dq = (jtj + lambda * Matrix6d::Identity()).ldlt().solve(jte);
      LegAngles next = q;
      for (std::size_t i = 0; i < 6; ++i)
        next[i] = std::clamp(q[i] + dq[static_cast<int>(i)], c.lo[i], c.hi[i]);
      std::array<Isometry3d, 6> nextBefore;
      const Isometry3d ns = forward(next, &nextBefore);
      const Vector6d ne = errorOf(ns);
      if (ne.squaredNorm() < e.squaredNorm()) {
        q = next;
        s = ns;
        e = ne;
        before = nextBefore;
        lambda = std::max(lambda * 0.3, 1e-9);
        improved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;  // a local minimum, e.g. against a stop: the pose is out of reach from here
  }
  result.angles = q;
  result.iterations = it;
  result.positionError = e.head<3>().norm();
  result.orientationError = e.tail<3>().norm() / kRotationWeight;
  result.reached =
      result.positionError <= kPositionTolerance && result.orientationError <= kOrientationTolerance;
  return result;
}

LegIkResult LegIk::solve(Foot foot, const Isometry3d& target, const LegAngles* seed) const {
  const Chain& c = chains_[foot == Foot::kLeft ? 0 : 1];
  if (!target.matrix().allFinite()) return LegIkResult{};
  LegIkResult best;
  best.positionError = best.orientationError = std::numeric_limits<double>::infinity();
  auto consider = [&](const LegAngles& start) {
    const LegIkResult r = refine(c, target, start);
    const double score = r.positionError + kRotationWeight * r.orientationError;
    if (score < best.positionError + kRotationWeight * best.orientationError) best = r;
    return best.reached;
  };
  if (seed && consider(*seed)) return best;
  // lj1 turns the foot about an axis whose vertical component is axis.z, so the foot's yaw gives a first
  // lj1; lj1 also tilts the leg, so for large angles a scan over lj1 (each completed analytically and
  // scored by its pose error) finds better starting points.
  const Eigen::Matrix3d& r = target.linear();
  const double yaw = std::atan2(-r(0, 1), r(1, 1));
  if (consider(guess(c, std::clamp(yaw / c.axis[0].z(), c.lo[0], c.hi[0]), target))) return best;
  constexpr int kScan = 16;
  std::array<std::pair<double, LegAngles>, kScan> scan;
  for (int i = 0; i < kScan; ++i) {
    const double q1 = c.lo[0] + (c.hi[0] - c.lo[0]) * i / (kScan - 1);
    const LegAngles g = guess(c, q1, target);
    const Isometry3d s = sole(foot, g);
    const double err = (target.translation() - s.translation()).norm() +
                       kRotationWeight * rotationError(target.linear(), s.linear()).norm();
    scan[static_cast<std::size_t>(i)] = {err, g};
  }
  std::sort(scan.begin(), scan.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (int i = 0; i < 4; ++i) {
    if (consider(scan[static_cast<std::size_t>(i)].second)) return best;
  }
  // Other starting points for poses far from the first guess (deep crouch, wide yaw, straight leg).
  for (const LegAngles& start : {LegAngles{0, 0, 0.5, -1.0, 0.5, 0}, LegAngles{0, 0, 1.2, -2.0, 0.8, 0},
                                 LegAngles{-0.6, 0, 0.6, -1.2, 0.6, 0}, LegAngles{0, 0, 0, 0, 0, 0}}) {
    if (consider(start)) return best;
  }
  return best;
}

}  // namespace roost::robot
