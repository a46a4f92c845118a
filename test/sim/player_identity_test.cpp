// Players added with addPlayer: spawn point and noise follow (side, unum) and the seed, not the order they
// were added in (roost-server's determinism with many agents, docs/sim.md); and the perception sent before
// a robot is in the world.
#include <gtest/gtest.h>

#include <tuple>
#include <vector>

#include "roost/sim/simulation.hpp"

namespace roost::sim {
namespace {

using protocol::Side;

struct Player {
  Side side;
  int unum;
};

// Landmark polar coordinates a player sees at cycle 0 (noise on), and its torso position, per player in the
// order given by `ask`.
std::vector<std::vector<double>> seenBy(const std::vector<Player>& addOrder, const std::vector<Player>& ask) {
  Simulation sim(SimConfig{.seed = 11});
  std::vector<std::tuple<Side, int, AgentId>> ids;
  for (const Player& p : addOrder)
    ids.emplace_back(p.side, p.unum, sim.addPlayer(0, p.unum, p.side, p.side == Side::kLeft ? "L" : "R"));
  std::vector<std::vector<double>> out;
  for (const Player& p : ask) {
    AgentId id = 0;
    for (const auto& [side, unum, agent] : ids)
      if (side == p.side && unum == p.unum) id = agent;
    const auto perception = sim.perceive(id);
    std::vector<double> values;
    EXPECT_TRUE(perception.vision);
    for (const auto& l : perception.vision->landmarks)
      values.insert(values.end(), {l.pos.distance, l.pos.horizontalDeg, l.pos.verticalDeg});
    const auto torso = sim.truth(id).torsoPosition;
    values.insert(values.end(), {torso.x(), torso.y(), torso.z()});
    out.push_back(values);
  }
  return out;
}

TEST(PlayerIdentity, SpawnAndNoiseFollowSideAndUnumNotTheOrderOfAdding) {
  const std::vector<Player> order{{Side::kLeft, 1}, {Side::kLeft, 2}, {Side::kRight, 1}, {Side::kRight, 7}};
  const std::vector<Player> reversed{
      {Side::kRight, 7}, {Side::kRight, 1}, {Side::kLeft, 2}, {Side::kLeft, 1}};
  const auto a = seenBy(order, order);
  const auto b = seenBy(reversed, order);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_GT(a[i].size(), 3U) << "player " << i << " sees no landmark from its spawn point";
    EXPECT_EQ(a[i], b[i]) << "player " << i;  // bit for bit
  }
  EXPECT_NE(a[0], a[1]) << "two players have their own spawn points and streams";
}

TEST(PlayerIdentity, AddPlayerJoinsTheTeamAndRefusesAPlayerWithoutSideOrNumber) {
  Simulation sim;
  const AgentId id = sim.addPlayer(4, 9, Side::kRight, "Blue");
  EXPECT_EQ(sim.truth(id).unum, 9);
  EXPECT_EQ(sim.truth(id).side, Side::kRight);
  EXPECT_EQ(sim.game().teamRight, "Blue");
  const auto gs = sim.perceive(id).gameState;
  ASSERT_TRUE(gs);
  EXPECT_EQ(gs->unum, 9);  // the identity in the first GS, as after setTeam
  EXPECT_THROW(sim.addPlayer(0, 0, Side::kLeft, "Red"), std::invalid_argument);
  EXPECT_THROW(sim.addPlayer(0, 1, Side::kUnknown, "Red"), std::invalid_argument);
  EXPECT_THROW(sim.addPlayer(5, 1, Side::kLeft, "Red"), std::invalid_argument);
}

TEST(PlayerIdentity, PerceptionWithoutABodyHasTimeGameStateAndZeroJoints) {
  Simulation sim;
  sim.step();
  sim.game().playMode = protocol::PlayMode::kPlayOn;
  const auto p = sim.perceiveWithoutBody(0);
  ASSERT_TRUE(p.time);
  EXPECT_DOUBLE_EQ(*p.time, sim.time());
  ASSERT_TRUE(p.gameState);
  EXPECT_FALSE(p.gameState->unum);
  EXPECT_EQ(p.gameState->playModeName, "PlayOn");
  ASSERT_TRUE(p.acceleration);
  EXPECT_DOUBLE_EQ(p.acceleration->z(), 9.81);
  ASSERT_TRUE(p.gyroDegPerSec);
  EXPECT_EQ(*p.gyroDegPerSec, Eigen::Vector3d::Zero());
  std::size_t joints = 0;
  for (const auto& angle : p.jointAnglesDeg) {
    if (!angle) continue;
    ++joints;
    EXPECT_EQ(*angle, 0.0);
  }
  EXPECT_EQ(joints, robot::jointCountForType(0));
  EXPECT_FALSE(p.vision);
  EXPECT_TRUE(p.forces.empty());
  std::size_t toeJoints = 0;
  for (const auto& angle : sim.perceiveWithoutBody(4).jointAnglesDeg)
    toeJoints += angle.has_value();
  EXPECT_EQ(toeJoints, robot::jointCountForType(4));
  EXPECT_THROW(sim.perceiveWithoutBody(-1), std::invalid_argument);
  EXPECT_TRUE(sim.agents().empty());
}

}  // namespace
}  // namespace roost::sim
