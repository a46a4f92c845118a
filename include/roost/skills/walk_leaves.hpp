#pragma once
// Leaves that walk: a fixed walk request, or the P controller of walk_control.hpp towards a field point,
// the ball, the player's home.

#include <optional>

#include <Eigen/Core>

#include "roost/behavior/leaf.hpp"
#include "roost/behavior/registry.hpp"
#include "roost/skills/kick.hpp"
#include "roost/skills/walk_control.hpp"
#include "roost/world/world_model.hpp"

namespace roost::skills {

// walk: vx, vy, omega as fractions of the gait's full speed (PlayerInfo::maxWalk); Running, or Success
// after `duration` s when that is above 0. Capability: `capability` (a fixed value: a fallback such as a
// search turn should lose against every purposeful skill), 0 while fallen.
class Walk : public behavior::Leaf {
 public:
  double vx = 0, vy = 0, omega = 0;
  double duration = 0;
  double fixedCapability = 0.1;

  void onEnter(behavior::Context& c) override;
  behavior::Capability capability(const behavior::Context& c, const behavior::Goal& g) const override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;

 private:
  double start_ = 0;
};

// Common part of the leaves that walk to a point: the target for this tick from the parameters, the goal
// and the world; nullopt when there is none (e.g. the ball is unknown).
class WalkToBase : public behavior::Leaf {
 public:
  double tolerance = 0.1;          // m
  double headingToleranceDeg = 8;  // deg
  double halfTime = 10;            // s: capability 0.5 for a target that far away in walking time
  // Walk round the other robots on the way (avoidance.hpp's tangent detour), at this centre distance.
  bool avoid = true;
  double avoidClearance = 0.45;  // m
  // Walk round robots lying on the way at this centre distance, also when `avoid` is off: stepping onto a
  // lying robot trips the walker and pins the one on the ground. 0: not.
  double avoidLying = 0.5;  // m

  behavior::Capability capability(const behavior::Context& c, const behavior::Goal& g) const override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;

 protected:
  virtual std::optional<WalkTarget> target(const behavior::Context& c, const behavior::Goal& g) const = 0;
  // Confidence in the target itself (1 for a fixed point).
  virtual double targetConfidence(const world::WorldModel&) const { return 1.0; }
  // A disc the walk must not enter (the ball at the opponents' restarts): the way bends round it and no
  // step is made towards its centre while the robot is near its edge.
  virtual std::optional<KeepOut> keepOut(const behavior::Context&) const { return std::nullopt; }
  WalkTarget makeTarget(const Eigen::Vector2d& p, std::optional<double> heading) const;
};

// walk_to: to (x, y) in the own field frame, facing `heading` (deg) at the end when use_heading is set.
// Goal arguments x, y and heading (deg) override the parameters (heading given means use it).
class WalkTo : public WalkToBase {
 public:
  double x = 0, y = 0, headingDeg = 0;
  bool useHeading = false;

 protected:
  std::optional<WalkTarget> target(const behavior::Context& c, const behavior::Goal& g) const override;
};

// go_home: to PlayerInfo::home, facing the opponent goal (heading 0).
class GoHome : public WalkToBase {
 protected:
  std::optional<WalkTarget> target(const behavior::Context& c, const behavior::Goal& g) const override;
};

// go_to_ball: to the kick spot: `distance` m behind the ball on the line from the opponent goal's centre
// through the ball, and the foot's offset (KickGeometry::footY) to the side, so the ball ends up in front
// of the foot it is nearer to now; facing the goal. No target while the ball is unknown or was last seen
// more than `max_age` s ago. While the robot is not yet behind the ball (as seen from the goal) it first
// walks to a point `clearance` m beside the ball on its own side and `distance` + 0.15 m behind it ("behind":
// at least `behind` m behind the ball along the line; negative, the default: `distance`). Success
// as soon as a kick from where it stands would have capability `ready` (chooseKick), or at the spot itself
// (within the tight default tolerances, which keep the controller correcting until then).
//
// Fine positioning (`fine` > 0): once the spot is within `fine` m, the last centimetres are stepped with
// motion::fineStepRequest on the spot's offset in the robot frame (from the egocentric ball, so the pose
// estimate's error does not enter), the robot stands once within `fine_stop` m and `fine_heading` deg
// (walking again only beyond `fine_resume` m: each start ramps the gait up), and Success comes only after
// standing there `settle` s; `ready` is then not used.
class GoToBall : public WalkToBase {
 public:
  GoToBall() {
    tolerance = 0.01;
    headingToleranceDeg = 2;
  }
  double ready = 0.8;
  double distance = KickGeometry{}.spotX;  // m
  double maxAge = 5;
  double clearance = 0.35;    // m
  double fine = 0;            // m: 0 = no fine positioning
  double fineStop = 0.02;     // m
  double fineResume = 0.035;  // m
  double fineHeadingDeg = 5;  // deg
  double settle = 0.3;        // s
  double behind = -1;         // m: no detour once this far behind the ball; negative: distance

  void onEnter(behavior::Context& c) override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;

 protected:
  std::optional<WalkTarget> target(const behavior::Context& c, const behavior::Goal& g) const override;
  double targetConfidence(const world::WorldModel& world) const override;

 private:
  // The foot the spot is for, kept while the ball stays within a foot's offset of the other side (a ball
  // straight ahead would otherwise flip the spot from one foot to the other with every estimate).
  mutable std::optional<bool> leftFoot_;
  std::optional<double> standingSince_;
};

// The fine positioning decision of go_to_ball for one cycle, from the kick spot's offset in the robot
// frame and the heading error (rad): walk (with the request) or stand, and whether it has arrived.
struct FineDecision {
  bool stand = false;
  motion::WalkRequest walk;
};
FineDecision decideFineStep(const Eigen::Vector2d& spotOffset, double headingError, bool standing,
                            double stop, double resume, double headingTolerance);

// turn_to: turn in place to face (x, y), or the ball when `ball` is set (goal arguments x, y override).
// Success when the bearing is within `tolerance_deg`.
class TurnTo : public behavior::Leaf {
 public:
  double x = 15, y = 0;
  bool ball = false;
  double toleranceDeg = 5;
  double maxAge = 5;  // s: the ball must have been seen this recently

  behavior::Capability capability(const behavior::Context& c, const behavior::Goal& g) const override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;

  // Bearing (rad) of the target from the torso heading; nullopt without a target.
  std::optional<double> bearing(const behavior::Context& c, const behavior::Goal& g) const;
};

void registerWalkLeaves(behavior::Registry& registry);

// The parameters every WalkToBase leaf shares: tolerance, heading_tolerance, half_time, avoid,
// avoid_clearance, avoid_lying.
template <class T>
void walkToParams(behavior::LeafRegistration<T>& r, double tolerance = 0.1, double headingTolerance = 8) {
  using behavior::Num;
  r.param("tolerance", &T::tolerance, Num().def(tolerance).range(0.005, 5).unit("m").help("arrival distance"))
      .param("heading_tolerance", &T::headingToleranceDeg,
             Num().def(headingTolerance).range(0.5, 180).unit("deg").help("arrival heading error"))
      .param("half_time", &T::halfTime,
             Num().def(10).range(0.1, 600).unit("s").help("walking time at which the capability is 0.5"))
      .param("avoid", &T::avoid, behavior::Bool().def(true).help("walk round other robots on the way"))
      .param("avoid_clearance", &T::avoidClearance,
             Num().def(0.45).range(0.1, 3).unit("m").help("centre distance that counts as a collision"))
      .param("avoid_lying", &T::avoidLying,
             Num().def(0.5).range(0, 3).unit("m").help(
                 "centre distance kept from robots lying on the way, also without avoid; 0: none"));
}

}  // namespace roost::skills
