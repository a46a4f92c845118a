// Every recorded message parsed by the sexp layer, written back, and mutated.
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "fixture_lines.hpp"
#include "roost/sexp/document.hpp"
#include "roost/sexp/writer.hpp"

namespace roost::sexp {
namespace {

using test::fixtureLines;

void writeTree(Writer& w, Expr e) {
  if (e.isList()) {
    w.open();
    for (const Expr c : e)
      writeTree(w, c);
    w.close();
  } else if (e.isString()) {
    w.string(e.unescaped());
  } else {
    w.atom(e.text());
  }
}

std::string rewrite(const Document& doc, Spacing spacing) {
  std::string out;
  Writer w(out, spacing);
  for (const Expr e : doc.root())
    writeTree(w, e);
  return out;
}

std::size_t countNodes(Expr e) {
  std::size_t n = 1;
  for (const Expr c : e)
    n += countNodes(c);
  return n;
}

// An independent, obviously-correct validator for the same grammar (no strings: the fixtures have none).
// Returns npos when text is valid, else the offset where Document must report the error.
std::size_t referenceErrorOffset(const std::string& text, std::size_t maxDepth) {
  std::size_t depth = 0;
  std::size_t lastOpen = 0;
  std::vector<std::size_t> opens;
  bool any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '(') {
      if (depth == maxDepth) return i;
      opens.push_back(i);
      ++depth;
      any = true;
    } else if (c == ')') {
      if (depth == 0) return i;
      opens.pop_back();
      --depth;
    } else if (c == '"') {
      return std::string::npos - 1;  // not used by this oracle
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
    } else if (c < 0x21 || c > 0x7E) {
      return i;
    } else {
      any = true;
    }
  }
  (void)lastOpen;
  if (depth != 0) return text.size();
  if (!any) return text.size();
  return std::string::npos;
}

TEST(Fixtures, EveryServerMessageParsesAndRewritesIdentically) {
  Document doc;
  const auto lines = fixtureLines("server_to_agent.txt");
  ASSERT_EQ(lines.size(), 60u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    ASSERT_TRUE(doc.parse(lines[i])) << "line " << i + 1 << ": " << doc.error().describe();
    EXPECT_EQ(doc.root().first().head(), "time") << "line " << i + 1;
    EXPECT_EQ(countNodes(doc.root()), doc.nodeCount()) << "line " << i + 1;
    EXPECT_EQ(rewrite(doc, Spacing::kSpaced), lines[i]) << "line " << i + 1;
  }
}

TEST(Fixtures, EveryAgentMessageParsesAndRewritesIdentically) {
  Document doc;
  const auto lines = fixtureLines("agent_to_server.txt");
  ASSERT_EQ(lines.size(), 30u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    ASSERT_TRUE(doc.parse(lines[i])) << "line " << i + 1 << ": " << doc.error().describe();
    EXPECT_EQ(countNodes(doc.root()), doc.nodeCount()) << "line " << i + 1;
    EXPECT_EQ(rewrite(doc, Spacing::kCompact), lines[i]) << "line " << i + 1;
  }
}

TEST(Fixtures, MonitorMessagesParse) {
  Document doc;
  for (const char* name :
       {"monitor_first_no_agents.txt", "monitor_full_scene_22_robots.txt", "monitor_updates.txt"}) {
    for (const auto& line : fixtureLines(name)) {
      EXPECT_TRUE(doc.parse(line)) << name << ": " << doc.error().describe();
    }
  }
}

TEST(Fixtures, LongestMessageStructure) {
  Document doc;
  const auto lines = fixtureLines("server_to_agent.txt");
  const std::string& longest = lines[45];  // index.tsv: line 46 is longest_message
  ASSERT_TRUE(doc.parse(longest));
  std::size_t hj = 0, frp = 0, players = 0, lineCount = 0;
  for (const Expr e : doc.root()) {
    if (e.head() == "HJ") ++hj;
    if (e.head() == "FRP") ++frp;
    if (e.head() == "See") {
      for (const Expr o : e) {
        if (o.head() == "P") ++players;
        if (o.head() == "L") ++lineCount;
      }
    }
  }
  EXPECT_EQ(hj, 22u);
  EXPECT_EQ(frp, 2u);
  EXPECT_EQ(players, 22u);
  EXPECT_EQ(lineCount, 19u);
}

TEST(Fixtures, TruncatedAtEveryByte) {
  Document doc;
  const auto server = fixtureLines("server_to_agent.txt");
  const auto agent = fixtureLines("agent_to_server.txt");
  for (const std::string* msg : {&server[0], &server[2], &server[45], &server[22], &agent[6], &agent[22]}) {
    for (std::size_t n = 0; n <= msg->size(); ++n) {
      const std::string prefix = msg->substr(0, n);
      const bool ok = doc.parse(prefix);
      const std::size_t expected = referenceErrorOffset(prefix, 64);
      ASSERT_EQ(ok, expected == std::string::npos) << "prefix " << n << ": " << doc.error().describe();
      if (!ok) {
        EXPECT_EQ(doc.error().offset, expected) << "prefix " << n << ": " << doc.error().describe();
        EXPECT_FALSE(doc.error().message.empty());
      } else {
        // A valid prefix is a whole number of top-level expressions of the original.
        EXPECT_EQ(rewrite(doc, msg == &agent[6] || msg == &agent[22] ? Spacing::kCompact : Spacing::kSpaced),
                  prefix);
      }
    }
  }
}

TEST(Fixtures, FlippedBytesAgreeWithTheReference) {
  Document doc;
  const auto server = fixtureLines("server_to_agent.txt");
  std::mt19937 rng(42);
  const unsigned char replacements[] = {'(', ')', ' ', 0x00, 0x01, 0x7F, 0x80, 0xFF, 'x', '\n'};
  for (const std::string& original : {server[9], server[45]}) {
    for (std::size_t i = 0; i < original.size(); ++i) {
      std::string mutated = original;
      mutated[i] = static_cast<char>(replacements[rng() % sizeof replacements]);
      const bool ok = doc.parse(mutated);
      const std::size_t expected = referenceErrorOffset(mutated, 64);
      ASSERT_EQ(ok, expected == std::string::npos) << "byte " << i << ": " << doc.error().describe();
      if (!ok) {
        ASSERT_EQ(doc.error().offset, expected) << "byte " << i;
      }
    }
    // Random bit flips at random places, several at once.
    for (int round = 0; round < 2000; ++round) {
      std::string mutated = original;
      for (int k = 0; k < 3; ++k)
        mutated[rng() % mutated.size()] ^= static_cast<char>(1u << (rng() % 8));
      const bool ok = doc.parse(mutated);
      const std::size_t expected = referenceErrorOffset(mutated, 64);
      if (expected == std::string::npos - 1) continue;  // a '"' appeared: outside this oracle
      ASSERT_EQ(ok, expected == std::string::npos) << doc.error().describe();
      if (!ok) {
        ASSERT_EQ(doc.error().offset, expected);
      }
    }
  }
}

}  // namespace
}  // namespace roost::sexp
