#include "roost/train/checkpoint.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace roost::train {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "roost-train checkpoint 1";

// JSON has no NaN; null stands for it.
json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

double number(const json& j) {
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  return j.get<double>();
}

json genes(const Genes& g) {
  json a = json::array();
  for (double v : g)
    a.push_back(number(v));
  return a;
}

Genes genes(const json& j) {
  Genes g;
  for (const auto& v : j)
    g.push_back(number(v));
  return g;
}

json evaluation(const Evaluation& e) {
  return {{"fitness", number(e.fitness)},
          {"progress", number(e.progress)},
          {"drift", number(e.drift)},
          {"falls", number(e.falls)},
          {"sim_seconds", number(e.simSeconds)}};
}

Evaluation evaluation(const json& j) {
  return {number(j.at("fitness")), number(j.at("progress")), number(j.at("drift")), number(j.at("falls")),
          number(j.at("sim_seconds"))};
}

}  // namespace

std::string checkpointText(const Checkpoint& c) {
  json j;
  j["format"] = kFormat;
  j["fingerprint"] = c.fingerprint;
  j["next"] = c.next;
  j["population"] = json::array();
  for (const auto& g : c.population)
    j["population"].push_back(genes(g));
  j["history"] = json::array();
  for (const auto& s : c.history) {
    j["history"].push_back({{"generation", s.generation},
                            {"best", number(s.best)},
                            {"mean", number(s.mean)},
                            {"worst", number(s.worst)},
                            {"best_progress", number(s.bestProgress)},
                            {"best_drift", number(s.bestDrift)},
                            {"fall_rate", number(s.fallRate)},
                            {"sim_seconds", number(s.simSeconds)},
                            {"wall_seconds", number(s.wallSeconds)}});
  }
  j["best"] = {{"generation", c.best.generation},
               {"genes", genes(c.best.genes)},
               {"evaluation", evaluation(c.best.evaluation)}};
  j["total_sim_seconds"] = number(c.totalSimSeconds);
  j["total_wall_seconds"] = number(c.totalWallSeconds);
  return j.dump(1) + "\n";
}

Checkpoint parseCheckpoint(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    if (j.at("format").get<std::string>() != kFormat) {
      throw std::runtime_error("not a " + std::string(kFormat) + " file");
    }
    Checkpoint c;
    c.fingerprint = j.at("fingerprint").get<std::string>();
    c.next = j.at("next").get<int>();
    for (const auto& g : j.at("population"))
      c.population.push_back(genes(g));
    for (const auto& s : j.at("history")) {
      c.history.push_back({s.at("generation").get<int>(), number(s.at("best")), number(s.at("mean")),
                           number(s.at("worst")), number(s.at("best_progress")), number(s.at("best_drift")),
                           number(s.at("fall_rate")), number(s.at("sim_seconds")),
                           number(s.at("wall_seconds"))});
    }
    const auto& b = j.at("best");
    c.best.generation = b.at("generation").get<int>();
    c.best.genes = genes(b.at("genes"));
    c.best.evaluation = evaluation(b.at("evaluation"));
    c.totalSimSeconds = number(j.at("total_sim_seconds"));
    c.totalWallSeconds = number(j.at("total_wall_seconds"));
    if (c.next < 0) throw std::runtime_error("negative generation");
    return c;
  } catch (const json::exception& e) {
    throw std::runtime_error(source + ": bad checkpoint: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(source + ": bad checkpoint: " + e.what());
  }
}

void saveCheckpoint(const std::filesystem::path& path, const Checkpoint& c) {
  writeFileAtomic(path, checkpointText(c));
}

Checkpoint loadCheckpoint(const std::filesystem::path& path) {
  return parseCheckpoint(readFile(path), path.string());
}

}  // namespace roost::train
