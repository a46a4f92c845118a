// GCC 12 reports a false -Wrestrict inside std::string operator+ (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "roost/xml/reader.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "roost/xml/node.hpp"

namespace roost::xml {
namespace {

template <typename T>
std::string formatNumber(T v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ')
    s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ')
    s.remove_suffix(1);
  return s;
}

std::string element(const xmlNode* node) {
  return "<" + std::string(name(node)) + ">";
}

template <typename T>
bool parseWhole(std::string_view text, T& value) {
  const std::string_view s = trimmed(text);
  if (s.empty()) return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

void Reader::error(const xmlNode* node, std::string message) const {
  report_({file_, line(node), std::move(message), false});
}

void Reader::warning(const xmlNode* node, std::string message) const {
  report_({file_, line(node), std::move(message), true});
}

void Reader::errorAt(int line, std::string message) const {
  report_({file_, line, std::move(message), false});
}

void Reader::allowOnly(const xmlNode* node, std::initializer_list<std::string_view> allowed) const {
  if (node == nullptr) return;
  for (const xmlAttr* a = node->properties; a != nullptr; a = a->next) {
    const std::string_view attr = reinterpret_cast<const char*>(a->name);
    bool ok = false;
    for (auto name : allowed)
      ok = ok || name == attr;
    if (ok) continue;
    std::string list;
    for (auto name : allowed)
      list += (list.empty() ? "" : ", ") + std::string(name);
    error(node, element(node) + ": unknown attribute '" + std::string(attr) +
                    "' (allowed: " + (list.empty() ? "none" : list) + ")");
  }
}

void Reader::missing(const xmlNode* node, const char* attr) const {
  error(node, element(node) + " needs the attribute '" + attr + "'");
}

std::string Reader::required(const xmlNode* node, const char* attr) const {
  auto v = attribute(node, attr);
  if (!v || v->empty()) {
    missing(node, attr);
    return {};
  }
  return *v;
}

// A number of type T within [lo, hi]: nullopt when absent, an error and nullopt when it is not one.
template <typename T>
std::optional<T> Reader::ranged(const xmlNode* node, const char* attr, T lo, T hi,
                                const char* expected) const {
  const auto text = attribute(node, attr);
  if (!text) return std::nullopt;
  T v{};
  if (!parseWhole(*text, v) || !std::isfinite(static_cast<double>(v))) {
    error(node, element(node) + ": '" + attr + "' expects " + expected + ", got \"" + *text + "\"");
    return std::nullopt;
  }
  if (v < lo || v > hi) {
    error(node, element(node) + ": '" + attr + "' = " + *text + " is outside [" + formatNumber(lo) + ", " +
                    formatNumber(hi) + "]");
    return std::nullopt;
  }
  return v;
}

template <typename T>
T Reader::requiredRanged(const xmlNode* node, const char* attr, T lo, T hi, const char* expected) const {
  if (!attribute(node, attr)) {
    missing(node, attr);
    return lo;
  }
  return ranged(node, attr, lo, hi, expected).value_or(lo);
}

std::optional<double> Reader::number(const xmlNode* node, const char* attr, double lo, double hi) const {
  return ranged(node, attr, lo, hi, "a finite number");
}

double Reader::requiredNumber(const xmlNode* node, const char* attr, double lo, double hi) const {
  return requiredRanged(node, attr, lo, hi, "a finite number");
}

std::optional<int> Reader::integer(const xmlNode* node, const char* attr, int lo, int hi) const {
  return ranged(node, attr, lo, hi, "a whole number");
}

int Reader::requiredInteger(const xmlNode* node, const char* attr, int lo, int hi) const {
  return requiredRanged(node, attr, lo, hi, "a whole number");
}

std::optional<bool> Reader::boolean(const xmlNode* node, const char* attr) const {
  const auto text = attribute(node, attr);
  if (!text) return std::nullopt;
  if (*text == "true") return true;
  if (*text == "false") return false;
  error(node, element(node) + ": '" + attr + "' expects true or false, got \"" + *text + "\"");
  return std::nullopt;
}

}  // namespace roost::xml
