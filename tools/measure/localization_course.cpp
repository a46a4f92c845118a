// roost-localization-course: a trainer on roost-server's monitor port that moves one player around a fixed
// course, so that localization is measured on the same places every run (docs/performance.md, "## world").
// Every `--hold` simulated seconds the player is teleported to the next waypoint (a kidnapping: the agent is
// not told) and the ball is put down near it, in PlayOn, so the player then walks to the ball as its
// behavior trees decide. With --ball-rolls the course instead rolls the ball across an empty part of the
// field at several speeds (for roost-ball-drag-fit). The tool ends the server with (killsim) after the last
// waypoint's hold.
//
//   roost-localization-course --port MONITOR_PORT [--team Left] [--unum 1] [--hold 6] [--start 3]

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "roost/net/connection.hpp"

namespace {

struct Waypoint {
  double x, y, rotDeg;  // player torso, field frame (left team's), degrees from +x
  double ballX, ballY;  // ball, at rest unless a velocity is given
  double ballVx, ballVy;
};

// Spread over the field: near both goals, the corners, the halfway line, facing every way.
const std::vector<Waypoint> kPlayerCourse{
    {-10, 0, 0, -8, 1, 0, 0},   {-13, 5, -45, -11, 3, 0, 0}, {-5, -7, 90, -4, -4, 0.6, 0},
    {0, 0, 180, -2, 0.5, 0, 0}, {6, 4, -90, 7, 1, 0, 0},     {11, -3, 30, 13, -2, 0, 0.5},
    {3, -8, 135, 1, -6, 0, 0},  {-8, 8, -120, -9, 6, 0, 0},  {-2, 3, 60, 0.5, 5, -0.5, 0},
    {9, 7, -150, 7, 5, 0, 0},
};

// The player stands aside at the corner; the ball rolls from the left half across the field.
const std::vector<Waypoint> kBallRolls{
    {-14, -9, 45, -10, 0, 1.0, 0}, {-14, -9, 45, -10, 2, 2.0, 0}, {-14, -9, 45, -10, -2, 3.0, 0},
    {-14, -9, 45, -8, 4, 4.0, -1}, {-14, -9, 45, -6, -4, 2.5, 2}, {-14, -9, 45, -12, 6, 5.0, -0.5},
};

std::optional<double> sceneTime(const std::string& payload) {
  const auto at = payload.find("(time ");
  if (at == std::string::npos) return std::nullopt;
  try {
    return std::stod(payload.substr(at + 6, 32));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string command(const Waypoint& w, const std::string& team, int unum) {
  char text[256];
  std::snprintf(text, sizeof text,
                "(playMode PlayOn)(agent (unum %d) (team %s) (move %.3f %.3f 0.4 %.1f))"
                "(ball (pos %.3f %.3f 0.042) (vel %.3f %.3f 0))",
                unum, team.c_str(), w.x, w.y, w.rotDeg, w.ballX, w.ballY, w.ballVx, w.ballVy);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"moves one player around a fixed course through roost-server's monitor port"};
  std::string host = "127.0.0.1", team = "Left";
  int port = 3200, unum = 1;
  double hold = 6, start = 3;
  bool ballRolls = false;
  app.add_option("--host", host, "server address")->capture_default_str();
  app.add_option("--port", port, "monitor port")->capture_default_str();
  app.add_option("--team", team, "Left or Right")
      ->check(CLI::IsMember({"Left", "Right"}))
      ->capture_default_str();
  app.add_option("--unum", unum, "uniform number of the player to move")->capture_default_str();
  app.add_option("--hold", hold, "simulated seconds at each waypoint")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--start", start, "simulated time of the first waypoint")->capture_default_str();
  app.add_flag("--ball-rolls", ballRolls, "roll the ball at several speeds instead of moving the player");
  CLI11_PARSE(app, argc, argv);

  using namespace std::chrono_literals;
  auto conn = roost::net::Connection::connect(host, static_cast<std::uint16_t>(port), 10s);
  if (!conn) {
    std::cerr << "roost-localization-course: cannot connect to " << host << ":" << port << ": "
              << conn.error() << "\n";
    return 1;
  }
  const auto& course = ballRolls ? kBallRolls : kPlayerCourse;
  std::size_t next = 0;
  for (;;) {
    const auto frame = conn->receiveFrame(60s);
    if (!frame.ok()) {
      std::cerr << "roost-localization-course: monitor connection: " << frame.reason << "\n";
      return 1;
    }
    const auto t = sceneTime(frame.payload);
    if (!t) continue;
    const double due = start + static_cast<double>(next) * hold;
    if (*t + 1e-6 < due) continue;
    if (next == course.size()) {
      (void)conn->sendFrame("(killsim)");
      std::printf("course done at t %.2f\n", *t);
      return 0;
    }
    const std::string text = command(course[next], team, unum);
    if (!conn->sendFrame(text).ok()) {
      std::cerr << "roost-localization-course: cannot send to the monitor port\n";
      return 1;
    }
    std::printf("t %.2f waypoint %zu: %s\n", *t, next, text.c_str());
    std::fflush(stdout);
    ++next;
  }
}
