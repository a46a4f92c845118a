#pragma once
// Field-by-field comparison of two Perceptions (exact doubles) with readable failure messages.

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "roost/protocol/perception.hpp"

namespace roost::protocol {

inline void expectSamePolar(const Polar& a, const Polar& b, const std::string& where) {
  EXPECT_EQ(a.distance, b.distance) << where;
  EXPECT_EQ(a.horizontalDeg, b.horizontalDeg) << where;
  EXPECT_EQ(a.verticalDeg, b.verticalDeg) << where;
}

// anyOrder: hear messages and foot forces may come in a different order.
inline void expectSamePerception(const Perception& a, const Perception& b, const std::string& where,
                                 bool anyOrder = false) {
  EXPECT_EQ(a.time, b.time) << where;
  ASSERT_EQ(a.gameState.has_value(), b.gameState.has_value()) << where;
  if (a.gameState) {
    EXPECT_EQ(a.gameState->unum, b.gameState->unum) << where;
    EXPECT_EQ(a.gameState->side, b.gameState->side) << where;
    EXPECT_EQ(a.gameState->scoreLeft, b.gameState->scoreLeft) << where;
    EXPECT_EQ(a.gameState->scoreRight, b.gameState->scoreRight) << where;
    EXPECT_EQ(a.gameState->gameTime, b.gameState->gameTime) << where;
    EXPECT_EQ(a.gameState->playMode, b.gameState->playMode) << where;
    EXPECT_EQ(a.gameState->playModeName, b.gameState->playModeName) << where;
  }
  EXPECT_EQ(a.gyroDegPerSec, b.gyroDegPerSec) << where;
  EXPECT_EQ(a.acceleration, b.acceleration) << where;
  for (std::size_t i = 0; i < a.jointAnglesDeg.size(); ++i) {
    EXPECT_EQ(a.jointAnglesDeg[i], b.jointAnglesDeg[i]) << where << " joint " << i;
    if (a.jointAnglesDeg[i] && b.jointAnglesDeg[i]) {
      EXPECT_EQ(std::signbit(*a.jointAnglesDeg[i]), std::signbit(*b.jointAnglesDeg[i]))
          << where << " joint " << i;
    }
  }
  auto forcesA = a.forces, forcesB = b.forces;
  auto heardA = a.heard, heardB = b.heard;
  if (anyOrder) {
    auto byName = [](const ForceResistance& x, const ForceResistance& y) { return x.name < y.name; };
    std::sort(forcesA.begin(), forcesA.end(), byName);
    std::sort(forcesB.begin(), forcesB.end(), byName);
    auto byTeam = [](const HeardMessage& x, const HeardMessage& y) {
      return x.team + x.message < y.team + y.message;
    };
    std::sort(heardA.begin(), heardA.end(), byTeam);
    std::sort(heardB.begin(), heardB.end(), byTeam);
  }
  ASSERT_EQ(forcesA.size(), forcesB.size()) << where;
  for (std::size_t i = 0; i < forcesA.size(); ++i) {
    EXPECT_EQ(forcesA[i].name, forcesB[i].name) << where;
    EXPECT_EQ(forcesA[i].center, forcesB[i].center) << where;
    EXPECT_EQ(forcesA[i].force, forcesB[i].force) << where;
  }
  ASSERT_EQ(heardA.size(), heardB.size()) << where;
  for (std::size_t i = 0; i < heardA.size(); ++i) {
    EXPECT_EQ(heardA[i].team, heardB[i].team) << where;
    EXPECT_EQ(heardA[i].time, heardB[i].time) << where;
    EXPECT_EQ(heardA[i].self, heardB[i].self) << where;
    EXPECT_EQ(heardA[i].directionDeg, heardB[i].directionDeg) << where;
    EXPECT_EQ(heardA[i].message, heardB[i].message) << where;
  }
  ASSERT_EQ(a.vision.has_value(), b.vision.has_value()) << where;
  if (!a.vision) return;
  const Vision& va = *a.vision;
  const Vision& vb = *b.vision;
  ASSERT_EQ(va.landmarks.size(), vb.landmarks.size()) << where;
  for (std::size_t i = 0; i < va.landmarks.size(); ++i) {
    EXPECT_EQ(va.landmarks[i].id, vb.landmarks[i].id) << where;
    expectSamePolar(va.landmarks[i].pos, vb.landmarks[i].pos, where + " landmark");
  }
  ASSERT_EQ(va.ball.has_value(), vb.ball.has_value()) << where;
  if (va.ball) expectSamePolar(*va.ball, *vb.ball, where + " ball");
  ASSERT_EQ(va.lines.size(), vb.lines.size()) << where;
  for (std::size_t i = 0; i < va.lines.size(); ++i) {
    expectSamePolar(va.lines[i].begin, vb.lines[i].begin, where + " line");
    expectSamePolar(va.lines[i].end, vb.lines[i].end, where + " line");
  }
  ASSERT_EQ(va.players.size(), vb.players.size()) << where;
  for (std::size_t i = 0; i < va.players.size(); ++i) {
    EXPECT_EQ(va.players[i].team, vb.players[i].team) << where;
    EXPECT_EQ(va.players[i].id, vb.players[i].id) << where;
    ASSERT_EQ(va.players[i].parts.size(), vb.players[i].parts.size()) << where;
    for (std::size_t k = 0; k < va.players[i].parts.size(); ++k) {
      EXPECT_EQ(va.players[i].parts[k].part, vb.players[i].parts[k].part) << where;
      expectSamePolar(va.players[i].parts[k].pos, vb.players[i].parts[k].pos, where + " player part");
    }
  }
  EXPECT_EQ(va.myPos, vb.myPos) << where;
  EXPECT_EQ(va.myOrienDeg, vb.myOrienDeg) << where;
  EXPECT_EQ(va.ballPos, vb.ballPos) << where;
}

}  // namespace roost::protocol
