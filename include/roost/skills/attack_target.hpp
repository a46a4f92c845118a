#pragma once
// Where the ball should go when our team attacks: the point the dribble walks the ball to and the kick
// aims at. Session 6's matches showed two ways the opponent goal's centre is the wrong point:
//  - a ball just before the goal line (4 cm short of it, seed 3 at 287 s) lies almost beside the centre,
//    so the line from the ball to it runs along the goal line: the approach spot sits on the line and the
//    push goes sideways, not in;
//  - a ball on the goal line beside the goal (our corner) gives a line along the goal line as well, reached
//    only by a slow sideways creep onto the line (SoccerCornerTest).
// attackTarget aims into the goal mouth, `depth` m behind the goal line, at the ball's y kept `postMargin`
// inside the posts; when that line would leave the ball more than `maxAngleDeg` off straight at the goal
// (the ball wide and near the goal line), it aims back in front of the goal instead, `cutBack` m before the
// goal line at the same y, which walks the ball off the line into the goal's front.

#include <Eigen/Core>

#include "roost/world/field.hpp"

namespace roost::skills {

struct AttackTargetParams {
  double depth = 0.5;       // m behind the goal line
  double postMargin = 0.3;  // m inside the posts
  double maxAngleDeg = 70;  // largest angle of the line into the goal against the field's x axis
  double cutBack = 1.5;     // m before the goal line: the target when the angle is larger
};

// The target in the own field frame (the opponent goal at +x) for a ball at `ball`.
Eigen::Vector2d attackTarget(const world::Field& field, const Eigen::Vector2d& ball,
                             const AttackTargetParams& p = {});

}  // namespace roost::skills
