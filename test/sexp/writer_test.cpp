#include "roost/sexp/writer.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "roost/sexp/document.hpp"

namespace roost::sexp {
namespace {

TEST(Writer, ServerStyleSpacing) {
  std::string out;
  Writer w(out);
  w.open("time").open("now").fixed(1294.66).close().close();
  w.open("GS")
      .open("sl")
      .integer(0)
      .close()
      .open("t")
      .fixed(0.0)
      .close()
      .open("pm")
      .atom("PlayOn")
      .close()
      .close();
  EXPECT_EQ(out, "(time (now 1294.66))(GS (sl 0) (t 0.00) (pm PlayOn))");
  EXPECT_EQ(w.depth(), 0u);
}

TEST(Writer, AgentStyleSpacing) {
  std::string out;
  Writer w(out, Spacing::kCompact);
  w.open("init").open("unum").integer(1).close().open("teamname").atom("UTA").close().close();
  w.open("beam").shortest(-14).shortest(0).shortest(0).close();
  w.open("lae3").shortest(4.93203e-08).close().open("syn").close();
  EXPECT_EQ(out, "(init (unum 1)(teamname UTA))(beam -14 0 0)(lae3 4.93203e-08)(syn)");
}

TEST(Writer, TopLevelAtomsAreSeparatedListsAreNot) {
  std::string out;
  Writer w(out);
  w.atom("eam").integer(5).open("a").close().open("b").close().atom("x").string("s").atom("y");
  EXPECT_EQ(out, "eam 5(a)(b)x \"s\" y");
  Document doc;
  ASSERT_TRUE(doc.parse(out));
  EXPECT_EQ(doc.root().size(), 7u);
}

TEST(Writer, FixedLikePrintf) {
  std::string out;
  appendFixed(out, -0.0, 2);
  out += ' ';
  appendFixed(out, -0.001, 2);
  out += ' ';
  appendFixed(out, 12.345, 1);
  out += ' ';
  appendFixed(out, 2.675, 2);
  out += ' ';
  appendFixed(out, 1e20, 2);
  EXPECT_EQ(out, "-0.00 -0.00 12.3 2.67 100000000000000000000.00");
  std::string big;
  appendFixed(big, std::numeric_limits<double>::max(), 2);
  EXPECT_EQ(big.size(), 309u + 3u);
}

TEST(Writer, ShortestRoundTrips) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> dist(-1e6, 1e6);
  Document doc;
  for (int i = 0; i < 1000; ++i) {
    const double v = i % 3 == 0 ? dist(rng) * 1e-12 : dist(rng);
    std::string out;
    Writer(out).open("v").shortest(v).close();
    ASSERT_TRUE(doc.parse(out)) << out;
    const auto back = doc.root().first()[1].toDouble();
    ASSERT_TRUE(back.ok()) << out;
    EXPECT_EQ(back.value, v) << out;
  }
  std::string out;
  appendShortest(out, -0.0);
  EXPECT_EQ(out, "-0");
}

TEST(Writer, StringsAreEscapedAndParseBack) {
  std::string out;
  Writer(out).open("say").string("a \"b\" \\ (c)").close();
  EXPECT_EQ(out, R"~((say "a \"b\" \\ (c)"))~");
  Document doc;
  ASSERT_TRUE(doc.parse(out));
  EXPECT_EQ(doc.root().first()[1].unescaped(), "a \"b\" \\ (c)");
}

TEST(Writer, PlainAtom) {
  EXPECT_TRUE(isPlainAtom("#*l#4h#F5nh#a"));
  EXPECT_TRUE(isPlainAtom("x\"y"));
  EXPECT_FALSE(isPlainAtom(""));
  EXPECT_FALSE(isPlainAtom("\"x"));
  EXPECT_FALSE(isPlainAtom("a b"));
  EXPECT_FALSE(isPlainAtom("a(b"));
  EXPECT_FALSE(isPlainAtom("a)"));
  EXPECT_FALSE(isPlainAtom("\xC3\xA9"));
}

}  // namespace
}  // namespace roost::sexp
