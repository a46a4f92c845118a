// GCC 12 reports a false -Wrestrict inside std::string operator+ (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "roost/strategy/strategy_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "xml_reader.hpp"

namespace roost::strategy {
namespace {

using detail::XmlReader;

constexpr double kRowTolerance = 1e-6;

// attack="..." stalemate="..." defense="..." summing to 1.
Belief readBelief(XmlReader& r, const xmlNode* node, std::initializer_list<std::string_view> allowed) {
  r.allowOnly(node, allowed);
  Belief b{};
  for (int s = 0; s < kGameStates; ++s) {
    const std::string name(gameStateName(static_cast<GameState>(s)));
    b[static_cast<std::size_t>(s)] = r.number(node, name.c_str(), std::nullopt, 0, 1);
  }
  const double sum = b[0] + b[1] + b[2];
  if (std::abs(sum - 1) > kRowTolerance)
    r.error(node, "<" + XmlReader::name(node) + ">: probabilities sum to " + std::to_string(sum) + ", not 1");
  return b;
}

// Every child of `node` (called `parent` in errors) must be a <ROW state="...">, one for each game state;
// `read` reads each.
template <typename Read>
void forEachStateRow(XmlReader& r, const xmlNode* node, const std::string& parent, const char* row,
                     Read read) {
  std::array<bool, kGameStates> seen{};
  for (const xmlNode* e : XmlReader::elements(node)) {
    if (!XmlReader::is(e, row)) {
      r.error(e, "unexpected <" + XmlReader::name(e) + "> in " + parent + ", expected <" + row + ">");
      continue;
    }
    const auto state = gameStateFromName(XmlReader::attribute(e, "state").value_or(""));
    if (!state) {
      r.error(e, std::string("<") + row + ">: state must be attack, stalemate or defense");
      continue;
    }
    seen[static_cast<std::size_t>(*state)] = true;
    read(e, *state);
  }
  for (int s = 0; s < kGameStates; ++s) {
    if (!seen[static_cast<std::size_t>(s)])
      r.error(node, parent + ": no <" + row + " state=\"" +
                        std::string(gameStateName(static_cast<GameState>(s))) + "\">");
  }
}

void readTransition(XmlReader& r, const xmlNode* node, GameStateConfig& c,
                    std::array<bool, kGameStates>& seen) {
  r.allowOnly(node, {"attribute"});
  const auto attribute = gameStateFromName(r.required(node, "attribute"));
  if (!attribute) {
    r.error(node, "<transition>: attribute must be attack, stalemate or defense");
    return;
  }
  if (seen[static_cast<std::size_t>(*attribute)])
    r.error(node, "<transition attribute=\"" + std::string(gameStateName(*attribute)) + "\"> is given twice");
  seen[static_cast<std::size_t>(*attribute)] = true;
  forEachStateRow(r, node, "<transition>", "from", [&](const xmlNode* from, GameState state) {
    c.transition[static_cast<std::size_t>(*attribute)][static_cast<std::size_t>(state)] =
        readBelief(r, from, {"state", "attack", "stalemate", "defense"});
  });
}

void readLikelihood(XmlReader& r, const xmlNode* node, GameStateConfig& c) {
  r.allowOnly(node, {"observation"});
  const std::string obs = r.required(node, "observation");
  int feature = -1;
  for (int f = 0; f < kFeatures; ++f) {
    if (featureName(static_cast<Feature>(f)) == obs) feature = f;
  }
  if (feature < 0) {
    r.error(node, "<likelihood>: unknown observation '" + obs +
                      "' (observations: ball_zone, ball_motion, closer, possession)");
    return;
  }
  const auto f = static_cast<Feature>(feature);
  forEachStateRow(r, node, "<likelihood observation=\"" + obs + "\">", "given",
                  [&](const xmlNode* given, GameState state) {
                    std::vector<std::string> names{"state"};
                    for (int v = 0; v < featureValueCount(f); ++v)
                      names.emplace_back(featureValueName(f, v));
                    for (const xmlAttr* a = given->properties; a != nullptr; a = a->next) {
                      const std::string attr = reinterpret_cast<const char*>(a->name);
                      if (std::find(names.begin(), names.end(), attr) == names.end())
                        r.error(given, "<given>: unknown value '" + attr + "' of observation " + obs);
                    }
                    double sum = 0;
                    auto& row =
                        c.likelihood[static_cast<std::size_t>(feature)][static_cast<std::size_t>(state)];
                    row = {0, 0, 0};
                    for (int v = 0; v < featureValueCount(f); ++v) {
                      row[static_cast<std::size_t>(v)] =
                          r.number(given, names[static_cast<std::size_t>(v) + 1].c_str(), std::nullopt, 0, 1);
                      sum += row[static_cast<std::size_t>(v)];
                    }
                    if (std::abs(sum - 1) > kRowTolerance)
                      r.error(given, "<given>: P(" + obs + " | " + std::string(gameStateName(state)) +
                                         ") sums to " + std::to_string(sum) + ", not 1");
                  });
}

void readGameState(XmlReader& r, const xmlNode* node, GameStateConfig& c) {
  r.allowOnly(node, {"floor", "zone-boundary", "moving-speed", "possession-radius", "switch-margin"});
  c.floor = r.number(node, "floor", c.floor, 0, 0.3);
  c.zoneBoundary = r.number(node, "zone-boundary", c.zoneBoundary, 0, 15);
  c.movingSpeed = r.number(node, "moving-speed", c.movingSpeed, 0, 10);
  c.possessionRadius = r.number(node, "possession-radius", c.possessionRadius, 0, 5);
  c.switchMargin = r.number(node, "switch-margin", c.switchMargin, 0, 1);
  std::array<bool, kGameStates> transitions{};
  for (const xmlNode* e : XmlReader::elements(node)) {
    if (XmlReader::is(e, "prior")) {
      c.prior = readBelief(r, e, {"attack", "stalemate", "defense"});
    } else if (XmlReader::is(e, "transition")) {
      readTransition(r, e, c, transitions);
    } else if (XmlReader::is(e, "likelihood")) {
      readLikelihood(r, e, c);
    } else {
      r.error(e, "unexpected <" + XmlReader::name(e) +
                     "> in <game-state>, expected <prior>, <transition> or "
                     "<likelihood>");
    }
  }
}

void readRoleMatch(XmlReader& r, const xmlNode* node, RoleHysteresis& h) {
  r.allowOnly(node, {"keep-ratio", "keep-bonus", "resync"});
  h.keepRatio = r.number(node, "keep-ratio", h.keepRatio, 0, 1);
  h.keepBonus = r.number(node, "keep-bonus", h.keepBonus, 0, 100);
  h.resyncPeriod = r.number(node, "resync", h.resyncPeriod, 0, 3600);
  for (const xmlNode* e : XmlReader::elements(node))
    r.error(e, "unexpected <" + XmlReader::name(e) + "> in <role-match>");
}

}  // namespace

StrategyConfigResult parseStrategyConfig(std::string_view xml, const std::string& sourceName,
                                         const std::string& baseDir) {
  StrategyConfigResult result;
  XmlReader r(sourceName, result.diagnostics);
  const auto doc = r.parse(xml);
  if (!doc) return result;
  const xmlNode* top = doc->root();
  if (!XmlReader::is(top, "strategy")) {
    r.error(top, "the document element must be <strategy>, not <" + XmlReader::name(top) + ">");
    return result;
  }
  StrategyConfig config;
  r.allowOnly(top, {"plays", "goalie"});
  if (auto plays = XmlReader::attribute(top, "plays")) {
    std::filesystem::path p(*plays);
    if (p.is_relative() && !baseDir.empty()) p = std::filesystem::path(baseDir) / p;
    config.playsDir = p.lexically_normal().string();
  }
  const double goalie = r.number(top, "goalie", 1, 0, 11);
  if (goalie != std::floor(goalie)) r.error(top, "<strategy>: goalie must be a uniform number 0-11");
  config.goalie = static_cast<int>(goalie);
  for (const xmlNode* e : XmlReader::elements(top)) {
    if (XmlReader::is(e, "game-state"))
      readGameState(r, e, config.gameState);
    else if (XmlReader::is(e, "role-match"))
      readRoleMatch(r, e, config.hysteresis);
    else
      r.error(e,
              "unexpected <" + XmlReader::name(e) + "> in <strategy>, expected <game-state> or <role-match>");
  }
  if (!r.failed()) result.config = std::move(config);
  return result;
}

StrategyConfigResult loadStrategyConfig(const std::string& path) {
  StrategyConfigResult result;
  const auto text = XmlReader(path, result.diagnostics).readFile();
  if (!text) return result;
  return parseStrategyConfig(*text, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace roost::strategy
