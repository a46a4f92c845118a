#include "roost/world/team_message.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "roost/world/angles.hpp"

namespace roost::world {

namespace {

using Bits = unsigned __int128;

constexpr unsigned kTag = 0xB;
constexpr double kXRange = 16, kYRange = 12, kSpeedRange = 8;
constexpr double kSigmaBase = 0.02, kSigmaStep = 1.5, kAgeStep = 0.1;

constexpr bool inAlphabet(char c) {
  return isSayCharacter(c) && c != '"' && c != '\\';
}

constexpr std::array<char, 90> makeAlphabet() {
  std::array<char, 90> a{};
  std::size_t n = 0;
  for (int c = 0x21; c < 0x7F && n < a.size(); ++c) {
    if (inAlphabet(static_cast<char>(c))) a[n++] = static_cast<char>(c);
  }
  return a;
}
constexpr std::array<char, 90> kAlphabet = makeAlphabet();
static_assert(kAlphabet[89] == '~');

int digitOf(char c) {
  const auto it = std::find(kAlphabet.begin(), kAlphabet.end(), c);
  return it == kAlphabet.end() ? -1 : static_cast<int>(it - kAlphabet.begin());
}

class Writer {
 public:
  void put(std::uint64_t value, int bits) {
    bits_ = (bits_ << bits) | (value & ((std::uint64_t{1} << bits) - 1));
  }
  void putLinear(double v, double lo, double hi, int bits) {
    const double max = static_cast<double>((std::uint64_t{1} << bits) - 1);
    const double t = std::isfinite(v) ? std::clamp((v - lo) / (hi - lo), 0.0, 1.0) : 0.5;
    put(static_cast<std::uint64_t>(std::lround(t * max)), bits);
  }
  Bits bits() const { return bits_; }

 private:
  Bits bits_ = 0;
};

class Reader {
 public:
  Reader(Bits bits, int total) : bits_(bits), left_(total) {}
  std::uint64_t get(int bits) {
    left_ -= bits;
    return static_cast<std::uint64_t>((bits_ >> left_) & ((Bits{1} << bits) - 1));
  }
  double getLinear(double lo, double hi, int bits) {
    const double max = static_cast<double>((std::uint64_t{1} << bits) - 1);
    return lo + (hi - lo) * static_cast<double>(get(bits)) / max;
  }

 private:
  Bits bits_;
  int left_;
};

constexpr int kPayloadBits = 95;

unsigned checksum(Bits payload) {
  unsigned c = 0x5A;
  for (int i = 0; i < 12; ++i)
    c = (c * 31 + static_cast<unsigned>((payload >> (8 * i)) & 0xFF)) & 0xFF;
  return c;
}

unsigned sigmaCode(double sigma) {
  if (!(sigma < 1e6)) return 15;  // also NaN: as unsure as it gets
  const double k = std::log(std::max(sigma, kSigmaBase) / kSigmaBase) / std::log(kSigmaStep);
  return static_cast<unsigned>(std::clamp(std::lround(std::ceil(k - 1e-9)), 0L, 15L));
}
double sigmaValue(std::uint64_t code) {
  return kSigmaBase * std::pow(kSigmaStep, static_cast<double>(code));
}

}  // namespace

std::string encodeTeamMessage(const TeamMessage& m) {
  Writer w;
  w.put(kTag, 4);
  w.put(static_cast<std::uint64_t>(std::clamp(m.unum, 0, 15)), 4);
  w.putLinear(m.pose.position.x(), -kXRange, kXRange, 12);
  w.putLinear(m.pose.position.y(), -kYRange, kYRange, 12);
  const double heading = std::isfinite(m.pose.heading) ? normalizeAngle(m.pose.heading) : 0.0;
  w.put(static_cast<std::uint64_t>(std::lround((heading + kPi) / (2 * kPi) * 256)) & 0xFF, 8);
  w.put(sigmaCode(m.poseSigma), 4);
  w.put(m.fallen ? 1 : 0, 1);
  w.put(m.ball ? 1 : 0, 1);
  const TeamMessage::Ball ball = m.ball.value_or(TeamMessage::Ball{});
  w.putLinear(ball.position.x(), -kXRange, kXRange, 12);
  w.putLinear(ball.position.y(), -kYRange, kYRange, 12);
  w.putLinear(ball.velocity.x(), -kSpeedRange, kSpeedRange, 8);
  w.putLinear(ball.velocity.y(), -kSpeedRange, kSpeedRange, 8);
  w.put(sigmaCode(ball.sigma), 4);
  const double age = std::isfinite(ball.age) ? std::clamp(ball.age, 0.0, 10.0) : 10.0;
  w.put(static_cast<std::uint64_t>(std::clamp(std::lround(age / kAgeStep), 0L, 31L)), 5);
  Bits value = (w.bits() << 8) | checksum(w.bits());

  std::string out(kTeamMessageLength, kAlphabet[0]);
  for (std::size_t i = kTeamMessageLength; i-- > 0;) {
    out[i] = kAlphabet[static_cast<std::size_t>(value % kAlphabet.size())];
    value /= kAlphabet.size();
  }
  return out;
}

std::optional<TeamMessage> decodeTeamMessage(std::string_view text, std::string* error) {
  auto fail = [&](std::string why) -> std::optional<TeamMessage> {
    if (error) *error = std::move(why);
    return std::nullopt;
  };
  if (text.size() != kTeamMessageLength) {
    return fail("say message: length " + std::to_string(text.size()) + ", expected " +
                std::to_string(kTeamMessageLength));
  }
  Bits value = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int d = digitOf(text[i]);
    if (d < 0) return fail("say message: character " + std::to_string(i) + " is not in the alphabet");
    value = value * kAlphabet.size() + static_cast<unsigned>(d);
  }
  if ((value >> (kPayloadBits + 8)) != 0) return fail("say message: value out of range");
  const Bits payload = value >> 8;
  if (static_cast<unsigned>(value & 0xFF) != checksum(payload)) return fail("say message: bad checksum");

  Reader r(payload, kPayloadBits);
  if (r.get(4) != kTag) return fail("say message: not a Roost message (tag)");
  TeamMessage m;
  m.unum = static_cast<int>(r.get(4));
  m.pose.position.x() = r.getLinear(-kXRange, kXRange, 12);
  m.pose.position.y() = r.getLinear(-kYRange, kYRange, 12);
  m.pose.heading = normalizeAngle(static_cast<double>(r.get(8)) / 256 * 2 * kPi - kPi);
  m.poseSigma = sigmaValue(r.get(4));
  m.fallen = r.get(1) != 0;
  const bool hasBall = r.get(1) != 0;
  TeamMessage::Ball ball;
  ball.position.x() = r.getLinear(-kXRange, kXRange, 12);
  ball.position.y() = r.getLinear(-kYRange, kYRange, 12);
  ball.velocity.x() = r.getLinear(-kSpeedRange, kSpeedRange, 8);
  ball.velocity.y() = r.getLinear(-kSpeedRange, kSpeedRange, 8);
  ball.sigma = sigmaValue(r.get(4));
  ball.age = static_cast<double>(r.get(5)) * kAgeStep;
  if (hasBall) m.ball = ball;
  return m;
}

}  // namespace roost::world
