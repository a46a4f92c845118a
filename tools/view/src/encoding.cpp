#include "roost/view/encoding.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roost::view {
namespace {

using nlohmann::json;

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

template <class T>
std::string encodeLittleEndian(const std::vector<T>& values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * sizeof(T));
  for (T v : values) {
    auto u = static_cast<std::make_unsigned_t<T>>(v);
    for (std::size_t i = 0; i < sizeof(T); ++i)
      bytes.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
  }
  return base64(bytes);
}

std::int16_t clampToInt16(double v) {
  return static_cast<std::int16_t>(std::clamp(std::lround(v), -32767L, 32767L));
}

std::int32_t centis(double t) {
  return std::isfinite(t) ? static_cast<std::int32_t>(std::lround(t * 100)) : -1;
}

}  // namespace

std::string base64(std::span<const std::uint8_t> bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t n = bytes[i] << 16 | bytes[i + 1] << 8 | bytes[i + 2];
    for (int s = 18; s >= 0; s -= 6)
      out += kAlphabet[(n >> s) & 63];
  }
  if (i + 1 == bytes.size()) {
    const std::uint32_t n = bytes[i] << 16;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const std::uint32_t n = bytes[i] << 16 | bytes[i + 1] << 8;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += '=';
  }
  return out;
}

std::vector<std::uint8_t> unbase64(const std::string& text) {
  if (text.size() % 4 != 0) throw std::invalid_argument("base64: length is not a multiple of 4");
  std::vector<std::uint8_t> out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t n = 0;
    int pad = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const char c = text[i + k];
      const char* at = std::find(kAlphabet, kAlphabet + 64, c);
      if (c == '=' && i + 4 == text.size() && k >= 2) {
        ++pad;
        n <<= 6;
        continue;
      }
      if (at == kAlphabet + 64 || pad > 0)
        throw std::invalid_argument("base64: bad character at byte " + std::to_string(i + k));
      n = n << 6 | static_cast<std::uint32_t>(at - kAlphabet);
    }
    out.push_back(static_cast<std::uint8_t>(n >> 16));
    if (pad < 2) out.push_back(static_cast<std::uint8_t>(n >> 8));
    if (pad < 1) out.push_back(static_cast<std::uint8_t>(n));
  }
  return out;
}

std::int16_t quantiseMetres(double m) {
  return std::isfinite(m) ? clampToInt16(m * 1000) : kMissing;
}

std::int16_t quantiseDegrees(double deg) {
  if (!std::isfinite(deg)) return kMissing;
  double d = std::remainder(deg, 360.0);
  if (d <= -180) d += 360;
  return clampToInt16(d * 100);
}

MatchEncoder::MatchEncoder(std::string source, int stride) : source_(std::move(source)), stride_(stride) {
  if (stride < 1) throw std::invalid_argument("the frame stride must be at least 1");
}

MatchEncoder::Slot& MatchEncoder::slot(const RobotState& robot) {
  const auto key = std::make_pair(robot.side, robot.unum);
  auto it = slotIndex_.find(key);
  if (it == slotIndex_.end()) {
    it = slotIndex_.emplace(key, slots_.size()).first;
    Slot s{robot.side, robot.unum, robot.type, {}, {}};
    // Frames before the robot joined: absent.
    s.pose.assign(3 * (times_.size() - 1), 0);
    s.flags.assign(times_.size() - 1, 0);
    slots_.push_back(std::move(s));
  }
  return slots_[it->second];
}

void MatchEncoder::add(const Cycle& c) {
  const std::int32_t t = centis(c.t);
  if (c.mode != lastMode_) {
    modes_.push_back({t, c.mode});
    lastMode_ = c.mode;
  }
  if (c.scoreLeft != lastLeft_ || c.scoreRight != lastRight_) {
    scores_.push_back({t, c.scoreLeft, c.scoreRight});
    lastLeft_ = c.scoreLeft;
    lastRight_ = c.scoreRight;
  }
  for (const auto& e : c.events)
    events_.push_back({t, e});
  for (const auto& r : c.robots)
    if (!r.team.empty()) teams_[r.side] = r.team;
  const bool keep = cycles_++ % static_cast<std::size_t>(stride_) == 0;
  if (!keep) return;

  frameAt_.emplace(t, times_.size());
  times_.push_back(t);
  gameTimes_.push_back(centis(c.gameTime));
  for (double b : c.ball)
    ball_.push_back(quantiseMetres(b));
  for (const auto& r : c.robots) {
    Slot& s = slot(r);
    if (s.flags.size() == times_.size()) continue;  // the same robot twice in a cycle: the first counts
    s.type = r.type;
    s.pose.push_back(quantiseMetres(r.x));
    s.pose.push_back(quantiseMetres(r.y));
    s.pose.push_back(quantiseDegrees(r.headingDeg));
    const bool present = std::isfinite(r.x) && std::isfinite(r.y);
    s.flags.push_back(static_cast<std::uint8_t>((present ? 1 : 0) | (r.fallen ? 2 : 0)));
  }
  for (auto& s : slots_) {
    if (s.flags.size() == times_.size()) continue;  // robots that left: absent
    s.pose.insert(s.pose.end(), 3, 0);
    s.flags.push_back(0);
  }
}

void MatchEncoder::addBeliefs(const BeliefTrack& track) {
  std::vector<std::int16_t> values(kBeliefValues * times_.size(), kMissing);
  json behaviors = json::array();
  std::string lastBehavior;
  std::size_t matched = 0;
  for (const Belief& b : track.beliefs) {
    if (b.behavior != lastBehavior) {
      behaviors.push_back({b.centis, b.behavior});
      lastBehavior = b.behavior;
    }
    const auto it = frameAt_.find(b.centis);
    if (it == frameAt_.end()) continue;
    ++matched;
    std::int16_t* v = &values[kBeliefValues * it->second];
    if (b.hasPose) {
      v[0] = quantiseMetres(b.x);
      v[1] = quantiseMetres(b.y);
      v[2] = quantiseDegrees(b.headingDeg);
      v[3] = quantiseMetres(b.sdX);
      v[4] = quantiseMetres(b.sdY);
      v[5] = std::isfinite(b.sdHeadingDeg) ? clampToInt16(b.sdHeadingDeg * 100) : kMissing;
    }
    if (b.hasBall) {
      v[6] = quantiseMetres(b.ballX);
      v[7] = quantiseMetres(b.ballY);
    }
    v[8] = b.ballSeenAge >= 0 && std::isfinite(b.ballSeenAge) ? clampToInt16(b.ballSeenAge * 100) : kMissing;
    v[9] = b.fallen ? 1 : 0;
  }
  beliefs_.push_back({{"source", track.source},
                      {"side", track.side},
                      {"unum", track.unum},
                      {"lines", track.beliefs.size()},
                      {"matched", matched},
                      {"values", encodeLittleEndian(values)},
                      {"behaviors", behaviors}});
}

json MatchEncoder::finish() const {
  std::vector<std::int16_t> poses;
  std::vector<std::uint8_t> flags;
  json slots = json::array();
  for (const auto& s : slots_) {
    poses.insert(poses.end(), s.pose.begin(), s.pose.end());
    flags.insert(flags.end(), s.flags.begin(), s.flags.end());
    slots.push_back({{"side", s.side}, {"unum", s.unum}, {"type", s.type}});
  }
  json teams = json::object();
  for (const auto& [side, name] : teams_)
    teams[side] = name;
  return {{"format", 1},
          {"source", source_},
          {"stride", stride_},
          {"cycles", cycles_},
          {"frames", times_.size()},
          {"teams", teams},
          {"t", encodeLittleEndian(times_)},
          {"gameTime", encodeLittleEndian(gameTimes_)},
          {"ball", encodeLittleEndian(ball_)},
          {"slots", slots},
          {"poses", encodeLittleEndian(poses)},
          {"flags", base64(flags)},
          {"modes", modes_},
          {"scores", scores_},
          {"events", events_},
          {"beliefs", beliefs_},
          {"problems", problems_}};
}

}  // namespace roost::view
