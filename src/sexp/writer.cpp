#include "roost/sexp/writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace roost::sexp {

void Writer::separate(bool isList) {
  if (needSeparator_) {
    // Two atoms always need a space. Lists need none; inside a list the spacing style decides.
    const bool space =
        depth_ == 0 ? !isList && !lastWasList_ : !isList || !lastWasList_ || spacing_ == Spacing::kSpaced;
    if (space) out_.push_back(' ');
  }
  lastWasList_ = isList;
}

Writer& Writer::open() {
  separate(true);
  out_.push_back('(');
  ++depth_;
  needSeparator_ = false;
  return *this;
}

Writer& Writer::open(std::string_view head) {
  open();
  return atom(head);
}

Writer& Writer::close() {
  out_.push_back(')');
  if (depth_ > 0) --depth_;
  needSeparator_ = true;
  lastWasList_ = true;
  return *this;
}

Writer& Writer::atom(std::string_view text) {
  separate(false);
  out_.append(text);
  needSeparator_ = true;
  return *this;
}

Writer& Writer::string(std::string_view text) {
  separate(false);
  out_.push_back('"');
  for (const char c : text) {
    if (c == '"' || c == '\\') out_.push_back('\\');
    out_.push_back(c);
  }
  out_.push_back('"');
  needSeparator_ = true;
  return *this;
}

Writer& Writer::integer(long long value) {
  separate(false);
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out_.append(buf, r.ptr);
  needSeparator_ = true;
  return *this;
}

Writer& Writer::fixed(double value, int decimals) {
  separate(false);
  appendFixed(out_, value, decimals);
  needSeparator_ = true;
  return *this;
}

Writer& Writer::shortest(double value) {
  separate(false);
  appendShortest(out_, value);
  needSeparator_ = true;
  return *this;
}

Writer& Writer::raw(std::string_view text) {
  out_.append(text);
  return *this;
}

bool isPlainAtom(std::string_view text) {
  if (text.empty() || text[0] == '"') return false;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x21 || u > 0x7E || c == '(' || c == ')') return false;
  }
  return true;
}

namespace {

// The characters of std::to_chars(fixed, decimals) for the values a perception or an action holds, about 4x
// faster; false (to_chars decides) for more than 9 decimals, |value| * 10^decimals >= 2^50, NaN, infinities
// and values within rounding error of a tie. |value| * 10^decimals is rounded once (the scale is exact), so
// it is within value * 10^decimals * 2^-53 of the exact product: away from a tie both round the same way.
bool appendFixedFast(std::string& out, double value, int decimals) {
  static constexpr double kScale[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
  if (decimals < 0 || decimals > 9) return false;
  const double scaled = std::fabs(value) * kScale[decimals];
  if (!(scaled < 0x1p50)) return false;
  const double whole = std::floor(scaled);
  const double frac = scaled - whole;  // exact
  if (std::fabs(frac - 0.5) <= scaled * 0x1p-52 + 0x1p-60) return false;
  std::uint64_t n = static_cast<std::uint64_t>(whole) + (frac > 0.5 ? 1 : 0);
  char buf[32];
  char* const end = buf + sizeof buf;
  char* p = end;
  for (int d = 0; d < decimals; ++d) {
    *--p = static_cast<char>('0' + n % 10);
    n /= 10;
  }
  if (decimals > 0) *--p = '.';
  do {
    *--p = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n != 0);
  if (std::signbit(value)) *--p = '-';  // to_chars writes "-0.00" too
  out.append(p, static_cast<std::size_t>(end - p));
  return true;
}

}  // namespace

void appendFixed(std::string& out, double value, int decimals) {
  if (appendFixedFast(out, value, decimals)) return;
  char buf[352];  // enough for DBL_MAX in fixed notation with a few decimals
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  if (r.ec == std::errc()) {
    out.append(buf, r.ptr);
  } else {
    const int n = std::snprintf(buf, sizeof buf, "%.*e", decimals, value);
    out.append(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  }
}

void appendShortest(std::string& out, double value) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

}  // namespace roost::sexp
