#include "roost/behavior/params.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace roost::behavior {
namespace {

std::string shortNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

std::string range(const ParamDef& def) {
  const bool low = std::isfinite(def.min);
  const bool high = std::isfinite(def.max);
  if (def.type == ParamType::Integer) {
    // Integer ranges default to the 32-bit limits; only say so when they were narrowed.
    if (def.min <= -2147483648.0 && def.max >= 2147483647.0) return {};
  } else if (!low && !high) {
    return {};
  }
  return " in [" + (low ? shortNumber(def.min) : std::string("-inf")) + ", " +
         (high ? shortNumber(def.max) : std::string("inf")) + "]";
}

}  // namespace

const char* toString(ParamType type) {
  switch (type) {
    case ParamType::Number:
      return "number";
    case ParamType::Integer:
      return "integer";
    case ParamType::Boolean:
      return "boolean";
    case ParamType::String:
      return "string";
  }
  return "?";
}

std::string formatValue(const ParamValue& value) {
  if (const double* d = std::get_if<double>(&value)) return shortNumber(*d);
  if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return "\"" + std::get<std::string>(value) + "\"";
}

std::string ParamDef::describe() const {
  std::string out = name + ": " + toString(type);
  if (type == ParamType::Number || type == ParamType::Integer) out += range(*this);
  if (!unit.empty()) out += " " + unit;
  if (!choices.empty()) {
    out += " one of {";
    for (std::size_t i = 0; i < choices.size(); ++i)
      out += (i ? ", " : "") + choices[i];
    out += "}";
  }
  out += def ? ", default " + formatValue(*def) : ", required";
  if (!help.empty()) out += " (" + help + ")";
  return out;
}

std::optional<ParamValue> ParamDef::parse(std::string_view text, std::string& error) const {
  const std::string unitText = unit.empty() ? "" : " " + unit;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  switch (type) {
    case ParamType::Number: {
      double v = 0;
      auto [ptr, ec] = std::from_chars(begin, end, v);
      if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
        error = "expects a finite number" + unitText + ", got \"" + std::string(text) + "\"";
        return std::nullopt;
      }
      if (v < min || v > max) {
        error = "= " + shortNumber(v) + unitText + " is out of range" + range(*this);
        return std::nullopt;
      }
      return v;
    }
    case ParamType::Integer: {
      std::int64_t v = 0;
      auto [ptr, ec] = std::from_chars(begin, end, v);
      if (text.empty() || ec != std::errc() || ptr != end) {
        error = "expects an integer" + unitText + ", got \"" + std::string(text) + "\"";
        return std::nullopt;
      }
      if (static_cast<double>(v) < min || static_cast<double>(v) > max) {
        error = "= " + std::to_string(v) + unitText + " is out of range" + range(*this);
        return std::nullopt;
      }
      return v;
    }
    case ParamType::Boolean:
      if (text == "true" || text == "1") return true;
      if (text == "false" || text == "0") return false;
      error = "expects true or false, got \"" + std::string(text) + "\"";
      return std::nullopt;
    case ParamType::String:
      if (!choices.empty()) {
        for (const std::string& c : choices) {
          if (c == text) return std::string(text);
        }
        std::string list;
        for (std::size_t i = 0; i < choices.size(); ++i)
          list += (i ? ", " : "") + choices[i];
        error = "expects one of {" + list + "}, got \"" + std::string(text) + "\"";
        return std::nullopt;
      }
      return std::string(text);
  }
  return std::nullopt;
}

}  // namespace roost::behavior
