#include "roost/sexp/number.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace roost::sexp {
namespace {

TEST(Number, ParsesTheFormsOnTheWire) {
  EXPECT_DOUBLE_EQ(parseDouble("4.93203e-08").value, 4.93203e-08);
  EXPECT_DOUBLE_EQ(parseDouble("1e+02").value, 100.0);
  EXPECT_DOUBLE_EQ(parseDouble("1E2").value, 100.0);
  EXPECT_DOUBLE_EQ(parseDouble("-38.14").value, -38.14);
  EXPECT_DOUBLE_EQ(parseDouble("+2.5").value, 2.5);
  EXPECT_DOUBLE_EQ(parseDouble(".5").value, 0.5);
  EXPECT_DOUBLE_EQ(parseDouble("5.").value, 5.0);
  EXPECT_DOUBLE_EQ(parseDouble("1294.66").value, 1294.66);
  const auto negZero = parseDouble("-0");
  ASSERT_TRUE(negZero.ok());
  EXPECT_EQ(negZero.value, 0.0);
  EXPECT_TRUE(std::signbit(negZero.value));
  EXPECT_TRUE(std::signbit(parseDouble("-0.00").value));
}

TEST(Number, RejectsGarbageAndNonFinite) {
  EXPECT_EQ(parseDouble("").error, "empty number");
  EXPECT_EQ(parseDouble("1.5x").error, "trailing characters after the number");
  EXPECT_EQ(parseDouble("1.5.2").error, "trailing characters after the number");
  EXPECT_EQ(parseDouble("1e").error, "trailing characters after the number");
  EXPECT_EQ(parseDouble("abc").error, "not a number");
  EXPECT_EQ(parseDouble("-").error, "not a number");
  EXPECT_EQ(parseDouble("--1").error, "not a number");
  EXPECT_EQ(parseDouble(" 1").error, "not a number");
  EXPECT_EQ(parseDouble("0x10").error, "trailing characters after the number");
  EXPECT_EQ(parseDouble("nan").error, "NaN and infinity are not accepted");
  EXPECT_EQ(parseDouble("-NaN").error, "NaN and infinity are not accepted");
  EXPECT_EQ(parseDouble("inf").error, "NaN and infinity are not accepted");
  EXPECT_EQ(parseDouble("-infinity").error, "NaN and infinity are not accepted");
  EXPECT_FALSE(parseDouble("1.5x"));
}

TEST(Number, OutOfRange) {
  EXPECT_EQ(parseDouble("1e400").error, "number out of range");
  EXPECT_EQ(parseDouble("-1e309").error, "number out of range");
  const auto tiny = parseDouble("1e-400");  // underflow is the nearest value, zero
  ASSERT_TRUE(tiny.ok()) << tiny.error;
  EXPECT_EQ(tiny.value, 0.0);
  EXPECT_TRUE(parseDouble("1.7976931348623157e308").ok());
  EXPECT_EQ(parseInt("2147483648").error, "number out of range");
  EXPECT_EQ(parseInt("-2147483649").error, "number out of range");
  EXPECT_EQ(parseInt("2147483647").value, 2147483647);
  EXPECT_EQ(parseInt64("9223372036854775808").error, "number out of range");
}

TEST(Number, Integers) {
  EXPECT_EQ(parseInt("0").value, 0);
  EXPECT_EQ(parseInt("-17").value, -17);
  EXPECT_EQ(parseInt("+5").value, 5);
  EXPECT_EQ(parseInt("").error, "empty number");
  EXPECT_EQ(parseInt("1.0").error, "trailing characters after the number");
  EXPECT_EQ(parseInt("x").error, "not a number");
  EXPECT_EQ(parseInt("-").error, "not a number");
  EXPECT_EQ(parseInt("+").error, "not a number");
  EXPECT_EQ(parseInt64("-9000000000").value, -9000000000LL);
}

}  // namespace
}  // namespace roost::sexp
