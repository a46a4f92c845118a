#pragma once
// The game state for monitors in rcssserver3d 0.7.3's monitor format (docs/monitor.md): an environment
// header S-expression, then (RSG 0 1) and the whole scene graph for a new monitor or after robots joined or
// left, or (RDS 0 1) and the same tree with the matrices of the moving nodes for an update.
// Transforms are 4 x 4 column-major matrices of the body in field coordinates (Nao axes: x right, y forward).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "roost/protocol/play_mode.hpp"
#include "roost/robot/body.hpp"

namespace roost::server {

struct MonitorRobot {
  int unum = 0;
  protocol::Side side = protocol::Side::kLeft;
  int robotType = 0;
  std::array<Eigen::Isometry3d, robot::kBodyPartCount> parts;  // by robot::BodyPartId
};

struct MonitorFrame {
  double time = 0;  // simulation time, s
  protocol::PlayMode playMode = protocol::PlayMode::kBeforeKickOff;
  int half = 1;
  int scoreLeft = 0, scoreRight = 0;
  std::string teamLeft, teamRight;
  Eigen::Vector3d ball = Eigen::Vector3d::Zero();
  std::vector<MonitorRobot> robots;  // in a stable order (side, unum)
};

// One connected monitor's view: what it was sent last, so that the header carries only what changed and a
// new scene graph goes out whenever the set of robots changes.
class MonitorStream {
 public:
  // The message for this cycle, appended to out.
  void write(const MonitorFrame& frame, std::string& out);
  // The next write() sends the whole header and scene again (a (reqfullstate) or a new connection).
  void requestFullState() { sent_ = false; }

 private:
  bool sent_ = false;
  protocol::PlayMode playMode_{};
  int half_ = 0, scoreLeft_ = -1, scoreRight_ = -1;
  std::string teamLeft_, teamRight_;
  std::vector<std::tuple<int, protocol::Side, int>> robots_;  // unum, side, type of the scene sent
};

// Column-major "(SLT m0 ... m15)" as rcssserver3d prints it (%g).
void appendMatrix(std::string& out, const Eigen::Isometry3d& pose);

}  // namespace roost::server
