#include "roost/sexp/number.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace roost::sexp {
namespace {

constexpr std::string_view kEmpty = "empty number";
constexpr std::string_view kNotNumber = "not a number";
constexpr std::string_view kTrailing = "trailing characters after the number";
constexpr std::string_view kNonFinite = "NaN and infinity are not accepted";
constexpr std::string_view kRange = "number out of range";

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// from_chars would accept "nan", "inf" and "infinity"; a number must start with a digit or a '.' digit.
bool startsLikeDecimal(std::string_view s) {
  if (s.empty()) return false;
  if (isDigit(s[0])) return true;
  return s[0] == '.' && s.size() > 1 && isDigit(s[1]);
}

template <class T>
NumberResult<T> parseInteger(std::string_view text) {
  if (text.empty()) return {T{}, kEmpty};
  std::string_view digits = text;
  if (digits[0] == '+') digits.remove_prefix(1);
  T value{};
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) return {T{}, kRange};
  if (ec != std::errc() || (digits[0] == '-' && digits.size() == 1)) return {T{}, kNotNumber};
  if (ptr != digits.data() + digits.size()) return {T{}, kTrailing};
  return {value, {}};
}

}  // namespace

NumberResult<double> parseDoubleGeneral(std::string_view text) {
  if (text.empty()) return {0.0, kEmpty};
  std::string_view body = text;
  bool negative = false;
  if (body[0] == '+' || body[0] == '-') {
    negative = body[0] == '-';
    body.remove_prefix(1);
  }
  if (!startsLikeDecimal(body)) {
    const bool nonFinite =
        !body.empty() && (body[0] == 'n' || body[0] == 'N' || body[0] == 'i' || body[0] == 'I');
    return {0.0, nonFinite ? kNonFinite : kNotNumber};
  }
  double value = 0;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
  const bool whole = ptr == body.data() + body.size();
  if (ec == std::errc::result_out_of_range) {
    if (!whole) return {0.0, kTrailing};
    // Overflow and underflow look alike here; strtod tells them apart (rare path, bounded copy).
    char buffer[128];
    if (body.size() >= sizeof buffer) return {0.0, kRange};
    body.copy(buffer, body.size());
    buffer[body.size()] = '\0';
    value = std::strtod(buffer, nullptr);
    if (std::isinf(value)) return {0.0, kRange};
  } else if (ec != std::errc()) {
    return {0.0, kNotNumber};
  } else if (!whole) {
    return {0.0, kTrailing};
  }
  return {negative ? -value : value, {}};
}

NumberResult<int> parseInt(std::string_view text) {
  return parseInteger<int>(text);
}
NumberResult<long long> parseInt64(std::string_view text) {
  return parseInteger<long long>(text);
}

}  // namespace roost::sexp
