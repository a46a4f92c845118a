// checkTreeFile, the library side of `roost-agent --check FILE`.
#include <gtest/gtest.h>

#include <sstream>

#include "roost/behavior/check.hpp"
#include "temp_file.hpp"
#include "toy_world.hpp"

namespace roost::behavior::toy {
namespace {

TEST(CheckTest, AGoodFilePrintsItsTreeAndReturnsZero) {
  Registry registry;
  registerToy(registry);
  TempDir dir;
  const std::string path = dir.write("t.xml", R"(<behaviors>
  <sequence name="main"><use ref="go"/><leaf type="wait" duration="0.5"/></sequence>
  <leaf name="go" type="walk" target="1" commit="true"/>
</behaviors>)");
  std::ostringstream out;
  EXPECT_EQ(checkTreeFile(path, registry, out), 0);
  EXPECT_EQ(out.str(), path + ": root main, 3 behaviors\n" +
                           "main: sequence\n"
                           "  go: leaf walk commit target=1 m speed=1 m/s tolerance=0.05 m\n"
                           "  main/wait#2: leaf wait duration=0.5 s\n" +
                           path + ": OK\n");
}

TEST(CheckTest, AFileWithProblemsListsThemAndReturnsNonZero) {
  Registry registry;
  registerToy(registry);
  TempDir dir;
  const std::string path = dir.write("t.xml", R"(<behaviors>
  <sequence name="main"><use ref="gone"/></sequence>
  <leaf name="go" type="walk" speed="fast"/>
</behaviors>)");
  std::ostringstream out;
  EXPECT_EQ(checkTreeFile(path, registry, out), 1);
  const std::string text = out.str();
  EXPECT_NE(text.find(path + ":3: error: leaf 'go' (type walk): parameter 'speed' expects a finite number"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("1 error(s), 0 warning(s); the file would be rejected"), std::string::npos) << text;
}

TEST(CheckTest, WarningsDoNotFailTheCheck) {
  Registry registry;
  registerToy(registry);
  TempDir dir;
  const std::string path = dir.write("t.xml", R"(<behaviors root="a">
  <leaf name="a" type="succeed"/>
  <leaf name="b" type="succeed"/>
</behaviors>)");
  std::ostringstream out;
  EXPECT_EQ(checkTreeFile(path, registry, out), 0);
  EXPECT_NE(out.str().find(":3: warning: leaf 'b' is not reachable from root 'a'"), std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find(": OK (1 warning(s))"), std::string::npos) << out.str();
}

TEST(CheckTest, AMissingFileFails) {
  Registry registry;
  std::ostringstream out;
  EXPECT_EQ(checkTreeFile("/nonexistent.xml", registry, out), 1);
  EXPECT_NE(out.str().find("cannot read the file"), std::string::npos);
}

}  // namespace
}  // namespace roost::behavior::toy
