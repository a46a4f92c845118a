#include "roost/sexp/writer.hpp"

#include <charconv>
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

void appendFixed(std::string& out, double value, int decimals) {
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
