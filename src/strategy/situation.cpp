#include "roost/strategy/situation.hpp"

namespace roost::strategy {

OwnMode ownMode(protocol::PlayMode mode, protocol::Side side) {
  using protocol::PlayMode;
  const bool left = side != protocol::Side::kRight;
  // ours(a, b): mode a is the left team's, b the right team's.
  auto pick = [&](bool leftsMode, OwnMode ours, OwnMode theirs) { return leftsMode == left ? ours : theirs; };
  switch (mode) {
    case PlayMode::kBeforeKickOff:
      return OwnMode::kBeforeKickOff;
    case PlayMode::kPlayOn:
      return OwnMode::kPlayOn;
    case PlayMode::kGameOver:
      return OwnMode::kGameOver;
    case PlayMode::kGoalLeft:
    case PlayMode::kGoalRight:
      return OwnMode::kGoal;
    case PlayMode::kKickOffLeft:
    case PlayMode::kKickOffRight:
      return pick(mode == PlayMode::kKickOffLeft, OwnMode::kOurKickOff, OwnMode::kTheirKickOff);
    case PlayMode::kKickInLeft:
    case PlayMode::kKickInRight:
      return pick(mode == PlayMode::kKickInLeft, OwnMode::kOurKickIn, OwnMode::kTheirKickIn);
    case PlayMode::kCornerKickLeft:
    case PlayMode::kCornerKickRight:
      return pick(mode == PlayMode::kCornerKickLeft, OwnMode::kOurCorner, OwnMode::kTheirCorner);
    case PlayMode::kGoalKickLeft:
    case PlayMode::kGoalKickRight:
      return pick(mode == PlayMode::kGoalKickLeft, OwnMode::kOurGoalKick, OwnMode::kTheirGoalKick);
    // An offside of the left team gives the right team a free kick.
    case PlayMode::kOffsideLeft:
    case PlayMode::kOffsideRight:
      return pick(mode == PlayMode::kOffsideRight, OwnMode::kOurFreeKick, OwnMode::kTheirFreeKick);
    case PlayMode::kFreeKickLeft:
    case PlayMode::kFreeKickRight:
    case PlayMode::kDirectFreeKickLeft:
    case PlayMode::kDirectFreeKickRight:
    case PlayMode::kPassLeft:
    case PlayMode::kPassRight: {
      const bool leftsMode = mode == PlayMode::kFreeKickLeft || mode == PlayMode::kDirectFreeKickLeft ||
                             mode == PlayMode::kPassLeft;
      return pick(leftsMode, OwnMode::kOurFreeKick, OwnMode::kTheirFreeKick);
    }
  }
  return OwnMode::kPlayOn;
}

std::string_view ownModeName(OwnMode mode) {
  switch (mode) {
    case OwnMode::kBeforeKickOff:
      return "before_kick_off";
    case OwnMode::kPlayOn:
      return "play_on";
    case OwnMode::kGameOver:
      return "game_over";
    case OwnMode::kGoal:
      return "goal";
    case OwnMode::kOurKickOff:
      return "our_kick_off";
    case OwnMode::kTheirKickOff:
      return "their_kick_off";
    case OwnMode::kOurKickIn:
      return "our_kick_in";
    case OwnMode::kTheirKickIn:
      return "their_kick_in";
    case OwnMode::kOurCorner:
      return "our_corner";
    case OwnMode::kTheirCorner:
      return "their_corner";
    case OwnMode::kOurGoalKick:
      return "our_goal_kick";
    case OwnMode::kTheirGoalKick:
      return "their_goal_kick";
    case OwnMode::kOurFreeKick:
      return "our_free_kick";
    case OwnMode::kTheirFreeKick:
      return "their_free_kick";
  }
  return "play_on";
}

}  // namespace roost::strategy
