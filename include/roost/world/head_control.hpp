#pragma once
// Active perception (the Little Green BATS design): each cycle choose between tracking the object of
// interest (the ball) and looking around to re-localize, by the uncertainty of the estimates, and return
// the head angles to aim at. A function of the world model; the behavior engine calls it.
//   - self pose unknown or uncertain (sigma above localizeSigma)  -> localize: look where most landmarks are
//     expected (or scan when the pose is unknown);
//   - ball well known                                             -> track it, with a short glance at the
//     landmarks every glanceInterval while the pose sigma exceeds glanceSigma;
//   - ball uncertain but seen recently                            -> look at its predicted position;
//   - ball lost                                                   -> scan.
// A chosen mode is held for at least minHold seconds so the head does not dither between targets.

#include "roost/world/world_model.hpp"

namespace roost::world {

enum class HeadMode { kTrackBall, kLookAtBallEstimate, kLocalize, kScan };

struct HeadCommand {
  double yaw = 0, pitch = 0;  // hj1 and hj2 targets, radians, within the joint limits
  HeadMode mode = HeadMode::kScan;
};

class HeadControl {
 public:
  struct Params {
    double localizeSigma = 0.5;  // m
    double localizeHeadingDeg = 10;
    double glanceSigma = 0.15;    // m
    double glanceInterval = 4.0;  // s
    double glanceDuration = 0.5;  // s
    double trackBallSigma = 0.6;  // m
    double lostBallAge = 3.0;     // s
    double minHold = 0.3;         // s
    double scanPeriod = 3.0;      // s for one sweep left and back
    double scanYawDeg = 110;
    double maxYawDeg = 119, minPitchDeg = -44, maxPitchDeg = 44;
  };

  HeadControl() : HeadControl(Params{}) {}
  explicit HeadControl(Params params) : params_(params) {}

  HeadCommand decide(const WorldModel& world);

  // Head yaw (radians) that brings the most landmarks into view from a pose, favouring near ones.
  static double bestLocalizeYaw(const WorldModel& world, double maxYaw);

 private:
  HeadMode choose(const WorldModel& world) const;
  HeadCommand aimAt(const WorldModel& world, const Eigen::Vector2d& fieldPoint, double height,
                    HeadMode mode) const;
  HeadCommand scan(double time) const;
  HeadCommand clamp(HeadCommand c) const;

  Params params_;
  HeadMode mode_ = HeadMode::kScan;
  double modeSince_ = -1e9;
  double lastLocalize_ = -1e9;
  double localizeYaw_ = 0;
};

}  // namespace roost::world
