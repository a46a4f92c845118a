#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "roost/motion/posture.hpp"
#include "roost/motion/script.hpp"

namespace roost::motion {

namespace {

using robot::JointId;

struct Token {
  std::string_view text;
  int column;  // 1-based
};

std::vector<Token> splitWords(std::string_view line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
      ++i;
    out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

class LineParser {
 public:
  LineParser(const std::string& source, int line) : source_(source), line_(line) {}

  [[noreturn]] void fail(int column, const std::string& what) const {
    throw MotionFileError(source_, line_, what, column);
  }

  double number(std::string_view text, int column, const char* what) const {
    double v = 0;
    const auto* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (text.empty() || ec != std::errc() || ptr != end) {
      fail(column, std::string("bad number '") + std::string(text) + "' for " + what);
    }
    if (!std::isfinite(v)) fail(column, std::string(what) + " must be finite");
    return v;
  }

 private:
  const std::string& source_;
  int line_;
};

// "llj3" -> {llj3}; "lj3" / "aj2" -> {left, right} with the right side mirrored.
std::vector<std::pair<JointId, double>> resolveJoint(std::string_view name) {
  if (auto id = robot::jointByPerceptor(name)) return {{*id, 1.0}};
  if (name.size() >= 3 && (name.starts_with("aj") || name.starts_with("lj"))) {
    const std::string left = std::string(name[0] == 'a' ? "la" : "ll") + std::string(name.substr(1));
    if (auto id = robot::jointByPerceptor(left)) {
      return {{*id, 1.0}, {robot::mirrorJoint(*id), robot::mirrorSign(*id)}};
    }
  }
  return {};
}

void addTarget(ScriptLine& line, const LineParser& p, int column, JointId id, double angle, double maxSpeed,
               bool fromPosture) {
  const auto& spec = robot::joint(id);
  if (angle < spec.minAngle() - 1e-9 || angle > spec.maxAngle() + 1e-9) {
    p.fail(column, std::string(spec.perceptor) + " angle " + std::to_string(robot::radToDeg(angle)) +
                       " deg is outside its stops [" + std::to_string(spec.minDeg) + ", " +
                       std::to_string(spec.maxDeg) + "]");
  }
  for (auto& t : line.targets) {
    if (t.joint != id) continue;
    if (!fromPosture) {
      // An explicit target overrides what a posture= set; two explicit targets are a mistake.
      if (t.maxSpeed < 0) {
        t = {id, angle, maxSpeed};
        return;
      }
      p.fail(column, std::string(spec.perceptor) + " is set twice on this line");
    }
    return;
  }
  line.targets.push_back({id, angle, fromPosture ? -1.0 : maxSpeed});
}

ScriptLine parseLine(const std::vector<Token>& words, const LineParser& p, int lineNo) {
  ScriptLine line;
  line.sourceLine = lineNo;
  line.wait = kDefaultScriptWait;
  line.tolerance = kDefaultScriptTolerance;
  std::optional<double> lineSpeed;
  for (const auto& w : words) {
    const auto eq = w.text.find('=');
    if (eq == std::string_view::npos || eq == 0) {
      p.fail(w.column, "expected KEY=VALUE, got '" + std::string(w.text) + "'");
    }
    const std::string_view key = w.text.substr(0, eq);
    std::string_view value = w.text.substr(eq + 1);
    const int valueColumn = w.column + static_cast<int>(eq) + 1;
    if (key == "wait" || key == "min") {
      const double s = p.number(value, valueColumn, key == "wait" ? "wait" : "min");
      if (s < 0 || s > kMaxScriptWait) {
        p.fail(valueColumn, std::string(key) + " must be in [0, " + std::to_string(kMaxScriptWait) + "] s");
      }
      (key == "wait" ? line.wait : line.minTime) = s;
    } else if (key == "tol") {
      const double deg = p.number(value, valueColumn, "tol");
      if (deg <= 0 || deg > 45) p.fail(valueColumn, "tol must be in (0, 45] deg");
      line.tolerance = robot::degToRad(deg);
    } else if (key == "lean") {
      const double deg = p.number(value, valueColumn, "lean");
      if (deg < -45 || deg > 45) p.fail(valueColumn, "lean must be in [-45, 45] deg");
      line.lean = robot::degToRad(deg);
    } else if (key == "fail") {
      if (value != "lying") p.fail(valueColumn, "fail must be 'lying'");
      line.failIfLying = true;
    } else if (key == "entry") {
      if (value != "after_shuffle") p.fail(valueColumn, "entry must be 'after_shuffle'");
      line.entryAfterShuffle = true;
    } else if (key == "speed") {
      const double degs = p.number(value, valueColumn, "speed");
      if (degs <= 0 || robot::degToRad(degs) > robot::kDefaultMaxSpeed + 1e-9) {
        p.fail(valueColumn, "speed must be in (0, 351.77] deg/s");
      }
      lineSpeed = robot::degToRad(degs);
    } else if (key == "posture") {
      const auto posture = postureByName(value);
      if (!posture) p.fail(valueColumn, "unknown posture '" + std::string(value) + "'");
      for (std::size_t i = 0; i < robot::kHingeCount; ++i) {
        addTarget(line, p, w.column, robot::jointAt(i), (*posture)[i], 0, true);
      }
    } else {
      const auto joints = resolveJoint(key);
      if (joints.empty()) p.fail(w.column, "unknown joint or option '" + std::string(key) + "'");
      double maxSpeed = 0;
      if (const auto at = value.find('@'); at != std::string_view::npos) {
        const int speedColumn = valueColumn + static_cast<int>(at) + 1;
        const double degs = p.number(value.substr(at + 1), speedColumn, "joint speed");
        if (degs <= 0 || robot::degToRad(degs) > robot::kDefaultMaxSpeed + 1e-9) {
          p.fail(speedColumn, "joint speed must be in (0, 351.77] deg/s");
        }
        maxSpeed = robot::degToRad(degs);
        value = value.substr(0, at);
      }
      const double deg = p.number(value, valueColumn, "joint angle");
      for (auto [id, sign] : joints) {
        addTarget(line, p, w.column, id, robot::degToRad(sign * deg), maxSpeed, false);
      }
    }
  }
  for (auto& t : line.targets) {
    if (t.maxSpeed <= 0) t.maxSpeed = lineSpeed.value_or(0.0);
  }
  return line;
}

}  // namespace

MotionScript parseScript(std::string_view text, std::string sourceName, std::string name) {
  MotionScript script;
  script.name = std::move(name);
  script.source = std::move(sourceName);
  int lineNo = 0;
  int mirrorLine = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    auto nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view raw = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++lineNo;
    const LineParser p(script.source, lineNo);
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const auto c = static_cast<unsigned char>(raw[i]);
      if (c == '#') {
        raw = raw.substr(0, i);
        break;
      }
      if (c != '\t' && c != '\r' && (c < 0x20 || c > 0x7e)) {
        p.fail(
            static_cast<int>(i) + 1, "unexpected byte 0x" + [c] {
              std::ostringstream s;
              s << std::hex << int(c);
              return s.str();
            }());
      }
    }
    const auto words = splitWords(raw);
    if (words.empty()) continue;
    if (words[0].text == "mirror") {
      if (words.size() != 2) p.fail(words[0].column, "expected 'mirror SCRIPT_NAME'");
      if (!script.lines.empty() || mirrorLine != 0) {
        p.fail(words[0].column, "'mirror' must be the only statement of a script file");
      }
      script.mirrorOf = std::string(words[1].text);
      mirrorLine = lineNo;
      continue;
    }
    if (mirrorLine != 0) p.fail(words[0].column, "'mirror' must be the only statement of a script file");
    script.lines.push_back(parseLine(words, p, lineNo));
    if (script.lines.back().entryAfterShuffle && script.entryAfterShuffleLine() + 1 != script.lines.size()) {
      p.fail(words[0].column, "entry=after_shuffle is already set on an earlier line");
    }
  }
  if (script.lines.empty() && script.mirrorOf.empty()) {
    throw MotionFileError(script.source, lineNo, "script has no lines");
  }
  return script;
}

MotionScript loadScriptFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MotionFileError(path.string(), 0, "cannot open file");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parseScript(buf.str(), path.string(), path.stem().string());
}

MotionScript MotionScript::mirrored(std::string newName) const {
  MotionScript m = *this;
  m.name = std::move(newName);
  m.mirrorOf.clear();
  for (auto& line : m.lines) {
    for (auto& t : line.targets) {
      t.angle *= robot::mirrorSign(t.joint);
      t.joint = robot::mirrorJoint(t.joint);
    }
  }
  return m;
}

std::optional<std::size_t> MotionScript::failIfLyingFrom() const {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].failIfLying) return i;
  return std::nullopt;
}

std::size_t MotionScript::entryAfterShuffleLine() const {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].entryAfterShuffle) return i;
  return 0;
}

std::string formatScript(const MotionScript& script) {
  std::ostringstream out;
  out.precision(10);
  out << "# " << script.name << "\n";
  if (!script.mirrorOf.empty()) out << "mirror " << script.mirrorOf << "\n";
  for (const auto& line : script.lines) {
    for (const auto& t : line.targets) {
      out << robot::joint(t.joint).perceptor << '=' << robot::radToDeg(t.angle);
      if (t.maxSpeed > 0) out << '@' << robot::radToDeg(t.maxSpeed);
      out << ' ';
    }
    out << "wait=" << line.wait << " tol=" << robot::radToDeg(line.tolerance);
    if (line.minTime > 0) out << " min=" << line.minTime;
    if (line.lean) out << " lean=" << robot::radToDeg(*line.lean);
    if (line.failIfLying) out << " fail=lying";
    if (line.entryAfterShuffle) out << " entry=after_shuffle";
    out << "\n";
  }
  return out.str();
}

}  // namespace roost::motion
