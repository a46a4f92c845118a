#include "roost/sexp/document.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace roost::sexp {
namespace {

TEST(Document, ParsesNestedListsAndAtoms) {
  Document doc;
  const std::string text = "(GS (unum 1) (team left) (t 0.00))";
  ASSERT_TRUE(doc.parse(text)) << doc.error().describe();
  const Expr root = doc.root();
  ASSERT_EQ(root.size(), 1u);
  const Expr gs = root.first();
  EXPECT_TRUE(gs.isList());
  EXPECT_EQ(gs.head(), "GS");
  EXPECT_EQ(gs.size(), 4u);
  EXPECT_EQ(gs.offset(), 0u);
  EXPECT_EQ(gs[1].head(), "unum");
  EXPECT_EQ(gs[1][1].text(), "1");
  EXPECT_EQ(gs[1][1].offset(), 10u);
  EXPECT_EQ(gs[2][1].text(), "left");
  EXPECT_DOUBLE_EQ(gs[3][1].toDouble().value, 0.0);
  EXPECT_FALSE(gs[4]);
  EXPECT_EQ(doc.nodeCount(), 1u + 1 + 1 + 3 * 3);
}

TEST(Document, AtomsAreViewsIntoTheBuffer) {
  Document doc;
  const std::string text = "(a bc)";
  ASSERT_TRUE(doc.parse(text));
  const std::string_view bc = doc.root().first()[1].text();
  EXPECT_EQ(bc.data(), text.data() + 3);
  EXPECT_EQ(bc.size(), 2u);
}

TEST(Document, SeveralTopLevelExpressionsWithOrWithoutSpaces) {
  Document doc;
  ASSERT_TRUE(doc.parse("(a)(b) (c)\n\t(d)\r\n"));
  const Expr root = doc.root();
  ASSERT_EQ(root.size(), 4u);
  std::string heads;
  for (const Expr e : root)
    heads += e.head();
  EXPECT_EQ(heads, "abcd");
}

TEST(Document, AcceptsArbitraryWhitespace) {
  Document doc;
  ASSERT_TRUE(doc.parse(" \t\r\n\v\f( \t a \n\r b\f)\v "));
  EXPECT_EQ(doc.root().first().size(), 2u);
  EXPECT_EQ(doc.root().first()[1].text(), "b");
}

TEST(Document, AtomsWithExponentsAndSigns) {
  Document doc;
  ASSERT_TRUE(doc.parse("(lae3 4.93203e-08)(x -0)(y 1e+02)"));
  EXPECT_DOUBLE_EQ(doc.root()[0][1].toDouble().value, 4.93203e-08);
  EXPECT_TRUE(std::signbit(doc.root()[1][1].toDouble().value));
  EXPECT_DOUBLE_EQ(doc.root()[2][1].toDouble().value, 100.0);
}

TEST(Document, QuotedStringsWithEscapes) {
  Document doc;
  const std::string text = R"~((say "a b(c)" "q\"x\\y" "")x"y)~";
  ASSERT_TRUE(doc.parse(text)) << doc.error().describe();
  const Expr say = doc.root().first();
  ASSERT_EQ(say.size(), 4u);
  EXPECT_TRUE(say[1].isString());
  EXPECT_EQ(say[1].text(), "a b(c)");
  EXPECT_EQ(say[1].unescaped(), "a b(c)");
  EXPECT_EQ(say[1].offset(), 5u);
  EXPECT_EQ(say[2].text(), R"(q\"x\\y)");
  EXPECT_EQ(say[2].unescaped(), R"(q"x\y)");
  EXPECT_EQ(say[3].text(), "");
  EXPECT_TRUE(say[3].isString());
  // A quote inside an atom is part of the atom.
  EXPECT_TRUE(doc.root()[1].isAtom());
  EXPECT_EQ(doc.root()[1].text(), "x\"y");
}

TEST(Document, BytesAbove0x7FAreAllowedInsideStrings) {
  Document doc;
  ASSERT_TRUE(doc.parse("(a \"\xC3\xA9\")"));
  EXPECT_EQ(doc.root().first()[1].text(), "\xC3\xA9");
}

TEST(Document, EmptyListsAndTopLevelAtoms) {
  Document doc;
  ASSERT_TRUE(doc.parse("() (()) x"));
  EXPECT_EQ(doc.root().size(), 3u);
  EXPECT_TRUE(doc.root()[0].isList());
  EXPECT_EQ(doc.root()[0].size(), 0u);
  EXPECT_FALSE(doc.root()[0].first());
  EXPECT_EQ(doc.root()[0].head(), "");
  EXPECT_EQ(doc.root()[1][0].size(), 0u);
  EXPECT_EQ(doc.root()[2].text(), "x");
}

TEST(Document, InvalidExprIsSafeToUse) {
  const Expr e;
  EXPECT_FALSE(e);
  EXPECT_FALSE(e.isList());
  EXPECT_EQ(e.kind(), Kind::kList);
  EXPECT_EQ(e.size(), 0u);
  EXPECT_EQ(e.text(), "");
  EXPECT_FALSE(e.first());
  EXPECT_FALSE(e.next());
  EXPECT_FALSE(e[3]);
  EXPECT_FALSE(e.toDouble().ok());
  EXPECT_TRUE(e.begin() == e.end());
}

struct Bad {
  std::string text;
  std::size_t offset;
  std::string fragment;  // part of the expected message
};

class Rejects : public ::testing::TestWithParam<Bad> {};

TEST_P(Rejects, WithOffsetAndMessage) {
  Document doc;
  const Bad& bad = GetParam();
  ASSERT_FALSE(doc.parse(bad.text));
  EXPECT_EQ(doc.error().offset, bad.offset) << doc.error().describe();
  EXPECT_NE(doc.error().message.find(bad.fragment), std::string::npos) << doc.error().describe();
  EXPECT_EQ(doc.root().size(), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, Rejects,
    ::testing::Values(Bad{"(a (b)", 6, "list opened at byte 0"}, Bad{"(a))", 3, "unexpected ')'"},
                      Bad{")", 0, "unexpected ')'"}, Bad{"(a)(b", 5, "opened at byte 3"},
                      Bad{"", 0, "empty message"}, Bad{"  \n ", 4, "empty message"},
                      Bad{"(a \x01)", 3, "control byte 0x01"}, Bad{std::string("(a\0b)", 5), 2, "NUL byte"},
                      Bad{"(a \xC3\xA9)", 3, "non-ASCII byte 0xC3"}, Bad{"(a \x7F)", 3, "control byte 0x7F"},
                      Bad{"(say \"abc)", 5, "unterminated quoted string"},
                      Bad{"(say \"abc\\\")", 5, "unterminated quoted string"},
                      Bad{"(a \"x\\", 3, "unterminated"},
                      Bad{std::string("(a \"x\0\")", 8), 5, "NUL byte inside a quoted string"},
                      Bad{std::string("(a \"x\\\0\")", 9), 6, "NUL byte inside a quoted string"}));

TEST(Document, NestingBound) {
  Document doc;
  std::string ok(64, '(');
  ok += std::string(64, ')');
  EXPECT_TRUE(doc.parse(ok)) << doc.error().describe();
  std::string deep(65, '(');
  deep += std::string(65, ')');
  ASSERT_FALSE(doc.parse(deep));
  EXPECT_EQ(doc.error().offset, 64u);
  EXPECT_NE(doc.error().message.find("deeper than 64"), std::string::npos);

  Document shallow(Limits{.maxDepth = 2});
  EXPECT_TRUE(shallow.parse("(a (b))"));
  ASSERT_FALSE(shallow.parse("(a (b (c)))"));
  EXPECT_EQ(shallow.error().offset, 6u);
}

TEST(Document, HugeNestingDoesNotOverflowTheStack) {
  Document doc;
  const std::string deep(1'000'000, '(');
  ASSERT_FALSE(doc.parse(deep));
  EXPECT_EQ(doc.error().offset, 64u);
}

TEST(Document, AllowEmpty) {
  Document doc(Limits{.maxDepth = 64, .allowEmpty = true});
  EXPECT_TRUE(doc.parse(" "));
  EXPECT_EQ(doc.root().size(), 0u);
}

TEST(Document, ReusableAfterAnErrorAndAcrossMessages) {
  Document doc;
  ASSERT_TRUE(doc.parse("(a b c d e f g h)"));
  ASSERT_FALSE(doc.parse("(a"));
  ASSERT_TRUE(doc.parse("(x)"));
  EXPECT_EQ(doc.root().size(), 1u);
  EXPECT_EQ(doc.root().first().head(), "x");
  EXPECT_EQ(doc.error().message, "");
}

TEST(Document, ErrorDescribeNamesTheByte) {
  Document doc;
  ASSERT_FALSE(doc.parse("(a))"));
  EXPECT_EQ(doc.error().describe(), "byte 3: unexpected ')' without a matching '('");
}

}  // namespace
}  // namespace roost::sexp
