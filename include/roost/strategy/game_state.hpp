#pragma once
// The game state {attack, stalemate, defense} as a Bayes filter: each cycle the belief is predicted through
// the transition matrix of the running play's attribute (a play that attacks makes attack more likely to
// last), then updated with the likelihood of what is observed (where the ball is, where it goes, which team
// is closer to it, who has it). A single odd observation moves the belief only a little, so the state does
// not flip with a missed ball or a mis-seen robot the way an evaluator of the latest observation does
// (LatestObservationEvaluator, kept beside it for comparison).

#include <array>
#include <optional>
#include <string_view>

#include "roost/strategy/situation.hpp"

namespace roost::strategy {

enum class GameState { kAttack = 0, kStalemate = 1, kDefense = 2 };
inline constexpr int kGameStates = 3;
using Belief = std::array<double, kGameStates>;

std::string_view gameStateName(GameState s);
std::optional<GameState> gameStateFromName(std::string_view name);

// What is observed in one cycle, each part discretised; nullopt: not observable this cycle (no ball, no
// opponent seen), which leaves the belief to the prediction.
enum class Feature { kBallZone = 0, kBallMotion = 1, kCloser = 2, kPossession = 3 };
inline constexpr int kFeatures = 4;
inline constexpr int kMaxFeatureValues = 3;
struct Observation {
  std::array<std::optional<int>, kFeatures> value;
};

std::string_view featureName(Feature f);
// Names of a feature's values in index order: ball_zone own/middle/opponent, ball_motion back/slow/forward,
// closer us/them, possession ours/none/theirs.
int featureValueCount(Feature f);
std::string_view featureValueName(Feature f, int value);

struct GameStateConfig {
  Belief prior{0.25, 0.5, 0.25};
  // transition[attribute][from][to]; attribute is the running play's (stalemate when no play runs).
  std::array<std::array<Belief, kGameStates>, kGameStates> transition{};
  // likelihood[feature][state][value] = P(value | state).
  std::array<std::array<std::array<double, kMaxFeatureValues>, kGameStates>, kFeatures> likelihood{};
  double floor = 1e-3;            // no state's probability drops below this, so the belief can recover
  double zoneBoundary = 5.0;      // m: |ball x| beyond this is the own or the opponent's third
  double movingSpeed = 0.3;       // m/s: ball vx beyond this is moving back or forward
  double possessionRadius = 0.6;  // m: a player this close to the ball, and closer than any opponent, has it
  // The evaluated state changes only when another state is more probable than the current one by this much,
  // so that a belief balanced between two states does not make the state flicker.
  double switchMargin = 0.1;

  // A usable default (conf/strategy.xml holds the tuned one): sticky transitions, plain likelihoods.
  static GameStateConfig defaults();
};

// Observation from a snapshot: fallen teammates do not count for closer and possession.
Observation observe(const Situation& situation, const GameStateConfig& config);

class GameStateFilter {
 public:
  explicit GameStateFilter(GameStateConfig config = GameStateConfig::defaults());

  void reset();
  // One cycle: predict with the running play's attribute, then update with the observation.
  void step(GameState playAttribute, const Observation& observation);
  void predict(GameState playAttribute);
  void update(const Observation& observation);

  const Belief& belief() const { return belief_; }
  double probability(GameState s) const { return belief_[static_cast<int>(s)]; }
  // The most probable state, once it leads the previous one by switchMargin.
  GameState state() const { return state_; }
  const GameStateConfig& config() const { return config_; }

 private:
  void normalize();

  GameStateConfig config_;
  Belief belief_;
  GameState state_ = GameState::kStalemate;
};

// The state from the latest observation alone: the most likely one (argmax of the likelihood, equal
// priors), no memory. With nothing observed it says stalemate.
class LatestObservationEvaluator {
 public:
  explicit LatestObservationEvaluator(GameStateConfig config = GameStateConfig::defaults())
      : config_(std::move(config)) {}
  GameState evaluate(const Observation& observation) const;

 private:
  GameStateConfig config_;
};

}  // namespace roost::strategy
