// Two (and eleven) agents that hear the same say messages compute the same play, state and roles, so no
// role is taken twice and every role an agent believes a teammate has is the one that teammate takes.
#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <random>
#include <set>

#include "roost/strategy/play_loader.hpp"
#include "roost/strategy/shared_board.hpp"
#include "roost/strategy/strategy_config.hpp"
#include "roost/strategy/team_strategy.hpp"
#include "roost/world/team_message.hpp"

namespace roost::strategy {
namespace {

std::unique_ptr<TeamStrategy> makeStrategy(const std::optional<RoleHysteresis>& hysteresis) {
  auto config = loadStrategyConfig(std::string(ROOST_SOURCE_DIR) + "/conf/strategy.xml");
  EXPECT_TRUE(config.config);
  if (hysteresis) config.config->hysteresis = *hysteresis;
  auto plays = loadPlayDirectory(config.config->playsDir);
  EXPECT_TRUE(plays.ok()) << behavior::format(plays.diagnostics);
  return std::make_unique<TeamStrategy>(*config.config, std::move(plays.plays));
}

// Messages go through the real say encoding, as they would on the wire.
world::TeamMessage wire(const world::TeamMessage& m) {
  auto decoded = world::decodeTeamMessage(world::encodeTeamMessage(m));
  EXPECT_TRUE(decoded);
  return *decoded;
}

struct RoleChanges {
  int total = 0;
  int undone = 0;  // A -> B -> A within 0.5 s
};

// 3000 cycles of a moving team and ball heard by 11 agents; checks agreement every cycle and counts each
// agent's changes of its own role.
void playTeam(const std::optional<RoleHysteresis>& hysteresis, RoleChanges& changes) {
  constexpr int kAgents = 11;
  std::vector<SharedBoard> boards(kAgents);
  std::vector<std::unique_ptr<TeamStrategy>> strategies;
  for (int i = 0; i < kAgents; ++i)
    strategies.push_back(makeStrategy(hysteresis));
  std::mt19937 rng(11);
  std::normal_distribution<double> step(0, 0.05);
  std::vector<Eigen::Vector2d> pos(12), ball{Eigen::Vector2d(0, 0)};
  for (int u = 1; u <= 11; ++u)
    pos[static_cast<std::size_t>(u)] = {-14.0 + u * 1.2, (u % 3 - 1) * 3.0};
  Eigen::Vector2d b(0, 0), v(0.8, 0.3);
  const protocol::PlayMode modes[] = {protocol::PlayMode::kKickOffLeft,     protocol::PlayMode::kPlayOn,
                                      protocol::PlayMode::kKickInLeft,      protocol::PlayMode::kPlayOn,
                                      protocol::PlayMode::kCornerKickRight, protocol::PlayMode::kPlayOn};
  int checked = 0;
  struct Held {
    std::string role, before;
    double since = -1;
  };
  std::map<int, Held> held;
  for (int cycle = 0; cycle < 3000; ++cycle) {
    const double now = 1.0 + cycle * 0.02;
    const auto mode = modes[(cycle / 500) % 6];
    // The world moves; one robot speaks per cycle (in turn), and every agent hears it the next cycle.
    for (int u = 1; u <= 11; ++u)
      pos[static_cast<std::size_t>(u)] += Eigen::Vector2d(step(rng), step(rng));
    b += v * 0.02;
    if (std::abs(b.x()) > 14) v.x() = -v.x();
    if (std::abs(b.y()) > 9) v.y() = -v.y();
    const int speaker = cycle % 11 + 1;
    world::TeamMessage m;
    m.unum = speaker;
    m.pose.position = pos[static_cast<std::size_t>(speaker)];
    m.poseSigma = 0.1;
    world::TeamMessage::Ball mb;
    mb.position = b;
    mb.velocity = v;
    mb.sigma = 0.2;
    mb.age = (speaker * 7 % 5) * 0.02;
    m.ball = mb;
    const auto heard = wire(m);
    std::vector<const RoleEntry*> own(kAgents + 1, nullptr);
    for (int a = 0; a < kAgents; ++a) {
      boards[static_cast<std::size_t>(a)].hear(heard, now);
      const auto s = boards[static_cast<std::size_t>(a)].situation(now, mode, protocol::Side::kLeft);
      strategies[static_cast<std::size_t>(a)]->step(s);
    }
    const auto& reference = strategies[0]->decision();
    for (int a = 1; a < kAgents; ++a) {
      const auto& d = strategies[static_cast<std::size_t>(a)]->decision();
      ASSERT_EQ(d.play ? d.play->name : "", reference.play ? reference.play->name : "") << "cycle " << cycle;
      ASSERT_EQ(d.state, reference.state);
    }
    // Each agent takes the role its own strategy gives its own number.
    std::set<std::string> taken;
    for (int a = 0; a < kAgents; ++a) {
      const int unum = a + 1;
      const RoleEntry* mine = strategies[static_cast<std::size_t>(a)]->roleOf(unum);
      if (!mine) continue;
      EXPECT_TRUE(taken.insert(mine->role).second)
          << "cycle " << cycle << ": role " << mine->role << " twice";
      // ...and every other agent believes the same of it.
      for (int other = 0; other < kAgents; ++other) {
        const RoleEntry* seen = strategies[static_cast<std::size_t>(other)]->roleOf(unum);
        ASSERT_TRUE(seen);
        ASSERT_EQ(seen->role, mine->role);
      }
      Held& h = held[unum];
      if (h.since >= 0 && h.role != mine->role) {
        ++changes.total;
        if (mine->role == h.before && now - h.since <= 0.5) ++changes.undone;
        h.before = h.role;
      }
      if (h.since < 0 || h.role != mine->role) h.since = now;
      h.role = mine->role;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 3000);
}

TEST(Agreement, AgentsHearingTheSameMessagesNeverTakeTheSameRole) {
  RoleChanges changes;
  playTeam(std::nullopt, changes);  // the shipped configuration, with hysteresis
  EXPECT_GT(changes.total, 11);     // the roles did move about: the test exercised the matching
}

// The role flicker of session 3: without hysteresis, two robots about equally far from two targets swap
// back and forth; with it (the previous agreed assignment preferred) far fewer changes are undone, and
// the agents still agree every cycle.
TEST(Agreement, HysteresisKeepsAgreementAndStopsRolesFlickering) {
  RoleChanges without, with;
  playTeam(RoleHysteresis::none(), without);
  playTeam(std::nullopt, with);
  std::printf("without: %d of %d undone; with: %d of %d\n", without.undone, without.total, with.undone,
              with.total);
  EXPECT_GT(without.undone, 20);
  EXPECT_LT(with.undone * 4, without.undone) << with.undone << " of " << with.total << " undone with, "
                                             << without.undone << " of " << without.total << " without";
  EXPECT_LT(with.total, without.total);
}

TEST(SharedBoard, FreshestBallWinsAndSilentTeammatesAge) {
  SharedBoard board;
  world::TeamMessage a;
  a.unum = 3;
  a.pose.position = {1, 2};
  world::TeamMessage::Ball ball;
  ball.position = {4, 0};
  ball.velocity = {1, 0};
  ball.age = 0.5;
  a.ball = ball;
  board.hear(a, 10.0);
  world::TeamMessage b = a;
  b.unum = 5;
  b.ball->position = {-2, 0};
  b.ball->velocity = {0, 0};
  b.ball->age = 0.1;
  board.hear(b, 9.9);
  auto s = board.situation(10.0, protocol::PlayMode::kPlayOn, protocol::Side::kLeft);
  ASSERT_EQ(s.teammates.size(), 2u);
  EXPECT_EQ(s.teammates[0].unum, 3);
  ASSERT_TRUE(s.ball);
  // b's ball was seen at 9.9 - 0.02 - 0.1 = 9.78, a's at 10 - 0.02 - 0.5 = 9.48: b's wins.
  EXPECT_NEAR(s.ball->position.x(), -2, 1e-12);
  s = board.situation(12.95, protocol::PlayMode::kPlayOn, protocol::Side::kLeft);
  EXPECT_EQ(s.teammates.size(), 1u);  // 5 was last heard 3.05 s ago: its ball goes with it
  ASSERT_TRUE(s.ball);                // 3's, seen 3.47 s ago, carried forward by at most 1 s
  EXPECT_NEAR(s.ball->position.x(), 5, 1e-12);
  s = board.situation(15.0, protocol::PlayMode::kPlayOn, protocol::Side::kLeft);
  EXPECT_TRUE(s.teammates.empty());
  EXPECT_FALSE(s.ball);
}

}  // namespace
}  // namespace roost::strategy
