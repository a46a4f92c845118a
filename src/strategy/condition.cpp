#include "roost/strategy/condition.hpp"

#include <cmath>
#include <limits>

#include "roost/behavior/context.hpp"
#include "roost/behavior/expression.hpp"
#include "roost/behavior/goal.hpp"

namespace roost::strategy {
namespace {

const Facts& factsOf(const behavior::Context& c) {
  return c.get<const Facts>();
}

bool isSetPiece(OwnMode m) {
  return m != OwnMode::kPlayOn && m != OwnMode::kBeforeKickOff && m != OwnMode::kGameOver &&
         m != OwnMode::kGoal;
}

bool oursSetPiece(OwnMode m) {
  return m == OwnMode::kOurKickOff || m == OwnMode::kOurKickIn || m == OwnMode::kOurCorner ||
         m == OwnMode::kOurGoalKick || m == OwnMode::kOurFreeKick;
}

OwnMode modeOf(const Facts& f) {
  return ownMode(f.situation->mode, f.situation->side);
}

template <class F>
void ballPredicate(behavior::Registry& r, std::string name, F test, std::string help) {
  r.predicate(
      std::move(name),
      [test](const behavior::Context& c) {
        const Facts& f = factsOf(c);
        return f.situation && f.situation->ball && test(*f.situation, f.situation->ball->position);
      },
      std::move(help));
}

behavior::Registry build() {
  behavior::Registry r;
  for (int m = 0; m <= static_cast<int>(OwnMode::kTheirFreeKick); ++m) {
    const auto mode = static_cast<OwnMode>(m);
    r.predicate(
        std::string(ownModeName(mode)),
        [mode](const behavior::Context& c) { return factsOf(c).situation && modeOf(factsOf(c)) == mode; },
        "the play mode, seen from our side");
  }
  r.predicate(
      "set_piece",
      [](const behavior::Context& c) { return factsOf(c).situation && isSetPiece(modeOf(factsOf(c))); },
      "any kick-off, kick-in, corner, goal kick or free kick");
  r.predicate(
      "ours_set_piece",
      [](const behavior::Context& c) { return factsOf(c).situation && oursSetPiece(modeOf(factsOf(c))); },
      "a set piece of ours");
  r.predicate(
      "theirs_set_piece",
      [](const behavior::Context& c) {
        const Facts& f = factsOf(c);
        return f.situation && isSetPiece(modeOf(f)) && !oursSetPiece(modeOf(f));
      },
      "a set piece of theirs");
  r.predicate(
      "ball_known",
      [](const behavior::Context& c) { return factsOf(c).situation && factsOf(c).situation->ball; },
      "someone in the team knows where the ball is");
  using V = Eigen::Vector2d;
  ballPredicate(
      r, "ball_in_own_half", [](const Situation&, const V& b) { return b.x() < 0; }, "ball x < 0");
  ballPredicate(
      r, "ball_in_opponent_half", [](const Situation&, const V& b) { return b.x() >= 0; }, "x >= 0");
  ballPredicate(
      r, "ball_in_own_third", [](const Situation& s, const V& b) { return b.x() < -s.fieldHalfLength / 3; },
      "ball in the own third");
  ballPredicate(
      r, "ball_in_opponent_third",
      [](const Situation& s, const V& b) { return b.x() > s.fieldHalfLength / 3; },
      "ball in the opponent's third");
  ballPredicate(
      r, "ball_near_own_goal",
      [](const Situation& s, const V& b) { return (b - V(-s.fieldHalfLength, 0)).norm() < 4; },
      "ball within 4 m of the own goal");
  ballPredicate(
      r, "ball_left", [](const Situation&, const V& b) { return b.y() > 0; }, "ball y > 0");
  ballPredicate(
      r, "ball_right", [](const Situation&, const V& b) { return b.y() <= 0; }, "ball y <= 0");
  auto feature = [&r](std::string name, Feature f, int value, std::string help) {
    r.predicate(
        std::move(name),
        [f, value](const behavior::Context& c) {
          return factsOf(c).observation.value[static_cast<std::size_t>(f)] == value;
        },
        std::move(help));
  };
  feature("we_are_closer", Feature::kCloser, 0, "our nearest standing player is nearer the ball than theirs");
  feature("they_are_closer", Feature::kCloser, 1, "their nearest player is nearer the ball");
  feature("our_possession", Feature::kPossession, 0, "one of ours is at the ball, nearer than any opponent");
  feature("their_possession", Feature::kPossession, 2, "one of theirs is at the ball");
  for (int s = 0; s < kGameStates; ++s) {
    const auto state = static_cast<GameState>(s);
    r.predicate(
        "state_" + std::string(gameStateName(state)),
        [state](const behavior::Context& c) { return factsOf(c).state == state; },
        "the evaluated game state");
  }
  return r;
}

}  // namespace

const behavior::Registry& strategyPredicates() {
  static const behavior::Registry registry = build();
  return registry;
}

struct Condition::Impl {
  behavior::Expression expression;
};

Condition::Condition() = default;
Condition::~Condition() = default;
Condition::Condition(Condition&&) noexcept = default;
Condition& Condition::operator=(Condition&&) noexcept = default;
Condition::Condition(const Condition& other)
    : impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}
Condition& Condition::operator=(const Condition& other) {
  if (this != &other) impl_ = other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr;
  return *this;
}

std::optional<Condition> Condition::parse(std::string_view text, std::string& error) {
  auto expression = behavior::Expression::parse(text, strategyPredicates(), error);
  if (!expression) return std::nullopt;
  Condition c;
  c.impl_ = std::make_unique<Impl>(Impl{std::move(*expression)});
  return c;
}

bool Condition::empty() const {
  return !impl_ || impl_->expression.empty();
}

const std::string& Condition::text() const {
  static const std::string none;
  return impl_ ? impl_->expression.text() : none;
}

bool Condition::eval(const Facts& facts) const {
  if (empty()) return true;
  behavior::Context context;
  context.bind(facts);
  return impl_->expression.eval(context, behavior::Goal{});
}

}  // namespace roost::strategy
