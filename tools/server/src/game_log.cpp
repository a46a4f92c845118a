#include "roost/server/game_log.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string_view>

namespace roost::server {

namespace {

void appendEscaped(std::string& out, const std::string& text) {
  out.push_back('"');
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<int>(c));
        else
          out.push_back(c);
    }
  }
  out.push_back('"');
}

// Fixed decimals; "-0.0000" is printed as "0.0000" so that the sign of a zero never differs between runs.
void appendNumber(std::string& out, double value, int decimals) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  // Formatted into a stack buffer: the log writes ~180 numbers a cycle, a string each would be an allocation.
  char buffer[64];
  const auto result = fmt::format_to_n(buffer, sizeof buffer, "{:.{}f}", value, decimals);
  std::string large;  // only for absurd magnitudes (an exploding simulation)
  if (result.size > sizeof buffer) large = fmt::format("{:.{}f}", value, decimals);
  const std::string_view s = large.empty() ? std::string_view(buffer, result.size) : std::string_view(large);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string_view::npos)
    out.append(s.substr(1));
  else
    out.append(s);
}

template <std::size_t N>
void appendArray(std::string& out, const std::array<double, N>& values, int decimals) {
  out.push_back('[');
  for (std::size_t i = 0; i < N; ++i) {
    if (i) out.push_back(',');
    appendNumber(out, values[i], decimals);
  }
  out.push_back(']');
}

}  // namespace

std::string formatLogLine(const LoggedCycle& c) {
  std::string out;
  out.reserve(256 + 160 * c.agents.size());
  out += "{\"t\":";
  appendNumber(out, c.time, 2);
  out += ",\"game_time\":";
  appendNumber(out, c.gameTime, 2);
  out += ",\"mode\":";
  appendEscaped(out, c.mode);
  fmt::format_to(std::back_inserter(out), ",\"score\":[{},{}],\"ball\":", c.score[0], c.score[1]);
  appendArray(out, c.ball, 4);
  out += ",\"agents\":[";
  for (std::size_t i = 0; i < c.agents.size(); ++i) {
    const auto& a = c.agents[i];
    if (i) out.push_back(',');
    out += "{\"team\":";
    appendEscaped(out, a.team);
    out += ",\"name\":";
    appendEscaped(out, a.teamName);
    fmt::format_to(std::back_inserter(out), ",\"unum\":{},\"type\":{},\"pos\":", a.unum, a.robotType);
    appendArray(out, a.pos, 4);
    out += ",\"quat\":";
    appendArray(out, a.quat, 5);
    out += a.fallen ? ",\"fallen\":true" : ",\"fallen\":false";
    if (!a.jointsDeg.empty()) {
      out += ",\"joints\":{";
      for (std::size_t j = 0; j < a.jointsDeg.size(); ++j) {
        if (j) out.push_back(',');
        appendEscaped(out, a.jointsDeg[j].first);
        out.push_back(':');
        appendNumber(out, a.jointsDeg[j].second, 2);
      }
      out.push_back('}');
    }
    out.push_back('}');
  }
  out.push_back(']');
  if (!c.events.empty()) {
    out += ",\"events\":[";
    for (std::size_t i = 0; i < c.events.size(); ++i) {
      if (i) out.push_back(',');
      appendEscaped(out, c.events[i]);
    }
    out.push_back(']');
  }
  out.push_back('}');
  return out;
}

GameLog::GameLog(const std::string& path) {
  open(path);
}

void GameLog::open(const std::string& path) {
  close();
  path_ = path;
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot write the game log " + path);
}

GameLog::~GameLog() {
  close();
}

void GameLog::write(const LoggedCycle& cycle) {
  if (!file_) return;
  const std::string line = formatLogLine(cycle);
  std::fwrite(line.data(), 1, line.size(), file_);
  std::fputc('\n', file_);
}

void GameLog::flush() {
  if (file_) std::fflush(file_);
}

void GameLog::close() {
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
}

}  // namespace roost::server
