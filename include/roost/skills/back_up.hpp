#pragma once
// The second player at the ball and the kick forward from anywhere (session 8).
//
// Session 7's full matches (/work/soccer-runs/s7/g*.jsonl): the baseline sends every player to the ball, we
// sent one. With the baseline down 41-45% of its player-time, the upright player nearest the ball was still
// theirs 56-59% of PlayOn, and two or three of theirs stood within 1.5 m of it a third of the time against
// our one. A loose ball (their kick, a fall at the ball) went to them. Our kicks were 9-12 a match, 0-2 of
// them from x > 7.5: everywhere outside 5 m of their goal the ball was only dribbled, at walking pace,
// through the scrum.
//  - back_up: the teammate second nearest the ball (second_to_ball) stands `distance` m from it on the own
//    goal's side, turned `angle` deg off the line to the own goal towards the field's long axis (with
//    hysteresis near it), facing the ball. A ball that squirts out of the scrum or is kicked towards our goal
//    comes to it, and it is the next nearest when the player at the ball falls. It never comes nearer than
//    `distance` - 0.1 m (the crowding rule: a team's third player may not be within 1 m of a contested ball,
//    the second within 0.4 m).
//  - kickable_forward: a kick towards attackTarget from where the robot stands has at least 0.8 capability
//    (kickable_cleanly's value: the ball within about 2 cm of the foot's line, the torso within about 11 deg
//    of the line to the goal mouth) anywhere on the field, without kickable_cleanly's line inside the
//    posts: a 4 m kick forward moves the ball further in its 2.9 s than the dribble does in ten.

#include <optional>

#include <Eigen/Core>

#include "roost/behavior/registry.hpp"
#include "roost/skills/walk_leaves.hpp"
#include "roost/world/field.hpp"

namespace roost::skills {

struct BackUpParams {
  double distance = 1.1;  // m from the ball
  double angleDeg = 30;   // off the line from the ball to the own goal's centre, to the side `side`
};

// The side of the line to the own goal the spot lies on: +1 (towards +y) or -1. Towards y = 0 (the side
// with more field), but a ball within `hysteresis` m of the axis keeps `previous` (0: none yet, then +1
// for a ball on the axis), so that the spot does not jump across with every estimate of a central ball.
int backUpSide(double ballY, int previous, double hysteresis = 0.5);

// The back-up spot for a ball at `ball` (own field frame) on side `side`, kept inside the field lines.
Eigen::Vector2d backUpSpot(const world::Field& field, const Eigen::Vector2d& ball, int side,
                           const BackUpParams& p = {});

// back_up: walk_to backUpSpot of the ball estimate, facing the ball, never entering the ball's disc of
// `distance` - 0.1 m. No target without a ball estimate.
class BackUp : public WalkToBase {
 public:
  BackUp() {
    tolerance = 0.2;
    headingToleranceDeg = 20;
  }
  double distance = 1.1, angleDeg = 30;

 protected:
  std::optional<WalkTarget> target(const behavior::Context& c, const behavior::Goal& g) const override;
  std::optional<KeepOut> keepOut(const behavior::Context& c) const override;

 private:
  mutable int side_ = 0;  // backUpSide's previous answer
};

// The kick value (chooseKick towards attackTarget, this robot type's foot) from where the robot stands, 0
// while fallen or without a ball seen within 1 s.
double kickValueNow(const behavior::Context& c);

// back_up (the leaf) and kickable_forward (the predicate).
void registerBackUp(behavior::Registry& registry);

}  // namespace roost::skills
