#include "roost/motion/gait_loader.hpp"

#include <libxml/tree.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "roost/motion/posture.hpp"
#include "roost/xml/document.hpp"
#include "roost/xml/node.hpp"
#include "roost/xml/reader.hpp"

namespace roost::motion {

namespace {

using robot::degToRad;

using xml::name;

// The gait file's reader: the shared xml::Reader, whose first problem is thrown as a MotionFileError.
class Reader {
 public:
  explicit Reader(const std::string& source)
      : xml_(source, [](xml::Problem p) { throw MotionFileError(p.file, p.line, p.message); }) {}

  [[noreturn]] void fail(const xmlNode* n, const std::string& what) const {
    throw MotionFileError(xml_.file(), xml::line(n), what);
  }

  void allowOnly(const xmlNode* n, std::initializer_list<std::string_view> allowed) const {
    xml_.allowOnly(n, allowed);
  }

  std::optional<std::string> attr(const xmlNode* n, const char* key) const { return xml::attribute(n, key); }

  std::string requiredAttr(const xmlNode* n, const char* key) const {
    auto v = attr(n, key);
    if (!v) fail(n, "<" + std::string(name(n)) + "> needs attribute '" + key + "'");
    return *v;
  }

  // A finite number in [lo, hi]; `fallback` when the attribute is absent (nullopt: required).
  double number(const xmlNode* n, const char* key, double lo, double hi,
                std::optional<double> fallback) const {
    if (!fallback) return xml_.requiredNumber(n, key, lo, hi);
    return xml_.number(n, key, lo, hi).value_or(*fallback);
  }

  // "true"/"false", and "1"/"0" which gait files have always accepted.
  bool boolean(const xmlNode* n, const char* key, bool fallback) const {
    const auto v = attr(n, key);
    if (!v) return fallback;
    if (*v == "1") return true;
    if (*v == "0") return false;
    return xml_.boolean(n, key).value_or(fallback);
  }

 private:
  xml::Reader xml_;
};

std::vector<const xmlNode*> elements(const xmlNode* parent, const Reader& r) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = parent->children; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) {
      out.push_back(c);
    } else if (c->type == XML_TEXT_NODE) {
      const auto* t = reinterpret_cast<const char*>(c->content);
      for (; t && *t; ++t) {
        if (!std::isspace(static_cast<unsigned char>(*t)))
          r.fail(c, "unexpected text in <" + std::string(name(parent)) + ">");
      }
    }
  }
  return out;
}

GaitTerm readTerm(const xmlNode* n, const Reader& r, double frequency) {
  r.allowOnly(n, {"amp", "phase", "offset", "harmonic", "freq"});
  GaitTerm t;
  t.amplitude = degToRad(r.number(n, "amp", -180, 180, 0.0));
  t.phase = degToRad(r.number(n, "phase", -720, 720, 0.0));
  t.offset = degToRad(r.number(n, "offset", -180, 180, 0.0));
  const bool hasHarmonic = r.attr(n, "harmonic").has_value();
  const bool hasFreq = r.attr(n, "freq").has_value();
  if (hasHarmonic && hasFreq) r.fail(n, "<term> takes 'harmonic' or 'freq', not both");
  const double hz =
      hasFreq ? r.number(n, "freq", 0, 20, std::nullopt) : frequency * r.number(n, "harmonic", 0, 8, 1.0);
  t.omega = 2 * robot::kPi * hz;
  return t;
}

GaitPattern readPattern(const xmlNode* n, const Reader& r, double frequency) {
  r.allowOnly(n, {"input", "scale"});
  GaitPattern p;
  p.sourceLine = static_cast<int>(n->line);
  const auto input = r.attr(n, "input").value_or("base");
  if (input == "base")
    p.input = GaitInput::kBase;
  else if (input == "vx")
    p.input = GaitInput::kVx;
  else if (input == "vy")
    p.input = GaitInput::kVy;
  else if (input == "omega")
    p.input = GaitInput::kOmega;
  else
    r.fail(n, "input must be base, vx, vy or omega, got '" + input + "'");
  const auto scale = r.attr(n, "scale").value_or("signed");
  if (p.input == GaitInput::kBase && r.attr(n, "scale")) r.fail(n, "the base pattern takes no 'scale'");
  if (scale == "signed")
    p.scale = GaitScale::kSigned;
  else if (scale == "positive")
    p.scale = GaitScale::kPositive;
  else if (scale == "negative")
    p.scale = GaitScale::kNegative;
  else if (scale == "abs")
    p.scale = GaitScale::kAbs;
  else
    r.fail(n, "scale must be signed, positive, negative or abs, got '" + scale + "'");

  std::set<robot::JointId> seen;
  for (const xmlNode* j : elements(n, r)) {
    if (name(j) != "joint") r.fail(j, "expected <joint> in <pattern>, got <" + std::string(name(j)) + ">");
    r.allowOnly(j, {"name"});
    const auto jn = r.requiredAttr(j, "name");
    const auto id = robot::jointByPerceptor(jn);
    if (!id) r.fail(j, "unknown joint '" + jn + "'");
    if (!seen.insert(*id).second) r.fail(j, "joint '" + jn + "' appears twice in this pattern");
    GaitJointPattern jp{*id, {}};
    for (const xmlNode* t : elements(j, r)) {
      if (name(t) != "term") r.fail(t, "expected <term> in <joint>, got <" + std::string(name(t)) + ">");
      jp.terms.push_back(readTerm(t, r, frequency));
    }
    if (jp.terms.empty()) r.fail(j, "joint '" + jn + "' has no <term>");
    p.joints.push_back(std::move(jp));
  }
  return p;
}

void readBalance(const xmlNode* n, const Reader& r, BalanceGains& b) {
  r.allowOnly(n, {"enabled", "ankle_pitch_gyro", "ankle_roll_gyro", "hip_pitch_acc", "hip_roll_acc", "max",
                  "filter"});
  b.enabled = r.boolean(n, "enabled", true);
  // Gyro gains: degrees of correction per deg/s (= seconds); accelerometer gains: degrees per m/s^2.
  b.anklePitchGyro = r.number(n, "ankle_pitch_gyro", -1, 1, 0.0);
  b.ankleRollGyro = r.number(n, "ankle_roll_gyro", -1, 1, 0.0);
  b.hipPitchAcc = degToRad(r.number(n, "hip_pitch_acc", -10, 10, 0.0));
  b.hipRollAcc = degToRad(r.number(n, "hip_roll_acc", -10, 10, 0.0));
  b.maxCorrection = degToRad(r.number(n, "max", 0, 30, 5.0));
  b.filter = r.number(n, "filter", 1e-3, 1, 1.0);
}

Gait readGait(const xmlNode* root, const Reader& r, const std::string& source) {
  if (name(root) != "gait")
    r.fail(root, "root element must be <gait>, got <" + std::string(name(root)) + ">");
  r.allowOnly(root, {"name", "frequency", "ramp", "rest"});
  Gait g;
  g.source = source;
  g.name = r.requiredAttr(root, "name");
  if (g.name.empty()) r.fail(root, "gait name is empty");
  g.frequency = r.number(root, "frequency", 0.1, 10, std::nullopt);
  g.ramp = r.number(root, "ramp", 0, 10, 0.5);
  g.restPosture = r.attr(root, "rest").value_or("walk_ready");
  const auto rest = postureByName(g.restPosture);
  if (!rest) r.fail(root, "unknown rest posture '" + g.restPosture + "'");
  g.rest = *rest;
  bool haveBase = false;
  bool haveSpeed = false;
  for (const xmlNode* c : elements(root, r)) {
    const auto cn = name(c);
    if (cn == "speed") {
      r.allowOnly(c, {"vx", "vy", "omega"});
      g.maxSpeed = {r.number(c, "vx", 1e-3, 5, std::nullopt), r.number(c, "vy", 1e-3, 5, std::nullopt),
                    r.number(c, "omega", 1e-3, 20, std::nullopt)};
      haveSpeed = true;
    } else if (cn == "rate") {
      r.allowOnly(c, {"vx", "vy", "omega"});
      g.maxRate = {r.number(c, "vx", 1e-3, 50, std::nullopt), r.number(c, "vy", 1e-3, 50, std::nullopt),
                   r.number(c, "omega", 1e-3, 100, std::nullopt)};
    } else if (cn == "balance") {
      readBalance(c, r, g.balance);
    } else if (cn == "pattern") {
      auto p = readPattern(c, r, g.frequency);
      if (p.input == GaitInput::kBase) {
        if (haveBase) r.fail(c, "more than one base pattern");
        haveBase = true;
      }
      for (const auto& j : p.joints) {
        g.owned |= 1u << robot::index(j.joint);
        if (p.input == GaitInput::kBase) g.baseOwned |= 1u << robot::index(j.joint);
      }
      g.patterns.push_back(std::move(p));
    } else {
      r.fail(c, "unknown element <" + std::string(cn) + "> in <gait>");
    }
  }
  if (!haveBase) r.fail(root, "gait has no base pattern (<pattern input=\"base\">)");
  if (!haveSpeed) r.fail(root, "gait has no <speed>");
  return g;
}

}  // namespace

Gait parseGait(std::string_view text, const std::string& sourceName) {
  const auto doc =
      xml::parse(text, sourceName, [](xml::Problem p) { throw MotionFileError(p.file, p.line, p.message); });
  if (!doc) throw MotionFileError(sourceName, 0, "malformed XML");  // not reached: the report throws
  const Reader r(sourceName);
  return readGait(doc->root(), r, sourceName);
}

Gait loadGaitFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MotionFileError(path.string(), 0, "cannot open file");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parseGait(buf.str(), path.string());
}

std::map<std::string, Gait> loadGaitDirectory(const std::filesystem::path& dir,
                                              std::vector<std::string>& errors) {
  std::map<std::string, Gait> out;
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".xml") files.push_back(entry.path());
  }
  if (ec) {
    errors.push_back(dir.string() + ": cannot read directory: " + ec.message());
    return out;
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      auto g = loadGaitFile(f);
      auto n = g.name;
      out.insert_or_assign(std::move(n), std::move(g));
    } catch (const MotionFileError& e) {
      errors.emplace_back(e.what());
    }
  }
  return out;
}

}  // namespace roost::motion
