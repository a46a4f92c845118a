#include "roost/strategy/game_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace roost::strategy {
namespace {

constexpr std::array<std::string_view, kGameStates> kStateNames{"attack", "stalemate", "defense"};
constexpr std::array<std::string_view, kFeatures> kFeatureNames{"ball_zone", "ball_motion", "closer",
                                                                "possession"};
constexpr std::array<std::array<std::string_view, kMaxFeatureValues>, kFeatures> kValueNames{{
    {"own", "middle", "opponent"},
    {"back", "slow", "forward"},
    {"us", "them", ""},
    {"ours", "none", "theirs"},
}};

int argmax(const Belief& b, int previous) {
  int best = previous;
  for (int s = 0; s < kGameStates; ++s) {
    if (b[static_cast<std::size_t>(s)] > b[static_cast<std::size_t>(best)]) best = s;
  }
  return best;
}

double nearest(const Eigen::Vector2d& ball, const std::vector<Eigen::Vector2d>& points) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : points)
    best = std::min(best, (p - ball).norm());
  return best;
}

}  // namespace

std::string_view gameStateName(GameState s) {
  return kStateNames[static_cast<std::size_t>(s)];
}

std::optional<GameState> gameStateFromName(std::string_view name) {
  for (int s = 0; s < kGameStates; ++s) {
    if (kStateNames[static_cast<std::size_t>(s)] == name) return static_cast<GameState>(s);
  }
  return std::nullopt;
}

std::string_view featureName(Feature f) {
  return kFeatureNames[static_cast<std::size_t>(f)];
}
int featureValueCount(Feature f) {
  return f == Feature::kCloser ? 2 : 3;
}
std::string_view featureValueName(Feature f, int value) {
  return kValueNames[static_cast<std::size_t>(f)][static_cast<std::size_t>(value)];
}

GameStateConfig GameStateConfig::defaults() {
  GameStateConfig c;
  // Under an attacking play attack persists; under any play the other states decay slowly towards it.
  c.transition[0] = {{{0.96, 0.03, 0.01}, {0.05, 0.93, 0.02}, {0.02, 0.05, 0.93}}};
  c.transition[1] = {{{0.93, 0.06, 0.01}, {0.02, 0.96, 0.02}, {0.01, 0.06, 0.93}}};
  c.transition[2] = {{{0.93, 0.05, 0.02}, {0.02, 0.93, 0.05}, {0.01, 0.03, 0.96}}};
  using F = Feature;
  auto& L = c.likelihood;
  L[static_cast<int>(F::kBallZone)] = {{{0.1, 0.3, 0.6}, {0.2, 0.6, 0.2}, {0.6, 0.3, 0.1}}};
  L[static_cast<int>(F::kBallMotion)] = {{{0.2, 0.4, 0.4}, {0.3, 0.4, 0.3}, {0.4, 0.4, 0.2}}};
  L[static_cast<int>(F::kCloser)] = {{{0.7, 0.3, 0}, {0.5, 0.5, 0}, {0.3, 0.7, 0}}};
  L[static_cast<int>(F::kPossession)] = {{{0.5, 0.35, 0.15}, {0.25, 0.5, 0.25}, {0.15, 0.35, 0.5}}};
  return c;
}

Observation observe(const Situation& situation, const GameStateConfig& config) {
  Observation o;
  if (!situation.ball) return o;
  const auto& ball = *situation.ball;
  const double x = ball.position.x();
  o.value[static_cast<int>(Feature::kBallZone)] = x < -config.zoneBoundary  ? 0
                                                  : x > config.zoneBoundary ? 2
                                                                            : 1;
  const double vx = ball.velocity.x();
  o.value[static_cast<int>(Feature::kBallMotion)] = vx < -config.movingSpeed  ? 0
                                                    : vx > config.movingSpeed ? 2
                                                                              : 1;
  std::vector<Eigen::Vector2d> ours;
  for (const auto& r : situation.teammates) {
    if (!r.fallen) ours.push_back(r.position);
  }
  const double us = nearest(ball.position, ours);
  const double them = nearest(ball.position, situation.opponents);
  if (!ours.empty() && !situation.opponents.empty()) {
    o.value[static_cast<int>(Feature::kCloser)] = us <= them ? 0 : 1;
  }
  if (!ours.empty() || !situation.opponents.empty()) {
    int possession = 1;
    if (us <= config.possessionRadius && us < them) possession = 0;
    if (them <= config.possessionRadius && them < us) possession = 2;
    o.value[static_cast<int>(Feature::kPossession)] = possession;
  }
  return o;
}

GameStateFilter::GameStateFilter(GameStateConfig config) : config_(std::move(config)) {
  reset();
}

void GameStateFilter::reset() {
  belief_ = config_.prior;
  normalize();
  state_ = static_cast<GameState>(argmax(belief_, static_cast<int>(GameState::kStalemate)));
}

void GameStateFilter::predict(GameState playAttribute) {
  const auto& t = config_.transition[static_cast<std::size_t>(playAttribute)];
  Belief next{0, 0, 0};
  for (std::size_t from = 0; from < kGameStates; ++from) {
    for (std::size_t to = 0; to < kGameStates; ++to)
      next[to] += belief_[from] * t[from][to];
  }
  belief_ = next;
  normalize();
}

void GameStateFilter::update(const Observation& observation) {
  for (int f = 0; f < kFeatures; ++f) {
    const auto& v = observation.value[static_cast<std::size_t>(f)];
    if (!v || *v < 0 || *v >= featureValueCount(static_cast<Feature>(f))) continue;
    for (std::size_t s = 0; s < kGameStates; ++s)
      belief_[s] *= config_.likelihood[static_cast<std::size_t>(f)][s][static_cast<std::size_t>(*v)];
  }
  normalize();
}

void GameStateFilter::step(GameState playAttribute, const Observation& observation) {
  predict(playAttribute);
  update(observation);
}

// Renormalises, keeps every state at least `floor` (then renormalises again) and updates the state. A
// belief that lost all mass (every likelihood 0) restarts from the prior rather than producing NaN.
void GameStateFilter::normalize() {
  double sum = belief_[0] + belief_[1] + belief_[2];
  if (!(sum > 0) || !std::isfinite(sum)) {
    belief_ = config_.prior;
    sum = belief_[0] + belief_[1] + belief_[2];
  }
  for (double& p : belief_)
    p /= sum;
  if (config_.floor > 0) {
    for (double& p : belief_)
      p = std::max(p, config_.floor);
    sum = belief_[0] + belief_[1] + belief_[2];
    for (double& p : belief_)
      p /= sum;
  }
  const int best = argmax(belief_, static_cast<int>(state_));
  if (belief_[static_cast<std::size_t>(best)] - belief_[static_cast<std::size_t>(state_)] >
      config_.switchMargin)
    state_ = static_cast<GameState>(best);
}

GameState LatestObservationEvaluator::evaluate(const Observation& observation) const {
  Belief b{1, 1, 1};
  for (int f = 0; f < kFeatures; ++f) {
    const auto& v = observation.value[static_cast<std::size_t>(f)];
    if (!v || *v < 0 || *v >= featureValueCount(static_cast<Feature>(f))) continue;
    for (std::size_t s = 0; s < kGameStates; ++s)
      b[s] *= config_.likelihood[static_cast<std::size_t>(f)][s][static_cast<std::size_t>(*v)];
  }
  return static_cast<GameState>(argmax(b, static_cast<int>(GameState::kStalemate)));
}

}  // namespace roost::strategy
