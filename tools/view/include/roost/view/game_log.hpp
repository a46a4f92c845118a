#pragma once
// Reads the roost-server game log (docs/game-log.md), one JSON object per cycle and per line.

#include <cstddef>
#include <functional>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace roost::view {

// A bad line of a log: where (file and line number) and what is wrong with it.
class LogError : public std::runtime_error {
 public:
  LogError(std::string source, std::size_t line, const std::string& message);
  const std::string& source() const { return source_; }
  std::size_t line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string source_;
  std::size_t line_;
  std::string message_;
};

struct RobotState {
  std::string side;  // "left" or "right"
  int unum = 0;
  int type = 0;
  std::string team;  // the team name the agent gave in init
  double x = 0, y = 0, z = 0;
  double headingDeg = 0;  // facing direction, counter-clockwise from +x, in (-180, 180]
  bool fallen = false;
};

struct Cycle {
  double t = 0;         // simulation time, s
  double gameTime = 0;  // the referee's clock, s
  std::string mode;
  int scoreLeft = 0, scoreRight = 0;
  double ball[3] = {0, 0, 0};  // NaN where the log has null
  std::vector<RobotState> robots;
  std::vector<std::string> events;
};

// The facing direction of a torso orientation [w, x, y, z] (the body's y axis is forward), degrees.
double headingFromQuat(double w, double x, double y, double z);

// One line of the log; `line` is its number for the error message.
Cycle parseCycle(std::string_view text, const std::string& source, std::size_t line);

struct ReadResult {
  std::size_t cycles = 0;         // lines read into cycles
  std::optional<LogError> error;  // the first bad line; reading stops there
};

// Reads `in` line by line and hands each cycle to `onCycle`; blank lines are skipped. A last line that does
// not end with a newline and does not parse is reported as truncated.
ReadResult readGameLog(std::istream& in, const std::string& source,
                       const std::function<void(const Cycle&)>& onCycle);

}  // namespace roost::view
