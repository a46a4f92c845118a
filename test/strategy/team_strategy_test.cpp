#include "roost/strategy/team_strategy.hpp"

#include <gtest/gtest.h>

#include "roost/strategy/play_loader.hpp"
#include "strategy_fixtures.hpp"

namespace roost::strategy {
namespace {

using protocol::PlayMode;
using testing::playFrom;
using testing::situationWith;

const char* kFsm = R"(<play name="fsm" attribute="stalemate" applicable="play_on" score="1" timeout="5">
  <state name="first">
    <match mode="once"><group><role name="r" task="t" relative="ball" x="0" y="0"/>
                              <role name="q" task="t" x="-10" y="0"/></group></match>
    <switch to="second" when="ball_in_opponent_half" after="1"/>
  </state>
  <state name="second">
    <match mode="none"><group><role name="r" task="u" x="5" y="5"/><role name="q" task="u" x="-5" y="0"/></group></match>
    <switch to="succeed" when="ball_in_opponent_third"/>
    <switch to="first" when="ball_in_own_half"/>
  </state>
</play>)";

std::vector<Eigen::Vector2d> three() {
  return {{-14, 0}, {-9, 0}, {2, 0}};
}

TEST(TeamStrategy, SwitchesStatesAfterTheirDelayAndEndsOnSucceed) {
  std::vector<Play> plays;
  plays.push_back(playFrom(kFsm));
  TeamStrategy t(StrategyConfig{}, std::move(plays));
  auto d = t.step(situationWith(three(), {-1, 0}, PlayMode::kPlayOn, 10.0));
  ASSERT_TRUE(d.play);
  EXPECT_EQ(d.play->name, "fsm");
  EXPECT_EQ(d.playState->name, "first");
  EXPECT_EQ(t.roleOf(3)->role, "r");
  // The condition holds at once, but the switch waits for one second in the state.
  d = t.step(situationWith(three(), {1, 0}, PlayMode::kPlayOn, 10.5));
  EXPECT_EQ(d.playState->name, "first");
  d = t.step(situationWith(three(), {1, 0}, PlayMode::kPlayOn, 11.0));
  EXPECT_EQ(d.playState->name, "second");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0], "fsm: first -> second");
  // No Match: the roles of the previous state stay (robot 3 keeps r although q's new spot is nearer),
  // with the new state's tasks and targets.
  EXPECT_EQ(t.roleOf(3)->role, "r");
  EXPECT_EQ(t.roleOf(3)->task, "u");
  EXPECT_EQ(t.roleOf(3)->target, Eigen::Vector2d(5, 5));
  d = t.step(situationWith(three(), {-1, 0}, PlayMode::kPlayOn, 11.02));
  EXPECT_EQ(d.playState->name, "first");
  d = t.step(situationWith(three(), {1, 0}, PlayMode::kPlayOn, 12.1));
  EXPECT_EQ(d.playState->name, "second");
  d = t.step(situationWith(three(), {6, 0}, PlayMode::kPlayOn, 12.12));
  // It succeeded and, being the only play, was chosen again at once.
  EXPECT_EQ(t.lastEnd(), PlayEnd::kSucceeded);
  EXPECT_EQ(d.playState->name, "first");
  ASSERT_EQ(d.notes.size(), 2u);
  EXPECT_EQ(d.notes[0].rfind("play fsm succeeded after 2.12", 0), 0u) << d.notes[0];
  EXPECT_EQ(d.notes[1].rfind("chose play fsm", 0), 0u) << d.notes[1];
}

TEST(TeamStrategy, TimeoutEndsThePlayAndAnotherIsPreferred) {
  std::vector<Play> plays;
  plays.push_back(playFrom(kFsm));
  plays.push_back(
      playFrom(R"(<play name="other" attribute="attack" applicable="play_on" score="0" timeout="5">
      <state name="s"><match><group><role name="r" task="t" x="0" y="0"/></group></match></state></play>)"));
  TeamStrategy t(StrategyConfig{}, std::move(plays));
  auto d = t.step(situationWith(three(), {-1, 0}, PlayMode::kPlayOn, 0));
  ASSERT_TRUE(d.play);
  EXPECT_EQ(d.play->name, "fsm");  // stalemate is the evaluated state; fsm fits it
  d = t.step(situationWith(three(), {-1, 0}, PlayMode::kPlayOn, 4.98));
  EXPECT_EQ(d.play->name, "fsm");
  d = t.step(situationWith(three(), {-1, 0}, PlayMode::kPlayOn, 5.0));
  EXPECT_EQ(t.lastEnd(), PlayEnd::kTimedOut);
  // The timed-out play is not chosen again at once while another applies.
  EXPECT_EQ(d.play->name, "other");
}

TEST(TeamStrategy, ThePlayFittingTheStateWinsThenTheScore) {
  auto play = [](const char* name, const char* attribute, int score) {
    return playFrom(std::string("<play name=\"") + name + "\" attribute=\"" + attribute +
                    "\" applicable=\"play_on\" score=\"" + std::to_string(score) +
                    "\"><state name=\"s\"><match/></state></play>");
  };
  std::vector<Play> plays;
  plays.push_back(play("attack_low", "attack", 1));
  plays.push_back(play("attack_high", "attack", 4));
  plays.push_back(play("defend_top", "defense", 9));
  Facts f;
  const auto s = situationWith(three());
  f.situation = &s;
  f.state = GameState::kAttack;
  EXPECT_EQ(choosePlay(plays, f)->name, "attack_high");
  f.state = GameState::kDefense;
  EXPECT_EQ(choosePlay(plays, f)->name, "defend_top");
  f.state = GameState::kStalemate;  // nothing fits: the best score of what applies
  EXPECT_EQ(choosePlay(plays, f)->name, "defend_top");
  const auto kickOff = situationWith(three(), {0, 0}, PlayMode::kKickOffLeft);
  f.situation = &kickOff;
  EXPECT_EQ(choosePlay(plays, f), nullptr);
}

TEST(TeamStrategy, SetPlaysFollowThePlayModeOnEitherSide) {
  PlayLoadOptions o;
  auto loaded = loadPlayDirectory(std::string(ROOST_SOURCE_DIR) + "/conf/plays", o);
  ASSERT_TRUE(loaded.ok()) << behavior::format(loaded.diagnostics);
  TeamStrategy t(StrategyConfig{}, std::move(loaded.plays));
  struct Case {
    PlayMode mode;
    protocol::Side side;
    const char* play;
  };
  const Case cases[] = {
      {PlayMode::kKickOffLeft, protocol::Side::kLeft, "kick_off"},
      {PlayMode::kKickOffLeft, protocol::Side::kRight, "their_set_piece"},
      {PlayMode::kKickInRight, protocol::Side::kRight, "kick_in"},
      {PlayMode::kCornerKickLeft, protocol::Side::kLeft, "corner"},
      {PlayMode::kFreeKickRight, protocol::Side::kRight, "free_kick"},
      {PlayMode::kGoalKickLeft, protocol::Side::kLeft, "free_kick"},
      {PlayMode::kOffsideLeft, protocol::Side::kRight, "free_kick"},
      {PlayMode::kCornerKickLeft, protocol::Side::kRight, "their_set_piece"},
  };
  double time = 0;
  for (const auto& c : cases) {
    auto s = situationWith(three(), {10, 9.9}, c.mode, time += 1);
    s.side = c.side;
    const auto& d = t.step(s);
    ASSERT_TRUE(d.play) << protocol::playModeName(c.mode);
    EXPECT_EQ(d.play->name, c.play) << protocol::playModeName(c.mode) << " " << protocol::sideName(c.side);
  }
}

TEST(TeamStrategy, KickOffFollowsIntoPlayOnThenHandsOver) {
  auto loaded = loadPlayDirectory(std::string(ROOST_SOURCE_DIR) + "/conf/plays");
  ASSERT_TRUE(loaded.ok());
  TeamStrategy t(StrategyConfig{}, std::move(loaded.plays));
  std::vector<Eigen::Vector2d> team{{-14, 0}, {-0.5, 0}, {-2, 3}, {-2, -3}};
  auto d = t.step(situationWith(team, {0, 0}, PlayMode::kKickOffLeft, 0));
  EXPECT_EQ(d.play->name, "kick_off");
  EXPECT_EQ(t.roleOf(2)->role, "kicker");
  d = t.step(situationWith(team, {0.5, 0}, PlayMode::kPlayOn, 1));
  EXPECT_EQ(d.play->name, "kick_off");
  EXPECT_EQ(d.playState->name, "follow");
  EXPECT_EQ(t.roleOf(2)->role, "kicker");
  d = t.step(situationWith(team, {0.5, 0}, PlayMode::kPlayOn, 3.5));
  EXPECT_EQ(d.playState->name, "follow");
  d = t.step(situationWith(team, {0.5, 0}, PlayMode::kPlayOn, 4.0));
  EXPECT_NE(d.play->name, "kick_off");
  // A foul in the middle of it aborts the play.
  d = t.step(situationWith(team, {0, 0}, PlayMode::kKickOffLeft, 10));
  EXPECT_EQ(d.play->name, "kick_off");
  d = t.step(situationWith(team, {0, 0}, PlayMode::kFreeKickRight, 10.5));
  EXPECT_EQ(t.lastEnd(), PlayEnd::kAborted);
  EXPECT_EQ(d.play->name, "their_set_piece");
}

TEST(TeamStrategy, ReplacingPlaysKeepsTheRunningPlayAndState) {
  std::vector<Play> plays;
  plays.push_back(playFrom(kFsm));
  TeamStrategy t(StrategyConfig{}, std::move(plays));
  t.step(situationWith(three(), {1, 0}, PlayMode::kPlayOn, 0));
  t.step(situationWith(three(), {1, 0}, PlayMode::kPlayOn, 1));
  ASSERT_EQ(t.decision().playState->name, "second");
  std::vector<Play> again;
  again.push_back(playFrom(kFsm));
  t.replacePlays(std::move(again));
  EXPECT_EQ(t.decision().play, &t.plays()[0]);
  EXPECT_EQ(t.decision().playState->name, "second");
  t.replacePlays({});
  EXPECT_EQ(t.decision().play, nullptr);
  EXPECT_EQ(t.lastEnd(), PlayEnd::kRemoved);
  const auto& d = t.step(situationWith(three(), {1, 0}, PlayMode::kPlayOn, 2));
  EXPECT_EQ(d.play, nullptr);
  EXPECT_TRUE(d.roles.entries.empty());
}

const char* kTwoBacks = R"(<play name="backs" attribute="stalemate" applicable="play_on" timeout="100">
  <state name="s"><match mode="always"><group><role name="left" task="t" x="-10" y="3"/>
                                              <role name="right" task="t" x="-10" y="-3"/></group></match></state>
</play>)";

std::vector<Eigen::Vector2d> backsAt(double y2, double y3) {
  return {{-14, 0}, {-10, y2}, {-10, y3}};
}

// The hysteresis uses only the previous agreed assignment. An agent that joins late (or missed a message)
// may therefore hold other roles than its teammates while the match is nearly a tie, but every resync
// period of server time all agents match afresh in the same cycle, and agree again.
TEST(TeamStrategy, AgentsThatDisagreeAgreeAgainAtTheResync) {
  std::vector<Play> early, late;
  early.push_back(playFrom(kTwoBacks));
  late.push_back(playFrom(kTwoBacks));
  StrategyConfig config;
  config.hysteresis = {0.75, 1.0, 5};
  TeamStrategy a(config, std::move(early)), b(config, std::move(late));
  a.step(situationWith(backsAt(1, -1), {0, 0}, PlayMode::kPlayOn, 10));
  EXPECT_EQ(a.roleOf(2)->role, "left");
  // The robots drift across: the fresh match would now swap them, the held one does not.
  for (double t = 10.02; t < 11; t += 0.02)
    a.step(situationWith(backsAt(1 - 1.3 * (t - 10), -1 + 1.3 * (t - 10)), {0, 0}, PlayMode::kPlayOn, t));
  const auto s = [](double t) { return situationWith(backsAt(-0.3, 0.3), {0, 0}, PlayMode::kPlayOn, t); };
  a.step(s(11));
  b.step(s(11));  // b joins now
  EXPECT_EQ(a.roleOf(2)->role, "left");
  EXPECT_EQ(b.roleOf(2)->role, "right");
  double t = 11;
  for (; t < 14.99; t += 0.02) {
    a.step(s(t));
    b.step(s(t));
  }
  EXPECT_NE(a.roleOf(2)->role, b.roleOf(2)->role);
  for (; t < 16; t += 0.02) {
    a.step(s(t));
    b.step(s(t));
    if (t >= 15) {
      EXPECT_EQ(a.roleOf(2)->role, b.roleOf(2)->role) << t;
      EXPECT_EQ(a.roleOf(3)->role, b.roleOf(3)->role) << t;
    }
  }
  EXPECT_EQ(a.roleOf(2)->role, "right");
}

TEST(TeamStrategy, WithoutHysteresisTheSameDriftSwapsAtOnce) {
  std::vector<Play> plays;
  plays.push_back(playFrom(kTwoBacks));
  StrategyConfig config;
  config.hysteresis = RoleHysteresis::none();
  TeamStrategy a(config, std::move(plays));
  a.step(situationWith(backsAt(1, -1), {0, 0}, PlayMode::kPlayOn, 10));
  EXPECT_EQ(a.roleOf(2)->role, "left");
  a.step(situationWith(backsAt(-0.3, 0.3), {0, 0}, PlayMode::kPlayOn, 10.02));
  EXPECT_EQ(a.roleOf(2)->role, "right");
}

}  // namespace
}  // namespace roost::strategy
