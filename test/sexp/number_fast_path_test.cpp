// parseDouble reads plain decimals without from_chars (a fast path): it must give the very same bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "roost/sexp/number.hpp"

namespace roost::sexp {
namespace {

double reference(const std::string& text) {
  std::string_view body = text;
  const bool negative = !body.empty() && body[0] == '-';
  if (!body.empty() && (body[0] == '-' || body[0] == '+')) body.remove_prefix(1);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v);
  EXPECT_EQ(ec, std::errc()) << text;
  EXPECT_EQ(ptr, body.data() + body.size()) << text;
  return negative ? -v : v;
}

void expectSameBits(const std::string& text) {
  const auto r = parseDouble(text);
  ASSERT_TRUE(r) << text << ": " << r.error;
  const double want = reference(text);
  EXPECT_EQ(std::memcmp(&r.value, &want, sizeof want), 0) << text << " gave " << r.value << ", want " << want;
}

TEST(ParseDoubleFastPath, GivesTheBitsOfFromCharsForRandomDecimals) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200000; ++i) {
    const int intDigits = static_cast<int>(rng() % 10);
    const int fracDigits = static_cast<int>(rng() % 12);
    std::string text;
    if (rng() % 3 == 0) text += '-';
    for (int d = 0; d < intDigits; ++d)
      text += static_cast<char>('0' + rng() % 10);
    if (fracDigits > 0 || intDigits == 0) {
      text += '.';
      for (int d = 0; d < std::max(fracDigits, 1); ++d)
        text += static_cast<char>('0' + rng() % 10);
    }
    expectSameBits(text);
  }
}

TEST(ParseDoubleFastPath, EdgesAndWhatGoesTheGeneralWay) {
  for (const char* text : {"0",
                           "-0",
                           "-0.0",
                           "0.1",
                           ".5",
                           "5.",
                           "-.25",
                           "+3.5",
                           "9007199254740993",
                           "123456789012345",
                           "1234567890123456",
                           "0.000000000000001",
                           "0.0000000000000001",
                           "99999999999999.9",
                           "1e5",
                           "12.34e2",
                           "-1.5E-3",
                           "0.30000000000000004",
                           "179.99",
                           "-179.99",
                           "1000000"}) {
    expectSameBits(text);
  }
  EXPECT_TRUE(std::signbit(parseDouble("-0.0").value));
  for (const char* bad : {"", "-", ".", "1.2.3", "1..", "12a", "nan", "1e", "--1", "1-"})
    EXPECT_FALSE(parseDouble(bad)) << bad;
}

}  // namespace
}  // namespace roost::sexp
