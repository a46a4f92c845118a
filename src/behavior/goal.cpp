#include "roost/behavior/goal.hpp"

namespace roost::behavior {

bool Goal::has(std::string_view name) const noexcept {
  for (const GoalArg& a : args) {
    if (a.name == name) return true;
  }
  return false;
}

double Goal::arg(std::string_view name, double fallback) const noexcept {
  for (const GoalArg& a : args) {
    if (a.name == name) return a.value;
  }
  return fallback;
}

}  // namespace roost::behavior
