// appendFixed writes most numbers without std::to_chars (a fast path): it must give the very same
// characters as to_chars(fixed, decimals), ties and their neighbours included.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include "roost/sexp/writer.hpp"

namespace roost::sexp {
namespace {

std::string reference(double value, int decimals) {
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  return std::string(buf, r.ptr);
}

void expectSame(double value, int decimals, int& failures) {
  std::string out;
  appendFixed(out, value, decimals);
  if (out != reference(value, decimals) && failures++ < 10) {
    ADD_FAILURE() << "appendFixed(" << std::hexfloat << value << ", " << decimals << ") gave " << out
                  << ", to_chars " << reference(value, decimals);
  }
}

TEST(AppendFixed, GivesTheCharactersOfToCharsForEdgesTiesAndRandomValues) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> field(-200, 200), unit(-1, 1);
  int failures = 0;
  for (int d = 0; d <= 10; ++d) {
    for (const double v : {0.0,
                           -0.0,
                           0.5,
                           -0.5,
                           1.5,
                           2.5,
                           0.125,
                           -0.125,
                           0.005,
                           0.015,
                           0.045,
                           1.005,
                           2.675,
                           9.995,
                           99.995,
                           0.9999999,
                           123456.785,
                           1e-300,
                           -1e-300,
                           1e14,
                           1e15,
                           4503599627370495.0,
                           1e300,
                           std::nextafter(0.5, 1.0),
                           std::nextafter(0.5, 0.0)})
      expectSame(v, d, failures);
    const double step = std::pow(10.0, -d);
    for (int i = 0; i < 20000; ++i) {
      expectSame(field(rng), d, failures);
      expectSame(unit(rng) * 1e-3, d, failures);
      // Halfway between two outputs, and the doubles either side of it.
      const double tie = std::floor(field(rng) * 1000) * step + 0.5 * step;
      expectSame(tie, d, failures);
      expectSame(std::nextafter(tie, 1e9), d, failures);
      expectSame(std::nextafter(tie, -1e9), d, failures);
      std::uint64_t bits = rng();
      double any;
      std::memcpy(&any, &bits, sizeof any);
      if (std::isfinite(any)) expectSame(any, d, failures);
    }
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace roost::sexp
