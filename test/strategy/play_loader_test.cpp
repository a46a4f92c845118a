#include "roost/strategy/play_loader.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace roost::strategy {
namespace {

const std::string kPlays = std::string(ROOST_SOURCE_DIR) + "/conf/plays";

PlayLoadOptions agentTasks() {
  PlayLoadOptions o;
  o.tasks = {"keeper", "defender", "midfielder", "attacker", "field"};
  return o;
}

TEST(PlayLoader, TheShippedPlaysLoad) {
  const auto r = loadPlayDirectory(kPlays, agentTasks());
  ASSERT_TRUE(r.ok()) << behavior::format(r.diagnostics);
  std::set<std::string> names;
  for (const auto& p : r.plays) {
    names.insert(p.name);
    for (const auto& s : p.states) {
      // Ten field roles, so that a full team has a role for every field player.
      EXPECT_EQ(s.match.orderedRoles().size(), 10u) << p.name << "/" << s.name;
    }
  }
  for (const char* set : {"kick_off", "kick_in", "corner", "free_kick", "their_set_piece"})
    EXPECT_TRUE(names.count(set)) << set;
}

TEST(PlayLoader, ReadsEveryPart) {
  const auto r = parsePlay(R"(<play name="p" attribute="defense" applicable="play_on and ball_known"
      abort="not play_on" score="7" timeout="12">
  <state name="a">
    <match mode="once">
      <goalie task="keeper" x="-13" y="0.5"/>
      <group priority="2"><role name="late" task="defender" x="-5" y="0"/></group>
      <group priority="1"><role name="first" task="attacker" relative="ball" x="-0.2" y="0.1" max-x="3"/>
                          <role name="second" task="attacker" relative="ball-x" x="-1" y="2"/></group>
    </match>
    <switch to="b" when="ball_in_own_half" after="1.5"/>
    <switch to="succeed"/>
  </state>
  <state name="b"><match mode="none"/></state>
</play>)",
                           "p.xml");
  ASSERT_TRUE(r.play) << behavior::format(r.diagnostics);
  const Play& p = *r.play;
  EXPECT_EQ(p.attribute, GameState::kDefense);
  EXPECT_EQ(p.applicable.text(), "play_on and ball_known");
  ASSERT_TRUE(p.abort);
  EXPECT_DOUBLE_EQ(p.score, 7);
  EXPECT_DOUBLE_EQ(p.timeout, 12);
  ASSERT_EQ(p.states.size(), 2u);
  const auto& m = p.states[0].match;
  EXPECT_EQ(m.mode, MatchMode::kMatchOnce);
  EXPECT_EQ(p.states[1].match.mode, MatchMode::kNoMatch);
  const auto roles = m.orderedRoles();
  ASSERT_EQ(roles.size(), 3u);
  EXPECT_EQ(roles[0]->name, "first");  // priority 1 before 2
  EXPECT_EQ(roles[2]->name, "late");
  EXPECT_EQ(roles[0]->target.relative, Target::Relative::kBall);
  EXPECT_EQ(roles[1]->target.relative, Target::Relative::kBallX);
  EXPECT_DOUBLE_EQ(roles[0]->target.maxX, 3);
  EXPECT_EQ(m.goalie.task, "keeper");
  EXPECT_DOUBLE_EQ(m.goalie.target.offset.x(), -13);
  ASSERT_EQ(p.states[0].switches.size(), 2u);
  EXPECT_EQ(p.states[0].switches[0].to, "b");
  EXPECT_DOUBLE_EQ(p.states[0].switches[0].after, 1.5);
  EXPECT_TRUE(p.states[0].switches[1].when.empty());
}

std::string errorsOf(const std::string& xml, const PlayLoadOptions& o = {}) {
  const auto r = parsePlay(xml, "plays/x.xml", o);
  EXPECT_FALSE(r.play);
  return behavior::format(r.diagnostics);
}

void expectError(const std::string& xml, const std::string& expected, const PlayLoadOptions& o = {}) {
  const auto text = errorsOf(xml, o);
  EXPECT_NE(text.find(expected), std::string::npos) << "expected: " << expected << "\ngot:\n" << text;
}

const std::string kHead = "<play name=\"p\" attribute=\"attack\">\n";

TEST(PlayLoader, ErrorsWithFileAndLine) {
  expectError(
      kHead + "<state name=\"a\">\n<match/>\n<switch to=\"nowhere\"/>\n</state></play>",
      "plays/x.xml:4: error: state 'a': switch to unknown state 'nowhere' (states: a; or succeed, fail)");
  expectError(
      kHead + "<state name=\"a\">\n<match/>\n<switch to=\"a\" when=\"play_on and balll\"/>\n</state></play>",
      "plays/x.xml:4: error: <switch>: when=\"play_on and balll\": unknown predicate 'balll'");
  expectError(kHead + "<state name=\"a\">\n<match mode=\"sometimes\"/>\n</state></play>",
              "plays/x.xml:3: error: <match>: mode must be none, once or always, got \"sometimes\"");
  expectError(
      kHead +
          "<state name=\"a\"><match>\n<group><role name=\"r\" task=\"dancer\" x=\"0\" y=\"0\"/></group>\n"
          "</match></state></play>",
      "plays/x.xml:3: error: role 'r': unknown task 'dancer' (tasks: attacker, defender, field, keeper, "
      "midfielder)",
      agentTasks());
  expectError(kHead +
                  "<state name=\"a\"><match><group>\n<role name=\"r\" task=\"t\" y=\"0\"/>\n</group></match>"
                  "</state></play>",
              "plays/x.xml:3: error: <role> needs the attribute 'x'");
  expectError(kHead +
                  "<state name=\"a\"><match><group>\n<role name=\"r\" task=\"t\" x=\"40\" y=\"0\"/>\n</group>"
                  "</match></state></play>",
              "plays/x.xml:3: error: <role>: 'x' = 40 is outside [-30, 30]");
  expectError(kHead +
                  "<state name=\"a\"><match><group><role name=\"r\" task=\"t\" x=\"0\" y=\"0\"/>\n"
                  "<role name=\"r\" task=\"t\" x=\"1\" y=\"0\"/></group></match></state></play>",
              "plays/x.xml:3: error: role 'r' appears twice in the state");
  expectError(kHead + "<state name=\"a\"><match/></state>\n<state name=\"a\"><match/></state></play>",
              "plays/x.xml:3: error: state 'a' is defined twice (first at line 2)");
  expectError(kHead + "<state name=\"a\">\n</state></play>",
              "plays/x.xml:2: error: state 'a' has no <match>");
  expectError("<play name=\"p\" attribute=\"hope\">\n<state name=\"a\"><match/></state></play>",
              "plays/x.xml:1: error: <play>: attribute must be attack, stalemate or defense, got \"hope\"");
  expectError(
      "<play name=\"p\" attribute=\"attack\" timeout=\"-1\"><state name=\"a\"><match/></state></play>",
      "plays/x.xml:1: error: <play>: 'timeout' = -1 is outside");
  expectError(
      "<play name=\"p\" attribute=\"attack\" colour=\"red\"><state name=\"a\"><match/></state></play>",
      "plays/x.xml:1: error: <play>: unknown attribute 'colour'");
  expectError(kHead + "</play>", "plays/x.xml:1: error: <play> 'p' has no <state>");
  expectError(kHead + "<state name=\"a\">\n<match>\n</state></play>",
              "plays/x.xml:4: error:");  // not well-formed
  expectError("<plays/>", "plays/x.xml:1: error: the document element must be <play>");
}

TEST(PlayLoader, DirectoryNamesEveryBadFileAndRefusesDuplicates) {
  const auto dir = std::filesystem::temp_directory_path() / ("roost_plays_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const char* name, const std::string& text) { std::ofstream(dir / name) << text; };
  write("a.xml", "<play name=\"same\" attribute=\"attack\"><state name=\"s\"><match/></state></play>");
  write("b.xml", "<play name=\"same\" attribute=\"attack\"><state name=\"s\"><match/></state></play>");
  write("c.xml", "<play name=\"c\" attribute=\"attack\">\n<state/></play>");
  const auto r = loadPlayDirectory(dir.string());
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.plays.empty());
  const auto text = behavior::format(r.diagnostics);
  EXPECT_NE(text.find("b.xml:1: error: play 'same' is also defined in"), std::string::npos) << text;
  EXPECT_NE(text.find("c.xml:2: error: <state> needs the attribute 'name'"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(loadPlayDirectory(dir.string()).ok());
}

}  // namespace
}  // namespace roost::strategy
