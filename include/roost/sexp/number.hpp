#pragma once
// Strict number conversion of atom text: the whole text must be the number (no leading or trailing
// spaces or garbage), NaN and infinity are refused, and values outside the type's range are errors.

#include <cstddef>
#include <string_view>

namespace roost::sexp {

template <class T>
struct NumberResult {
  T value{};
  std::string_view error;  // empty on success; otherwise a static message such as "number out of range"

  bool ok() const { return error.empty(); }
  explicit operator bool() const { return ok(); }
};

// Decimal floating point as printed by C/C++ streams: [+|-]digits[.digits][(e|E)[+|-]digits], also
// ".5" and "5.". Underflow to a denormal or zero is accepted as that value; overflow is an error.
// The value is the correctly rounded one (std::from_chars'), also on the inline fast path below.
NumberResult<double> parseDouble(std::string_view text);
// parseDouble without the fast path: std::from_chars for everything (the reference the fast path equals).
NumberResult<double> parseDoubleGeneral(std::string_view text);

namespace detail {
inline constexpr double kExactPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                         1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
}  // namespace detail

// Plain decimals as the servers send them ([-]digits[.digits], at most 15 digits): the digits make an
// integer m < 10^15 < 2^53 and at most 15 of them follow the point, so m and 10^k are exact doubles and
// m / 10^k is one correctly rounded division, the very value from_chars gives (Clinger's fast path).
// Anything else (a '+', longer, an exponent, an error) goes to parseDoubleGeneral.
inline NumberResult<double> parseDouble(std::string_view text) {
  const char* s = text.data();
  std::size_t n = text.size();
  const bool negative = n > 0 && s[0] == '-';
  if (negative) {
    ++s;
    --n;
  }
  if (n > 0 && n <= 16) {
    unsigned long long m = 0;
    std::size_t dot = n;
    std::size_t i = 0;
    for (; i < n; ++i) {
      const unsigned d = static_cast<unsigned>(static_cast<unsigned char>(s[i])) - '0';
      if (d < 10) {
        m = m * 10 + d;
      } else if (s[i] == '.' && dot == n) {
        dot = i;
      } else {
        break;
      }
    }
    // Whole text read, at least one digit, and 16 characters only with a point (15 digits).
    if (i == n && n - (dot != n) > 0 && (dot != n || n < 16)) {
      const double v = static_cast<double>(m) / detail::kExactPow10[dot == n ? 0 : n - 1 - dot];
      return {negative ? -v : v, {}};
    }
  }
  return parseDoubleGeneral(text);
}
// Decimal integer with an optional sign.
NumberResult<int> parseInt(std::string_view text);
NumberResult<long long> parseInt64(std::string_view text);

}  // namespace roost::sexp
