#pragma once
// Teammates and opponents: one small filter per (team, uniform number) over the position on the field
// (random walk at walking speed), fed by the body parts seen in vision and by teammates' say messages, and
// dropped when nothing has been heard or seen of a player for maxAge seconds.

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "roost/world/pose2.hpp"

namespace roost::world {

struct TrackedPlayer {
  bool teammate = false;
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // own team frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  double lastSeen = 0;  // world time of the last vision sighting or message
  bool fallen = false;
  bool fromVision = false;  // false: the latest information came from a say message
};

class PlayerTracker {
 public:
  static constexpr int kMaxId = 11;

  struct Params {
    double maxAge = 3.0;      // s without news before a player is dropped
    double speedSigma = 0.7;  // m/s, random walk of an unseen player
  };

  PlayerTracker() : PlayerTracker(Params{}) {}
  explicit PlayerTracker(Params params) : params_(params) {}

  void predict(double dt);
  void observe(bool teammate, int id, const Eigen::Vector2d& position, const Eigen::Matrix2d& covariance,
               double time, bool fallen, bool fromVision);
  void ageOut(double now);
  // The robot's own pose estimate jumped from `from` to `to` (a restart after a kidnap): players whose latest
  // news is a sighting later than `since` were placed with the wrong pose and move with it (their place
  // relative to the robot kept, extraCovariance added); those from say messages or older sightings stay.
  void moveWithPose(const Pose2& from, const Pose2& to, double since, const Eigen::Matrix2d& extraCovariance);
  void clear();

  const TrackedPlayer* find(bool teammate, int id) const;
  // All players currently tracked (teammates first), rebuilt on demand.
  std::vector<TrackedPlayer> players() const;
  std::vector<TrackedPlayer> teammates() const { return select(true); }
  std::vector<TrackedPlayer> opponents() const { return select(false); }

 private:
  std::vector<TrackedPlayer> select(bool teammate) const;
  std::optional<TrackedPlayer>& slot(bool teammate, int id) { return (teammate ? mates_ : others_)[id]; }

  Params params_;
  // Index 0 holds players whose number was not seen.
  std::array<std::optional<TrackedPlayer>, kMaxId + 1> mates_, others_;
};

}  // namespace roost::world
