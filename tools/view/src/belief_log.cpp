#include "roost/view/belief_log.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace roost::view {
namespace {

using nlohmann::json;

struct BadLine {
  std::string message;
};

// Fills out[0..n) from an array of n numbers; false for null (or a null inside, which is not finite).
bool numbers(const json& j, const char* key, double* out, std::size_t n) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return false;
  if (!it->is_array() || it->size() < n)
    throw BadLine{std::string("'") + key + "' is not null or an array of " + std::to_string(n) + " numbers"};
  for (std::size_t i = 0; i < n; ++i) {
    if ((*it)[i].is_null()) return false;
    if (!(*it)[i].is_number()) throw BadLine{std::string("'") + key + "' holds a non-number"};
    out[i] = (*it)[i].get<double>();
  }
  return true;
}

std::string behaviorPath(const json& j) {
  const auto it = j.find("behavior");
  if (it == j.end() || it->is_null()) return "";
  if (it->is_string()) return it->get<std::string>();
  if (!it->is_array()) throw BadLine{"'behavior' is not a string or an array of names"};
  std::string path;
  for (const json& name : *it) {
    if (!name.is_string()) throw BadLine{"'behavior' holds a non-string"};
    if (!path.empty()) path += " > ";
    path += name.get<std::string>();
  }
  return path;
}

Belief belief(const json& j, std::string& side, int& unum) {
  if (!j.is_object()) throw BadLine{"the line is not a JSON object"};
  Belief b;
  const auto t = j.find("t");
  if (t == j.end() || !t->is_number() || !std::isfinite(t->get<double>()))
    throw BadLine{"'t' is not a number"};
  b.centis = std::lround(t->get<double>() * 100);
  if (const auto s = j.find("side"); s != j.end() && s->is_string() && (*s == "left" || *s == "right"))
    side = s->get<std::string>();
  if (const auto u = j.find("unum"); u != j.end() && u->is_number_integer() && u->get<int>() > 0)
    unum = u->get<int>();
  double v[3];
  if (numbers(j, "pose", v, 3)) {
    b.hasPose = true;
    b.x = v[0];
    b.y = v[1];
    b.headingDeg = v[2];
    if (numbers(j, "pose_sd", v, 3)) {
      b.sdX = v[0];
      b.sdY = v[1];
      b.sdHeadingDeg = v[2];
    }
  }
  if (numbers(j, "ball", v, 2)) {
    b.hasBall = true;
    b.ballX = v[0];
    b.ballY = v[1];
  }
  if (const auto a = j.find("ball_seen_age"); a != j.end() && a->is_number())
    b.ballSeenAge = a->get<double>();
  if (const auto f = j.find("fallen"); f != j.end() && f->is_boolean()) b.fallen = f->get<bool>();
  b.behavior = behaviorPath(j);
  return b;
}

}  // namespace

BeliefTrack readBeliefLog(std::istream& in, const std::string& source) {
  BeliefTrack track;
  track.source = source;
  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const bool complete = !in.eof();
    const json j = json::parse(text, nullptr, false);
    try {
      if (j.is_discarded())
        throw BadLine{complete ? "not valid JSON" : "truncated: the file ends in the middle of a line"};
      track.beliefs.push_back(belief(j, track.side, track.unum));
    } catch (const BadLine& bad) {
      track.error = LogError(source, line, bad.message);
      break;
    }
  }
  if (!track.error && (track.side.empty() || track.unum == 0))
    track.error = LogError(source, line, "no line names the agent's side and uniform number");
  return track;
}

std::vector<BeliefTrack> readBeliefDir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw std::runtime_error(dir.string() + ": not a folder");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".jsonl") files.push_back(entry.path());
  if (ec) throw std::runtime_error(dir.string() + ": " + ec.message());
  std::sort(files.begin(), files.end());
  std::vector<BeliefTrack> tracks;
  for (const auto& path : files) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path.string() + ": cannot open");
    tracks.push_back(readBeliefLog(in, path.string()));
  }
  return tracks;
}

}  // namespace roost::view
