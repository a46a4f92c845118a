#include "roost/motion/script_player.hpp"

#include <algorithm>
#include <cmath>

#include "roost/motion/joint_controller.hpp"

namespace roost::motion {

void ScriptPlayer::start(const MotionScript& script, double now, const robot::JointArray& angles,
                         bool mirrored, std::size_t firstLine) {
  script_ = mirrored ? script.mirrored(script.name) : script;
  frame_ = {};
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
    frame_.targets[i] = std::isfinite(angles[i]) ? angles[i] : 0.0;
  }
  running_ = !script_.lines.empty();
  finished_ = !running_;
  held_ = false;
  if (running_) enterLine(std::min(firstLine, script_.lines.size() - 1), now);
}

void ScriptPlayer::stop() {
  running_ = false;
  finished_ = false;
  held_ = false;
}

void ScriptPlayer::enterLine(std::size_t index, double now) {
  line_ = index;
  lineStart_ = now;
  frame_.lean = script_.lines[index].lean;
  for (const auto& t : script_.lines[index].targets) {
    const auto i = robot::index(t.joint);
    frame_.targets[i] = t.angle;
    frame_.speedCaps[i] = t.maxSpeed;
    frame_.owned |= 1u << i;
  }
}

bool ScriptPlayer::lineReached(const robot::JointArray& angles) const {
  const auto& line = script_.lines[line_];
  return std::all_of(line.targets.begin(), line.targets.end(), [&](const ScriptTarget& t) {
    const auto i = robot::index(t.joint);
    // A NaN reading never counts as reached; the wait still ends the line.
    return std::abs(JointController::clampToLimits(t.joint, t.angle) - angles[i]) <= line.tolerance;
  });
}

const ScriptFrame& ScriptPlayer::step(double now, const robot::JointArray& angles) {
  // Several lines may end in one cycle (e.g. pure wait=0 lines), but never loop forever.
  while (running_ && !held_) {
    const auto& line = script_.lines[line_];
    // The epsilon absorbs the rounding of cycle times (10.1 - 10.0 < 0.1).
    const double elapsed = now - lineStart_ + 1e-9;
    const bool done = elapsed >= line.wait || (elapsed >= line.minTime && lineReached(angles));
    if (!done) break;
    if (line_ + 1 >= script_.lines.size()) {
      running_ = false;
      finished_ = true;
      break;
    }
    enterLine(line_ + 1, now);
    if (script_.lines[line_].wait > 0 || !script_.lines[line_].targets.empty()) break;
  }
  return frame_;
}

}  // namespace roost::motion
