#pragma once
// Who this agent is, as the skills need it. The agent fills one at start (from conf/agent.xml and the
// command line) and binds it into the behavior::Context as `const skills::PlayerInfo`.

#include <string>

#include <Eigen/Core>

#include "roost/motion/gait.hpp"

namespace roost::skills {

struct PlayerInfo {
  int unum = 0;                       // uniform number, 1-11 (0: not known yet)
  std::string playerClass = "field";  // the class name of <player-classes> (e.g. keeper, field)
  Eigen::Vector2d home{-3.0, 0.0};    // m, team's own frame (own goal at -x): where go_home walks to
  int robotType = 0;                  // rcssserver3d heterogeneous type 0-4
  // The walk request at full gait amplitude (m/s, m/s, rad/s): what `walk` fractions are scaled by and
  // what the walking skills' controllers saturate at. The default is conf/gaits/omni.xml's <speed>.
  motion::WalkRequest maxWalk{0.3, 0.12, 0.24};
  // This agent took our kick-off and may not touch the ball again yet (KickOffHold, kick_off_hold.hpp).
  bool kickOffHold = false;
};

}  // namespace roost::skills
