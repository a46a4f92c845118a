#pragma once
// dribble: walk the ball forward towards a target (default attackTarget: into the opponent goal's mouth).
//  - in control (the ball ahead of the torso within `reach` m and the lane's half width sideways, the torso
//    facing within `aim_tolerance` of the ball-to-target line): walk forward at `speed`, stepping sideways
//    to keep the ball centred (with `at_foot`: in front of the nearer foot, on its kick line) and turning
//    towards the target, so the feet push the ball on;
//  - otherwise: walk_to the spot `behind` m behind the ball on the line from the target through it, facing
//    the target, going round the ball first when the robot is on its far side (as go_to_ball does).
//  - with `evade` > 0: an opponent standing in the lane ahead of the ball (session 6's 120 s matches: in one,
//    an opponent stood there in 67% of the cycles our player was at the ball) turns the dribble's line by
//    `evade_angle` to the side away from it (dribbleTarget), so the ball is walked past it, not into it.
//  - with `hold` > 0: an opponent standing within `hold` m of the torso and `hold_angle` deg of its heading
//    (or, with `hold_lying` > 0, any robot lying within `hold_lying` m there) stops the forward walk: the
//    robot steps in place, still turning and stepping sideways, instead of walking its chest into it
//    (session 11: 18 of 35 falls in a full match were the ball player walking at ~0.17 m/s into an
//    opponent standing 0.25-0.45 m ahead, the ball between them; every one onto the back).
//  - with `hold_turn` > 0: held like that for `hold_patience` s (a break under 2 s does not count), the
//    robot turns the ball away: for `hold_turn_time` s (or until the ball is 0.6 m from where the turn began)
//    the target's line turns `hold_turn` deg to the side away from the robot that holds it as this robot sees
//    it (its left or right; within 0.05 m of straight ahead: to the left; dribbleTurnSide). Two players with
//    `hold` at the ball face each other and both step in place for good otherwise (session 17: our tree
//    against itself stood still at the ball for 250 s at a time). While the turn lasts only a standing
//    opponent within `hold_turn_cone` deg of the heading stops the forward walk: the holder stands next to
//    the ball, so from any spot behind the ball it stays within ~45 deg of the heading, and with the full
//    cone the turned robot stayed held. Only with the ball at x >= `hold_turn_from_x` (own frame): against a
//    team that kicks, the turn opens the way to our goal (session 17: in two of four matches against the
//    baseline it kicked the goal through the gap). With 0, of two players facing each other at the ball
//    exactly one turns, the one in its opponent's half. With `hold_turn_near` > 0 the patience runs only
//    while the holder stands at least that far from the torso (smoothed over ~0.5 s): two players that both
//    hold settle at the hold's edge, while a robot that walks into the ball presses in closer (session 18:
//    against the baseline the turn gave up the squeeze that made its keeper fall or put the ball into its own
//    goal). With `hold_turn_anyway` > 0 a hold that has lasted that long turns whatever the distance.
//    With `hold_turn_still` > 0 a hold that has lasted that long with the ball within 0.5 m of one spot all
//    the while turns whatever the distance (session 19: what the trees use, with hold_patience 0; against
//    the baseline it came 6 times in 20 full matches, in our tree against itself every standoff). Each turn
//    is reported as a SkillEvents line for the agent's log.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "roost/behavior/leaf.hpp"
#include "roost/behavior/registry.hpp"
#include "roost/skills/walk_control.hpp"
#include "roost/world/world_model.hpp"

namespace roost::skills {

struct DribbleParams {
  double speed = 1.0;           // fraction of the full forward speed while in control
  double reach = 0.35;          // m: the ball at most this far ahead counts as at the feet
  double lane = 0.09;           // m: the ball at most this far sideways counts as at the feet
  double aimToleranceDeg = 25;  // facing error to the ball-to-target line allowed in control
  double behind = 0.2;          // m behind the ball to approach
  double clearance = 0.35;      // m sideways round the ball when approaching from its far side
  double turnFirstDeg = 45;     // near the spot (WalkGains::nearDistance) a larger turn is made in place
  // m: the ball is kept this far to the side of the foot it is nearer to (0: centred between the feet).
  // With the foot's offset (KickGeometry::footY) the pushed ball lies on that foot's kick line, so a kick
  // can be taken out of the dribble (session 8: centred, the kick value stayed near 0.3, below 0.8).
  double footOffset = 0;
};

struct DribbleDecision {
  bool inControl = false;
  motion::WalkRequest walk;  // what to request now (zero: stand)
  double seconds = 0;        // rough time until the ball is at the feet (0 in control)
};

struct DribbleEvade {
  double ahead = 0;          // m beyond the ball along the line to the target an opponent blocks it; 0: off
  double width = 0.35;       // m either side of that line
  double angleDeg = 20;      // the line turns this much to the free side (within the aim tolerance)
  double touchMargin = 1.5;  // m: a turn towards a touch line this near the ball goes to the other side
};

// The nearest of `opponents` (own frame) standing in the lane ahead of the ball towards `target`: beyond the
// ball by more than 0 and at most `ahead` m along the line, at most `width` m to either side of it. Its
// offset to the left of the line (m), or nothing (also for `ahead` <= 0 or the ball at the target).
std::optional<double> blockerAhead(const Eigen::Vector2d& ballField, const Eigen::Vector2d& target,
                                   const std::vector<Eigen::Vector2d>& opponents, double ahead, double width);

// The opponents the world model holds upright and saw within `maxAge` s, own frame.
std::vector<Eigen::Vector2d> standingOpponents(const world::WorldModel& world, double maxAge);

// +1 (turn left) or -1 (turn right): away from a robot `blockerLeft` m to the left of the line from the ball
// along `dir` (unit); with it within `centred` m of the line, `centredTurn` (+1, -1), or with that 0
// towards y = 0; never towards a touch line within `touchMargin` m of the ball that a turn of `angleDeg`
// would head for (then the other side).
double dribbleTurnSide(const Eigen::Vector2d& ballField, const Eigen::Vector2d& dir, double blockerLeft,
                       double angleDeg, double fieldHalfWidth, double touchMargin, double centred = 1e-3,
                       double centredTurn = 0);

// The point as far from the ball as `target`, on the line from the ball turned by `angleDeg` (+: left).
Eigen::Vector2d turnedTarget(const Eigen::Vector2d& ballField, const Eigen::Vector2d& target,
                             double angleDeg);

// The point to dribble to: `target`, or, when one of `opponents` (own frame) stands in the lane ahead of
// the ball, the point as far from the ball on the line turned by `angleDeg` away from the nearest such
// opponent (away from the touch line when the ball is within `touchMargin` of it, ties towards y = 0).
Eigen::Vector2d dribbleTarget(const Eigen::Vector2d& ballField, const Eigen::Vector2d& target,
                              const std::vector<Eigen::Vector2d>& opponents, const DribbleEvade& e,
                              double fieldHalfWidth);

// Whether any of `robots` (own frame) lies within `distance` m of the torso at `pose` and within
// `angleDeg` deg of its heading (ahead of it). False for `distance` <= 0.
bool robotAhead(const world::Pose2& pose, const std::vector<Eigen::Vector2d>& robots, double distance,
                double angleDeg);
// The nearest such robot, or nothing.
std::optional<Eigen::Vector2d> nearestRobotAhead(const world::Pose2& pose,
                                                 const std::vector<Eigen::Vector2d>& robots, double distance,
                                                 double angleDeg);

// The walk with no forward step (vx at most 0) when `blocked`; unchanged otherwise.
motion::WalkRequest holdForward(const motion::WalkRequest& walk, bool blocked);

// The decision from the pose, the ball (field and egocentric) and the target, all in the own frame.
DribbleDecision decideDribble(const world::Pose2& pose, const Eigen::Vector2d& ballField,
                              const Eigen::Vector2d& ballLocal, const Eigen::Vector2d& target,
                              const motion::WalkRequest& max, const DribbleParams& p);

// Capability: 1 / (1 + seconds / half_time) from the time to have the ball at the feet, 0 without a ball
// seen within `max_age` or while fallen; confidence from the pose and ball sigmas. Running; Failure
// without a ball; Success once the ball is within `until` m of the target (0: never).
class Dribble : public behavior::Leaf {
 public:
  double x = 15, y = 0;  // target, own frame (goal args x, y override)
  bool intoGoal = true;  // without goal args x, y: attackTarget instead of x, y
  double speed = 1.0, reach = 0.35, lane = 0.09, aimToleranceDeg = 25, behind = 0.2, clearance = 0.35;
  bool atFoot = false;  // DribbleParams::footOffset = this robot type's foot offset
  double maxAge = 2;
  double evade = 0, evadeWidth = 0.35, evadeAngleDeg = 20;  // DribbleEvade
  double hold = 0, holdAngleDeg = 50, holdLying = 0;        // robotAhead / holdForward
  double holdTurnDeg = 0, holdPatience = 1.5, holdTurnTime = 4, holdTurnFromX = -20, holdTurnConeDeg = 20;
  double holdTurnNear = 0, holdTurnAnyway = 0, holdTurnStill = 0;
  double halfTime = 10;
  double until = 0;

  behavior::Capability capability(const behavior::Context& c, const behavior::Goal& g) const override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;
  void onEnter(behavior::Context& c) override;

  // Whether the hold turn is on now (the line turned away from a robot that held the dribble).
  bool turning(double time) const { return time < turnUntil_; }

 private:
  std::optional<DribbleDecision> decide(const behavior::Context& c, const behavior::Goal& g) const;
  Eigen::Vector2d targetOf(const world::WorldModel& world, const behavior::Goal& g) const;
  // The robot that stops the forward walk (`hold`, `hold_lying`), own frame, or nothing.
  std::optional<Eigen::Vector2d> holder(const world::WorldModel& world) const;
  void updateHoldTurn(behavior::Context& c, const behavior::Goal& g,
                      const std::optional<Eigen::Vector2d>& holdingRobot);

  double heldSince_ = -1;      // < 0: not held
  double patienceSince_ = -1;  // the hold turn's patience: restarted by a holder nearer than hold_turn_near
  double heldAt_ = 0;          // the last tick held
  double holderDistance_ = 0;  // smoothed, from the torso
  double turnUntil_ = 0;
  double turnSign_ = 0;
  Eigen::Vector2d turnFrom_ = Eigen::Vector2d::Zero();
  // hold_turn_still: since when the ball has lain within kStillRadius of stillFrom_ (< 0: not known), and
  // the last tick that looked (the clock restarts after a gap, in which the ball may have gone and come
  // back).
  double stillSince_ = -1;
  double stillCheckedAt_ = 0;
  Eigen::Vector2d stillFrom_ = Eigen::Vector2d::Zero();
};

void registerDribble(behavior::Registry& registry);

}  // namespace roost::skills
