#include "roost/behavior/diagnostic.hpp"

namespace roost::behavior {

std::string Diagnostic::str() const {
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));
  out.append(warning ? ": warning: " : ": error: ");
  out.append(message);
  return out;
}

std::string format(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics)
    out.append(d.str()).append("\n");
  return out;
}

bool hasErrors(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics) {
    if (!d.warning) return true;
  }
  return false;
}

}  // namespace roost::behavior
