#include "roost/view/game_log.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <nlohmann/json.hpp>

namespace roost::view {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct BadLine {
  std::string message;
};

const json& field(const json& object, const char* key, const char* what) {
  const auto it = object.find(key);
  if (it == object.end()) throw BadLine{std::string(what) + " has no '" + key + "'"};
  return *it;
}

// A number, or NaN for null (the log writes values that are not finite as null).
double number(const json& object, const char* key, const char* what) {
  const json& v = field(object, key, what);
  if (v.is_null()) return kNaN;
  if (!v.is_number()) throw BadLine{std::string(what) + ": '" + key + "' is not a number"};
  return v.get<double>();
}

double finiteNumber(const json& object, const char* key, const char* what) {
  const double v = number(object, key, what);
  if (!std::isfinite(v)) throw BadLine{std::string(what) + ": '" + key + "' is null"};
  return v;
}

int integer(const json& v, const std::string& what) {
  if (!v.is_number_integer()) throw BadLine{what + " is not an integer"};
  return v.get<int>();
}

void vector(const json& object, const char* key, const char* what, double* out, std::size_t n) {
  const json& v = field(object, key, what);
  if (!v.is_array() || v.size() != n)
    throw BadLine{std::string(what) + ": '" + key + "' is not an array of " + std::to_string(n) + " numbers"};
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i].is_null()) {
      out[i] = kNaN;
    } else if (v[i].is_number()) {
      out[i] = v[i].get<double>();
    } else {
      throw BadLine{std::string(what) + ": '" + key + "' holds a non-number"};
    }
  }
}

RobotState robot(const json& a) {
  if (!a.is_object()) throw BadLine{"an entry of 'agents' is not an object"};
  RobotState r;
  const json& side = field(a, "team", "an agent");
  if (!side.is_string() || (side != "left" && side != "right"))
    throw BadLine{"an agent's 'team' is not \"left\" or \"right\""};
  r.side = side.get<std::string>();
  r.unum = integer(field(a, "unum", "an agent"), "an agent's 'unum'");
  if (r.unum < 0 || r.unum > 99)
    throw BadLine{"an agent's 'unum' " + std::to_string(r.unum) + " is out of range"};
  if (const auto it = a.find("type"); it != a.end()) r.type = integer(*it, "an agent's 'type'");
  if (const auto it = a.find("name"); it != a.end() && it->is_string()) r.team = it->get<std::string>();
  double pos[3], q[4];
  vector(a, "pos", "an agent", pos, 3);
  vector(a, "quat", "an agent", q, 4);
  r.x = pos[0];
  r.y = pos[1];
  r.z = pos[2];
  r.headingDeg = headingFromQuat(q[0], q[1], q[2], q[3]);
  if (const auto it = a.find("fallen"); it != a.end()) {
    if (!it->is_boolean()) throw BadLine{"an agent's 'fallen' is not true or false"};
    r.fallen = it->get<bool>();
  }
  return r;
}

}  // namespace

LogError::LogError(std::string source, std::size_t line, const std::string& message)
    : std::runtime_error(source + ":" + std::to_string(line) + ": " + message),
      source_(std::move(source)),
      line_(line),
      message_(message) {}

double headingFromQuat(double w, double x, double y, double z) {
  const double fx = 2 * (x * y - w * z), fy = 1 - 2 * (x * x + z * z);
  return std::atan2(fy, fx) * 180.0 / std::numbers::pi;
}

Cycle parseCycle(std::string_view text, const std::string& source, std::size_t line) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte is where the parser stopped; its own message repeats the line we already name.
    throw LogError(source, line, "not valid JSON at byte " + std::to_string(e.byte) + " of the line");
  }
  try {
    if (!j.is_object()) throw BadLine{"the line is not a JSON object"};
    Cycle c;
    c.t = finiteNumber(j, "t", "the cycle");
    c.gameTime = number(j, "game_time", "the cycle");
    const json& mode = field(j, "mode", "the cycle");
    if (!mode.is_string()) throw BadLine{"'mode' is not a string"};
    c.mode = mode.get<std::string>();
    const json& score = field(j, "score", "the cycle");
    if (!score.is_array() || score.size() != 2) throw BadLine{"'score' is not [left, right]"};
    c.scoreLeft = integer(score[0], "'score'[0]");
    c.scoreRight = integer(score[1], "'score'[1]");
    vector(j, "ball", "the cycle", c.ball, 3);
    const json& agents = field(j, "agents", "the cycle");
    if (!agents.is_array()) throw BadLine{"'agents' is not an array"};
    c.robots.reserve(agents.size());
    for (const json& a : agents)
      c.robots.push_back(robot(a));
    if (const auto it = j.find("events"); it != j.end()) {
      if (!it->is_array()) throw BadLine{"'events' is not an array"};
      for (const json& e : *it) {
        if (!e.is_string()) throw BadLine{"an entry of 'events' is not a string"};
        c.events.push_back(e.get<std::string>());
      }
    }
    return c;
  } catch (const BadLine& bad) {
    throw LogError(source, line, bad.message);
  } catch (const json::exception& e) {
    throw LogError(source, line, e.what());
  }
}

ReadResult readGameLog(std::istream& in, const std::string& source,
                       const std::function<void(const Cycle&)>& onCycle) {
  ReadResult result;
  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const bool complete = !in.eof();  // getline hit a newline
    try {
      onCycle(parseCycle(text, source, line));
      ++result.cycles;
    } catch (const LogError& e) {
      if (!complete)
        result.error =
            LogError(source, line, "truncated: the file ends in the middle of a cycle (" + e.message() + ")");
      else
        result.error = e;
      return result;
    }
  }
  if (result.cycles == 0 && !result.error) result.error = LogError(source, line, "no cycles in the log");
  return result;
}

}  // namespace roost::view
