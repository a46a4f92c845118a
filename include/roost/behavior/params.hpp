#pragma once
// Typed leaf parameters declared in code: a number, integer, boolean or string, with a default (none means
// the parameter is required), a range for numbers, a unit and a help text. The XML sets them as attributes.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace roost::behavior {

class Leaf;

// Parameter specs, built fluently: Num().def(0.5).range(0, 2).unit("m/s").help("walking speed").
struct Num {
  std::optional<double> defaultValue;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::string unitName;
  std::string helpText;

  Num& def(double v) { return defaultValue = v, *this; }
  Num& range(double lo, double hi) { return min = lo, max = hi, *this; }
  Num& unit(std::string u) { return unitName = std::move(u), *this; }
  Num& help(std::string h) { return helpText = std::move(h), *this; }
};

struct Int {
  std::optional<std::int64_t> defaultValue;
  std::int64_t min = std::numeric_limits<std::int32_t>::min();
  std::int64_t max = std::numeric_limits<std::int32_t>::max();
  std::string unitName;
  std::string helpText;

  Int& def(std::int64_t v) { return defaultValue = v, *this; }
  Int& range(std::int64_t lo, std::int64_t hi) { return min = lo, max = hi, *this; }
  Int& unit(std::string u) { return unitName = std::move(u), *this; }
  Int& help(std::string h) { return helpText = std::move(h), *this; }
};

struct Bool {
  std::optional<bool> defaultValue;
  std::string helpText;

  Bool& def(bool v) { return defaultValue = v, *this; }
  Bool& help(std::string h) { return helpText = std::move(h), *this; }
};

struct Str {
  std::optional<std::string> defaultValue;
  std::vector<std::string> choices;  // empty: any text
  std::string helpText;

  Str& def(std::string v) { return defaultValue = std::move(v), *this; }
  Str& oneOf(std::vector<std::string> c) { return choices = std::move(c), *this; }
  Str& help(std::string h) { return helpText = std::move(h), *this; }
};

enum class ParamType { Number, Integer, Boolean, String };
const char* toString(ParamType type);

using ParamValue = std::variant<double, std::int64_t, bool, std::string>;

struct ParamDef {
  std::string name;
  ParamType type = ParamType::Number;
  std::optional<ParamValue> def;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::string unit;
  std::string help;
  std::vector<std::string> choices;
  std::function<void(Leaf&, const ParamValue&)> assign;

  bool required() const { return !def.has_value(); }
  // e.g. "speed: number in [0, 2] m/s, default 0.5"
  std::string describe() const;
  // Parses an attribute value; on failure returns nullopt and sets `error` to what is wrong.
  std::optional<ParamValue> parse(std::string_view text, std::string& error) const;
};

std::string formatValue(const ParamValue& value);

}  // namespace roost::behavior
