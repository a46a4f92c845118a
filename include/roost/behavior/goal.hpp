#pragma once
// The goal a parent gives to a behavior: what "achieved" means (a predicate expression evaluated by the
// engine) and named numeric arguments that leaves and predicates may read (e.g. a target position).

#include <span>
#include <string>
#include <string_view>

namespace roost::behavior {

struct GoalArg {
  std::string name;
  double value = 0.0;
};

struct Goal {
  std::string_view text;  // the goal expression as written in the XML; empty when the slot has none
  std::span<const GoalArg> args;

  bool has(std::string_view name) const noexcept;
  double arg(std::string_view name, double fallback) const noexcept;
};

}  // namespace roost::behavior
