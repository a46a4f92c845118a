#include "roost/behavior/status.hpp"

#include <algorithm>
#include <cmath>

namespace roost::behavior {

const char* toString(Status status) {
  switch (status) {
    case Status::Running:
      return "running";
    case Status::Success:
      return "success";
    case Status::Failure:
      return "failure";
  }
  return "?";
}

Capability clamped(Capability c) {
  auto unit = [](double v) { return std::isnan(v) ? 0.0 : std::clamp(v, 0.0, 1.0); };
  return {unit(c.value), std::isnan(c.confidence) ? 0.0 : unit(c.confidence)};
}

}  // namespace roost::behavior
