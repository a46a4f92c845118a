#pragma once
// Runs a MotionScript line by line: a line's targets hold until they are all reached (within the line's
// tolerance, and the line's min time has passed) or the line's wait is over; then the next line starts.

#include <cstdint>
#include <optional>

#include "roost/motion/script.hpp"
#include "roost/robot/joints.hpp"

namespace roost::motion {

struct ScriptFrame {
  robot::JointArray targets{};    // rad, for the joints in `owned`
  robot::JointArray speedCaps{};  // rad/s, 0 = none
  std::uint32_t owned = 0;        // bit i = the script has set joint i
  std::optional<double> lean;     // the current line's `lean=` (rad), if it has one
};

class ScriptPlayer {
 public:
  // Starts `script` (copied) at time `now`. Joints the script sets only in later lines hold `angles`
  // until then. A mirrored start plays the script with left and right swapped. `firstLine` > 0 skips the
  // lines before it (at most to the last line).
  void start(const MotionScript& script, double now, const robot::JointArray& angles, bool mirrored = false,
             std::size_t firstLine = 0);
  void stop();
  // While held, the current line does not end (its targets stay); released, it ends as it would have
  // (a line held past its wait ends at the next step). start() and stop() release it.
  void hold(bool on) { held_ = on; }

  // Advances by the measured angles at time `now` and returns this cycle's targets.
  const ScriptFrame& step(double now, const robot::JointArray& angles);

  bool running() const { return running_; }
  bool finished() const { return finished_; }
  const std::string& scriptName() const { return script_.name; }
  std::size_t lineIndex() const { return line_; }
  double lineElapsed(double now) const { return now - lineStart_; }
  const MotionScript& script() const { return script_; }  // the one playing (or played last)
  const ScriptFrame& frame() const { return frame_; }

 private:
  void enterLine(std::size_t index, double now);
  bool lineReached(const robot::JointArray& angles) const;

  MotionScript script_;
  ScriptFrame frame_;
  std::size_t line_ = 0;
  double lineStart_ = 0;
  bool running_ = false;
  bool finished_ = false;
  bool held_ = false;
};

}  // namespace roost::motion
