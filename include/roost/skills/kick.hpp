#pragma once
// kick: the kick_left / kick_right script, by which foot the ball lies in front of.

#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "roost/behavior/leaf.hpp"
#include "roost/behavior/registry.hpp"
#include "roost/world/world_model.hpp"

namespace roost::skills {

struct KickGeometry {
  double spotX = 0.17;   // m ahead of the torso centre: the ball's ideal place before the kick
  double footY = 0.055;  // m left/right of the torso centre: the foot's centre line (hip half width)
  double sigmaX = 0.06;  // m: capability falls to 0.61 this far from the spot (a Gaussian)
  // The ball nearer than the spot: the spread is this fraction of sigmaX. The kick's lift brushes a ball
  // closer than ~0.145 m ahead of the torso (docs/motion.md's trials: 1.2 m at 0.11 m ahead of the foot
  // against 3.4 m at 0.13 m), and that first touch makes the swing a second one (a foul at the kick-off).
  double nearSideFactor = 0.35;
  double sigmaY = 0.035;        // m
  double aimToleranceDeg = 25;  // the ball's line (kickDirection) must be within this of the target
  // deg: the ball leaves this much outward of the torso's heading (a left kick to the left of it, a right
  // kick to the right). 0 here; kickGeometry(type) and the kick leaf set kKickOutwardDeg.
  double outwardDeg = 0;
};

// The kick's measured outward angle on the fielded types 0, 2 and 4 (docs/motion.md, "Kick series
// (session 8)": the mean over their 120 kicks; every kick 2.8-5.1 deg outward, per type and leg 3.2-4.6).
inline constexpr double kKickOutwardDeg = 4.0;

// The ball's direction (rad, own field frame) for a kick with the left (or right) foot from a torso
// heading: heading + outwardDeg for the left foot, heading - outwardDeg for the right.
double kickDirection(double heading, bool left, const KickGeometry& geometry);
// The torso heading that sends the ball along `direction`: the inverse of kickDirection (the torso aims
// outwardDeg inward, towards the kicking foot's other side).
double kickHeading(double direction, bool left, const KickGeometry& geometry);

// Which foot and how well a kick towards the opponent goal can be made now, from the ball's egocentric
// position (x forward, y left) and the robot's pose. value 0 when the ball is behind the feet or the aim
// (the ball's line, kickDirection, against the line from the ball to `goal`) is off by more than the
// tolerance.
struct KickChoice {
  bool left = true;
  double value = 0;
};
KickChoice chooseKick(const Eigen::Vector2d& ballLocal, const world::Pose2& pose, const Eigen::Vector2d& goal,
                      const KickGeometry& geometry);

// Once started, the kick keeps capability 1 until its script is over: the ball leaving the foot must not
// cancel the kick half way.
class Kick : public behavior::Leaf {
 public:
  std::string foot = "auto";  // auto, left, right
  double duration = 2.9;      // s: the script's length (conf/motions/kick_left.mot)
  double maxAge = 1.0;        // s: the ball must have been seen this recently
  // KickGeometry's fields but footY, which comes from PlayerInfo::robotType's hip width.
  double spotX = 0.17, sigmaX = 0.06, sigmaY = 0.035, aimToleranceDeg = 25;
  double outwardDeg = kKickOutwardDeg;  // KickGeometry::outwardDeg

  void onEnter(behavior::Context& c) override;
  behavior::Capability capability(const behavior::Context& c, const behavior::Goal& g) const override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;

  const std::string& script() const { return script_; }

 private:
  std::optional<KickChoice> choice(const behavior::Context& c) const;

  std::string script_;
  double start_ = 0;
  double lastTick_ = -1e9;
  bool active_ = false;
  std::uint32_t run_ = 0;
};

// The kick geometry for a robot type (footY from its hip width, outwardDeg kKickOutwardDeg); defaults for
// an invalid type.
KickGeometry kickGeometry(int robotType);

// Whether a kick from `ball` along `heading` (own field frame: the ball's direction; kickable_cleanly passes
// kickDirection, the torso's heading turned outward) crosses the opponent goal line between the posts,
// `postMargin` m inside them. Session 7's seed 4: a kick 8.7 deg off from 3.7 m, inside the kick's 25 deg
// aim tolerance, passed the post.
bool shotOnGoal(const world::Field& field, const Eigen::Vector2d& ball, double heading,
                double postMargin = 0.15);

// Session 11: where the dribble leaves the ball (0.14-0.24 m ahead of the torso, |y| up to 0.08 m:
// docs/soccer.md "Session 10: attack") against where kick_left / kick_right still send it in the in-process
// trials (bench_motion_kick with ROOST_KICK_WINDOW_MM; docs/soccer.md "Session 11: attack"): the ball's
// centre 0.132-0.162 m ahead of the kicking foot's centre (the foot's centre is ~0.033 m ahead of the
// torso's) and from 0.055 m inside the foot's line (between the feet) to 0.015 m outside it: 60 of 60 kicks
// of type 0 (both legs) 3.67-4.48 m, 3.6-5.1 deg outward, no fall, no foul (types 2 and 4: 20 of 20 each).
// Nearer than 0.132 m with the ball more than 0.02 m inside the foot's line the lift brushes it and the
// kicker falls (8 of 20); from 0.172 m on the swing passes over it (12 of 12 at 0.14-1.36 m, 9 falls);
// more than 0.015 m outside the foot's line 4 of 8 go 9-27 deg off.
// All this with the kicker standing still when the kick starts. Out of a walk (ROOST_KICK_WALK_VX 0.15-0.3,
// the ball put still in the same window) the gait's last steps knock the ball on before the script starts:
// median 0.07-0.32 m. So kickable_from_dribble is not in the shipped trees (docs/soccer.md "Session 11").
struct DribbleShotWindow {
  double minX = 0.165;  // m ahead of the torso centre
  double maxX = 0.195;
  double inside = 0.055;   // m from the foot's line towards the other foot (0.055: the torso's centre line)
  double outside = 0.015;  // m from the foot's line away from the other foot
};

// A kick from the ball's egocentric position (x forward, y left) and the pose: the foot by the side the ball
// is on (as chooseKick), value 1 inside the window with the ball's line (kickDirection of that foot)
// crossing the goal line between the posts (shotOnGoal), 0 otherwise.
KickChoice dribbleShot(const Eigen::Vector2d& ballLocal, const world::Pose2& pose, const world::Field& field,
                       const KickGeometry& geometry, const DribbleShotWindow& window = {});

// Registers the kick leaf, the predicate kickable (goal arg min, default 0.5: the kick's value for the
// ball and pose now is at least that) and kickable_cleanly (value at least 0.8 and shotOnGoal along the
// ball's line, kickDirection) and kickable_from_dribble (dribbleShot: the ball seen within 1 s, not fallen).
// All use kickGeometry(type), so the kick's outward angle.
void registerKick(behavior::Registry& registry);

}  // namespace roost::skills
