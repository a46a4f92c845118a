#include "roost/train/config.hpp"

#include <libxml/tree.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "roost/xml/document.hpp"
#include "roost/xml/node.hpp"
#include "roost/xml/reader.hpp"

namespace roost::train {

namespace {

std::string_view nodeName(const xmlNode* n) {
  return xml::name(n);
}

// The config file's reader: the shared xml::Reader, whose first problem is thrown as a ConfigError.
class Reader {
 public:
  explicit Reader(const std::string& source)
      : xml_(source, [](xml::Problem p) { throw ConfigError(p.file, p.line, p.message); }) {}

  [[noreturn]] void fail(const xmlNode* n, const std::string& what) const {
    throw ConfigError(xml_.file(), xml::line(n), what);
  }

  void allowOnly(const xmlNode* n, std::initializer_list<std::string_view> allowed) const {
    xml_.allowOnly(n, allowed);
  }

  std::optional<std::string> attr(const xmlNode* n, const char* key) const { return xml::attribute(n, key); }

  // A finite number in [lo, hi], `fallback` when the attribute is absent.
  double number(const xmlNode* n, const char* key, double lo, double hi, double fallback) const {
    return xml_.number(n, key, lo, hi).value_or(fallback);
  }

  int integer(const xmlNode* n, const char* key, int lo, int hi, int fallback) const {
    const double d = number(n, key, lo, hi, fallback);
    if (d != std::floor(d)) fail(n, std::string("attribute '") + key + "' must be a whole number");
    return static_cast<int>(d);
  }

  // "true"/"false", and "1"/"0" which config files have always accepted.
  bool boolean(const xmlNode* n, const char* key, bool fallback) const {
    const auto v = attr(n, key);
    if (!v) return fallback;
    if (*v == "1") return true;
    if (*v == "0") return false;
    return xml_.boolean(n, key).value_or(fallback);
  }

  std::vector<const xmlNode*> elements(const xmlNode* parent) const {
    std::vector<const xmlNode*> out;
    for (const xmlNode* c = parent->children; c; c = c->next) {
      if (c->type == XML_ELEMENT_NODE) {
        out.push_back(c);
      } else if (c->type == XML_TEXT_NODE) {
        for (const auto* t = reinterpret_cast<const char*>(c->content); t && *t; ++t) {
          if (!std::isspace(static_cast<unsigned char>(*t)))
            fail(c, "unexpected text in <" + std::string(nodeName(parent)) + ">");
        }
      }
    }
    return out;
  }

 private:
  xml::Reader xml_;
};

Task parseTask(const Reader& r, const xmlNode* n, const std::string& s) {
  for (Task t : {Task::kForward, Task::kSideways, Task::kTurning, Task::kCurve, Task::kKick}) {
    if (s == taskName(t)) return t;
  }
  r.fail(n, "task must be forward, sideways, turning, curve or kick, got '" + s + "'");
}

std::vector<robot::JointId> parseJoints(const Reader& r, const xmlNode* n, const std::string& list) {
  std::vector<robot::JointId> out;
  std::set<robot::JointId> seen;
  std::istringstream in(list);
  std::string name;
  while (in >> name) {
    const auto id = robot::jointByPerceptor(name);
    if (!id) r.fail(n, "unknown joint '" + name + "'");
    if (!seen.insert(*id).second) r.fail(n, "joint '" + name + "' listed twice");
    out.push_back(*id);
  }
  if (out.empty()) r.fail(n, "'joints' lists no joint");
  return out;
}

void readGa(const Reader& r, const xmlNode* n, GaConfig& g) {
  r.allowOnly(n, {"seed", "population", "generations", "tournament", "elitism", "crossover", "mutation_rate",
                  "mutation_sigma"});
  g.seed =
      static_cast<std::uint64_t>(r.number(n, "seed", 0, 9.007199254740992e15, static_cast<double>(g.seed)));
  g.population = r.integer(n, "population", 2, 100000, g.population);
  g.generations = r.integer(n, "generations", 1, 1000000, g.generations);
  g.tournament = r.integer(n, "tournament", 1, 64, g.tournament);
  g.elitism = r.integer(n, "elitism", 0, 100000, g.elitism);
  if (g.elitism >= g.population) r.fail(n, "elitism must be smaller than the population");
  g.crossoverRate = r.number(n, "crossover", 0, 1, g.crossoverRate);
  g.mutationRate = r.number(n, "mutation_rate", 0, 1, g.mutationRate);
  g.mutationSigma = r.number(n, "mutation_sigma", 0, 1, g.mutationSigma);
}

void readGenotype(const Reader& r, const xmlNode* n, GenotypeConfig& g) {
  r.allowOnly(n, {"joints", "terms", "symmetric", "freq_min", "freq_max", "frequency", "speed_factor"});
  if (auto j = r.attr(n, "joints")) g.joints = parseJoints(r, n, *j);
  g.terms = r.integer(n, "terms", 1, 8, g.terms);
  g.symmetric = r.boolean(n, "symmetric", g.symmetric);
  g.freqMin = r.number(n, "freq_min", 0.05, 20, g.freqMin);
  g.freqMax = r.number(n, "freq_max", 0.05, 20, g.freqMax);
  if (g.freqMin > g.freqMax) r.fail(n, "freq_min is above freq_max");
  if (auto f = r.attr(n, "frequency")) {
    if (*f == "free")
      g.frequency = GenotypeConfig::Frequency::kFree;
    else if (*f == "shared")
      g.frequency = GenotypeConfig::Frequency::kShared;
    else if (*f == "harmonic")
      g.frequency = GenotypeConfig::Frequency::kHarmonic;
    else
      r.fail(n, "frequency must be free, shared or harmonic, got '" + *f + "'");
  }
  g.speedFactor = r.number(n, "speed_factor", 0.1, 10, g.speedFactor);
  if (g.symmetric) {
    for (auto id : g.joints) {
      const auto m = robot::mirrorJoint(id);
      if (m == id)
        r.fail(n, "symmetric: joint '" + std::string(robot::joint(id).perceptor) + "' has no mirror");
      if (std::find(g.joints.begin(), g.joints.end(), m) == g.joints.end()) {
        r.fail(n, "symmetric: joint '" + std::string(robot::joint(id).perceptor) + "' needs its mirror '" +
                      std::string(robot::joint(m).perceptor) + "' in the list");
      }
    }
  }
}

void readInit(const Reader& r, const xmlNode* n, InitConfig& c, const std::filesystem::path& baseDir) {
  r.allowOnly(n, {"gait", "sigma", "keep_other_joints"});
  if (auto g = r.attr(n, "gait")) {
    if (g->empty()) r.fail(n, "'gait' is empty");
    c.seedGait = std::filesystem::path(*g).is_absolute() ? std::filesystem::path(*g) : baseDir / *g;
  }
  c.sigma = r.number(n, "sigma", 0, 1, c.sigma);
  c.keepOtherJoints = r.boolean(n, "keep_other_joints", c.keepOtherJoints);
}

void readFitness(const Reader& r, const xmlNode* n, FitnessConfig& f) {
  r.allowOnly(n, {"task", "duration", "settle", "trials", "noise", "robot_type", "fall_height",
                  "fall_penalty", "drift_cost", "radius", "start_time", "gain"});
  if (auto t = r.attr(n, "task")) f.task = parseTask(r, n, *t);
  f.duration = r.number(n, "duration", 0.02, 600, f.duration);
  f.settle = r.number(n, "settle", 0, 60, f.settle);
  f.trials = r.integer(n, "trials", 1, 1000, f.trials);
  f.noise = r.boolean(n, "noise", f.noise);
  f.robotType = r.integer(n, "robot_type", 0, 4, f.robotType);
  f.fallHeight = r.number(n, "fall_height", 0, 1, f.fallHeight);
  f.fallPenalty = r.number(n, "fall_penalty", 0, 1e6, f.fallPenalty);
  f.driftCost = r.number(n, "drift_cost", 0, 1e6, f.driftCost);
  f.radius = r.number(n, "radius", 0.1, 100, f.radius);
  f.startTime = r.number(n, "start_time", 0.01, 10, f.startTime);
  f.gain = r.number(n, "gain", 0.01, 1000, f.gain);
}

void readOutput(const Reader& r, const xmlNode* n, OutputConfig& o) {
  r.allowOnly(n, {"gait_name", "speed", "frequency"});
  if (auto g = r.attr(n, "gait_name")) {
    if (g->empty()) r.fail(n, "'gait_name' is empty");
    o.gaitName = *g;
  }
  o.nominalSpeed = r.number(n, "speed", 1e-3, 5, o.nominalSpeed);
  o.frequency = r.number(n, "frequency", 0.1, 10, o.frequency);
}

}  // namespace

std::string_view taskName(Task task) {
  switch (task) {
    case Task::kForward:
      return "forward";
    case Task::kSideways:
      return "sideways";
    case Task::kTurning:
      return "turning";
    case Task::kCurve:
      return "curve";
    case Task::kKick:
      return "kick";
  }
  return "?";
}

TrainConfig defaultTrainConfig() {
  TrainConfig c;
  using robot::JointId;
  c.genotype.joints = {JointId::kLLeg3, JointId::kLLeg4, JointId::kLLeg5,
                       JointId::kRLeg3, JointId::kRLeg4, JointId::kRLeg5};
  return c;
}

TrainConfig parseTrainConfig(std::string_view text, const std::string& sourceName,
                             const std::filesystem::path& baseDir) {
  const auto doc =
      xml::parse(text, sourceName, [](xml::Problem p) { throw ConfigError(p.file, p.line, p.message); });
  if (!doc) throw ConfigError(sourceName, 0, "malformed XML");  // not reached: the report throws
  const Reader r(sourceName);
  const xmlNode* root = doc->root();
  if (!root) throw ConfigError(sourceName, 0, "empty document");
  if (nodeName(root) != "train")
    r.fail(root, "root element must be <train>, got <" + std::string(nodeName(root)) + ">");
  r.allowOnly(root, {});
  TrainConfig c = defaultTrainConfig();
  c.source = sourceName;
  std::set<std::string> seen;
  for (const xmlNode* n : r.elements(root)) {
    const std::string name(nodeName(n));
    if (!seen.insert(name).second) r.fail(n, "<" + name + "> appears twice");
    if (name == "ga")
      readGa(r, n, c.ga);
    else if (name == "genotype")
      readGenotype(r, n, c.genotype);
    else if (name == "init")
      readInit(r, n, c.init, baseDir);
    else if (name == "fitness")
      readFitness(r, n, c.fitness);
    else if (name == "output")
      readOutput(r, n, c.output);
    else
      r.fail(n, "unknown element <" + name + "> in <train>");
    if (!r.elements(n).empty()) r.fail(n, "<" + name + "> takes no child elements");
  }
  return c;
}

TrainConfig loadTrainConfig(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path.string(), 0, "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return parseTrainConfig(s.str(), path.string(), path.parent_path());
}

}  // namespace roost::train
