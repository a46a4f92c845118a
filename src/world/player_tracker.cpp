#include "roost/world/player_tracker.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace roost::world {

void PlayerTracker::predict(double dt) {
  if (!(dt > 0)) return;
  const double q = params_.speedSigma * params_.speedSigma * dt;
  for (auto* team : {&mates_, &others_}) {
    for (auto& p : *team) {
      if (p) p->covariance.diagonal().array() += q;
    }
  }
}

void PlayerTracker::observe(bool teammate, int id, const Eigen::Vector2d& position,
                            const Eigen::Matrix2d& covariance, double time, bool fallen, bool fromVision) {
  if (id < 0 || id > kMaxId) id = 0;
  auto& p = slot(teammate, id);
  if (!p) {
    p = TrackedPlayer{teammate, id, position, covariance, time, fallen, fromVision};
    return;
  }
  const Eigen::Matrix2d k = p->covariance * (p->covariance + covariance).inverse();
  p->position += k * (position - p->position);
  p->covariance = (Eigen::Matrix2d::Identity() - k) * p->covariance;
  p->lastSeen = time;
  p->fallen = fallen;
  p->fromVision = fromVision;
}

void PlayerTracker::ageOut(double now) {
  for (auto* team : {&mates_, &others_}) {
    for (auto& p : *team) {
      if (p && now - p->lastSeen > params_.maxAge) p.reset();
    }
  }
}

void PlayerTracker::moveWithPose(const Pose2& from, const Pose2& to, double since,
                                 const Eigen::Matrix2d& extraCovariance) {
  const double turn = to.heading - from.heading;
  Eigen::Matrix2d r;
  r << std::cos(turn), -std::sin(turn), std::sin(turn), std::cos(turn);
  for (auto* team : {&mates_, &others_}) {
    for (auto& p : *team) {
      if (!p || !p->fromVision || !(p->lastSeen > since)) continue;
      p->position = to.toField(from.toLocal(p->position));
      p->covariance = r * p->covariance * r.transpose() + extraCovariance;
    }
  }
}

void PlayerTracker::clear() {
  for (auto& p : mates_)
    p.reset();
  for (auto& p : others_)
    p.reset();
}

const TrackedPlayer* PlayerTracker::find(bool teammate, int id) const {
  if (id < 0 || id > kMaxId) return nullptr;
  const auto& p = (teammate ? mates_ : others_)[id];
  return p ? &*p : nullptr;
}

std::vector<TrackedPlayer> PlayerTracker::select(bool teammate) const {
  std::vector<TrackedPlayer> out;
  for (const auto& p : teammate ? mates_ : others_) {
    if (p) out.push_back(*p);
  }
  return out;
}

std::vector<TrackedPlayer> PlayerTracker::players() const {
  auto out = teammates();
  auto more = opponents();
  out.insert(out.end(), more.begin(), more.end());
  return out;
}

}  // namespace roost::world
