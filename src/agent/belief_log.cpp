#include "roost/agent/belief_log.hpp"

#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace roost::agent {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// A number, or null when it is not finite (JSON has no NaN).
void number(std::string& out, double v, int decimals) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  if (v == 0) v = 0;  // no "-0"
  fmt::format_to(std::back_inserter(out), "{:.{}f}", v, decimals);
}

void pose(std::string& out, const world::Field& field, const world::Pose2& own) {
  const Eigen::Vector2d p = field.toGlobal(own.position);
  out += '[';
  number(out, p.x(), 4);
  out += ',';
  number(out, p.y(), 4);
  out += ',';
  number(out, field.headingToGlobal(own.heading) * kDeg, 2);
  out += ']';
}

}  // namespace

std::string beliefLine(const world::WorldModel& world, const std::vector<std::string>& behaviorPath) {
  const world::Field& field = world.field();
  std::string out;
  out.reserve(256);
  out += "{\"t\":";
  number(out, world.time(), 2);
  fmt::format_to(std::back_inserter(out), ",\"unum\":{},\"team\":{},\"side\":\"{}\"", world.unum(),
                 nlohmann::json(world.teamName()).dump(), protocol::sideName(world.side()));

  out += ",\"pose\":";
  if (world.self().initialized())
    pose(out, field, world.pose());
  else
    out += "null";
  out += ",\"pose_sd\":";
  if (world.self().initialized()) {
    const Eigen::Matrix3d& c = world.self().covariance();
    out += '[';
    number(out, std::sqrt(c(0, 0)), 4);
    out += ',';
    number(out, std::sqrt(c(1, 1)), 4);
    out += ',';
    number(out, std::sqrt(c(2, 2)) * kDeg, 2);
    out += ']';
  } else {
    out += "null";
  }

  out += ",\"naive\":";
  if (const auto& naive = world.naive().estimate())
    pose(out, field, naive->pose);
  else
    out += "null";

  out += ",\"ball\":";
  if (world.ball().known()) {
    const Eigen::Vector2d b = field.toGlobal(world.ball().position());
    out += '[';
    number(out, b.x(), 4);
    out += ',';
    number(out, b.y(), 4);
    out += ']';
  } else {
    out += "null";
  }
  out += ",\"ball_seen_age\":";
  if (const auto seen = world.ballLastSeen())
    number(out, world.time() - *seen, 2);
  else
    out += "null";
  out += world.fallen() ? ",\"fallen\":true" : ",\"fallen\":false";
  // Every tracked player: which team, the number (0: not seen), where, lying or not, seconds since news.
  out += ",\"players\":[";
  bool first = true;
  for (const world::TrackedPlayer& tp : world.players().players()) {
    const Eigen::Vector2d g = field.toGlobal(tp.position);
    fmt::format_to(std::back_inserter(out), "{}{{\"mate\":{},\"id\":{},\"pos\":[", first ? "" : ",",
                   tp.teammate, tp.id);
    number(out, g.x(), 3);
    out += ',';
    number(out, g.y(), 3);
    out += tp.fallen ? "],\"fallen\":true,\"age\":" : "],\"fallen\":false,\"age\":";
    number(out, world.time() - tp.lastSeen, 2);
    out += '}';
    first = false;
  }
  out += ']';
  if (!behaviorPath.empty()) out += ",\"behavior\":" + nlohmann::json(behaviorPath).dump();
  out += '}';
  return out;
}

BeliefLog::BeliefLog(const std::string& path) : path_(path), out_(path, std::ios::out | std::ios::trunc) {
  if (!out_) throw std::runtime_error("belief log " + path + ": cannot open for writing");
}

void BeliefLog::write(const world::WorldModel& world, const std::vector<std::string>& behaviorPath) {
  out_ << beliefLine(world, behaviorPath) << '\n';
  out_.flush();
}

}  // namespace roost::agent
