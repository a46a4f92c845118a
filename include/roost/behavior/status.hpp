#pragma once
// The result of ticking a behavior, and the capability a behavior reports for a goal.

#include <cstdint>

namespace roost::behavior {

enum class Status : std::uint8_t { Running, Success, Failure };

const char* toString(Status status);

// How well a behavior can achieve the goal it is given, now. `value` is in [0, 1]: 0 means it cannot
// achieve it (not applicable, precondition false, or no longer achievable), 1 means it surely can.
// `confidence` is in [0, 1] too: how sure the behavior is of `value` (1 when it does not estimate one).
// Values outside the range are clamped, NaN counts as 0.
struct Capability {
  double value = 0.0;
  double confidence = 1.0;
};

Capability clamped(Capability capability);

}  // namespace roost::behavior
