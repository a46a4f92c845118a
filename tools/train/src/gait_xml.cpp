#include "roost/train/gait_xml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "roost/motion/posture.hpp"

namespace roost::train {

namespace {

const char* inputName(motion::GaitInput input) {
  switch (input) {
    case motion::GaitInput::kVx:
      return "vx";
    case motion::GaitInput::kVy:
      return "vy";
    case motion::GaitInput::kOmega:
      return "omega";
    case motion::GaitInput::kBase:
      return "base";
  }
  return "vx";
}

std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0;
  return fmt::format("{:.10g}", v);
}

std::string safeComment(std::string s) {
  for (std::size_t p = s.find("--"); p != std::string::npos; p = s.find("--"))
    s.replace(p, 2, "- -");
  return s;
}

}  // namespace

motion::GaitInput taskInput(Task task) {
  switch (task) {
    case Task::kSideways:
      return motion::GaitInput::kVy;
    case Task::kTurning:
      return motion::GaitInput::kOmega;
    default:
      return motion::GaitInput::kVx;
  }
}

std::string gaitXml(const GaitDescription& g) {
  const auto& rest = motion::walkReadyPosture();
  std::string out = "<?xml version=\"1.0\"?>\n";
  if (!g.comment.empty()) out += "<!--\n" + safeComment(g.comment) + "\n-->\n";
  out += fmt::format("<gait name=\"{}\" frequency=\"{}\" ramp=\"0.5\" rest=\"walk_ready\">\n", g.name,
                     num(g.frequency));
  auto axis = [&](motion::GaitInput in, double full, double other) { return g.input == in ? full : other; };
  const double maxRate = g.input == motion::GaitInput::kOmega ? 100.0 : 50.0;
  const double rate = std::clamp(g.speed / g.startTime, 1e-3, maxRate);
  out += fmt::format(
      "  <speed vx=\"{}\" vy=\"{}\" omega=\"{}\"/>\n", num(axis(motion::GaitInput::kVx, g.speed, 1)),
      num(axis(motion::GaitInput::kVy, g.speed, 1)), num(axis(motion::GaitInput::kOmega, g.speed, 1)));
  out +=
      fmt::format("  <rate vx=\"{}\" vy=\"{}\" omega=\"{}\"/>\n", num(axis(motion::GaitInput::kVx, rate, 1)),
                  num(axis(motion::GaitInput::kVy, rate, 1)), num(axis(motion::GaitInput::kOmega, rate, 1)));
  out += "  <!-- A zero request holds the rest posture. -->\n  <pattern input=\"base\">\n";
  for (const auto& j : g.joints) {
    out += fmt::format("    <joint name=\"{}\"><term offset=\"{}\"/></joint>\n",
                       robot::joint(j.joint).perceptor, num(robot::radToDeg(rest[robot::index(j.joint)])));
  }
  out += "  </pattern>\n";
  out += fmt::format(
      "  <!-- At full request: target = sum of A sin(2 pi f t + phase) + C (the first term's offset is "
      "relative "
      "to rest). -->\n  <pattern input=\"{}\" scale=\"positive\">\n",
      inputName(g.input));
  for (const auto& j : g.joints) {
    out += fmt::format("    <joint name=\"{}\">", robot::joint(j.joint).perceptor);
    const double restDeg = robot::radToDeg(rest[robot::index(j.joint)]);
    double offset = -restDeg;
    for (const auto& t : j.terms)
      offset += t.offset;
    bool first = true;
    for (const auto& t : j.terms) {
      out += fmt::format("<term amp=\"{}\" freq=\"{}\" phase=\"{}\" offset=\"{}\"/>", num(t.amp), num(t.freq),
                         num(t.phase), num(first ? offset : 0.0));
      first = false;
    }
    if (j.terms.empty()) out += fmt::format("<term offset=\"{}\"/>", num(offset));
    out += "</joint>\n";
  }
  out += "  </pattern>\n</gait>\n";
  return out;
}

std::vector<JointTerms> collapseGait(const motion::Gait& gait, motion::GaitInput input) {
  std::array<double, 3> s{};
  if (input != motion::GaitInput::kBase) s[static_cast<std::size_t>(input) - 1] = 1.0;
  std::vector<JointTerms> out;
  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
    if ((gait.owned & (1u << i)) == 0) continue;
    const auto id = robot::jointAt(i);
    std::vector<std::pair<double, std::complex<double>>> waves;  // Hz, phasor (deg)
    double offset = 0;
    auto add = [&](const motion::GaitJointPattern& p, double w) {
      for (const auto& t : p.terms) {
        offset += w * robot::radToDeg(t.offset);
        const double hz = t.omega / (2 * robot::kPi);
        const auto phasor = std::polar(w * robot::radToDeg(t.amplitude), t.phase);
        if (hz <= 0) {
          offset += phasor.imag();  // A sin(theta) is a constant
          continue;
        }
        auto it = std::find_if(waves.begin(), waves.end(),
                               [&](const auto& x) { return std::abs(x.first - hz) < 1e-9; });
        if (it == waves.end())
          waves.emplace_back(hz, phasor);
        else
          it->second += phasor;
      }
    };
    bool inBase = false;
    for (const auto& p : gait.patterns) {
      const double w = p.input == motion::GaitInput::kBase
                           ? 1.0
                           : motion::gaitWeight(p.scale, s[static_cast<std::size_t>(p.input) - 1]);
      for (const auto& jp : p.joints) {
        if (jp.joint != id) continue;
        if (p.input == motion::GaitInput::kBase) inBase = true;
        if (w != 0) add(jp, w);
      }
    }
    if (!inBase) offset += robot::radToDeg(gait.rest[i]);
    JointTerms jt{id, {}};
    for (const auto& [hz, ph] : waves) {
      if (std::abs(ph) < 1e-9) continue;
      jt.terms.push_back({std::abs(ph), hz, robot::radToDeg(std::arg(ph)), 0});
    }
    std::stable_sort(jt.terms.begin(), jt.terms.end(),
                     [](const Term& a, const Term& b) { return a.amp > b.amp; });
    if (jt.terms.empty()) jt.terms.push_back({0, 0, 0, 0});
    jt.terms.front().offset = offset;
    out.push_back(std::move(jt));
  }
  return out;
}

}  // namespace roost::train
