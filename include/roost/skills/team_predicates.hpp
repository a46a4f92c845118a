#pragma once
// Play-mode classes and team-play questions for the player trees: whose restart it is, who of the team
// should go for the ball, where the ball is.

#include "roost/behavior/registry.hpp"
#include "roost/world/world_model.hpp"

namespace roost::skills {

// The opponent's kick-off.
bool isTheirKickOff(const world::WorldModel& world);
// A restart other than the kick-off taken by us (kick-in, corner, goal kick, free kick, direct free kick,
// pass mode, or an offside of theirs) or by them.
bool isOurSetPlay(const world::WorldModel& world);
bool isTheirSetPlay(const world::WorldModel& world);
// Goal_Left or Goal_Right (the pause after a goal, while beaming is allowed).
bool isGoalScored(const world::WorldModel& world);
bool isGameOver(const world::WorldModel& world);

// The time-like cost of a player at `position` going for `ball` to play it towards the opponent goal:
// the distance, plus `wrongSidePenalty` when the player stands between the ball and the goal (it must
// walk round the ball first).
double chaseCost(const Eigen::Vector2d& position, const Eigen::Vector2d& ball, double wrongSidePenalty = 1.0);
// True when no teammate the world model knows of (news within 2 s, upright; the keeper #1 left out unless
// `withKeeper`) has a chaseCost more than `margin` below this agent's own, or one within `margin` of it
// and a lower uniform number. False when the ball is unknown.
bool isClosestToBall(const world::WorldModel& world, double margin, bool withKeeper = false);
// How many such teammates go before this agent by that rule (0: it is the closest).
int teammatesAheadForBall(const world::WorldModel& world, double margin, bool withKeeper = false);
// Exactly one field player (the keeper left out) goes before this agent: it backs the player at the ball
// up (back_up.hpp). False when the ball is unknown.
bool isSecondToBall(const world::WorldModel& world, double margin);
// The ball estimate lies in the own penalty area grown by `margin` m.
bool isBallInOwnPenaltyArea(const world::WorldModel& world, double margin);
// The ball estimate is within `distance` m of the opponent goal's centre.
bool isBallNearTheirGoal(const world::WorldModel& world, double distance);
// An upright opponent seen within 1 s stands beyond the ball within `ahead` m along the line to attackTarget
// and `width` m to either side of it (blockerAhead).
bool isOpponentAheadOfBall(const world::WorldModel& world, double ahead, double width);

// their_kick_off, our_set_play, their_set_play, goal_scored, game_over, closest_to_ball (goal args margin,
// default 0.3 m, and with_keeper, default 0), ball_in_own_penalty_area (goal arg margin, default 0.3 m),
// second_to_ball (goal arg margin), ball_near_their_goal (goal arg distance, default 5 m),
// opponent_ahead_of_ball (goal args ahead, 0.6 m, and width, 0.3 m), ball_in_own_half,
// kick_off_hold (PlayerInfo::kickOffHold).
void registerTeamPredicates(behavior::Registry& registry);

}  // namespace roost::skills
