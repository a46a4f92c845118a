#include "roost/server/match_summary.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace roost::server {

void MatchSummary::recordPlayer(const LoggedAgent& a) {
  Player& p = players_[{a.team, a.unum}];
  p.teamName = a.teamName;
  p.robotType = a.robotType;
  ++p.cycles;
  if (a.fallen && !p.fallen) ++p.falls;
  p.fallen = a.fallen;
  p.lowestTorso = std::min(p.lowestTorso, a.pos[2]);
  p.lastPos = a.pos;
  if (a.team == "left") teamLeft_ = a.teamName;
  if (a.team == "right") teamRight_ = a.teamName;
}

void MatchSummary::recordCycle(const LoggedCycle& c) {
  if (firstTime_ < 0) firstTime_ = c.time;
  time_ = c.time;
  gameTime_ = c.gameTime;
  mode_ = c.mode;
  score_ = c.score;
  for (const auto& e : c.events) {
    if (e.rfind("goal ", 0) == 0) goals_.push_back(e);
  }
}

std::string MatchSummary::format() const {
  std::string out;
  const double played = firstTime_ < 0 ? 0 : time_ - firstTime_ + 0.02;
  out += fmt::format("match over after {:.2f} simulated s (game time {:.2f}, {})\n", played, gameTime_,
                     mode_.empty() ? "no cycle played" : mode_);
  out += fmt::format("final score: {} {} - {} {}\n", teamLeft_.empty() ? "(left)" : teamLeft_, score_[0],
                     score_[1], teamRight_.empty() ? "(right)" : teamRight_);
  for (const auto& g : goals_)
    out += "  " + g + "\n";
  for (const auto& [key, p] : players_) {
    const auto& [side, unum] = key;
    out += fmt::format(
        "  {:<5} {} #{} (type {}): played {:.2f} s, {} fall{}, lowest torso {:.3f} m, {} at ({:.2f}, "
        "{:.2f})\n",
        side, p.teamName, unum, p.robotType, p.cycles * 0.02, p.falls, p.falls == 1 ? "" : "s", p.lowestTorso,
        p.fallen ? "lying" : "upright", p.lastPos[0], p.lastPos[1]);
  }
  return out;
}

}  // namespace roost::server
