// <player-classes>: which tree and root each player class plays.
#include <gtest/gtest.h>

#include "roost/behavior/player_classes.hpp"

namespace roost::behavior {
namespace {

TEST(PlayerClassesTest, ParsesClassesNumbersAndDefault) {
  const auto r = parsePlayerClasses(R"(<agent><other/><player-classes default="field">
    <class name="keeper" tree="behaviors/keeper.xml" root="keep_goal" numbers="1"/>
    <class name="defender" tree="behaviors/field.xml" root="defend" numbers="2, 3 4-5"/>
    <class name="field" tree="/abs/field.xml"/>
  </player-classes></agent>)",
                                    "conf/agent.xml", "conf");
  ASSERT_TRUE(r.classes) << format(r.diagnostics);
  const PlayerClasses& c = *r.classes;
  ASSERT_EQ(c.classes.size(), 3u);
  EXPECT_EQ(c.forUniform(1)->name, "keeper");
  EXPECT_EQ(c.forUniform(1)->tree, "conf/behaviors/keeper.xml");
  EXPECT_EQ(c.forUniform(1)->root, "keep_goal");
  EXPECT_EQ(c.forUniform(4)->name, "defender");
  EXPECT_EQ(c.byName("defender")->numbers, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_EQ(c.forUniform(9)->name, "field");
  EXPECT_EQ(c.byName("field")->tree, "/abs/field.xml");
  EXPECT_EQ(c.byName("field")->root, "");
  EXPECT_EQ(c.byName("striker"), nullptr);
}

TEST(PlayerClassesTest, ErrorsNameTheLine) {
  auto r = parsePlayerClasses(R"(<player-classes default="nobody">
  <class name="a" tree="a.xml" numbers="1-3"/>
  <class name="b" tree="b.xml" numbers="3"/>
  <class name="c"/>
  <class name="d" tree="d.xml" numbers="0"/>
  <player name="e"/>
</player-classes>)",
                              "p.xml");
  EXPECT_FALSE(r.classes);
  const std::string text = format(r.diagnostics);
  EXPECT_NE(text.find("p.xml:3: error: uniform number 3 is in two classes"), std::string::npos) << text;
  EXPECT_NE(text.find("p.xml:4: error: class 'c' needs a tree file"), std::string::npos) << text;
  EXPECT_NE(text.find("p.xml:5: error: class 'd': numbers must be uniform numbers 1-99"), std::string::npos)
      << text;
  EXPECT_NE(text.find("p.xml:6: error: unexpected <player> in <player-classes>"), std::string::npos) << text;
  EXPECT_NE(text.find("p.xml:1: error: default class 'nobody' is not defined"), std::string::npos) << text;
}

TEST(PlayerClassesTest, MissingElementOrBrokenXml) {
  EXPECT_FALSE(parsePlayerClasses("<agent/>", "a.xml").classes);
  EXPECT_EQ(parsePlayerClasses("<agent/>", "a.xml").diagnostics.front().str(),
            "a.xml: error: no <player-classes> element");
  const auto r = parsePlayerClasses("<agent>\n<player-classes>", "a.xml");
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics.front().file, "a.xml");
  EXPECT_EQ(r.diagnostics.front().line, 2);
}

TEST(PlayerClassesTest, TheExampleFileLoadsAndItsTreesResolve) {
  const auto r = loadPlayerClasses(std::string(ROOST_SOURCE_DIR) + "/conf/behaviors/player_classes.xml");
  ASSERT_TRUE(r.classes) << format(r.diagnostics);
  EXPECT_EQ(r.classes->forUniform(1)->root, "guard");
  EXPECT_EQ(r.classes->forUniform(7)->root, "patrol");
  EXPECT_EQ(r.classes->forUniform(7)->tree, std::string(ROOST_SOURCE_DIR) + "/conf/behaviors/toy_patrol.xml");
}

}  // namespace
}  // namespace roost::behavior
