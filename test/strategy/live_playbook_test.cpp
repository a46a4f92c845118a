#include "roost/strategy/live_playbook.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "strategy_fixtures.hpp"

namespace roost::strategy {
namespace {

namespace fs = std::filesystem;

std::string play(const std::string& name, const std::string& stateName, double score = 1) {
  return "<play name=\"" + name + "\" attribute=\"stalemate\" applicable=\"play_on\" score=\"" +
         std::to_string(score) + "\">\n<state name=\"" + stateName +
         "\"><match><group><role name=\"r\" task=\"t\" x=\"0\" y=\"0\"/></group></match></state>\n</play>\n";
}

// Writes by rename, as editors do, so the watcher sees a new inode even within one clock tick.
void save(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  std::ofstream(tmp) << text;
  fs::rename(tmp, file);
}

TEST(LivePlaybook, ReloadsChangedAddedAndRemovedFilesAndKeepsTheOldOnError) {
  const fs::path dir = fs::temp_directory_path() / ("roost_live_plays_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  save(dir / "a.xml", play("a", "one"));
  std::vector<std::string> log;
  LivePlaybook live(dir.string(), {}, [&](const std::string& line) { log.push_back(line); });
  ASSERT_EQ(live.plays().size(), 1u);
  TeamStrategy strategy(StrategyConfig{}, live.plays());
  strategy.step(testing::situationWith({{-14, 0}, {0, 0}}));
  ASSERT_TRUE(strategy.decision().play);
  EXPECT_FALSE(live.reloadIfChanged(strategy));  // nothing changed

  save(dir / "b.xml", play("b", "x", 0.5));  // added
  EXPECT_TRUE(live.reloadIfChanged(strategy));
  EXPECT_EQ(strategy.plays().size(), 2u);
  EXPECT_EQ(strategy.decision().play->name, "a");  // the running play goes on

  save(dir / "a.xml", "<play name=\"a\" attribute=\"stalemate\">\n<state name=\"one\">\n</state></play>");
  EXPECT_FALSE(live.reloadIfChanged(strategy));  // broken: the old plays stay
  EXPECT_EQ(strategy.plays().size(), 2u);
  EXPECT_NE(behavior::format(live.lastDiagnostics()).find("a.xml:2: error: state 'one' has no <match>"),
            std::string::npos);
  EXPECT_NE(log.back().find("the old ones stay"), std::string::npos);
  EXPECT_FALSE(live.reloadIfChanged(strategy));  // not tried again until it changes

  save(dir / "a.xml", play("a", "two"));  // fixed, with another state name: the play restarts its FSM
  EXPECT_TRUE(live.reloadIfChanged(strategy));
  EXPECT_EQ(strategy.decision().playState->name, "two");

  fs::remove(dir / "b.xml");  // removed
  EXPECT_TRUE(live.reloadIfChanged(strategy));
  EXPECT_EQ(strategy.plays().size(), 1u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace roost::strategy
