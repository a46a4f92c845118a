#pragma once
// Strict number conversion of atom text: the whole text must be the number (no leading or trailing
// spaces or garbage), NaN and infinity are refused, and values outside the type's range are errors.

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
NumberResult<double> parseDouble(std::string_view text);
// Decimal integer with an optional sign.
NumberResult<int> parseInt(std::string_view text);
NumberResult<long long> parseInt64(std::string_view text);

}  // namespace roost::sexp
