#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "roost/xml/document.hpp"
#include "roost/xml/node.hpp"
#include "roost/xml/reader.hpp"
#include "roost/xml/schema.hpp"

namespace roost::xml {
namespace {

struct Collected {
  std::vector<Problem> problems;
  Report report() {
    return [this](Problem p) { problems.push_back(std::move(p)); };
  }
  std::string text() const { return format(problems); }
};

const char* kGood =
    "<?xml version=\"1.0\"?>\n"
    "<team name=\"roost\">\n"
    "  <!-- a comment -->\n"
    "  <player unum=\"1\" x=\"-14.5\" fast=\"true\"/>\n"
    "  text between\n"
    "  <player unum=\"2\" x=\" 3 \" fast=\"false\"/>\n"
    "</team>\n";

TEST(XmlDocument, ParsesTextWithLineNumbers) {
  Collected c;
  const auto doc = parse(kGood, "team.xml", c.report());
  ASSERT_TRUE(doc);
  EXPECT_TRUE(c.problems.empty()) << c.text();
  const xmlNode* root = doc->root();
  EXPECT_TRUE(is(root, "team"));
  EXPECT_FALSE(is(root, "player"));
  EXPECT_FALSE(is(nullptr, "team"));
  EXPECT_EQ(line(root), 2);
  EXPECT_EQ(attribute(root, "name"), "roost");
  EXPECT_FALSE(attribute(root, "missing"));
  const auto players = elements(root);
  ASSERT_EQ(players.size(), 2u);  // the comment and the text are not elements
  EXPECT_EQ(name(players[0]), "player");
  EXPECT_EQ(line(players[0]), 4);
  EXPECT_EQ(line(players[1]), 6);
  EXPECT_EQ(doc->file(), "team.xml");
}

TEST(XmlDocument, MalformedTextNamesTheLine) {
  Collected c;
  EXPECT_FALSE(parse("<team>\n<player>\n</team>\n", "bad.xml", c.report()));
  ASSERT_FALSE(c.problems.empty());
  EXPECT_EQ(c.problems[0].file, "bad.xml");
  EXPECT_EQ(c.problems[0].line, 3);
  EXPECT_EQ(c.problems[0].str().rfind("bad.xml:3: error: malformed XML: ", 0), 0u) << c.text();
}

TEST(XmlDocument, EmptyTruncatedAndBinaryTextAreErrors) {
  for (const std::string& text : {std::string(), std::string("<team name=\"a"),
                                  std::string("\x01\x02\xff", 3), std::string("just text")}) {
    Collected c;
    EXPECT_FALSE(parse(text, "x.xml", c.report())) << text;
    ASSERT_FALSE(c.problems.empty()) << text;
    EXPECT_EQ(c.problems[0].file, "x.xml");
    EXPECT_FALSE(c.problems[0].warning);
  }
}

TEST(XmlDocument, ExternalEntitiesAreNotFetched) {
  // No network and no file inclusion: the entity stays unexpanded, so its text never reaches the value.
  const auto dir = std::filesystem::temp_directory_path() / ("roost_xml_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto secret = dir / "secret.txt";
  std::ofstream(secret) << "SECRET";
  const std::string text =
      "<!DOCTYPE t [<!ENTITY e SYSTEM \"file://" + secret.string() + "\">]>\n<t a=\"x\">&e;</t>";
  Collected c;
  const auto doc = parse(text, "e.xml", c.report());
  if (doc) {
    const xmlNode* root = doc->root();
    for (const xmlNode* n = root->children; n; n = n->next) {
      if (n->content) {
        EXPECT_EQ(std::string(reinterpret_cast<const char*>(n->content)).find("SECRET"), std::string::npos);
      }
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(XmlDocument, LoadsAFileAndNamesAMissingOne) {
  const auto path =
      std::filesystem::temp_directory_path() / ("roost_xml_load_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << kGood;
  Collected c;
  const auto doc = load(path.string(), c.report());
  ASSERT_TRUE(doc) << c.text();
  EXPECT_EQ(doc->file(), path.string());
  EXPECT_EQ(elements(doc->root()).size(), 2u);
  std::filesystem::remove(path);

  EXPECT_FALSE(load("/nonexistent/roost.xml", c.report()));
  ASSERT_EQ(c.problems.size(), 1u);
  EXPECT_EQ(c.problems[0].line, 0);
  EXPECT_EQ(c.problems[0].str().rfind("/nonexistent/roost.xml: error: cannot read the file: ", 0), 0u)
      << c.text();
  std::string error;
  EXPECT_FALSE(readFile("/nonexistent/roost.xml", &error));
  EXPECT_FALSE(error.empty());
}

class XmlReaderTest : public ::testing::Test {
 protected:
  const xmlNode* node(const std::string& attributes) {
    doc_ = parse("<root>\n<e " + attributes + "/>\n</root>", "r.xml", c.report());
    EXPECT_TRUE(doc_) << c.text();
    return elements(doc_->root()).at(0);
  }
  Reader reader() { return Reader("r.xml", c.report()); }

  Collected c;
  std::optional<Document> doc_;
};

TEST_F(XmlReaderTest, GoodNumbersIntegersAndBooleans) {
  const xmlNode* e = node("x=\"-1.5\" n=\"7\" s=\" 2 \" b=\"true\" f=\"false\" name=\"keeper\"");
  const Reader r = reader();
  EXPECT_EQ(r.number(e, "x", -2, 2), -1.5);
  EXPECT_EQ(r.number(e, "s", 0, 5), 2.0);  // spaces around a number are fine
  EXPECT_EQ(r.requiredNumber(e, "x", -2, 2), -1.5);
  EXPECT_EQ(r.integer(e, "n", 1, 11), 7);
  EXPECT_EQ(r.requiredInteger(e, "n", 1, 11), 7);
  EXPECT_EQ(r.boolean(e, "b"), true);
  EXPECT_EQ(r.boolean(e, "f"), false);
  EXPECT_EQ(r.required(e, "name"), "keeper");
  // Absent optional attributes are not problems.
  EXPECT_FALSE(r.number(e, "y", 0, 1));
  EXPECT_FALSE(r.integer(e, "m", 0, 1));
  EXPECT_FALSE(r.boolean(e, "g"));
  r.allowOnly(e, {"x", "n", "s", "b", "f", "name"});
  EXPECT_TRUE(c.problems.empty()) << c.text();
}

TEST_F(XmlReaderTest, BadValuesAreErrorsAtTheLine) {
  const xmlNode* e = node(
      "nan=\"nan\" inf=\"inf\" word=\"3x\" empty=\"\" big=\"40\" frac=\"2.5\" yes=\"yes\" huge=\"1e999\"");
  const Reader r = reader();
  EXPECT_FALSE(r.number(e, "nan", -1e9, 1e9));
  EXPECT_FALSE(r.number(e, "inf", -1e9, 1e9));
  EXPECT_FALSE(r.number(e, "word", -1e9, 1e9));
  EXPECT_FALSE(r.number(e, "empty", -1e9, 1e9));
  EXPECT_FALSE(r.number(e, "big", -30, 30));
  EXPECT_FALSE(r.number(e, "huge", -1e9, 1e9));
  EXPECT_FALSE(r.integer(e, "frac", 0, 10));
  EXPECT_FALSE(r.integer(e, "big", 0, 10));
  EXPECT_FALSE(r.boolean(e, "yes"));
  EXPECT_EQ(r.requiredNumber(e, "absent", -3, 3), -3);  // lo after an error
  EXPECT_EQ(r.requiredInteger(e, "absent", 1, 11), 1);
  EXPECT_EQ(r.required(e, "empty"), "");
  r.allowOnly(e, {"nan", "inf", "word", "empty", "big", "frac", "yes"});
  const std::vector<std::string> expected = {
      "r.xml:2: error: <e>: 'nan' expects a finite number, got \"nan\"",
      "r.xml:2: error: <e>: 'inf' expects a finite number, got \"inf\"",
      "r.xml:2: error: <e>: 'word' expects a finite number, got \"3x\"",
      "r.xml:2: error: <e>: 'empty' expects a finite number, got \"\"",
      "r.xml:2: error: <e>: 'big' = 40 is outside [-30, 30]",
      "r.xml:2: error: <e>: 'huge' expects a finite number, got \"1e999\"",
      "r.xml:2: error: <e>: 'frac' expects a whole number, got \"2.5\"",
      "r.xml:2: error: <e>: 'big' = 40 is outside [0, 10]",
      "r.xml:2: error: <e>: 'yes' expects true or false, got \"yes\"",
      "r.xml:2: error: <e> needs the attribute 'absent'",
      "r.xml:2: error: <e> needs the attribute 'absent'",
      "r.xml:2: error: <e> needs the attribute 'empty'",
      "r.xml:2: error: <e>: unknown attribute 'huge' (allowed: nan, inf, word, empty, big, frac, yes)",
  };
  ASSERT_EQ(c.problems.size(), expected.size()) << c.text();
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(c.problems[i].str(), expected[i]);
}

TEST_F(XmlReaderTest, ErrorsWarningsAndLinesOfTheirOwn) {
  const xmlNode* e = node("a=\"1\"");
  const Reader r = reader();
  r.warning(e, "unused");
  r.errorAt(7, "switch to an unknown state");
  r.errorAt(0, "no plays");
  r.allowOnly(e, {});
  ASSERT_EQ(c.problems.size(), 4u);
  EXPECT_EQ(c.problems[0].str(), "r.xml:2: warning: unused");
  EXPECT_TRUE(c.problems[0].warning);
  EXPECT_EQ(c.problems[1].str(), "r.xml:7: error: switch to an unknown state");
  EXPECT_EQ(c.problems[2].str(), "r.xml: error: no plays");
  EXPECT_EQ(c.problems[3].str(), "r.xml:2: error: <e>: unknown attribute 'a' (allowed: none)");
}

TEST(XmlProblem, FormatListsEveryProblemAndOnlyErrorsCount) {
  std::vector<Problem> problems{{"a.xml", 3, "unused", true}};
  EXPECT_FALSE(hasErrors(problems));
  problems.push_back({"a.xml", 0, "cannot read the file: No such file", false});
  EXPECT_TRUE(hasErrors(problems));
  EXPECT_EQ(format(problems), "a.xml:3: warning: unused\na.xml: error: cannot read the file: No such file\n");
  EXPECT_EQ(format({}), "");
}

TEST_F(XmlReaderTest, AThrowingReportStopsAtTheFirstProblem) {
  const xmlNode* e = node("x=\"oops\"");
  const Reader r("r.xml", [](Problem p) { throw std::runtime_error(p.str()); });
  try {
    r.number(e, "x", 0, 1);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "r.xml:2: error: <e>: 'x' expects a finite number, got \"oops\"");
  }
  // A throwing report is also safe for malformed text: it is called after libxml2 returned.
  EXPECT_THROW(parse("<a><b></a>", "t.xml", [](Problem p) { throw std::runtime_error(p.str()); }),
               std::runtime_error);
}

const char* kTeamSchema = R"(<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema">
  <xs:element name="team"><xs:complexType><xs:sequence>
    <xs:element name="player" maxOccurs="unbounded"><xs:complexType>
      <xs:attribute name="unum" type="xs:int" use="required"/>
    </xs:complexType></xs:element>
  </xs:sequence></xs:complexType></xs:element>
</xs:schema>)";

TEST(XmlSchema, ValidatesDocumentsAndNamesTheLineOfEachMismatch) {
  Collected c;
  const auto schema = Schema::compile(kTeamSchema, "team.xsd", c.report());
  ASSERT_TRUE(schema) << c.text();
  const auto good = parse("<team>\n<player unum=\"1\"/>\n</team>", "good.xml", c.report());
  ASSERT_TRUE(good);
  EXPECT_TRUE(schema->validate(*good, c.report()));
  EXPECT_TRUE(c.problems.empty()) << c.text();
  const auto bad =
      parse("<team>\n<player unum=\"1\"/>\n<player unum=\"x\"/>\n<coach/>\n</team>", "bad.xml", c.report());
  ASSERT_TRUE(bad);
  EXPECT_FALSE(schema->validate(*bad, c.report()));
  ASSERT_EQ(c.problems.size(), 2u) << c.text();
  EXPECT_EQ(c.problems[0].line, 3);
  EXPECT_EQ(c.problems[0].str().rfind("bad.xml:3: error: Element 'player', attribute 'unum': 'x'", 0), 0u)
      << c.text();
  EXPECT_EQ(c.problems[1].line, 4);
  EXPECT_NE(c.problems[1].message.find("Element 'coach': This element is not expected"), std::string::npos);
}

TEST(XmlSchema, ASchemaThatDoesNotCompileIsReported) {
  Collected c;
  EXPECT_FALSE(
      Schema::compile("<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\"><xs:bogus/></xs:schema>",
                      "broken.xsd", c.report()));
  ASSERT_FALSE(c.problems.empty());
  EXPECT_EQ(c.problems[0].str().rfind("broken.xsd", 0), 0u) << c.text();
  EXPECT_NE(c.text().find("schema: "), std::string::npos) << c.text();
  c.problems.clear();
  EXPECT_FALSE(Schema::compile("not xml", "text.xsd", c.report()));
  EXPECT_FALSE(c.problems.empty());
}

}  // namespace
}  // namespace roost::xml
