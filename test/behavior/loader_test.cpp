// The loader: every kind of error names the file and the line; parameters get their defaults.
#include <gtest/gtest.h>

#include <libxml/globals.h>
#include <libxml/xmlerror.h>

#include <fstream>
#include <sstream>

#include "roost/behavior/loader.hpp"
#include "toy_world.hpp"

namespace roost::behavior::toy {
namespace {

class LoaderTest : public ::testing::Test {
 protected:
  LoaderTest() { registerToy(registry); }

  // Loads a file whose first line is <behaviors>, so the body starts on line 2.
  LoadResult load(const std::string& body) {
    return loadTreeString("<behaviors>\n" + body + "\n</behaviors>\n", "trees/test.xml", registry);
  }

  // The single error's text, asserting there is exactly one.
  std::string onlyError(const LoadResult& r) {
    EXPECT_FALSE(r.ok());
    std::vector<Diagnostic> errors;
    for (const Diagnostic& d : r.diagnostics) {
      if (!d.warning) errors.push_back(d);
    }
    EXPECT_EQ(errors.size(), 1u) << r.errorText();
    return errors.empty() ? std::string() : errors.front().str();
  }

  Registry registry;
};

TEST_F(LoaderTest, AValidFileLoadsWithDefaultsApplied) {
  LoadResult r = load(R"(<leaf name="w" type="walk" target="2.5"/>)");
  ASSERT_TRUE(r.ok()) << r.errorText();
  EXPECT_EQ(r.tree->rootName(), "w");
  EXPECT_EQ(r.tree->describe(), "w: leaf walk target=2.5 m speed=1 m/s tolerance=0.05 m\n");
}

TEST_F(LoaderTest, UnknownBehaviorType) {
  const std::string e = onlyError(load(R"(<leaf name="w" type="wlak"/>)"));
  EXPECT_NE(e.find("trees/test.xml:2: error: leaf 'w': unknown behavior type 'wlak'"), std::string::npos)
      << e;
  EXPECT_NE(e.find("registered leaf types: count, fail, probe, succeed, wait, walk"), std::string::npos) << e;
}

TEST_F(LoaderTest, ParameterOfTheWrongType) {
  const std::string e = onlyError(load("\n<leaf name=\"w\" type=\"walk\" speed=\"fast\"/>"));
  EXPECT_NE(
      e.find("trees/test.xml:3: error: leaf 'w' (type walk): parameter 'speed' expects a finite number m/s, "
             "got \"fast\""),
      std::string::npos)
      << e;
}

TEST_F(LoaderTest, ParameterOutOfRangeOrNotFinite) {
  std::string e = onlyError(load(R"(<leaf name="w" type="walk" speed="12"/>)"));
  EXPECT_NE(e.find(":2: error: leaf 'w' (type walk): parameter 'speed' = 12 m/s is out of range in [0, 10]"),
            std::string::npos)
      << e;
  e = onlyError(load(R"(<leaf name="w" type="walk" speed="nan"/>)"));
  EXPECT_NE(e.find("expects a finite number"), std::string::npos) << e;
  e = onlyError(load(R"(<leaf name="c" type="count" n="2.5"/>)"));
  EXPECT_NE(e.find("parameter 'n' expects an integer ticks, got \"2.5\""), std::string::npos) << e;
  e = onlyError(load(R"(<leaf name="c" type="count" n="99999999999999999999"/>)"));
  EXPECT_NE(e.find("parameter 'n' expects an integer"), std::string::npos) << e;
}

TEST_F(LoaderTest, MissingRequiredParameter) {
  const std::string e = onlyError(load(R"(<leaf name="p" type="probe"/>)"));
  EXPECT_NE(e.find(":2: error: leaf 'p' (type probe): missing required parameter label: string, required"),
            std::string::npos)
      << e;
}

TEST_F(LoaderTest, UnknownParameter) {
  const std::string e = onlyError(load(R"(<leaf name="w" type="walk" sped="1"/>)"));
  EXPECT_NE(e.find("unknown parameter 'sped' (parameters: target, speed, tolerance)"), std::string::npos)
      << e;
}

TEST_F(LoaderTest, DanglingReference) {
  const std::string e = onlyError(load("<sequence name=\"s\">\n  <use ref=\"nowhere\"/>\n</sequence>"));
  EXPECT_NE(e.find("trees/test.xml:3: error: reference to undefined behavior 'nowhere' in sequence 's'"),
            std::string::npos)
      << e;
}

TEST_F(LoaderTest, CycleIsRejectedWithItsPath) {
  const std::string e = onlyError(load(R"(<sequence name="a"><use ref="b"/></sequence>
<sequence name="b"><leaf type="succeed"/><use ref="c"/></sequence>
<priority name="c"><use ref="a"/></priority>)"));
  EXPECT_NE(e.find("trees/test.xml:4: error: cycle: a -> b -> c -> a"), std::string::npos) << e;
}

TEST_F(LoaderTest, SelfReferenceIsACycle) {
  const std::string e = onlyError(load(R"(<loop name="again"><use ref="again"/></loop>)"));
  EXPECT_NE(e.find(":2: error: cycle: again -> again"), std::string::npos) << e;
}

TEST_F(LoaderTest, SharingWithoutACycleIsFine) {
  LoadResult r = load(R"(<sequence name="a"><use ref="x"/><use ref="y"/></sequence>
<sequence name="x"><use ref="z"/></sequence><sequence name="y"><use ref="z"/></sequence>
<leaf name="z" type="succeed"/>)");
  EXPECT_TRUE(r.ok()) << r.errorText();
}

TEST_F(LoaderTest, UnknownPredicateAndBadExpressions) {
  std::string e = onlyError(load(R"(<leaf name="p" type="probe" label="p" when="flag_a and flag_z"/>)"));
  EXPECT_NE(
      e.find(":2: error: leaf 'p': when=\"flag_a and flag_z\": unknown predicate 'flag_z' at column 12"),
      std::string::npos)
      << e;
  e = onlyError(load(R"(<loop name="l" while="(flag_a or"><leaf type="succeed"/></loop>)"));
  EXPECT_NE(e.find("expression ends where a predicate name was expected at column 11"), std::string::npos)
      << e;
  e = onlyError(load(R"(<loop name="l" while="flag_a flag_b"><leaf type="succeed"/></loop>)"));
  EXPECT_NE(e.find("unexpected 'flag_b' at column 8"), std::string::npos) << e;
  e = onlyError(load(R"(<loop name="l" while="(flag_a"><leaf type="succeed"/></loop>)"));
  EXPECT_NE(e.find("missing ')'"), std::string::npos) << e;
  e = onlyError(load("<loop name=\"l\" while=\"" + std::string(40, '(') + "flag_a" + std::string(40, ')') +
                     "\"><leaf type=\"succeed\"/></loop>"));
  EXPECT_NE(e.find("nested too deeply"), std::string::npos) << e;
  std::string chain = "flag_a";
  for (int i = 0; i < 300; ++i)
    chain += " and flag_b";
  e = onlyError(load("<loop name=\"l\" while=\"" + chain + "\"><leaf type=\"succeed\"/></loop>"));
  EXPECT_NE(e.find("expression has more than 256 terms"), std::string::npos) << e;
}

TEST_F(LoaderTest, SchemaViolationsNameTheLine) {
  std::string e = onlyError(load("<behavior name=\"b\">\n<slot><leaf type=\"succeed\"/></slot></behavior>"));
  EXPECT_NE(
      e.find("trees/test.xml:3: error: Element 'slot': This element is not expected. Expected is ( step )"),
      std::string::npos)
      << e;
  e = onlyError(load(R"(<leaf name="x" type="succeed" commit="maybe"/>)"));
  EXPECT_NE(e.find(":2: error: Element 'leaf', attribute 'commit': 'maybe' is not a valid value"),
            std::string::npos)
      << e;
  e = onlyError(load(R"(<loop name="l" count="0"><leaf type="succeed"/></loop>)"));
  EXPECT_NE(e.find(":2: error: Element 'loop', attribute 'count'"), std::string::npos) << e;
  e = onlyError(load(R"(<loop name="l" duration="INF"><leaf type="succeed"/></loop>)"));
  EXPECT_NE(e.find("attribute 'duration'"), std::string::npos) << e;
  e = onlyError(load(R"(<loop name="l"><leaf type="succeed"/><leaf type="succeed"/></loop>)"));
  EXPECT_NE(e.find("Element 'leaf': This element is not expected"), std::string::npos) << e;
  e = onlyError(load(R"(<dance name="d"/>)"));
  EXPECT_NE(e.find(":2: error: Element 'dance': This element is not expected"), std::string::npos) << e;
  e = onlyError(load(R"(<leaf name="9lives" type="succeed"/>)"));
  EXPECT_NE(e.find("attribute 'name'"), std::string::npos) << e;
}

TEST_F(LoaderTest, MalformedXmlNamesTheLine) {
  LoadResult r =
      loadTreeString("<behaviors>\n<leaf name=\"x\" type=\"succeed\">\n</behaviors>", "bad.xml", registry);
  ASSERT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics.front().file, "bad.xml");
  EXPECT_EQ(r.diagnostics.front().line, 3);
  EXPECT_NE(r.diagnostics.front().message.find("mismatch"), std::string::npos) << r.errorText();
  r = loadTreeString("", "empty.xml", registry);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.diagnostics.empty());
  r = loadTreeString("<behaviors><leaf name=\"x\" type=\"succ", "truncated.xml", registry);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics.front().file, "truncated.xml");
}

TEST_F(LoaderTest, TheDocumentElementMustBeBehaviors) {
  LoadResult r =
      loadTreeString("<?xml version=\"1.0\"?>\n<leaf name=\"x\" type=\"succeed\"/>", "f.xml", registry);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics.front().str(),
            "f.xml:2: error: the document element must be <behaviors>, found <leaf>");
}

TEST_F(LoaderTest, DuplicateNames) {
  const std::string e =
      onlyError(load("<leaf name=\"x\" type=\"succeed\"/>\n<leaf name=\"x\" type=\"fail\"/>"));
  EXPECT_NE(e.find(":3: error: behavior name 'x' is already used at line 2"), std::string::npos) << e;
}

TEST_F(LoaderTest, UnknownRoot) {
  LoadResult r = loadTreeString("<behaviors root=\"main\">\n<leaf name=\"x\" type=\"succeed\"/></behaviors>",
                                "f.xml", registry);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics.front().str(), "f.xml:1: error: root behavior 'main' is not defined in this file");
  r = loadTreeString("<behaviors root=\"x\">\n<leaf name=\"x\" type=\"succeed\"/></behaviors>", "f.xml",
                     registry, {"y"});
  EXPECT_FALSE(r.ok());
}

TEST_F(LoaderTest, RootFromAttributeOrOptionsAndUnreachableWarnings) {
  const std::string xml =
      "<behaviors root=\"b\">\n<leaf name=\"a\" type=\"succeed\"/>\n<leaf name=\"b\" "
      "type=\"fail\"/></behaviors>";
  LoadResult r = loadTreeString(xml, "f.xml", registry);
  ASSERT_TRUE(r.ok()) << r.errorText();
  EXPECT_EQ(r.tree->rootName(), "b");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].str(), "f.xml:2: warning: leaf 'a' is not reachable from root 'b'");
  r = loadTreeString(xml, "f.xml", registry, {"a"});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.tree->rootName(), "a");
}

TEST_F(LoaderTest, SeveralErrorsAreAllReported) {
  LoadResult r = load("<leaf name=\"a\" type=\"nope\"/>\n<leaf name=\"b\" type=\"walk\" speed=\"-1\"/>");
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 2u) << r.errorText();
  EXPECT_EQ(r.diagnostics[0].line, 2);
  EXPECT_EQ(r.diagnostics[1].line, 3);
}

TEST_F(LoaderTest, TooDeepTreesAreRejected) {
  std::string body;
  for (int i = 0; i < kMaxTreeDepth + 5; ++i) {
    body += "<sequence name=\"s" + std::to_string(i) + "\"><use ref=\"s" + std::to_string(i + 1) +
            "\"/></sequence>\n";
  }
  body += "<leaf name=\"s" + std::to_string(kMaxTreeDepth + 5) + "\" type=\"succeed\"/>";
  const std::string e = onlyError(load(body));
  EXPECT_NE(e.find("deeper than 64 levels"), std::string::npos) << e;
}

TEST_F(LoaderTest, GoalArgumentsAndHysteresisAreChecked) {
  std::string e =
      onlyError(load(R"(<behavior name="b"><step><slot><arg name="x" value="1"/><arg name="x" value="2"/>
<leaf type="succeed"/></slot></step></behavior>)"));
  EXPECT_NE(e.find(":2: error: behavior 'b' step 1 slot: goal argument 'x' given twice"), std::string::npos)
      << e;
  e = onlyError(load(
      R"(<behavior name="b"><step><slot hysteresis="1.5"><leaf type="succeed"/></slot></step></behavior>)"));
  EXPECT_NE(e.find("attribute 'hysteresis'"), std::string::npos) << e;
}

TEST_F(LoaderTest, UnreadableFile) {
  LoadResult r = loadTreeFile("/nonexistent/tree.xml", registry);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.diagnostics.front().str().find("/nonexistent/tree.xml: error: cannot read the file"),
            std::string::npos);
}

TEST_F(LoaderTest, TheDocumentedSchemaIsTheOneCompiledIn) {
  std::ifstream in(std::string(ROOST_SOURCE_DIR) + "/docs/schema/behavior.xsd");
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), std::string(behaviorSchema()));
}

TEST_F(LoaderTest, RegistryRejectsDuplicatesAndReservedParameterNames) {
  EXPECT_THROW(registry.leaf<Probe>("probe"), std::invalid_argument);
  EXPECT_THROW(registry.leaf<Probe>("probe2").param("when", &Probe::label, Str()), std::invalid_argument);
  EXPECT_THROW(registry.predicate("flag_a", [](const Context&) { return true; }), std::invalid_argument);
  EXPECT_THROW(registry.predicate("not", [](const Context&) { return true; }), std::invalid_argument);
  const std::string d = registry.describe();
  EXPECT_NE(d.find("speed: number in [0, 10] m/s, default 1"), std::string::npos) << d;
  EXPECT_NE(d.find("label: string, required (name recorded in World::ran)"), std::string::npos) << d;
  EXPECT_NE(d.find("at_target - the robot is within 5 cm of the goal's x"), std::string::npos) << d;
}

}  // namespace
}  // namespace roost::behavior::toy

namespace roost::behavior::toy {
namespace {

void otherHandler(void*, xmlErrorPtr) {}

TEST(LoaderXmlErrorHandler, AnotherModulesHandlerIsRestoredAfterALoad) {
  Registry registry;
  registerToy(registry);
  int marker = 0;
  xmlSetStructuredErrorFunc(&marker, &otherHandler);
  LoadResult r = loadTreeString("<behaviors><oops/></behaviors>", "x.xml", registry);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(xmlStructuredErrorContext, &marker);
  EXPECT_EQ(xmlStructuredError, &otherHandler);
  xmlSetStructuredErrorFunc(nullptr, nullptr);
}

}  // namespace
}  // namespace roost::behavior::toy
