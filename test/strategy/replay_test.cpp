// The game-state filter and the latest-observation evaluator on the same recorded roost-server match,
// with the perception errors an agent makes injected (seeded): the ball missed for a few cycles, an
// opponent mis-seen next to the ball, noisy ball velocity. The filter must flip far less often. The
// figures go to docs/performance.md ("strategy"): run with --gtest_filter='Replay*' to print them.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "roost/strategy/game_state.hpp"
#include "roost/strategy/strategy_config.hpp"

namespace roost::strategy {
namespace {

struct Frame {
  double t = 0;
  protocol::PlayMode mode = protocol::PlayMode::kPlayOn;
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  std::vector<TeamRobot> left, right;
};

// test/strategy/data/*.tsv: "t mode ball_x ball_y" then "L3 x y fallen" per robot, tab-separated.
std::vector<Frame> readLog(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<Frame> frames;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string cell, mode;
    Frame f;
    std::getline(fields, cell, '\t');
    f.t = std::stod(cell);
    std::getline(fields, mode, '\t');
    const auto m = protocol::playModeFromName(mode);
    EXPECT_TRUE(m) << path << ":" << lineNo << ": play mode " << mode;
    f.mode = m.value_or(protocol::PlayMode::kPlayOn);
    std::getline(fields, cell, '\t');
    f.ball.x() = std::stod(cell);
    std::getline(fields, cell, '\t');
    f.ball.y() = std::stod(cell);
    while (std::getline(fields, cell, '\t')) {
      std::istringstream robot(cell);
      std::string id;
      TeamRobot r;
      int fallen = 0;
      robot >> id >> r.position.x() >> r.position.y() >> fallen;
      EXPECT_TRUE(robot && id.size() >= 2) << path << ":" << lineNo << ": robot \"" << cell << "\"";
      r.unum = std::stoi(id.substr(1));
      r.fallen = fallen != 0;
      (id[0] == 'L' ? f.left : f.right).push_back(r);
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

struct Counts {
  int frames = 0, filterFlips = 0, latestFlips = 0;
  std::array<int, kGameStates> filterTime{}, latestTime{};
};

Counts replay(const std::vector<Frame>& frames, const GameStateConfig& config, bool inject, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 1);
  GameStateFilter filter(config);
  LatestObservationEvaluator latest(config);
  Counts c;
  std::optional<GameState> lastFilter, lastLatest;
  int missing = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& f = frames[i];
    Situation s;
    s.time = f.t;
    s.mode = f.mode;
    s.teammates = f.left;  // the left team's view: its own frame is the field frame
    for (const auto& r : f.right)
      s.opponents.push_back(r.position);
    const double dt = i > 0 ? f.t - frames[i - 1].t : 0.04;
    BallInfo ball{f.ball, i > 0 && dt > 0 ? Eigen::Vector2d((f.ball - frames[i - 1].ball) / dt)
                                          : Eigen::Vector2d(0, 0)};
    if (inject) {
      ball.position += 0.1 * Eigen::Vector2d(noise(rng), noise(rng));
      ball.velocity += 0.25 * Eigen::Vector2d(noise(rng), noise(rng));
      if (missing == 0 && u(rng) < 0.05) missing = 1 + static_cast<int>(u(rng) * 5);  // 1-5 frames blind
      if (u(rng) < 0.03) s.opponents.push_back(f.ball + Eigen::Vector2d(0.3, 0));     // a phantom at the ball
    }
    if (missing > 0) {
      --missing;
    } else {
      s.ball = ball;
    }
    const Observation o = observe(s, config);
    filter.step(GameState::kStalemate, o);  // no play runs: the plain prediction
    const GameState a = filter.state(), b = latest.evaluate(o);
    if (lastFilter && a != *lastFilter) ++c.filterFlips;
    if (lastLatest && b != *lastLatest) ++c.latestFlips;
    lastFilter = a;
    lastLatest = b;
    ++c.filterTime[static_cast<std::size_t>(a)];
    ++c.latestTime[static_cast<std::size_t>(b)];
    ++c.frames;
  }
  return c;
}

void print(const char* name, const Counts& c) {
  std::printf(
      "%s: %d frames; state flips: filter %d, latest observation %d; frames attack/stalemate/defense: "
      "filter %d/%d/%d, latest %d/%d/%d\n",
      name, c.frames, c.filterFlips, c.latestFlips, c.filterTime[0], c.filterTime[1], c.filterTime[2],
      c.latestTime[0], c.latestTime[1], c.latestTime[2]);
}

TEST(Replay, TheFilterIsStableWhereTheLatestObservationFlips) {
  const auto config = loadStrategyConfig(std::string(ROOST_SOURCE_DIR) + "/conf/strategy.xml");
  ASSERT_TRUE(config.config);
  const auto frames = readLog(std::string(ROOST_SOURCE_DIR) + "/test/strategy/data/match_11v11_seed5.tsv");
  ASSERT_GT(frames.size(), 1000u);
  const Counts clean = replay(frames, config.config->gameState, false, 0);
  print("recorded match", clean);
  EXPECT_LE(clean.filterFlips, clean.latestFlips);
  for (unsigned seed : {1u, 2u, 3u}) {
    const Counts noisy = replay(frames, config.config->gameState, true, seed);
    print(("with perception errors, seed " + std::to_string(seed)).c_str(), noisy);
    EXPECT_GT(noisy.latestFlips, 0);
    EXPECT_LE(noisy.filterFlips * 5, noisy.latestFlips) << "the filter should flip at most a fifth as often";
  }
}

}  // namespace
}  // namespace roost::strategy
