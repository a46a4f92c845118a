#pragma once
// The proportional controller every walking skill shares: from the pose estimate to a target point (and an
// optional final heading) to a walk request, saturated at the gait's full speed.
//  - far from the target: turn towards it (rate ~ bearing) and walk forward, slower the larger the bearing
//    (forward speed ~ distance * cos^2(bearing), none once the target is beside or behind);
//  - near it (within nearDistance): step straight to it, forward and sideways, while turning to the final
//    heading (or on to the target when there is none), never slower than minStepFraction / minTurnFraction
//    of the full speed until within the tolerances.

#include <optional>

#include <Eigen/Core>

#include "roost/motion/gait.hpp"
#include "roost/world/pose2.hpp"

namespace roost::skills {

struct WalkGains {
  double distanceGain = 1.0;      // (m/s) per m of distance
  double turnGain = 1.5;          // (rad/s) per rad of bearing or heading error
  double nearDistance = 0.6;      // m
  double backwardFraction = 0.5;  // of the forward maximum, when stepping back near the target
  // Near the target, a step request is scaled up to at least this fraction of the full speed (its larger
  // component) and a turn to at least this fraction of the full turn rate: the gait makes no real step
  // for a request of a few per cent, so a plain P controller stalls a few cm before the target.
  double minStepFraction = 0.3;
  double minTurnFraction = 0.3;
};

struct WalkTarget {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // own field frame, m
  std::optional<double> heading;                       // own field frame, rad; none: any
  double tolerance = 0.1;                              // m
  double headingTolerance = 0.1;                       // rad
};

struct WalkCommand {
  motion::WalkRequest walk;  // m/s, m/s, rad/s; zero once arrived
  double distance = 0;       // m to the target
  double bearing = 0;        // rad, target direction relative to the torso heading (left positive)
  double headingError = 0;   // rad, final heading minus current (0 without a final heading)
  bool arrived = false;      // within tolerance (and heading tolerance when a heading is given)
};

WalkCommand walkToward(const world::Pose2& pose, const WalkTarget& target, const motion::WalkRequest& max,
                       const WalkGains& gains = {});

// A disc the robot must stay out of (own field frame).
struct KeepOut {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0;  // m
  double band = 1.0;  // m beyond the radius in which no step is made towards the centre
};

// The request with the part that walks towards `keep.centre` taken out while the robot is within the band,
// and, inside the disc, replaced by a step straight out: the gait turns and steps at once, so a robot that
// turns towards its way while walking would otherwise curve into the disc.
motion::WalkRequest keepOutOf(const world::Pose2& pose, const KeepOut& keep, motion::WalkRequest walk,
                              const motion::WalkRequest& max);

// The turn of a request cut while it also steps: at most `max.omega` standing, falling linearly to
// `steppingFraction` of it at a full forward or sideways step (the larger of the two fractions). The omni
// gait turns at 47 deg/s in place, but a full turn and a full step at once throws the robot (session 7:
// two falls in TheirCornerIsKeptClearOf once the skills saturated at the gait's 0.9 rad/s).
motion::WalkRequest limitTurnWhileStepping(motion::WalkRequest walk, const motion::WalkRequest& max,
                                           double steppingFraction = 0.27);

// Rough time (s) to get there at full speed: distance over forward speed plus the turns over the turn rate.
double walkTime(const WalkCommand& command, const motion::WalkRequest& max);

// The capability of reaching a target that takes `seconds`: 1 now, 0.5 after `halfTime`, towards 0 beyond.
double capabilityFromTime(double seconds, double halfTime);

}  // namespace roost::skills
