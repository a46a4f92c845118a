#pragma once
// The JSON Lines game log of roost-server: one object per simulated cycle (format in docs/game-log.md).
// Numbers are printed with a fixed number of decimals so that the same match gives the same bytes.

#include <array>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace roost::server {

struct LoggedAgent {
  std::string team;  // "left" or "right"
  std::string teamName;
  int unum = 0;
  int robotType = 0;
  std::array<double, 3> pos{};             // torso centre, field coordinates, m
  std::array<double, 4> quat{1, 0, 0, 0};  // torso orientation w, x, y, z
  bool fallen = false;
  std::vector<std::pair<std::string, double>> jointsDeg;  // only with --log-joints
};

struct LoggedCycle {
  double time = 0;      // simulation time, s
  double gameTime = 0;  // referee clock, s
  std::string mode;
  std::array<int, 2> score{};
  std::array<double, 3> ball{};
  std::vector<LoggedAgent> agents;
  std::vector<std::string> events;  // free text: joins, leaves, play mode changes, goals
};

// Formats one cycle as a single line of JSON (without the newline).
std::string formatLogLine(const LoggedCycle& cycle);

class GameLog {
 public:
  GameLog() = default;
  // Opens (truncates) the file; throws std::runtime_error naming it when it cannot be written.
  explicit GameLog(const std::string& path);
  ~GameLog();
  GameLog(const GameLog&) = delete;
  GameLog& operator=(const GameLog&) = delete;

  // Opens (truncates) the file, closing any file open before.
  void open(const std::string& path);
  bool isOpen() const { return file_ != nullptr; }
  void write(const LoggedCycle& cycle);
  void flush();
  void close();

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace roost::server
