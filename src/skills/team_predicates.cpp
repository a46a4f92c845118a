#include "roost/skills/team_predicates.hpp"

#include <cmath>

#include "roost/skills/access.hpp"
#include "roost/skills/attack_target.hpp"
#include "roost/skills/dribble.hpp"
#include "roost/skills/predicates.hpp"

namespace roost::skills {

using behavior::Context;
using behavior::Goal;
using protocol::PlayMode;
using protocol::Side;

namespace {

// The side a mode favours: the team that takes the restart, kicks off or scored.
Side modeSide(PlayMode m) {
  switch (m) {
    case PlayMode::kKickOffLeft:
    case PlayMode::kKickInLeft:
    case PlayMode::kCornerKickLeft:
    case PlayMode::kGoalKickLeft:
    case PlayMode::kFreeKickLeft:
    case PlayMode::kDirectFreeKickLeft:
    case PlayMode::kPassLeft:
    case PlayMode::kOffsideRight:  // the right team was offside: the left team takes the free kick
    case PlayMode::kGoalLeft:
      return Side::kLeft;
    case PlayMode::kKickOffRight:
    case PlayMode::kKickInRight:
    case PlayMode::kCornerKickRight:
    case PlayMode::kGoalKickRight:
    case PlayMode::kFreeKickRight:
    case PlayMode::kDirectFreeKickRight:
    case PlayMode::kPassRight:
    case PlayMode::kOffsideLeft:
    case PlayMode::kGoalRight:
      return Side::kRight;
    default:
      return Side::kUnknown;
  }
}

bool isSetPlay(PlayMode m) {
  switch (m) {
    case PlayMode::kBeforeKickOff:
    case PlayMode::kKickOffLeft:
    case PlayMode::kKickOffRight:
    case PlayMode::kPlayOn:
    case PlayMode::kGameOver:
    case PlayMode::kGoalLeft:
    case PlayMode::kGoalRight:
      return false;
    default:
      return true;
  }
}

bool setPlayOf(const world::WorldModel& world, bool ours) {
  const auto mode = world.playMode();
  if (!mode || !isSetPlay(*mode) || !world.sideKnown()) return false;
  return (modeSide(*mode) == world.side()) == ours;
}

}  // namespace

bool isTheirKickOff(const world::WorldModel& world) {
  const auto mode = world.playMode();
  return world.sideKnown() && (mode == PlayMode::kKickOffLeft || mode == PlayMode::kKickOffRight) &&
         modeSide(*mode) != world.side();
}

bool isOurSetPlay(const world::WorldModel& world) {
  return setPlayOf(world, true);
}

bool isTheirSetPlay(const world::WorldModel& world) {
  return setPlayOf(world, false);
}

bool isGoalScored(const world::WorldModel& world) {
  return world.playMode() == PlayMode::kGoalLeft || world.playMode() == PlayMode::kGoalRight;
}

bool isGameOver(const world::WorldModel& world) {
  return world.playMode() == PlayMode::kGameOver;
}

double chaseCost(const Eigen::Vector2d& position, const Eigen::Vector2d& ball, double wrongSidePenalty) {
  const double cost = (position - ball).norm();
  return position.x() > ball.x() + 0.2 ? cost + wrongSidePenalty : cost;
}

int teammatesAheadForBall(const world::WorldModel& world, double margin, bool withKeeper) {
  const Eigen::Vector2d ball = world.ball().position();
  const double mine = chaseCost(world.pose().position, ball);
  int ahead = 0;
  for (const auto& p : world.players().teammates()) {
    if (p.id == world.unum() || p.fallen || world.time() - p.lastSeen > 2.0) continue;
    if (p.id == 1 && !withKeeper) continue;
    // Clearly nearer, or about as near with a lower number: that teammate goes, so that two players of
    // nearly the same cost do not both go (two of a team near the ball is the crowding foul).
    const double theirs = chaseCost(p.position, ball);
    if (theirs < mine - margin || (theirs <= mine + margin && p.id > 0 && p.id < world.unum())) ++ahead;
  }
  return ahead;
}

bool isClosestToBall(const world::WorldModel& world, double margin, bool withKeeper) {
  return world.ball().known() && teammatesAheadForBall(world, margin, withKeeper) == 0;
}

bool isSecondToBall(const world::WorldModel& world, double margin) {
  return world.ball().known() && teammatesAheadForBall(world, margin, false) == 1;
}

bool isBallInOwnPenaltyArea(const world::WorldModel& world, double margin) {
  if (!world.ball().known()) return false;
  const Eigen::Vector2d b = world.ball().position();
  const Eigen::Vector2d lo = world.field().ownPenaltyMin(), hi = world.field().ownPenaltyMax();
  return b.x() >= lo.x() - margin && b.x() <= hi.x() + margin && b.y() >= lo.y() - margin &&
         b.y() <= hi.y() + margin;
}

bool isBallNearTheirGoal(const world::WorldModel& world, double distance) {
  return world.ball().known() && (world.ball().position() - world.field().opponentGoal()).norm() <= distance;
}

bool isOpponentAheadOfBall(const world::WorldModel& world, double ahead, double width) {
  if (!world.ball().known()) return false;
  const Eigen::Vector2d ball = world.ball().position();
  return blockerAhead(ball, attackTarget(world.field(), ball), standingOpponents(world, 1.0), ahead, width)
      .has_value();
}

void registerTeamPredicates(behavior::Registry& registry) {
  registry.predicate(
      "their_kick_off", [](const Context& c) { return isTheirKickOff(worldOf(c)); },
      "play mode KickOff of the other side");
  registry.predicate(
      "our_set_play", [](const Context& c) { return isOurSetPlay(worldOf(c)); },
      "a kick-in, corner, goal kick, free kick or pass mode that we take (or their offside)");
  registry.predicate(
      "their_set_play", [](const Context& c) { return isTheirSetPlay(worldOf(c)); },
      "a kick-in, corner, goal kick, free kick or pass mode that they take (or our offside)");
  registry.predicate(
      "goal_scored", [](const Context& c) { return isGoalScored(worldOf(c)); }, "Goal_Left or Goal_Right");
  registry.predicate(
      "game_over", [](const Context& c) { return isGameOver(worldOf(c)); }, "GameOver");
  registry.predicate(
      "closest_to_ball",
      [](const Context& c, const Goal& g) {
        return isClosestToBall(worldOf(c), g.arg("margin", 0.3), g.arg("with_keeper", 0.0) > 0.5);
      },
      "no upright teammate heard or seen within 2 s is closer to the ball by more than goal arg margin "
      "(0.3 m; walking round the ball costs 1 m), nor within the margin with a lower number; the keeper "
      "counts only with goal arg with_keeper=1");
  registry.predicate(
      "second_to_ball",
      [](const Context& c, const Goal& g) { return isSecondToBall(worldOf(c), g.arg("margin", 0.3)); },
      "exactly one upright field player of the team (news within 2 s, the keeper left out) goes before this "
      "agent by closest_to_ball's rule (goal arg margin, 0.3 m)");
  registry.predicate(
      "kick_off_hold", [](const Context& c) { return playerOf(c).kickOffHold; },
      "this agent took our kick-off and nobody else has touched the ball since (PlayerInfo::kickOffHold)");
  registry.predicate(
      "ball_in_own_penalty_area",
      [](const Context& c, const Goal& g) {
        return isBallInOwnPenaltyArea(worldOf(c), g.arg("margin", 0.3));
      },
      "the ball estimate is in the own penalty area grown by goal arg margin (0.3 m)");
  registry.predicate(
      "ball_near_their_goal",
      [](const Context& c, const Goal& g) { return isBallNearTheirGoal(worldOf(c), g.arg("distance", 5.0)); },
      "the ball estimate is within goal arg distance (5 m) of the opponent goal's centre");
  registry.predicate(
      "opponent_ahead_of_ball",
      [](const Context& c, const Goal& g) {
        return isOpponentAheadOfBall(worldOf(c), g.arg("ahead", 0.6), g.arg("width", 0.3));
      },
      "an upright opponent seen within 1 s stands in the lane ahead of the ball towards attackTarget: at "
      "most "
      "goal arg ahead (0.6 m) beyond it, goal arg width (0.3 m) to either side (blockerAhead); a kick now "
      "hits it (session 9)");
  registry.predicate(
      "ball_in_own_half",
      [](const Context& c) { return worldOf(c).ball().known() && worldOf(c).ball().position().x() < 0; },
      "the ball estimate is in the own half");
}

}  // namespace roost::skills
