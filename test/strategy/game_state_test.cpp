#include "roost/strategy/game_state.hpp"

#include <gtest/gtest.h>

#include "roost/strategy/strategy_config.hpp"

namespace roost::strategy {
namespace {

Observation obs(std::optional<int> zone, std::optional<int> motion = {}, std::optional<int> closer = {},
                std::optional<int> possession = {}) {
  Observation o;
  o.value = {zone, motion, closer, possession};
  return o;
}

// Every number below is worked out by hand from GameStateConfig::defaults() (the same tables as
// conf/strategy.xml).
TEST(GameStateFilter, PredictionThroughTheAttackMatrix) {
  GameStateFilter f;
  f.predict(GameState::kAttack);
  // prior (0.25, 0.5, 0.25) x T_attack rows (.96 .03 .01), (.05 .93 .02), (.02 .05 .93)
  EXPECT_NEAR(f.probability(GameState::kAttack), 0.27, 1e-12);
  EXPECT_NEAR(f.probability(GameState::kStalemate), 0.485, 1e-12);
  EXPECT_NEAR(f.probability(GameState::kDefense), 0.245, 1e-12);
  EXPECT_EQ(f.state(), GameState::kStalemate);
}

TEST(GameStateFilter, UpdateWithTheBallInTheOpponentThird) {
  GameStateFilter f;
  f.step(GameState::kAttack, obs(2));
  // (0.27 * 0.6, 0.485 * 0.2, 0.245 * 0.1) = (0.162, 0.097, 0.0245), sum 0.2835
  EXPECT_NEAR(f.probability(GameState::kAttack), 0.162 / 0.2835, 1e-12);
  EXPECT_NEAR(f.probability(GameState::kStalemate), 0.097 / 0.2835, 1e-12);
  EXPECT_NEAR(f.probability(GameState::kDefense), 0.0245 / 0.2835, 1e-12);
  EXPECT_EQ(f.state(), GameState::kAttack);
}

TEST(GameStateFilter, TwoObservationsMultiply) {
  GameStateFilter f;
  f.step(GameState::kAttack, obs(0, std::nullopt, std::nullopt, 2));  // own third, their possession
  // (0.27 * 0.1 * 0.15, 0.485 * 0.2 * 0.25, 0.245 * 0.6 * 0.5) = (0.00405, 0.02425, 0.0735), sum 0.1018
  EXPECT_NEAR(f.probability(GameState::kAttack), 0.00405 / 0.1018, 1e-12);
  EXPECT_NEAR(f.probability(GameState::kStalemate), 0.02425 / 0.1018, 1e-12);
  EXPECT_NEAR(f.probability(GameState::kDefense), 0.0735 / 0.1018, 1e-12);
  EXPECT_EQ(f.state(), GameState::kDefense);
}

TEST(GameStateFilter, NothingObservedLeavesThePrediction) {
  GameStateFilter f;
  f.step(GameState::kDefense, Observation{});
  // (0.25, 0.5, 0.25) x T_defense: (.93 .05 .02), (.02 .93 .05), (.01 .03 .96)
  EXPECT_NEAR(f.probability(GameState::kAttack), 0.2325 + 0.01 + 0.0025, 1e-12);
  EXPECT_NEAR(f.probability(GameState::kStalemate), 0.0125 + 0.465 + 0.0075, 1e-12);
  EXPECT_NEAR(f.probability(GameState::kDefense), 0.005 + 0.025 + 0.24, 1e-12);
}

TEST(GameStateFilter, FloorKeepsAStateAlive) {
  auto c = GameStateConfig::defaults();
  c.likelihood[0][0] = {0, 0.5, 0.5};  // attack never sees the ball in the own third
  c.floor = 0.01;
  GameStateFilter f(c);
  f.update(obs(0));
  // (0, 0.5*0.2, 0.25*0.6) = (0, 0.1, 0.15) -> (0, 0.4, 0.6) -> floor (0.01, 0.4, 0.6) / 1.01
  EXPECT_NEAR(f.probability(GameState::kAttack), 0.01 / 1.01, 1e-12);
  EXPECT_NEAR(f.probability(GameState::kDefense), 0.6 / 1.01, 1e-12);
}

TEST(GameStateFilter, AllLikelihoodsZeroRestartsFromThePrior) {
  auto c = GameStateConfig::defaults();
  c.likelihood[0][0] = c.likelihood[0][1] = c.likelihood[0][2] = {0, 1, 0};
  c.floor = 0;
  GameStateFilter f(c);
  f.update(obs(0));
  EXPECT_NEAR(f.probability(GameState::kStalemate), 0.5, 1e-12);
}

TEST(GameStateFilter, OneOddObservationDoesNotFlipButTheLatestEvaluatorDoes) {
  GameStateFilter f;
  LatestObservationEvaluator latest;
  const Observation attacking = obs(2, 2, 0, 0);
  for (int i = 0; i < 50; ++i)
    f.step(GameState::kAttack, attacking);
  EXPECT_EQ(f.state(), GameState::kAttack);
  // A mis-seen opponent at the ball: they are closer and have it, the ball seems to roll back.
  const Observation glitch = obs(1, 0, 1, 2);
  EXPECT_NE(latest.evaluate(glitch), GameState::kAttack);
  f.step(GameState::kAttack, glitch);
  EXPECT_EQ(f.state(), GameState::kAttack);
  // Sustained, it does turn.
  for (int i = 0; i < 30; ++i)
    f.step(GameState::kAttack, glitch);
  EXPECT_NE(f.state(), GameState::kAttack);
}

TEST(Observe, DiscretisesTheSituation) {
  Situation s;
  s.ball = BallInfo{{6, 1}, {-0.5, 0}};
  s.teammates = {{2, {5.8, 1}, false}, {3, {0, 0}, false}};
  s.opponents = {{8, 1}};
  const auto c = GameStateConfig::defaults();
  auto o = observe(s, c);
  EXPECT_EQ(o.value[0], 2);      // x 6 > 5: opponent third
  EXPECT_EQ(o.value[1], 0);      // vx -0.5 < -0.3: back
  EXPECT_EQ(o.value[2], 0);      // ours 0.2 m, theirs 2 m
  EXPECT_EQ(o.value[3], 0);      // ours within 0.6 m
  s.teammates[0].fallen = true;  // a fallen player does not count
  o = observe(s, c);
  EXPECT_EQ(o.value[2], 1);
  EXPECT_EQ(o.value[3], 1);
  s.opponents.clear();
  o = observe(s, c);
  EXPECT_FALSE(o.value[2]);  // nobody to compare with
  s.ball.reset();
  o = observe(s, c);
  for (const auto& v : o.value)
    EXPECT_FALSE(v);
}

TEST(StrategyConfig, TheShippedFileLoadsWithTheDefaultTables) {
  const auto r = loadStrategyConfig(std::string(ROOST_SOURCE_DIR) + "/conf/strategy.xml");
  ASSERT_TRUE(r.config) << behavior::format(r.diagnostics);
  const auto d = GameStateConfig::defaults();
  EXPECT_EQ(r.config->gameState.prior, d.prior);
  EXPECT_EQ(r.config->gameState.transition, d.transition);
  EXPECT_EQ(r.config->gameState.likelihood, d.likelihood);
  EXPECT_EQ(r.config->goalie, 1);
  const RoleHysteresis h;
  EXPECT_EQ(r.config->hysteresis.keepRatio, h.keepRatio);
  EXPECT_EQ(r.config->hysteresis.keepBonus, h.keepBonus);
  EXPECT_EQ(r.config->hysteresis.resyncPeriod, h.resyncPeriod);
  EXPECT_EQ(r.config->playsDir, std::string(ROOST_SOURCE_DIR) + "/conf/plays");
}

std::string errorsOf(const std::string& xml) {
  return behavior::format(parseStrategyConfig(xml, "s.xml").diagnostics);
}

TEST(StrategyConfig, ErrorsNameFileAndLine) {
  EXPECT_NE(errorsOf("<strategy>\n<game-state>\n<prior attack=\"0.5\" stalemate=\"0.6\" defense=\"0\"/>\n"
                     "</game-state></strategy>")
                .find("s.xml:3: error: <prior>: probabilities sum to 1.1"),
            std::string::npos);
  EXPECT_NE(errorsOf("<strategy>\n<game-state>\n<likelihood observation=\"ball_zone\">\n"
                     "<given state=\"attack\" own=\"x\" middle=\"0.5\" opponent=\"0.5\"/>\n"
                     "</likelihood></game-state></strategy>")
                .find("s.xml:4: error: <given>: 'own' expects a finite number, got \"x\""),
            std::string::npos);
  EXPECT_NE(
      errorsOf("<strategy>\n<game-state>\n<likelihood observation=\"weather\"/></game-state></strategy>")
          .find("s.xml:3: error: <likelihood>: unknown observation 'weather'"),
      std::string::npos);
  EXPECT_NE(errorsOf("<strategy>\n<game-state>\n<transition attribute=\"attack\">\n"
                     "<from state=\"attack\" attack=\"1\" stalemate=\"0\" defense=\"0\"/>\n"
                     "</transition></game-state></strategy>")
                .find("s.xml:3: error: <transition>: no <from state=\"stalemate\">"),
            std::string::npos);
  EXPECT_NE(
      errorsOf("<strategy>\n<game-state>\n<likelihood observation=\"closer\">\n"
               "<given state=\"attack\" us=\"0.7\" them=\"0.3\"/>\n<prior/>\n"
               "</likelihood></game-state></strategy>")
          .find(
              "s.xml:5: error: unexpected <prior> in <likelihood observation=\"closer\">, expected <given>"),
      std::string::npos);
  EXPECT_NE(errorsOf("<strategy>\n<game-state>\n<likelihood observation=\"closer\">\n"
                     "<given state=\"attack\" us=\"0.7\" them=\"0.3\"/>\n"
                     "</likelihood></game-state></strategy>")
                .find("s.xml:3: error: <likelihood observation=\"closer\">: no <given state=\"stalemate\">"),
            std::string::npos);
  EXPECT_NE(
      errorsOf("<strategy goalie=\"12\"/>").find("s.xml:1: error: <strategy>: 'goalie' = 12 is outside"),
      std::string::npos);
  EXPECT_NE(errorsOf("<strategy>\n<game-state floor=\"nan\"/></strategy>")
                .find("s.xml:2: error: <game-state>: 'floor' expects a finite number"),
            std::string::npos);
  EXPECT_NE(errorsOf("<strategy>\n <oops/>\n</strategy>").find("s.xml:2: error: unexpected <oops>"),
            std::string::npos);
  EXPECT_NE(errorsOf("<strategy>\n<game-state>\n</strategy>").find("s.xml:3: error:"), std::string::npos);
  EXPECT_NE(errorsOf("<strategy>\n<role-match keep-ratio=\"1.5\"/></strategy>")
                .find("s.xml:2: error: <role-match>: 'keep-ratio' = 1.5 is outside"),
            std::string::npos);
  EXPECT_NE(errorsOf("<strategy>\n<role-match hold=\"1\"/></strategy>").find("s.xml:2: error:"),
            std::string::npos);
  const auto tuned = parseStrategyConfig(
      "<strategy><role-match keep-ratio=\"0.5\" keep-bonus=\"2\" resync=\"0\"/></strategy>", "s.xml");
  ASSERT_TRUE(tuned.config) << behavior::format(tuned.diagnostics);
  EXPECT_EQ(tuned.config->hysteresis.keepRatio, 0.5);
  EXPECT_EQ(tuned.config->hysteresis.keepBonus, 2);
  EXPECT_EQ(tuned.config->hysteresis.resyncPeriod, 0);
  EXPECT_NE(errorsOf("<other/>").find("must be <strategy>"), std::string::npos);
  const auto missing = loadStrategyConfig("/nonexistent/strategy.xml");
  EXPECT_FALSE(missing.config);
  EXPECT_NE(behavior::format(missing.diagnostics).find("/nonexistent/strategy.xml: error: cannot read"),
            std::string::npos);
}

}  // namespace
}  // namespace roost::strategy
