#pragma once
// Small plays and situations for the strategy tests.

#include <string>

#include <gtest/gtest.h>

#include "roost/strategy/play_loader.hpp"
#include "roost/strategy/situation.hpp"

namespace roost::strategy::testing {

inline Play playFrom(const std::string& xml) {
  auto r = parsePlay(xml, "test.xml");
  EXPECT_TRUE(r.play) << behavior::format(r.diagnostics);
  return r.play ? std::move(*r.play) : Play{};
}

// Robots 1..n at the given positions (1 is the goalie).
inline Situation situationWith(std::vector<Eigen::Vector2d> positions, Eigen::Vector2d ball = {0, 0},
                               protocol::PlayMode mode = protocol::PlayMode::kPlayOn, double time = 0) {
  Situation s;
  s.time = time;
  s.mode = mode;
  s.ball = BallInfo{ball, {0, 0}};
  for (std::size_t i = 0; i < positions.size(); ++i)
    s.teammates.push_back({static_cast<int>(i) + 1, positions[i], false});
  return s;
}

}  // namespace roost::strategy::testing
